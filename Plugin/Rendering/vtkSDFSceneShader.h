/**
 * @class   vtkSDFSceneShader
 * @brief   The GPU side of an SDF scene for a shader: its GLSL (vtkSDFGLSLWriter), its
 *          packed parameters (the uniform array sdfP) and the 3D textures of its grids.
 *
 * Shared by vtkSDFMapper (the tracing shader) and the GPU particle simulator (the particle
 * step's shaders). Update() emits the trees' GLSL when they change: another tree, a new
 * structure (vtkSDFNode::GetStructureKey) or, with InlineConstants, another value written
 * as a literal; GetSourceVersion() tells the caller when the source itself changed, that
 * is, when its shader must be rebuilt. Bind() sets sdfP from the trees' current values
 * (so a parameter edit recompiles nothing), uploads the images of vtkSDFGrid nodes (and
 * vtkSDFImplicitFunction's samples) that are new or modified since their last upload, and
 * binds them to the samplers the writer names (vtkSDFGLSLWriter::GetTextureName). The
 * data of data-driven unions (vtkSDFGLSLWriter::AddData: BVH nodes and primitives' packed
 * values) goes to one GL_RGBA32F 2D texture per node, read unfiltered, uploaded again
 * only when its texels change.
 *
 * Input: the scene tree (entry `sdfMap`) and optionally a colour tree (entry
 * `sdfColorField`); a current OpenGL context and a program made current by the caller.
 * Output: GetSource() for the caller's shader; the uniforms and textures set on each
 * program passed to Bind(), one GL_R32F 3D texture per image, filtered trilinearly by the
 * hardware and clamped to the edge. Errors (an invalid tree, an image that is not one
 * float per point, a texture the context refuses) make Update() or Bind() return false
 * with GetLastError() for the caller to report; the helper prints nothing itself (its
 * vtkSDFGLSLWriter reports an invalid tree as its own error). Tests: TestSDFSceneShader
 * (Testing/Rendering), the mapper's tests, GPUOnly.GridScenesCollideAsOnTheCPU
 * (Testing/Particles).
 */
#ifndef vtkSDFSceneShader_h
#define vtkSDFSceneShader_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkObject.h"

#include <string> // std::string
#include <vector> // std::vector

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkSDFGLSLWriter;
class vtkSDFNode;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class SDFTRACERENDERING_EXPORT vtkSDFSceneShader : public vtkObject
{
public:
  static vtkSDFSceneShader* New();
  vtkTypeMacro(vtkSDFSceneShader, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Values that do not change with time as literals in the source
   * (vtkSDFGLSLWriter::InlineConstants): every edit of one then changes the source.
   * Off by default.
   */
  vtkSetMacro(InlineConstants, bool);
  vtkGetMacro(InlineConstants, bool);
  vtkBooleanMacro(InlineConstants, bool);
  ///@}

  /**
   * Emits sdf as `sdfMap` and, when given, colorSDF as `sdfColorField`, unless these trees
   * were emitted last with the same structure (and literals). False, with GetLastError(),
   * for a missing or invalid tree.
   */
  bool Update(vtkSDFNode* sdf, vtkSDFNode* colorSDF = nullptr);

  /** The GLSL declarations of the last Update(): sdfP, the samplers, the functions. */
  const std::string& GetSource() { return this->Source; }

  /**
   * Changes whenever Update() emits a source other than the previous one (never 0): a
   * shader built from version v is current while this is still v.
   */
  vtkGetMacro(SourceVersion, unsigned long);

  /** Number of floats in sdfP (at least 1). */
  int GetNumberOfUniformValues();

  /**
   * Sets sdfP on the program (made current by the caller) to the trees' current values,
   * uploads the textures that are new or modified, activates them and points the
   * program's samplers at their units. False, with GetLastError(), when an image cannot
   * be uploaded (that texture stays unbound; the others are bound).
   */
  bool Bind(vtkOpenGLRenderWindow* win, vtkShaderProgram* program);

  /** Frees the texture units Bind() took (after the draws). */
  void Deactivate();

  /** Frees the textures and forgets the emitted trees (the next Update() emits again). */
  void ReleaseGraphicsResources(vtkWindow* win);

  /** Textures uploaded since this object was made (each upload of each image counts). */
  vtkGetMacro(NumberOfUploads, int);

  /** Why the last Update() or Bind() returned false. */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkSDFSceneShader();
  ~vtkSDFSceneShader() override;

  /**
   * What the source depends on: the trees' structure keys and, with InlineConstants, the
   * bits of the values written as literals.
   */
  std::string ComputeKey(vtkSDFNode* sdf, vtkSDFNode* colorSDF);
  /** Uploads one image into a texture; false with LastError. */
  bool Upload(int index, vtkImageData* image, vtkTextureObject* texture);
  void FreeTextures(vtkWindow* win, size_t keep);
  /** Uploads the data textures that changed and binds them all; false with LastError. */
  bool BindData(vtkOpenGLRenderWindow* win, vtkShaderProgram* program);
  void FreeData(vtkWindow* win);

  vtkSDFGLSLWriter* Writer = nullptr;
  bool InlineConstants = false;
  std::string Source;
  std::string Key;
  unsigned long SourceVersion = 0;
  // The trees of the last emission (the writer holds references to them).
  vtkSDFNode* Trees[2] = { nullptr, nullptr };
  std::vector<float> UniformValues;
  int NumberOfUploads = 0;
  std::string LastError;

  struct SceneTexture
  {
    vtkTextureObject* Texture = nullptr;
    vtkImageData* Image = nullptr; // compared only, never dereferenced
    vtkMTimeType Uploaded = 0;
  };
  std::vector<SceneTexture> Textures;

  struct SceneData
  {
    vtkTextureObject* Texture = nullptr;
    std::vector<float> Uploaded; // the texels of the last upload
  };
  std::vector<SceneData> Data;
  std::vector<float> DataValues;

private:
  vtkSDFSceneShader(const vtkSDFSceneShader&) = delete;
  void operator=(const vtkSDFSceneShader&) = delete;
};

#endif
