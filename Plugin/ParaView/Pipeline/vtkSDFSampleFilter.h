/**
 * @class   vtkSDFSampleFilter
 * @brief   vtkSDFSampler as a pipeline filter: samples the SDF its input carries.
 *
 * Input: data carrying an SDF in its field data (vtkSDFFieldData: SDF sources and
 * filters). Output: vtkSDFSampler's image over the SDF's padded bounds, with
 * SampleDimensions points, point data "Distance" (and "Gradient"), and the input's SDF
 * field arrays, so the image still carries its SDF.
 *
 * The whole extent depends on SampleDimensions only (announced in RequestInformation);
 * origin and spacing follow the SDF's bounds at the requested time and are set in
 * RequestData, the way vtkResampleToImage does with its input's bounds: the SDF is data
 * and is not known before the input has executed.
 *
 * Pieces: the filter produces sub-extents and samples only the UPDATE_EXTENT, so under
 * `mpiexec pvbatch` each rank samples its own slab of the grid (the SDF input is
 * requested whole on every rank) and the slabs tile the one-rank image exactly.
 *
 * Time: UPDATE_TIME_STEP of the request, else the input's "SDFTime".
 * ParaView: "SDF Sample" (Plugin/ParaView/SDFTrace/SDFFilters.xml).
 */
#ifndef vtkSDFSampleFilter_h
#define vtkSDFSampleFilter_h

#include "SDFTraceParaViewPipelineModule.h" // export macro
#include "vtkImageAlgorithm.h"

class SDFTRACEPARAVIEWPIPELINE_EXPORT vtkSDFSampleFilter : public vtkImageAlgorithm
{
public:
  static vtkSDFSampleFilter* New();
  vtkTypeMacro(vtkSDFSampleFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** As in vtkSDFSampler. */
  vtkSetVector3Macro(SampleDimensions, int);
  vtkGetVector3Macro(SampleDimensions, int);
  vtkSetMacro(BoundsPadding, double);
  vtkGetMacro(BoundsPadding, double);
  vtkSetMacro(ComputeGradients, bool);
  vtkGetMacro(ComputeGradients, bool);
  vtkSetMacro(NarrowBand, bool);
  vtkGetMacro(NarrowBand, bool);
  vtkSetMacro(BandWidth, double);
  vtkGetMacro(BandWidth, double);
  ///@}

protected:
  vtkSDFSampleFilter();
  ~vtkSDFSampleFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int SampleDimensions[3] = { 64, 64, 64 };
  double BoundsPadding = 0.05;
  bool ComputeGradients = false;
  bool NarrowBand = false;
  double BandWidth = 0.0;

private:
  vtkSDFSampleFilter(const vtkSDFSampleFilter&) = delete;
  void operator=(const vtkSDFSampleFilter&) = delete;
};

#endif
