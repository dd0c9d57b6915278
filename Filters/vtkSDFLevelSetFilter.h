/**
 * @class   vtkSDFLevelSetFilter
 * @brief   Turns an image of signed distances into SDF data: a grid node that travels
 *          through the pipeline like the other SDF sources.
 *
 * Input: a vtkImageData whose point array (the active scalars, or the one named by
 * ArrayName) holds one signed distance per point, negative inside, e.g. the output of
 * vtkSDFOpenVDBReader or vtkSDFSampler.
 * Output: the box of the image carrying the node's JSON, `{"type": "grid", "field":
 * "SDFGrid0"}`, and the grid's values and geometry as field arrays (vtkSDFFieldData), so
 * ParaView's "SDF Surface" representation sphere-traces the level set and the SDF
 * filters (combine, transform, sample) take it as input. The values are the input's
 * minus IsoValue (the traced surface is the IsoValue level set), as floats.
 *
 * Errors (no such array, several components, fewer than 2 points along an axis) are
 * VTK errors and leave the output empty.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFLevelSetFilter> levelSet;
 * levelSet->SetInputConnection(reader->GetOutputPort()); // vtkSDFOpenVDBReader
 * mapper->SetInputConnection(levelSet->GetOutputPort());  // vtkSDFMapper
 * @endcode
 * Tests: Testing/Filters/TestSDFLevelSetFilter.cxx, Testing/ParaView/test_level_set.py
 */
#ifndef vtkSDFLevelSetFilter_h
#define vtkSDFLevelSetFilter_h

#include "SDFTraceFiltersModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // std::string

class SDFTRACEFILTERS_EXPORT vtkSDFLevelSetFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFLevelSetFilter* New();
  vtkTypeMacro(vtkSDFLevelSetFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Point array of distances; empty (the default) means the active scalars. */
  vtkSetStdStringFromCharMacro(ArrayName);
  vtkGetCharFromStdStringMacro(ArrayName);
  ///@}

  ///@{
  /** The level traced as the surface (default 0). */
  vtkSetMacro(IsoValue, double);
  vtkGetMacro(IsoValue, double);
  ///@}

  ///@{
  /**
   * Distances are clamped to [-Background, Background]; 0 (the default) takes the
   * image's "LevelSetBackground" field (a .vdb import), else no clamping (vtkSDFGrid).
   */
  vtkSetClampMacro(Background, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Background, double);
  ///@}

protected:
  vtkSDFLevelSetFilter() = default;
  ~vtkSDFLevelSetFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSDFLevelSetFilter(const vtkSDFLevelSetFilter&) = delete;
  void operator=(const vtkSDFLevelSetFilter&) = delete;

  std::string ArrayName;
  double IsoValue = 0.0;
  double Background = 0.0;
};

#endif
