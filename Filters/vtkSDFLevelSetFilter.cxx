#include "vtkSDFLevelSetFilter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFGrid.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkStandardNewMacro(vtkSDFLevelSetFilter);

//------------------------------------------------------------------------------
void vtkSDFLevelSetFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArrayName: " << (this->ArrayName.empty() ? "(scalars)" : this->ArrayName)
     << "\n";
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "Background: " << this->Background << "\n";
}

//------------------------------------------------------------------------------
int vtkSDFLevelSetFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFLevelSetFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The grid node needs every voxel; our output, not the image, is split into pieces.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFLevelSetFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "the input image is empty");
    return 0;
  }
  vtkDataArray* values = this->ArrayName.empty()
    ? input->GetPointData()->GetScalars()
    : input->GetPointData()->GetArray(this->ArrayName.c_str());
  if (!values)
  {
    vtkErrorMacro(<< "the input image has no point array "
                  << (this->ArrayName.empty() ? std::string("of active scalars")
                                              : "'" + this->ArrayName + "'")
                  << " holding the distances");
    return 0;
  }
  if (values->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< "the distances must have 1 component, '"
                  << (values->GetName() ? values->GetName() : "(unnamed)") << "' has "
                  << values->GetNumberOfComponents());
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro(<< "the image needs at least 2 points along each axis, has " << dims[0] << " x "
                  << dims[1] << " x " << dims[2]);
    return 0;
  }

  // The node's own image: the input's geometry, the distances to the iso-value.
  vtkNew<vtkImageData> image;
  image->CopyStructure(input);
  vtkNew<vtkFloatArray> shifted;
  shifted->SetName("distance");
  shifted->SetNumberOfValues(values->GetNumberOfTuples());
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    shifted->SetValue(i, static_cast<float>(values->GetComponent(i, 0) - this->IsoValue));
  }
  image->GetPointData()->SetScalars(shifted);
  if (vtkDataArray* bg = input->GetFieldData()->GetArray("LevelSetBackground"))
  {
    image->GetFieldData()->AddArray(bg);
  }
  vtkNew<vtkSDFGrid> grid;
  grid->SetImage(image);
  grid->SetBackground(this->Background);
  grid->SetFieldName("SDFGrid0");

  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  std::string error;
  if (!vtkSDFFieldData::MakeProxy(grid, 0.0, nullptr, piece, pieces, output, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  return 1;
}
