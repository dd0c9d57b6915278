#include "vtkSDFMeshAccuracyFilter.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSDFMeshAccuracy.h"
#include "vtkSDFPipelineUtilities.h"

vtkStandardNewMacro(vtkSDFMeshAccuracyFilter);

//------------------------------------------------------------------------------
vtkSDFMeshAccuracyFilter::vtkSDFMeshAccuracyFilter()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkSDFMeshAccuracyFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFMeshAccuracyFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0], 0);
  vtkDataObject* carrier = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkDataObject::GetData(inputVector[1], 0)
    : mesh;
  output->Initialize();
  const double time = sdftrace_pipeline::RequestTime(outInfo, carrier);
  std::string error;
  vtkSmartPointer<vtkSDFNode> sdf = sdftrace_pipeline::ReadSDF(carrier, time, error);
  if (!sdf)
  {
    vtkErrorMacro(<< (carrier == mesh ? "The mesh (no SDF input given): " : "The SDF input: ")
                  << error);
    return 0;
  }
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(mesh);
  vtkNew<vtkSDFMeshAccuracy> accuracy;
  accuracy->SetInputData(copy);
  accuracy->SetSDF(sdf);
  accuracy->SetIsoValue(this->IsoValue);
  accuracy->Update();
  output->ShallowCopy(accuracy->GetOutput());
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFMeshAccuracyFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "IsoValue: " << this->IsoValue << "\n";
}
