/**
 * @class   vtkSDFFieldDataPass
 * @brief   Passes a polydata's field data and time on without its points and cells.
 *
 * vtkSDFMapper's input carries the scene in its field data (the "SDF" string array and
 * "SDFTime", see vtkSDFMapper); its geometry, a box, is not what is drawn. Pickers that
 * intersect a mapper's input (vtkCellPicker the cells, vtkPointPicker the points) would
 * report that box, so the mapper reads its input through this filter: they then find
 * nothing to hit on an SDF actor.
 *
 * Input: a vtkPolyData (optional). Output: a vtkPolyData with an empty points object and
 * no cells, the input's field data (shallow copy) and its DATA_TIME_STEP.
 * Used by vtkSDFMapper; tests in Testing/Rendering/TestSDFPicker.cxx.
 */
#ifndef vtkSDFFieldDataPass_h
#define vtkSDFFieldDataPass_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"

class SDFTRACERENDERING_EXPORT vtkSDFFieldDataPass : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFFieldDataPass* New();
  vtkTypeMacro(vtkSDFFieldDataPass, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkSDFFieldDataPass() = default;
  ~vtkSDFFieldDataPass() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkSDFFieldDataPass(const vtkSDFFieldDataPass&) = delete;
  void operator=(const vtkSDFFieldDataPass&) = delete;
};

#endif
