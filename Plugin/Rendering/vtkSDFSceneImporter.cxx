#include "vtkSDFSceneImporter.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationStringKey.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataReader.h"
#include "vtkProperty.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFMapper.h"
#include "vtkSDFNode.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneSections.h"
#include "vtkSDFText.h"
#include "vtkSTLReader.h"
#include "vtkSequencePass.h"
#include "vtkShadowMapBakerPass.h"
#include "vtkShadowMapPass.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <functional>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkSDFSceneImporter);
vtkInformationKeyMacro(vtkSDFSceneImporter, DESCRIPTION, String);
vtkInformationKeyMacro(vtkSDFSceneImporter, LIGHT_KIT, Integer);

using namespace vtkSDFSceneFields;

namespace
{
vtkSmartPointer<vtkAlgorithm> PlaneSource(const PropParameters& p)
{
  auto plane = vtkSmartPointer<vtkPlaneSource>::New();
  // A plane of the given size in its own XY plane, then turned to the normal.
  plane->SetOrigin(-0.5 * p.Size[0], -0.5 * p.Size[1], 0.0);
  plane->SetPoint1(0.5 * p.Size[0], -0.5 * p.Size[1], 0.0);
  plane->SetPoint2(-0.5 * p.Size[0], 0.5 * p.Size[1], 0.0);
  const int res = std::max(p.Resolution, 3);
  plane->SetResolution(res, res);
  plane->SetCenter(p.Center[0], p.Center[1], p.Center[2]);
  plane->SetNormal(p.Normal[0], p.Normal[1], p.Normal[2]);
  return plane;
}

vtkSmartPointer<vtkAlgorithm> CylinderSource(const PropParameters& p)
{
  auto cylinder = vtkSmartPointer<vtkCylinderSource>::New();
  cylinder->SetRadius(p.Radius);
  cylinder->SetHeight(p.Height);
  cylinder->SetResolution(std::max(p.Resolution, 8));
  // vtkCylinderSource stands along Y at the origin: turn Y onto the axis, then move.
  auto t = vtkSmartPointer<vtkTransform>::New();
  t->Translate(p.Center);
  double y[3] = { 0, 1, 0 };
  double n[3] = { p.Normal[0], p.Normal[1], p.Normal[2] };
  double axis[3];
  vtkMath::Cross(y, n, axis);
  const double len = vtkMath::Norm(axis);
  const double angle = vtkMath::DegreesFromRadians(std::atan2(len, vtkMath::Dot(y, n)));
  if (len > 1e-12)
  {
    t->RotateWXYZ(angle, axis);
  }
  else if (vtkMath::Dot(y, n) < 0)
  {
    t->RotateX(180.0);
  }
  auto moved = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  moved->SetInputConnection(cylinder->GetOutputPort());
  moved->SetTransform(t);
  return moved;
}

// The source of a prop's polydata; files get theirs when they are loaded.
vtkSmartPointer<vtkAlgorithm> PropSource(const PropParameters& p)
{
  switch (p.Type)
  {
    case PLANE_PROP:
      return PlaneSource(p);
    case SPHERE_PROP:
    {
      auto sphere = vtkSmartPointer<vtkSphereSource>::New();
      sphere->SetCenter(p.Center[0], p.Center[1], p.Center[2]);
      sphere->SetRadius(p.Radius);
      sphere->SetThetaResolution(std::max(p.Resolution, 8));
      sphere->SetPhiResolution(std::max(p.Resolution, 8));
      return sphere;
    }
    case CUBE_PROP:
    {
      auto cube = vtkSmartPointer<vtkCubeSource>::New();
      cube->SetCenter(p.Center[0], p.Center[1], p.Center[2]);
      cube->SetXLength(p.Size[0]);
      cube->SetYLength(p.Size[1]);
      cube->SetZLength(p.Size[2]);
      return cube;
    }
    case CYLINDER_PROP:
      return CylinderSource(p);
    default:
      return nullptr;
  }
}

// A reader for the mesh file's extension, or nullptr.
template <class Reader>
vtkSmartPointer<vtkAlgorithm> MakeReader(const std::string& path)
{
  auto r = vtkSmartPointer<Reader>::New();
  r->SetFileName(path.c_str());
  return r;
}

vtkSmartPointer<vtkAlgorithm> MeshReader(const std::string& path, const std::string& ext)
{
  return ext == ".vtp" ? MakeReader<vtkXMLPolyDataReader>(path)
    : ext == ".vtk"    ? MakeReader<vtkPolyDataReader>(path)
    : ext == ".stl"    ? MakeReader<vtkSTLReader>(path)
    : ext == ".ply"    ? MakeReader<vtkPLYReader>(path)
    : ext == ".obj"    ? MakeReader<vtkOBJReader>(path)
                       : nullptr;
}

Json ParseSection(const std::string& text)
{
  // vtkSDFScene keeps sections as parsed JSON: its text always parses.
  return Json::parse(text);
}
}

struct vtkSDFSceneImporter::Internals
{
  struct Prop
  {
    PropParameters Parameters;
    vtkSmartPointer<vtkAlgorithm> Source;
    vtkSmartPointer<vtkActor> Actor;
  };

  std::string LastError;
  vtkSmartPointer<vtkCamera> Camera; // none: the renderer resets its camera
  std::vector<vtkSmartPointer<vtkLight>> Lights;
  RenderSettings Render;
  std::vector<Prop> Props;
  std::string Prefix; // the file name and ": " before errors of sections
};

//------------------------------------------------------------------------------
vtkSDFSceneImporter::vtkSDFSceneImporter()
  : Internal(new Internals)
{
}

vtkSDFSceneImporter::~vtkSDFSceneImporter()
{
  this->SetScene(nullptr);
  if (this->SDFActor)
  {
    this->SDFActor->Delete();
    this->SDFMapper->Delete();
  }
}

//------------------------------------------------------------------------------
void vtkSDFSceneImporter::SetFileName(const char* name)
{
  this->SetScene(nullptr);
  this->InputString.clear();
  this->FileName = name ? name : "";
  this->Modified();
}

void vtkSDFSceneImporter::SetInputString(const char* json)
{
  this->SetScene(nullptr);
  this->FileName.clear();
  this->InputString = json ? json : "";
  this->Modified();
}

void vtkSDFSceneImporter::SetScene(vtkSDFScene* scene)
{
  if (scene == this->Scene)
  {
    return;
  }
  vtkSDFScene* old = this->Scene;
  this->Scene = scene;
  if (scene)
  {
    scene->Register(this);
    this->FileName.clear();
    this->InputString.clear();
  }
  if (old)
  {
    old->UnRegister(this);
  }
  this->Modified();
}

const char* vtkSDFSceneImporter::GetLastError()
{
  return this->Internal->LastError.c_str();
}

bool vtkSDFSceneImporter::Fail(const std::string& message)
{
  // File names may hold bytes that are not UTF-8; Python would then get bytes, not a str.
  this->Internal->LastError = sdftrace::ValidUTF8(message);
  vtkErrorMacro(<< this->Internal->LastError);
  return false;
}

//------------------------------------------------------------------------------
bool vtkSDFSceneImporter::ReadScene()
{
  Internals& in = *this->Internal;
  in.LastError.clear();
  in.Prefix = this->FileName.empty() ? std::string() : this->FileName + ": ";
  if (!this->Scene)
  {
    if (this->FileName.empty() && this->InputString.empty())
    {
      return this->Fail("no scene to import: set a FileName, an InputString or a Scene");
    }
    vtkNew<vtkSDFScene> scene;
    // The scene's error names the file already; it is reported once, from here.
    vtkNew<vtkCallbackCommand> quiet;
    scene->AddObserver(vtkCommand::ErrorEvent, quiet);
    const bool read = this->InputString.empty() ? scene->ReadFromFile(this->FileName.c_str())
                                                : scene->ReadFromString(this->InputString);
    if (!read)
    {
      return this->Fail(scene->GetLastError());
    }
    const std::string name = this->FileName, text = this->InputString;
    this->SetScene(scene);
    this->FileName = name;
    this->InputString = text;
  }
  if (!this->Scene->GetSDF())
  {
    return this->Fail(in.Prefix + "the scene has no SDF");
  }
  if (this->SDFActor)
  {
    this->SDFActor->Delete();
    this->SDFMapper->Delete();
  }
  this->SDFActor = vtkActor::New();
  this->SDFMapper = vtkSDFMapper::New();
  this->SDFActor->SetMapper(this->SDFMapper);
  this->SDFMapper->SetSDF(this->Scene->GetSDF());
  this->SDFMapper->SetColorSDF(this->Scene->GetColorSDF());
  this->SDFMapper->SetTime(this->Scene->GetTime());
  // The format's scalar range, used by step and distance colouring.
  this->SDFMapper->SetColorRange(0.0, 1.0);
  in.Camera = nullptr;
  in.Lights.clear();
  in.Props.clear();
  in.Render = RenderSettings();
  in.Render.Mapper = this->SDFMapper;
  this->CameraParallelScaleGiven = false;
  return this->ReadSections();
}

bool vtkSDFSceneImporter::ReadSections()
{
  Internals& in = *this->Internal;
  vtkSDFScene* s = this->Scene;
  SectionReader reader;
  Values values;
  const std::string camera = s->GetSection("camera");
  if (!camera.empty())
  {
    in.Camera = vtkSmartPointer<vtkCamera>::New();
    if (!reader.ReadSection(CameraSection(), ParseSection(camera), "/camera", *in.Camera, values))
    {
      return this->Fail(in.Prefix + reader.Error);
    }
    in.Camera->GetInformation()->Set(DESCRIPTION(), camera.c_str());
    this->CameraParallelScaleGiven = values["parallelScale"].Given;
  }
  if (!this->ReadLights(s->GetSection("lights")))
  {
    return false;
  }
  struct
  {
    const char* Name;
    std::function<bool(const Json&)> Read;
  } const sections[] = {
    { "material",
      [&](const Json& j)
      {
        return reader.ReadSection(
          MaterialSection(), j, "/material", *this->SDFActor->GetProperty(), values);
      } },
    { "coloring",
      [&](const Json& j)
      { return reader.ReadSection(ColoringSection(), j, "/coloring", *this->SDFMapper, values); } },
    { "render",
      [&](const Json& j)
      { return reader.ReadSection(RenderSection(), j, "/render", in.Render, values); } },
  };
  for (const auto& section : sections)
  {
    const std::string text = s->GetSection(section.Name);
    if (!text.empty() && !section.Read(ParseSection(text)))
    {
      return this->Fail(in.Prefix + reader.Error);
    }
  }
  return this->ReadProps(s->GetSection("props"));
}

bool vtkSDFSceneImporter::ReadLights(const std::string& text)
{
  if (text.empty())
  {
    return true;
  }
  const Json j = ParseSection(text);
  SectionReader reader;
  Values values;
  if (!reader.Array(j, "/lights", "lights"))
  {
    return this->Fail(this->Internal->Prefix + reader.Error);
  }
  for (size_t i = 0; i < j.size(); ++i)
  {
    auto light = vtkSmartPointer<vtkLight>::New();
    if (!reader.ReadSection(LightSection(), j[i], Item("/lights", i), *light, values))
    {
      return this->Fail(this->Internal->Prefix + reader.Error);
    }
    this->Internal->Lights.push_back(light);
  }
  return true;
}

bool vtkSDFSceneImporter::ReadProps(const std::string& text)
{
  if (text.empty())
  {
    return true;
  }
  const Json j = ParseSection(text);
  SectionReader reader;
  Values values;
  if (!reader.Array(j, "/props", "props"))
  {
    return this->Fail(this->Internal->Prefix + reader.Error);
  }
  for (size_t i = 0; i < j.size(); ++i)
  {
    const Json& item = j[i];
    const std::string where = Item("/props", i);
    Value type;
    Internals::Prop prop;
    if (!item.is_object())
    {
      reader.Fail(where, "expected a prop object, got " + TypeName(item));
    }
    else if (!item.contains("type"))
    {
      reader.Fail(where, "missing prop \"type\"");
    }
    else if (reader.Read(PropTypeSpec(), item["type"], Member(where, "type"), type))
    {
      prop.Parameters.Type = type.Index;
      prop.Parameters.Resolution = type.Index == PLANE_PROP ? 1 : 32;
      reader.ReadSection(PropSection(type.Index), item, where, prop.Parameters, values);
    }
    if (!reader.Error.empty())
    {
      return this->Fail(this->Internal->Prefix + reader.Error);
    }
    prop.Source = PropSource(prop.Parameters);
    prop.Actor = vtkSmartPointer<vtkActor>::New();
    prop.Actor->GetProperty()->SetColor(prop.Parameters.Color);
    prop.Actor->GetProperty()->SetOpacity(prop.Parameters.Opacity);
    // A file prop's path is tagged resolved, so that an exporter writing elsewhere finds it.
    Json description = item;
    if (prop.Parameters.Type == FILE_PROP)
    {
      description["path"] = this->Scene->GetFullPath(prop.Parameters.Path);
    }
    vtkNew<vtkInformation> keys;
    keys->Set(DESCRIPTION(), description.dump().c_str());
    prop.Actor->SetPropertyKeys(keys);
    this->Internal->Props.push_back(prop);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFSceneImporter::LoadPropFiles()
{
  Internals& in = *this->Internal;
  for (size_t i = 0; i < in.Props.size(); ++i)
  {
    Internals::Prop& prop = in.Props[i];
    if (prop.Parameters.Type == FILE_PROP)
    {
      const std::string where = in.Prefix + Member(Item("/props", i), "path") + ": ";
      const std::string path = this->Scene->GetFullPath(prop.Parameters.Path);
      const std::string ext =
        vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
      if (!vtksys::SystemTools::FileExists(path, true))
      {
        return this->Fail(where + "cannot read '" + path + "'");
      }
      prop.Source = MeshReader(path, ext);
      if (!prop.Source)
      {
        return this->Fail(
          where + "unknown mesh format '" + ext + "' (expected .vtp, .vtk, .stl, .ply or .obj)");
      }
    }
    prop.Source->Update();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(prop.Source->GetOutputPort());
    prop.Actor->SetMapper(mapper);
  }
  return true;
}

int vtkSDFSceneImporter::ImportBegin()
{
  // Everything is read and loaded before the renderer is touched: a fault adds nothing.
  return this->ReadScene() && this->LoadPropFiles() ? 1 : 0;
}

void vtkSDFSceneImporter::ImportActors(vtkRenderer* ren)
{
  ren->AddActor(this->SDFActor);
  for (const Internals::Prop& prop : this->Internal->Props)
  {
    ren->AddActor(prop.Actor);
  }
}

void vtkSDFSceneImporter::ImportCameras(vtkRenderer* ren)
{
  if (this->Internal->Camera)
  {
    ren->SetActiveCamera(this->Internal->Camera);
  }
  else
  {
    ren->ResetCamera();
  }
}

void vtkSDFSceneImporter::ImportLights(vtkRenderer* ren)
{
  if (this->Internal->Render.LightKit)
  {
    const int before = ren->GetLights()->GetNumberOfItems();
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(ren);
    // The kit's lights are tagged, so that an exporter writes the kit, not its lights.
    for (int i = before; i < ren->GetLights()->GetNumberOfItems(); ++i)
    {
      vtkLight::SafeDownCast(ren->GetLights()->GetItemAsObject(i))
        ->GetInformation()
        ->Set(LIGHT_KIT(), 1);
    }
  }
  for (vtkLight* light : this->Internal->Lights)
  {
    ren->AddLight(light);
  }
}

void vtkSDFSceneImporter::ImportProperties(vtkRenderer* ren)
{
  const RenderSettings& r = this->Internal->Render;
  ren->SetBackground(r.Background[0], r.Background[1], r.Background[2]);
  this->RenderWindow->SetSize(r.Size[0], r.Size[1]);
  if (r.ShadowMaps)
  {
    UseShadowMaps(ren, this->ShadowMapResolution);
  }
  if (this->HasTranslucentActor())
  {
    UseDepthPeeling(ren);
  }
}

bool vtkSDFSceneImporter::HasTranslucentActor()
{
  bool translucent = this->SDFActor && this->SDFActor->GetProperty()->GetOpacity() < 1.0;
  for (const Internals::Prop& prop : this->Internal->Props)
  {
    translucent = translucent || prop.Actor->GetProperty()->GetOpacity() < 1.0;
  }
  return translucent;
}

void vtkSDFSceneImporter::UseDepthPeeling(vtkRenderer* ren)
{
  // Dual depth peeling sorts every layer (the order-independent default only weights
  // them); VTK 9.2 peels only in a window without multisampling.
  ren->SetUseDepthPeeling(1);
  ren->SetMaximumNumberOfPeels(8);
  ren->SetOcclusionRatio(0.0);
  if (ren->GetRenderWindow())
  {
    ren->GetRenderWindow()->SetMultiSamples(0);
  }
}

void vtkSDFSceneImporter::ImportEnd()
{
  this->Renderer->ResetCameraClippingRange();
}

//------------------------------------------------------------------------------
void vtkSDFSceneImporter::UseShadowMaps(vtkRenderer* ren, int resolution)
{
  vtkNew<vtkShadowMapPass> shadows;
  shadows->GetShadowMapBakerPass()->SetResolution(resolution);
  vtkNew<vtkRenderPassCollection> passes;
  passes->AddItem(shadows->GetShadowMapBakerPass());
  passes->AddItem(shadows);
  vtkNew<vtkSequencePass> sequence;
  sequence->SetPasses(passes);
  vtkNew<vtkCameraPass> camera;
  camera->SetDelegatePass(sequence);
  ren->SetPass(camera);
}

bool vtkSDFSceneImporter::UsesShadowMaps(vtkRenderer* ren)
{
  vtkCameraPass* camera = ren ? vtkCameraPass::SafeDownCast(ren->GetPass()) : nullptr;
  vtkSequencePass* sequence =
    camera ? vtkSequencePass::SafeDownCast(camera->GetDelegatePass()) : nullptr;
  vtkRenderPassCollection* passes = sequence ? sequence->GetPasses() : nullptr;
  for (int i = 0; passes && i < passes->GetNumberOfItems(); ++i)
  {
    if (vtkShadowMapPass::SafeDownCast(passes->GetItemAsObject(i)))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
int vtkSDFSceneImporter::GetNumberOfPropActors()
{
  return static_cast<int>(this->Internal->Props.size());
}

vtkActor* vtkSDFSceneImporter::GetPropActor(int i)
{
  return i >= 0 && i < this->GetNumberOfPropActors() ? this->Internal->Props[i].Actor.Get()
                                                     : nullptr;
}

vtkAlgorithm* vtkSDFSceneImporter::GetPropSource(int i)
{
  return i >= 0 && i < this->GetNumberOfPropActors() ? this->Internal->Props[i].Source.Get()
                                                     : nullptr;
}

//------------------------------------------------------------------------------
void vtkSDFSceneImporter::UpdateTimeStep(double timeValue)
{
  if (this->Scene)
  {
    this->Scene->SetTime(timeValue);
  }
  if (this->SDFMapper)
  {
    this->SDFMapper->SetTime(timeValue);
  }
}

vtkIdType vtkSDFSceneImporter::GetNumberOfAnimations()
{
  vtkSDFScene* s = this->Scene;
  return s &&
      ((s->GetSDF() && s->GetSDF()->IsTimeDependent()) ||
        (s->GetColorSDF() && s->GetColorSDF()->IsTimeDependent()))
    ? 1
    : 0;
}

std::string vtkSDFSceneImporter::GetAnimationName(vtkIdType animationIndex)
{
  return animationIndex == 0 && this->GetNumberOfAnimations() == 1 ? "time" : "";
}

bool vtkSDFSceneImporter::IsAnimationEnabled(vtkIdType animationIndex)
{
  return animationIndex == 0 && this->GetNumberOfAnimations() == 1;
}

std::string vtkSDFSceneImporter::GetOutputsDescription()
{
  std::ostringstream s;
  if (this->Scene && this->Scene->GetSDF())
  {
    s << "SDF: " << this->Scene->GetSDF()->GetNodeType() << " at time " << this->Scene->GetTime()
      << "\n";
  }
  s << "Props: " << this->Internal->Props.size() << "\n";
  s << "Lights: " << this->Internal->Lights.size()
    << (this->Internal->Render.LightKit ? " and a light kit" : "") << "\n";
  s << "Camera: " << (this->Internal->Camera ? "the scene's" : "reset to the bounds") << "\n";
  return s.str();
}

//------------------------------------------------------------------------------
void vtkSDFSceneImporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "InputString: " << this->InputString.size() << " characters\n";
  os << indent << "Scene: " << this->Scene << "\n";
  os << indent << "SDFActor: " << this->SDFActor << "\n";
  os << indent << "CameraParallelScaleGiven: " << this->CameraParallelScaleGiven << "\n";
  os << indent << "ShadowMapResolution: " << this->ShadowMapResolution << "\n";
  os << indent << "LastError: " << this->Internal->LastError << "\n";
  std::istringstream outputs(this->GetOutputsDescription());
  for (std::string line; std::getline(outputs, line);)
  {
    os << indent << line << "\n";
  }
}
