#include "vtkSDFOpenVDBFileWriter.h"

#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSDFOpenVDBWriter.h"
#include "vtkSDFPipelineUtilities.h"

vtkStandardNewMacro(vtkSDFOpenVDBFileWriter);

//------------------------------------------------------------------------------
vtkSDFOpenVDBFileWriter::vtkSDFOpenVDBFileWriter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
}

//------------------------------------------------------------------------------
vtkSDFOpenVDBFileWriter::~vtkSDFOpenVDBFileWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkSDFOpenVDBFileWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkSDFOpenVDBFileWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->Superclass::ProcessRequest(request, inputVector, outputVector);
  }
  // As vtkWriter does: the file is written when the pipeline asks the sink for data,
  // after the input was brought up to date (at the requested time, under ParaView).
  this->Written = 0;
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkDataObject* input = inInfo ? inInfo->Get(vtkDataObject::DATA_OBJECT()) : nullptr;
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName");
    return 1;
  }
  double time = 0.0;
  vtkSDFFieldData::GetTime(input, time);
  std::string error;
  vtkSmartPointer<vtkSDFNode> sdf = sdftrace_pipeline::ReadSDF(input, time, error);
  if (!sdf)
  {
    vtkErrorMacro(<< error);
    return 1;
  }
  vtkNew<vtkSDFOpenVDBWriter> writer;
  writer->SetSDF(sdf);
  writer->SetTime(time);
  writer->SetFileName(this->FileName);
  writer->SetVoxelSize(this->VoxelSize);
  writer->SetHalfWidth(this->HalfWidth);
  writer->SetGridName(this->GridName.c_str());
  writer->SetCompression(this->Compression);
  // ParaView runs the writer on every rank: the ranks share the leaves and rank 0 writes
  // the one file (vtkSDFOpenVDBWriter's Controller).
  writer->SetController(vtkMultiProcessController::GetGlobalController());
  this->Written = writer->Write();
  this->LeafCount = writer->GetLeafCount();
  this->LocalLeafCount = writer->GetLocalLeafCount();
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFOpenVDBFileWriter::Write()
{
  // Always write, even when nothing changed since the last call.
  this->Modified();
  this->Written = 0;
  this->Update();
  return this->Written;
}

//------------------------------------------------------------------------------
void vtkSDFOpenVDBFileWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "HalfWidth: " << this->HalfWidth << "\n";
  os << indent << "GridName: " << this->GridName << "\n";
  os << indent << "Compression: " << this->Compression << "\n";
  os << indent << "LeafCount: " << this->LeafCount << "\n";
  os << indent << "LocalLeafCount: " << this->LocalLeafCount << "\n";
}
