#include "vtkSDFMeshFilter.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSDFMesher.h"
#include "vtkSDFPipelineUtilities.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkStandardNewMacro(vtkSDFMeshFilter);

//------------------------------------------------------------------------------
int vtkSDFMeshFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFMeshFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every piece of the mesh needs the whole SDF: ask for all of the input.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFMeshFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  output->Initialize();
  const double time = sdftrace_pipeline::RequestTime(outInfo, input);
  std::string error;
  vtkSmartPointer<vtkSDFNode> sdf = sdftrace_pipeline::ReadSDF(input, time, error);
  if (!sdf)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkNew<vtkSDFMesher> mesher;
  mesher->SetSDF(sdf);
  mesher->SetSampleDimensions(this->SampleDimensions);
  mesher->SetBoundsPadding(this->BoundsPadding);
  mesher->SetIsoValue(this->IsoValue);
  mesher->SetSparse(this->Sparse);
  mesher->SetComputeNormals(this->ComputeNormals);
  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  mesher->UpdatePiece(piece, pieces, 0);
  output->ShallowCopy(mesher->GetOutput());
  sdftrace_pipeline::PassSDF(input, output);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFMeshFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDimensions: " << this->SampleDimensions[0] << ", "
     << this->SampleDimensions[1] << ", " << this->SampleDimensions[2] << "\n";
  os << indent << "BoundsPadding: " << this->BoundsPadding << "\n";
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "Sparse: " << this->Sparse << "\n";
  os << indent << "ComputeNormals: " << this->ComputeNormals << "\n";
}
