#include "vtkSDFScenePropsSource.h"

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationStringKey.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFSceneImporter.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFScenePropsSource);

namespace
{
// The "type" of an imported prop, from the "props" item its actor carries.
std::string PropType(vtkActor* actor)
{
  vtkInformation* keys = actor->GetPropertyKeys();
  if (!keys || !keys->Has(vtkSDFSceneImporter::DESCRIPTION()))
  {
    return "prop";
  }
  const nlohmann::json item =
    nlohmann::json::parse(keys->Get(vtkSDFSceneImporter::DESCRIPTION()), nullptr, false);
  return item.is_object() && item.contains("type") && item["type"].is_string()
    ? item["type"].get<std::string>()
    : "prop";
}

void AddFieldArray(vtkPolyData* mesh, const char* name, const double* values, int count)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(count);
  array->InsertNextTuple(values);
  mesh->GetFieldData()->AddArray(array);
}

// The block of one prop: its mesh, its look as field data and as RGBA point scalars.
vtkSmartPointer<vtkPolyData> PropBlock(
  vtkAlgorithm* source, vtkActor* actor, const std::string& kind)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(vtkPolyData::SafeDownCast(source->GetOutputDataObject(0)));
  double color[3];
  actor->GetProperty()->GetColor(color);
  const double opacity = actor->GetProperty()->GetOpacity();
  AddFieldArray(mesh, "PropColor", color, 3);
  AddFieldArray(mesh, "PropOpacity", &opacity, 1);
  vtkNew<vtkStringArray> type;
  type->SetName("PropType");
  type->InsertNextValue(kind);
  mesh->GetFieldData()->AddArray(type);

  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetName("PropRGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(mesh->GetNumberOfPoints());
  unsigned char c[4];
  for (int k = 0; k < 3; ++k)
  {
    c[k] = static_cast<unsigned char>(std::lround(255.0 * std::min(std::max(color[k], 0.0), 1.0)));
  }
  c[3] = static_cast<unsigned char>(std::lround(255.0 * std::min(std::max(opacity, 0.0), 1.0)));
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    rgba->SetTypedTuple(i, c);
  }
  // The mesh's own point data stays (normals, texture coordinates); only its scalars change.
  mesh->GetPointData()->SetScalars(rgba);
  return mesh;
}
}

//------------------------------------------------------------------------------
vtkSDFScenePropsSource::vtkSDFScenePropsSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkSDFScenePropsSource::~vtkSDFScenePropsSource()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkSDFScenePropsSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  output->Initialize();
  this->LastError.clear();

  vtkNew<vtkSDFSceneImporter> importer;
  // The importer's error is reported once, from here, under this source's name.
  vtkNew<vtkCallbackCommand> quiet;
  importer->AddObserver(vtkCommand::ErrorEvent, quiet);
  if (!this->SceneText.empty())
  {
    importer->SetInputString(this->SceneText.c_str());
  }
  else if (this->FileName && *this->FileName)
  {
    importer->SetFileName(this->FileName);
  }
  else
  {
    importer->SetInputString(vtkSDFDefaultScene::GetJSON().c_str());
  }
  if (!importer->ReadScene() || !importer->LoadPropFiles())
  {
    this->LastError = importer->GetLastError();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  // Under MPI every rank reads the scene (so a scene error ends every rank's update), and
  // piece 0 alone holds the props: the other pieces have the same blocks, empty, so the
  // props are drawn once and the block structure is the same on every rank.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const bool holder = !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) ||
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) <= 0;
  const int n = importer->GetNumberOfPropActors();
  output->SetNumberOfBlocks(n);
  for (int i = 0; i < n; ++i)
  {
    vtkActor* actor = importer->GetPropActor(i);
    const std::string kind = PropType(actor);
    vtkSmartPointer<vtkPolyData> block = PropBlock(importer->GetPropSource(i), actor, kind);
    if (!holder)
    {
      auto empty = vtkSmartPointer<vtkPolyData>::New();
      empty->GetFieldData()->ShallowCopy(block->GetFieldData());
      block = empty;
    }
    output->SetBlock(i, block);
    const std::string name = kind + " " + std::to_string(i);
    output->GetMetaData(i)->Set(vtkCompositeDataSet::NAME(), name.c_str());
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFScenePropsSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "SceneText: " << (this->SceneText.empty() ? "(none)" : "(set)") << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
