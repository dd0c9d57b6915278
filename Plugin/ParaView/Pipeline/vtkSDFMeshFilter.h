/**
 * @class   vtkSDFMeshFilter
 * @brief   vtkSDFMesher as a pipeline filter: triangulates the SDF its input carries.
 *
 * Input: data carrying an SDF in its field data (vtkSDFFieldData). Output: vtkSDFMesher's
 * iso-surface of that SDF (grid of SampleDimensions over the padded bounds, sparse or
 * dense path, point normals), carrying the input's "SDF" and "SDFTime" arrays so that
 * vtkSDFMeshAccuracyFilter, or the SDF Surface representation, still find the SDF.
 * Pieces (UPDATE_PIECE_NUMBER) are passed to the mesher, which splits its block layers.
 *
 * Time: UPDATE_TIME_STEP of the request, else the input's "SDFTime".
 * ParaView: "SDF Mesh" (Plugin/ParaView/SDFTrace/SDFFilters.xml).
 */
#ifndef vtkSDFMeshFilter_h
#define vtkSDFMeshFilter_h

#include "SDFTraceParaViewPipelineModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"

class SDFTRACEPARAVIEWPIPELINE_EXPORT vtkSDFMeshFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFMeshFilter* New();
  vtkTypeMacro(vtkSDFMeshFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** As in vtkSDFMesher. */
  vtkSetVector3Macro(SampleDimensions, int);
  vtkGetVector3Macro(SampleDimensions, int);
  vtkSetMacro(BoundsPadding, double);
  vtkGetMacro(BoundsPadding, double);
  vtkSetMacro(IsoValue, double);
  vtkGetMacro(IsoValue, double);
  vtkSetMacro(Sparse, bool);
  vtkGetMacro(Sparse, bool);
  vtkSetMacro(ComputeNormals, bool);
  vtkGetMacro(ComputeNormals, bool);
  ///@}

protected:
  vtkSDFMeshFilter() = default;
  ~vtkSDFMeshFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int SampleDimensions[3] = { 64, 64, 64 };
  double BoundsPadding = 0.05;
  double IsoValue = 0.0;
  bool Sparse = true;
  bool ComputeNormals = true;

private:
  vtkSDFMeshFilter(const vtkSDFMeshFilter&) = delete;
  void operator=(const vtkSDFMeshFilter&) = delete;
};

#endif
