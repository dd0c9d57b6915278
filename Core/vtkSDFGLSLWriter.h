/**
 * @class   vtkSDFGLSLWriter
 * @brief   Turns SDF node trees into GLSL source for the tracing and particle shaders.
 *
 * Every node becomes two functions, `float sdfN<k>(vec3 p)` and `vec4 sdfN<k>c(vec3 p)`
 * (distance, r, g, b), calling its children's. Parameters are read from one uniform
 * array `sdfP[]` whose layout is the pre-order concatenation of the nodes' packed values
 * (vtkSDFNode::AppendPackedValues), so a new parameter value is a new upload of the array
 * and only a new tree structure changes the source.
 *
 * Nodes backed by voxel data (vtkSDFGrid) also register 3D textures with AddTexture():
 * texture k is the uniform `sampler3D sdfTex<k>`, declared by GetSource(); the mapper
 * uploads GetTexture(k)'s single float component of point scalars and binds it.
 *
 * Nodes whose parameters are too many for uniforms (a union's data-driven run of
 * primitives, vtkSDFFoldNode) register themselves with AddData(): data k is the uniform
 * `sampler2D sdfData<k>` of RGBA float texels, DataWidth texels a row, which the mapper
 * fills from CollectData(k) and reads with texelFetch (no filtering).
 *
 * Usage: AddScene(root, "sdfMap") for each tree, then GetSource() for the declarations
 * (uniform array, textures, shared library from Shaders/sdf, node functions, entry
 * points) and CollectUniformValues() each frame.
 */
#ifndef vtkSDFGLSLWriter_h
#define vtkSDFGLSLWriter_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkObject.h"

#include <string> // std::string
#include <vector> // std::vector

class vtkImageData;
class vtkSDFNode;

class SDFTRACECORE_EXPORT vtkSDFGLSLWriter : public vtkObject
{
public:
  static vtkSDFGLSLWriter* New();
  vtkTypeMacro(vtkSDFGLSLWriter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Forgets every tree added so far. */
  void Reset();

  ///@{
  /**
   * Off (default): every packed value is an element of the uniform array sdfP, so that
   * editing a parameter changes no shader. On: values that do not change with time are
   * written into the source as literals, which the GLSL compiler folds (a zero centre,
   * an identity matrix, a constant radius); the source then changes with any edit, so
   * a caller that rebuilds its shader when the source changes sees each edit. For
   * shaders run many times per edit (the particle step). Set it before AddScene().
   */
  vtkSetMacro(InlineConstants, bool);
  vtkGetMacro(InlineConstants, bool);
  vtkBooleanMacro(InlineConstants, bool);
  ///@}

  ///@{
  /**
   * On: unions and differences call a costly child only behind the test of its box
   * (sdfBoxNearer), as the C++ evaluation always does (vtkSDFFoldNode); the value is the
   * same. Off (default): every child is called. A branch saves work only where all the
   * pixels a GPU runs together skip it; Mesa's llvmpipe runs both sides of a branch
   * under a mask, and there the tests cost more than they save on the default scene
   * (measured: about +20 % per frame; -10 % for a twist beside 20 spheres). For hardware
   * whose branches are real. Set it before AddScene().
   */
  vtkSetMacro(CullChildren, bool);
  vtkGetMacro(CullChildren, bool);
  vtkBooleanMacro(CullChildren, bool);
  ///@}

  /**
   * Emits the tree rooted at root and entry points `float <entry>(vec3 p)` and
   * `vec4 <entry>c(vec3 p)`. Returns false (with an error) for an incomplete tree.
   */
  bool AddScene(vtkSDFNode* root, const char* entry);

  /** The GLSL declarations: uniform array, shared library, functions, entry points. */
  std::string GetSource();

  /** Number of floats in the uniform array (at least 1). */
  int GetNumberOfUniformValues();

  /** Current values of the uniform array for the trees added, in order. */
  void CollectUniformValues(std::vector<float>& values);

  /** The shared GLSL/C++ library (primitives, operators, domain maps). */
  static std::string GetLibrarySource();

  ///@{
  /** Used by nodes while emitting. */
  int Reserve(int count);
  std::string NewFunctionName();
  void AddFunction(const std::string& code);
  std::string Uniform(int index);
  std::string UniformVec3(int index);
  std::string UniformMat3(int index);
  /**
   * Registers an image whose point scalars (one float component) a node samples as a
   * 3D texture; returns its index k, whose uniform is GetTextureName(k). The same
   * image registered twice gets one texture.
   */
  int AddTexture(vtkImageData* image);
  ///@}

  /**
   * Registers a node whose GPU data (vtkSDFNode::AppendGLSLData) its GLSL reads from the
   * sampler GetDataName(k); returns k. The same node registered twice gets one texture.
   */
  int AddData(vtkSDFNode* owner);

  ///@{
  /**
   * The data textures registered since the last Reset(): their number, their samplers,
   * and the current texels of data k (whole rows of DataWidth RGBA texels).
   */
  int GetNumberOfData();
  static std::string GetDataName(int k);
  void CollectData(int k, std::vector<float>& texels);
  static int GetDataWidth();
  ///@}

  ///@{
  /** The textures registered since the last Reset(), in index order. */
  int GetNumberOfTextures();
  vtkImageData* GetTexture(int i);
  static std::string GetTextureName(int i);
  ///@}

protected:
  vtkSDFGLSLWriter();
  ~vtkSDFGLSLWriter() override;

private:
  vtkSDFGLSLWriter(const vtkSDFGLSLWriter&) = delete;
  void operator=(const vtkSDFGLSLWriter&) = delete;

  std::vector<vtkSDFNode*> Roots;
  bool InlineConstants = false;
  bool CullChildren = false;
  std::vector<float> Values;        // the packed values of the trees, when inlining
  std::vector<char> TimeDependence; // AppendPackedTimeDependence() of the trees
  std::vector<vtkImageData*> Textures;
  std::vector<vtkSDFNode*> DataOwners;
  std::string Functions;
  int NumberOfValues = 0;
  int NumberOfFunctions = 0;
};

#endif
