#include "vtkSDFSceneExporter.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationStringKey.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSDFMapper.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneImporter.h"
#include "vtkSDFSceneSections.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkXMLPolyDataWriter.h"

#include <filesystem>

vtkStandardNewMacro(vtkSDFSceneExporter);

using namespace vtkSDFSceneFields;

namespace
{
vtkSDFMapper* SDFMapperOf(vtkActor* actor)
{
  return actor ? vtkSDFMapper::SafeDownCast(actor->GetMapper()) : nullptr;
}

Json ColorJson(vtkProperty* p)
{
  return ToJson(VectorSpec("color", 3, UnitNumber), Numbers(p->GetDiffuseColor(), 3));
}

Json OpacityJson(vtkProperty* p)
{
  return ToJson(NumberSpec("opacity", UnitNumber), Number(p->GetOpacity()));
}

// The actor's polydata in world coordinates.
vtkSmartPointer<vtkPolyData> WorldPolyData(vtkActor* actor, vtkPolyData* input)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkMatrix4x4* m = actor->GetMatrix();
  if (m->IsIdentity())
  {
    out->ShallowCopy(input);
    return out;
  }
  vtkNew<vtkTransform> t;
  t->SetMatrix(m);
  vtkNew<vtkTransformPolyDataFilter> moved;
  moved->SetInputData(input);
  moved->SetTransform(t);
  moved->Update();
  out->ShallowCopy(moved->GetOutput());
  return out;
}
}

//------------------------------------------------------------------------------
bool vtkSDFSceneExporter::Fail(const std::string& message)
{
  this->LastError = message;
  vtkErrorMacro(<< message);
  return false;
}

vtkRenderer* vtkSDFSceneExporter::FindRenderer()
{
  if (this->ActiveRenderer)
  {
    return this->ActiveRenderer;
  }
  return this->RenderWindow ? this->RenderWindow->GetRenderers()->GetFirstRenderer() : nullptr;
}

//------------------------------------------------------------------------------
void vtkSDFSceneExporter::WriteData()
{
  this->LastError.clear();
  vtkRenderer* ren = this->FindRenderer();
  if (this->FileName.empty())
  {
    this->Fail("no FileName to write the scene to");
    return;
  }
  if (!ren)
  {
    this->Fail(this->FileName + ": no render window or renderer to export");
    return;
  }
  vtkActor* sdfActor = nullptr;
  vtkActorCollection* actors = ren->GetActors();
  for (int i = 0; i < actors->GetNumberOfItems() && !sdfActor; ++i)
  {
    vtkActor* actor = vtkActor::SafeDownCast(actors->GetItemAsObject(i));
    vtkSDFMapper* m = SDFMapperOf(actor);
    sdfActor = m && m->GetSDF() ? actor : nullptr;
  }
  if (!sdfActor)
  {
    this->Fail(this->FileName +
      ": the renderer has no SDF actor (a vtkSDFMapper given its tree "
      "by SetSDF()); nothing written");
    return;
  }
  vtkSDFMapper* mapper = SDFMapperOf(sdfActor);
  vtkNew<vtkSDFScene> scene;
  scene->SetTime(mapper->GetTime());
  scene->SetSDF(mapper->GetSDF());
  scene->SetSection("camera", WriteSection(CameraSection(), *ren->GetActiveCamera()).dump());
  bool lightKit = false;
  this->WriteLights(ren, scene, lightKit);
  scene->SetSection("material", WriteSection(MaterialSection(), *sdfActor->GetProperty()).dump());
  scene->SetSection("coloring", WriteSection(ColoringSection(), *mapper).dump());
  scene->SetColorSDF(mapper->GetColorSDF());
  RenderSettings render;
  render.Mapper = mapper;
  const int* size = this->RenderWindow->GetSize();
  render.Size[0] = size[0];
  render.Size[1] = size[1];
  ren->GetBackground(render.Background);
  render.ShadowMaps = vtkSDFSceneImporter::UsesShadowMaps(ren);
  render.LightKit = lightKit;
  scene->SetSection("render", WriteSection(RenderSection(), render).dump());
  if (!this->WriteProps(ren, sdfActor, scene))
  {
    return;
  }
  // The scene's error is reported once, from here.
  vtkNew<vtkCallbackCommand> quiet;
  scene->AddObserver(vtkCommand::ErrorEvent, quiet);
  if (!scene->WriteToFile(this->FileName.c_str()))
  {
    this->Fail(scene->GetLastError());
  }
}

void vtkSDFSceneExporter::WriteLights(vtkRenderer* ren, vtkSDFScene* scene, bool& lightKit)
{
  Json lights = Json::array();
  vtkLightCollection* all = ren->GetLights();
  for (int i = 0; i < all->GetNumberOfItems(); ++i)
  {
    vtkLight* light = vtkLight::SafeDownCast(all->GetItemAsObject(i));
    if (!light || !light->GetSwitch())
    {
      continue;
    }
    // The importer's light kit is written as the kit, not as its five lights.
    vtkInformation* info = light->GetInformation();
    if (info && info->Has(vtkSDFSceneImporter::LIGHT_KIT()))
    {
      lightKit = true;
      continue;
    }
    lights.push_back(WriteSection(LightSection(), *light));
  }
  if (!lights.empty())
  {
    scene->SetSection("lights", lights.dump());
  }
}

bool vtkSDFSceneExporter::WriteProps(vtkRenderer* ren, vtkActor* sdfActor, vtkSDFScene* scene)
{
  namespace fs = std::filesystem;
  const fs::path target(this->FileName);
  const fs::path directory = fs::absolute(target).parent_path();
  Json props = Json::array();
  vtkActorCollection* actors = ren->GetActors();
  for (int i = 0; i < actors->GetNumberOfItems(); ++i)
  {
    vtkActor* actor = vtkActor::SafeDownCast(actors->GetItemAsObject(i));
    if (!actor || actor == sdfActor)
    {
      continue;
    }
    if (SDFMapperOf(actor))
    {
      vtkWarningMacro(<< this->FileName << ": a scene holds one SDF; SDF actor " << i
                      << " is not written");
      continue;
    }
    vtkInformation* keys = actor->GetPropertyKeys();
    if (keys && keys->Has(vtkSDFSceneImporter::DESCRIPTION()))
    {
      Json prop = Json::parse(keys->Get(vtkSDFSceneImporter::DESCRIPTION()));
      if (prop.value("type", "") == "file")
      {
        // The importer tags the resolved path: relative to the new file where it can be.
        const fs::path relative =
          fs::path(prop["path"].get<std::string>()).lexically_relative(directory);
        if (!relative.empty())
        {
          prop["path"] = relative.string();
        }
      }
      prop["color"] = ColorJson(actor->GetProperty());
      prop["opacity"] = OpacityJson(actor->GetProperty());
      props.push_back(prop);
      continue;
    }
    vtkPolyDataMapper* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    if (mapper)
    {
      mapper->Update();
    }
    vtkPolyData* input = mapper ? mapper->GetInput() : nullptr;
    if (!input)
    {
      vtkWarningMacro(<< this->FileName << ": actor " << i
                      << " is not drawn from polydata and is not written");
      continue;
    }
    const std::string name =
      target.stem().string() + "-prop" + std::to_string(props.size()) + ".vtp";
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(WorldPolyData(actor, input));
    writer->SetFileName((directory / name).string().c_str());
    if (!writer->Write())
    {
      return this->Fail((directory / name).string() + ": cannot write the prop's mesh");
    }
    Json prop = { { "type", "file" }, { "path", name } };
    prop["color"] = ColorJson(actor->GetProperty());
    prop["opacity"] = OpacityJson(actor->GetProperty());
    props.push_back(prop);
  }
  if (!props.empty())
  {
    scene->SetSection("props", props.dump());
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFSceneExporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
