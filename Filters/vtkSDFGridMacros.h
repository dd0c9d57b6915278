/**
 * @file   vtkSDFGridMacros.h
 * @brief  The SDF and grid properties that vtkSDFSampler and vtkSDFMesher share, declared
 *         and implemented once.
 *
 * vtkSDFGridPropertiesMacro() declares, at the end of a filter's public section:
 * - SetSDF()/GetSDF(): the SDF to sample, else the one the optional input port 0 carries
 *   (FillInputPortInformation());
 * - SetModelBounds()/GetModelBounds(): the region sampled; setting it turns UseSDFBounds
 *   off. With UseSDFBounds on (the default) the region is the SDF's ComputeBounds() grown
 *   on each side by BoundsPadding (default 0.05) times the largest side, and by at least
 *   two voxels, so that a contour of the grid is closed;
 * - SampleDimensions: number of points along each axis (default 64^3), used when Spacing
 *   is 0;
 * - Spacing: distance between points (all three positive), or (0, 0, 0) (the default) to
 *   use SampleDimensions; with a spacing the grid starts at the region's minimum corner
 *   and has enough points to cover it;
 * - MemoryLimit: the largest grid the filter allocates, in MiB; 0 (the default) means
 *   the available physical memory, which is always an upper limit too;
 * - GetMTime(), which includes the SDF's modification time;
 * and leaves the class in its protected section, with the members SDF, ModelBounds,
 * UseSDFBounds, BoundsPadding, SampleDimensions, Spacing and MemoryLimit,
 * PrintGridProperties(), RequestUpdateExtent(), which asks for the whole input
 * whatever part of the output is requested (the SDF is needed whole), and the
 * declarations of the RequestInformation() and RequestData() each filter defines.
 * vtkSDFGridPropertiesImplementationMacro(thisClass) defines them in the filter's .cxx,
 * which includes vtkSDFPipelineInput.h.
 * The Python and ParaView wrappers see the properties as each filter's own.
 */
#ifndef vtkSDFGridMacros_h
#define vtkSDFGridMacros_h

#include "vtkIndent.h"         // PrintGridProperties
#include "vtkSetGet.h"         // vtkSetMacro and friends
#include "vtkSystemIncludes.h" // ostream

#include <algorithm> // std::copy, std::equal, std::max

class vtkInformation;
class vtkInformationVector;
class vtkSDFNode;

// clang-format off
#define vtkSDFGridPropertiesMacro()                                                               \
  virtual void SetSDF(vtkSDFNode* sdf);                                                          \
  vtkGetObjectMacro(SDF, vtkSDFNode);                                                            \
  virtual void SetModelBounds(double x0, double x1, double y0, double y1, double z0, double z1);  \
  virtual void SetModelBounds(const double bounds[6]);                                           \
  vtkGetVector6Macro(ModelBounds, double);                                                       \
  vtkSetMacro(UseSDFBounds, bool);                                                               \
  vtkGetMacro(UseSDFBounds, bool);                                                               \
  vtkBooleanMacro(UseSDFBounds, bool);                                                           \
  vtkSetMacro(BoundsPadding, double);                                                            \
  vtkGetMacro(BoundsPadding, double);                                                            \
  vtkSetVector3Macro(SampleDimensions, int);                                                     \
  vtkGetVector3Macro(SampleDimensions, int);                                                     \
  vtkSetVector3Macro(Spacing, double);                                                           \
  vtkGetVector3Macro(Spacing, double);                                                           \
  void SetSpacing(double h) { this->SetSpacing(h, h, h); }                                       \
  vtkSetMacro(MemoryLimit, double);                                                              \
  vtkGetMacro(MemoryLimit, double);                                                              \
  vtkMTimeType GetMTime() override;                                                              \
                                                                                                 \
protected:                                                                                       \
  int FillInputPortInformation(int port, vtkInformation* info) override;                         \
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,           \
    vtkInformationVector* outputVector) override;                                                \
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,            \
    vtkInformationVector* outputVector) override;                                                \
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,                   \
    vtkInformationVector* outputVector) override;                                                \
  void PrintGridProperties(ostream& os, vtkIndent indent);                                       \
  vtkSDFNode* SDF = nullptr;                                                                     \
  double ModelBounds[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 };                                   \
  bool UseSDFBounds = true;                                                                      \
  double BoundsPadding = 0.05;                                                                   \
  int SampleDimensions[3] = { 64, 64, 64 };                                                      \
  double Spacing[3] = { 0.0, 0.0, 0.0 };                                                         \
  double MemoryLimit = 0.0

#define vtkSDFGridPropertiesImplementationMacro(thisClass)                                        \
  vtkCxxSetObjectMacro(thisClass, SDF, vtkSDFNode);                                              \
  void thisClass::SetModelBounds(double x0, double x1, double y0, double y1, double z0, double z1) \
  {                                                                                              \
    const double b[6] = { x0, x1, y0, y1, z0, z1 };                                              \
    this->SetModelBounds(b);                                                                     \
  }                                                                                              \
  void thisClass::SetModelBounds(const double bounds[6])                                         \
  {                                                                                              \
    if (!this->UseSDFBounds && std::equal(bounds, bounds + 6, this->ModelBounds))                \
    {                                                                                            \
      return;                                                                                    \
    }                                                                                            \
    std::copy(bounds, bounds + 6, this->ModelBounds);                                            \
    this->UseSDFBounds = false;                                                                  \
    this->Modified();                                                                            \
  }                                                                                              \
  vtkMTimeType thisClass::GetMTime()                                                             \
  {                                                                                              \
    vtkMTimeType t = this->Superclass::GetMTime();                                               \
    return this->SDF ? std::max(t, this->SDF->GetMTime()) : t;                                   \
  }                                                                                              \
  int thisClass::FillInputPortInformation(int, vtkInformation* info)                             \
  {                                                                                              \
    /* Optional: an SDF carried as data (vtkSDFFieldData) when SetSDF() was not called. */      \
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");                       \
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);                                             \
    return 1;                                                                                    \
  }                                                                                              \
  int thisClass::RequestUpdateExtent(                                                            \
    vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)                  \
  {                                                                                              \
    sdftrace::pipeline::RequestWholeInput(inputVector[0]);                                       \
    return 1;                                                                                    \
  }                                                                                              \
  void thisClass::PrintGridProperties(ostream& os, vtkIndent indent)                             \
  {                                                                                              \
    os << indent << "SDF: " << (this->SDF ? this->SDF->GetNodeType() : "(none)") << "\n";        \
    os << indent << "UseSDFBounds: " << this->UseSDFBounds << "\n";                              \
    os << indent << "ModelBounds: " << this->ModelBounds[0] << ", " << this->ModelBounds[1]      \
       << ", " << this->ModelBounds[2] << ", " << this->ModelBounds[3] << ", "                   \
       << this->ModelBounds[4] << ", " << this->ModelBounds[5] << "\n";                          \
    os << indent << "BoundsPadding: " << this->BoundsPadding << "\n";                            \
    os << indent << "SampleDimensions: " << this->SampleDimensions[0] << ", "                    \
       << this->SampleDimensions[1] << ", " << this->SampleDimensions[2] << "\n";                \
    os << indent << "Spacing: " << this->Spacing[0] << ", " << this->Spacing[1] << ", "          \
       << this->Spacing[2] << "\n";                                                              \
    os << indent << "MemoryLimit: " << this->MemoryLimit << " MiB\n";                           \
  }                                                                                              \
  static_assert(true, "")
// clang-format on

#endif
