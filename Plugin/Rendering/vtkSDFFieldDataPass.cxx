#include "vtkSDFFieldDataPass.h"

#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkSDFFieldDataPass);

//------------------------------------------------------------------------------
int vtkSDFFieldDataPass::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFFieldDataPass::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* input = inputVector[0]->GetNumberOfInformationObjects()
    ? vtkPolyData::GetData(inputVector[0], 0)
    : nullptr;
  output->Initialize();
  // No points, but a points object: vtkOpenGLPolyDataMapper draws nothing without one.
  vtkNew<vtkPoints> none;
  output->SetPoints(none);
  if (!input)
  {
    return 1;
  }
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkInformation* inData = input->GetInformation();
  if (inData->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    output->GetInformation()->Set(
      vtkDataObject::DATA_TIME_STEP(), inData->Get(vtkDataObject::DATA_TIME_STEP()));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFFieldDataPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
