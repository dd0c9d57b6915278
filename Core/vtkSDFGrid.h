/**
 * @class   vtkSDFGrid
 * @brief   An SDF node backed by a voxel grid of distances (e.g. a level set read from
 *          a .vdb file), sampled trilinearly on the CPU and as a 3D texture on the GPU.
 *
 * Input: SetImage(image), a vtkImageData whose point scalars (or the point array named
 * by ArrayName) hold signed distances in world units at the grid points, negative
 * inside. vtkSDFOpenVDBReader produces such images and a node over them (GetSDF()).
 *
 * Output: the node's value at p. Inside the image box: the trilinear interpolation of
 * the values, clamped to [-Background, Background] (the narrow band of a level set;
 * values beyond it only say "at least that far"). Outside the box, with q the nearest
 * point of the box, a = |p - q| and g the value at q: sqrt(a^2 + g^2) when g >= 0, a
 * true lower bound of the distance because the surface lies in the box and q is p's
 * projection onto it, and g + a when g < 0 (a surface cut open by the box). The
 * Lipschitz constant is measured from the data: the largest gradient of the trilinear
 * interpolant over the cells, at least 1 (and times sqrt(2) when the box boundary has
 * negative values), so sphere tracing stays a valid bound even for data that is not an
 * exact distance. The values are the data, not divided by that constant: GetLipschitz()
 * reports it (usually close to 1 for a level set) and a tree holding the grid reports the
 * largest of its nodes'. ComputeBounds() is the image's bounds, grown by the background
 * where the boundary has negative values (the surface cut open by the box continues
 * outside it, at most that far, since g >= -Background), so that outside the box the
 * value is at least the distance to it.
 *
 * On the GPU the values are one R32F texture (vtkSDFGLSLWriter::AddTexture) sampled
 * with linear filtering, which vtkSDFMapper uploads and binds.
 *
 * JSON: the node type is "grid". The image lives outside the JSON: with a FieldName the
 * node is written as `{"type": "grid", "field": "SDFGrid0"}`, naming two arrays of the
 * field data that carries the JSON (WriteFieldArrays(): "SDFGrid0", the float values,
 * and "SDFGrid0Geometry", dimensions, origin, spacing and background), which
 * vtkSDFSceneIO::ReadNode() resolves with ReadFieldArrays(). vtkSDFLevelSetFilter
 * (Filters) makes such data from an image of distances.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFOpenVDBReader> reader;  // Filters: OpenVDB level set -> image + node
 * reader->SetFileName("sphere.vdb");
 * reader->Update();
 * mapper->SetSDF(reader->GetSDF());    // or: grid->SetImage(reader->GetOutput())
 * @endcode
 * Tests: Testing/Filters/TestSDFOpenVDBRender.cxx
 */
#ifndef vtkSDFGrid_h
#define vtkSDFGrid_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class vtkFieldData;
class vtkImageData;

class SDFTRACECORE_EXPORT vtkSDFGrid : public vtkSDFNode
{
public:
  static vtkSDFGrid* New();
  vtkTypeMacro(vtkSDFGrid, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "grid"; }
  double GetLipschitz() override;
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** The image of distances (at least 2 points along each axis). */
  virtual void SetImage(vtkImageData* image);
  vtkGetObjectMacro(Image, vtkImageData);
  ///@}

  ///@{
  /** Point array holding the distances; empty (the default) means the point scalars. */
  vtkSetStdStringFromCharMacro(ArrayName);
  vtkGetCharFromStdStringMacro(ArrayName);
  ///@}

  ///@{
  /**
   * Values are clamped to [-Background, Background]. 0 (the default) takes the image's
   * field array "LevelSetBackground" when there is one (vtkSDFOpenVDBReader writes it),
   * else the largest |value| (no clamping).
   */
  vtkSetClampMacro(Background, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Background, double);
  ///@}

  ///@{
  /**
   * Name of the field arrays the node's JSON refers to ("field"); empty (the default)
   * means the node has no JSON form that can be read back.
   */
  vtkSetStdStringFromCharMacro(FieldName);
  vtkGetCharFromStdStringMacro(FieldName);
  ///@}

  /**
   * Adds the arrays FieldName and FieldName + "Geometry" to fd: the clamped float
   * values the node samples and its dimensions, origin, spacing and background (10
   * doubles). Returns false (and reports a VTK error) without a name or a valid image.
   */
  bool WriteFieldArrays(vtkFieldData* fd);

  /**
   * Sets the image from the arrays WriteFieldArrays() wrote to fd under FieldName.
   * Returns false and fills `error` when they are missing or inconsistent.
   */
  bool ReadFieldArrays(vtkFieldData* fd, std::string& error);

  /** The suffix of the geometry array's name. */
  static const char* GetGeometrySuffix() { return "Geometry"; }

  /** The clamp value in use (after Update()). */
  double GetEffectiveBackground();

  /** MTime including the image's (and so its arrays'). */
  vtkMTimeType GetMTime() override;

  /**
   * The single-component float image the node samples (values clamped), which it
   * registers with the GLSL writer as its texture; valid after Update().
   */
  vtkImageData* GetTextureImage();

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
#endif

protected:
  bool HasExternalData() const override
  {
    return true;
  }
  vtkSDFGrid();
  ~vtkSDFGrid() override;

  void ComputeDerivedValues(std::vector<float>& packed) override;
  // A trilinear interpolation of eight samples (a texture read on the GPU).
  int GetOwnEvaluationCost() override
  {
    return vtkSDFNode::GetCullingCost();
  }
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFGrid(const vtkSDFGrid&) = delete;
  void operator=(const vtkSDFGrid&) = delete;

  /** Converts the input to TextureImage and measures the Lipschitz constant. */
  bool PrepareSamples();

  vtkImageData* Image = nullptr;
  vtkImageData* TextureImage = nullptr;
  std::string ArrayName;
  std::string FieldName;
  double Background = 0.0;
  double EffectiveBackground = 0.0;
  double MeasuredLipschitz = 1.0;
  bool NegativeBoundary = false;
  bool Valid = false;

  // What Evaluate() reads (owned by TextureImage): the values, the point counts and the
  // box (origin and far corner), all as the GPU sees them.
  const float* Samples = nullptr;
  int Dimensions[3] = { 0, 0, 0 };
  float Lo[3] = { 0.0f, 0.0f, 0.0f };
  float Hi[3] = { 0.0f, 0.0f, 0.0f };
  float InvSpacing[3] = { 1.0f, 1.0f, 1.0f };
};

#endif
