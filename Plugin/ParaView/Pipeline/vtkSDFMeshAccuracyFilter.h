/**
 * @class   vtkSDFMeshAccuracyFilter
 * @brief   vtkSDFMeshAccuracy as a pipeline filter: the SDF comes from an input.
 *
 * Input 0: a surface mesh (vtkPolyData). Input 1 (optional): data carrying the SDF the
 * mesh approximates (vtkSDFFieldData); without it the mesh's own field data must carry
 * the SDF (vtkSDFMeshFilter's output does). Output: vtkSDFMeshAccuracy's, the mesh with
 * "DistanceError" and "NormalError" point arrays and the summary field arrays.
 *
 * Time: UPDATE_TIME_STEP of the request, else the SDF's "SDFTime".
 * ParaView: "SDF Mesh Accuracy" (Plugin/ParaView/SDFTrace/SDFFilters.xml).
 */
#ifndef vtkSDFMeshAccuracyFilter_h
#define vtkSDFMeshAccuracyFilter_h

#include "SDFTraceParaViewPipelineModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"

class SDFTRACEPARAVIEWPIPELINE_EXPORT vtkSDFMeshAccuracyFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFMeshAccuracyFilter* New();
  vtkTypeMacro(vtkSDFMeshAccuracyFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Connects the data carrying the SDF (input 1). */
  void SetSDFConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /** The level the mesh represents (default 0). */
  vtkSetMacro(IsoValue, double);
  vtkGetMacro(IsoValue, double);
  ///@}

protected:
  vtkSDFMeshAccuracyFilter();
  ~vtkSDFMeshAccuracyFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double IsoValue = 0.0;

private:
  vtkSDFMeshAccuracyFilter(const vtkSDFMeshAccuracyFilter&) = delete;
  void operator=(const vtkSDFMeshAccuracyFilter&) = delete;
};

#endif
