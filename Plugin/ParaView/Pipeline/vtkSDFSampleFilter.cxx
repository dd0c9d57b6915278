#include "vtkSDFSampleFilter.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSDFPipelineUtilities.h"
#include "vtkSDFSampler.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkStandardNewMacro(vtkSDFSampleFilter);

//------------------------------------------------------------------------------
vtkSDFSampleFilter::vtkSDFSampleFilter()
{
  this->SetNumberOfInputPorts(1);
}

//------------------------------------------------------------------------------
int vtkSDFSampleFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFSampleFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  for (int i = 0; i < 3; ++i)
  {
    if (this->SampleDimensions[i] < 2)
    {
      vtkErrorMacro(<< "SampleDimensions must be at least 2 along each axis");
      return 0;
    }
  }
  const int extent[6] = { 0, this->SampleDimensions[0] - 1, 0, this->SampleDimensions[1] - 1, 0,
    this->SampleDimensions[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  // Placeholders: the grid's placement follows the SDF, known in RequestData only.
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  // Each piece (an MPI rank under pvbatch) samples only its UPDATE_EXTENT.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFSampleFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole SDF is needed whatever part of the grid is asked for.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFSampleFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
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
  vtkNew<vtkSDFSampler> sampler;
  sampler->SetSDF(sdf);
  sampler->SetSampleDimensions(this->SampleDimensions);
  sampler->SetBoundsPadding(this->BoundsPadding);
  sampler->SetComputeGradients(this->ComputeGradients);
  sampler->SetNarrowBand(this->NarrowBand);
  sampler->SetBandWidth(this->BandWidth);
  // Only the requested extent: the piece's slab under ParaView. The whole extent and
  // the grid's placement follow from the same SDF and settings on every rank, so the
  // pieces tile the one-rank image exactly. The sampler reports its own errors
  // (unbounded SDF, memory); they name it.
  int extent[6] = { 0, this->SampleDimensions[0] - 1, 0, this->SampleDimensions[1] - 1, 0,
    this->SampleDimensions[2] - 1 };
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  }
  const bool empty = extent[0] > extent[1] || extent[2] > extent[3] || extent[4] > extent[5];
  if (empty)
  {
    sdftrace_pipeline::PassSDF(input, output);
    return 1; // a piece with no points (more pieces than slabs)
  }
  sampler->UpdateExtent(extent);
  vtkImageData* image = sampler->GetOutput();
  if (image->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "Sampling the SDF failed");
    return 0;
  }
  output->ShallowCopy(image);
  sdftrace_pipeline::PassSDF(input, output);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFSampleFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDimensions: " << this->SampleDimensions[0] << ", "
     << this->SampleDimensions[1] << ", " << this->SampleDimensions[2] << "\n";
  os << indent << "BoundsPadding: " << this->BoundsPadding << "\n";
  os << indent << "ComputeGradients: " << this->ComputeGradients << "\n";
  os << indent << "NarrowBand: " << this->NarrowBand << "\n";
  os << indent << "BandWidth: " << this->BandWidth << "\n";
}
