#include "vtkSDFSceneBuilder.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkLight.h"
#include "vtkLightKit.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataReader.h"
#include "vtkProperty.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderer.h"
#include "vtkSDFMapper.h"
#include "vtkSDFScene.h"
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

vtkStandardNewMacro(vtkSDFSceneBuilder);
vtkCxxSetObjectMacro(vtkSDFSceneBuilder, Scene, vtkSDFScene);

vtkSDFSceneBuilder::vtkSDFSceneBuilder()
{
  this->SDFActor = vtkActor::New();
  this->SDFMapper = vtkSDFMapper::New();
  this->SDFActor->SetMapper(this->SDFMapper);
}

vtkSDFSceneBuilder::~vtkSDFSceneBuilder()
{
  this->SetScene(nullptr);
  this->SDFActor->Delete();
  this->SDFMapper->Delete();
}

void vtkSDFSceneBuilder::SetTime(double t)
{
  this->SDFMapper->SetTime(t);
}

bool vtkSDFSceneBuilder::Build(vtkRenderer* ren)
{
  vtkSDFScene* s = this->Scene;
  if (!s || !s->GetSDF() || !ren)
  {
    vtkErrorMacro(<< "Build needs a scene with an SDF and a renderer");
    return false;
  }
  vtkSDFMapper* m = this->SDFMapper;
  m->SetSDF(s->GetSDF());
  m->SetColorSDF(s->GetColorSDF());
  m->SetTime(s->GetTime());
  m->SetMaximumSteps(s->GetMaxSteps());
  m->SetShadows(s->GetShadows());
  m->SetProxyBounds(s->GetRenderBounds());
  m->SetAmbientOcclusion(s->GetAmbientOcclusion());
  // The scene's colouring modes use the mapper's numbering.
  m->SetColoringMode(s->GetColoringMode());
  double range[2];
  s->GetScalarRange(range);
  if (s->GetColoringMode() == vtkSDFScene::STEP_COLORING ||
    s->GetColoringMode() == vtkSDFScene::DISTANCE_COLORING)
  {
    m->SetColorRange(range);
  }
  vtkProperty* p = this->SDFActor->GetProperty();
  p->SetColor(s->GetMaterialColor());
  p->SetAmbient(s->GetAmbient());
  p->SetDiffuse(s->GetDiffuse());
  p->SetSpecular(s->GetSpecular());
  p->SetSpecularPower(s->GetSpecularPower());
  p->SetOpacity(s->GetOpacity());
  ren->AddActor(this->SDFActor);
  if (!this->AddProps(ren))
  {
    return false;
  }
  this->AddLights(ren);
  if (s->GetShadowMaps())
  {
    UseShadowMaps(ren);
  }
  ren->SetBackground(s->GetBackground());
  this->SetCamera(ren);
  return true;
}

void vtkSDFSceneBuilder::UseShadowMaps(vtkRenderer* ren, int resolution)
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

bool vtkSDFSceneBuilder::AddProps(vtkRenderer* ren)
{
  vtkSDFScene* s = this->Scene;
  for (int i = 0; i < s->GetNumberOfProps(); ++i)
  {
    double c[3], n[3], size[3];
    s->GetPropCenter(i, c);
    s->GetPropNormal(i, n);
    s->GetPropSize(i, size);
    const int res = std::max(s->GetPropResolution(i), 3);
    vtkSmartPointer<vtkAlgorithm> source;
    switch (s->GetPropType(i))
    {
      case vtkSDFScene::PLANE_PROP:
      {
        auto plane = vtkSmartPointer<vtkPlaneSource>::New();
        // A plane of the given size in its own XY plane, then turned to the normal.
        plane->SetOrigin(-0.5 * size[0], -0.5 * size[1], 0.0);
        plane->SetPoint1(0.5 * size[0], -0.5 * size[1], 0.0);
        plane->SetPoint2(-0.5 * size[0], 0.5 * size[1], 0.0);
        plane->SetResolution(res, res);
        plane->SetCenter(c);
        plane->SetNormal(n);
        source = plane;
        break;
      }
      case vtkSDFScene::SPHERE_PROP:
      {
        auto sphere = vtkSmartPointer<vtkSphereSource>::New();
        sphere->SetCenter(c);
        sphere->SetRadius(s->GetPropRadius(i));
        sphere->SetThetaResolution(std::max(res, 8));
        sphere->SetPhiResolution(std::max(res, 8));
        source = sphere;
        break;
      }
      case vtkSDFScene::CUBE_PROP:
      {
        auto cube = vtkSmartPointer<vtkCubeSource>::New();
        cube->SetCenter(c);
        cube->SetXLength(size[0]);
        cube->SetYLength(size[1]);
        cube->SetZLength(size[2]);
        source = cube;
        break;
      }
      case vtkSDFScene::CYLINDER_PROP:
      {
        auto cyl = vtkSmartPointer<vtkCylinderSource>::New();
        cyl->SetRadius(s->GetPropRadius(i));
        cyl->SetHeight(s->GetPropHeight(i));
        cyl->SetResolution(std::max(res, 8));
        // vtkCylinderSource stands along Y at the origin: turn Y onto the axis, then move.
        auto t = vtkSmartPointer<vtkTransform>::New();
        t->Translate(c);
        double y[3] = { 0, 1, 0 };
        double axis[3];
        vtkMath::Cross(y, n, axis);
        double len = vtkMath::Norm(axis);
        double angle = vtkMath::DegreesFromRadians(std::atan2(len, vtkMath::Dot(y, n)));
        if (len > 1e-12)
        {
          t->RotateWXYZ(angle, axis);
        }
        else if (vtkMath::Dot(y, n) < 0)
        {
          t->RotateX(180.0);
        }
        auto tf = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
        tf->SetInputConnection(cyl->GetOutputPort());
        tf->SetTransform(t);
        source = tf;
        break;
      }
      default:
      {
        const std::string path = s->GetPropFullPath(i);
        const std::string ext =
          vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
        if (!vtksys::SystemTools::FileExists(path, true))
        {
          vtkErrorMacro(<< "Prop " << i << ": cannot read '" << path << "'");
          return false;
        }
        if (ext == ".vtp")
        {
          auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
          r->SetFileName(path.c_str());
          source = r;
        }
        else if (ext == ".vtk")
        {
          auto r = vtkSmartPointer<vtkPolyDataReader>::New();
          r->SetFileName(path.c_str());
          source = r;
        }
        else if (ext == ".stl")
        {
          auto r = vtkSmartPointer<vtkSTLReader>::New();
          r->SetFileName(path.c_str());
          source = r;
        }
        else if (ext == ".ply")
        {
          auto r = vtkSmartPointer<vtkPLYReader>::New();
          r->SetFileName(path.c_str());
          source = r;
        }
        else if (ext == ".obj")
        {
          auto r = vtkSmartPointer<vtkOBJReader>::New();
          r->SetFileName(path.c_str());
          source = r;
        }
        else
        {
          vtkErrorMacro(<< "Prop " << i << ": unknown mesh format '" << ext << "' of " << path);
          return false;
        }
      }
    }
    source->Update();
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(source->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    double color[3];
    s->GetPropColor(i, color);
    actor->GetProperty()->SetColor(color);
    actor->GetProperty()->SetOpacity(s->GetPropOpacity(i));
    ren->AddActor(actor);
  }
  return true;
}

void vtkSDFSceneBuilder::AddLights(vtkRenderer* ren)
{
  vtkSDFScene* s = this->Scene;
  if (s->GetLightKit())
  {
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(ren);
  }
  for (int i = 0; i < s->GetNumberOfLights(); ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightType(s->GetLightType(i));
    double v[3];
    s->GetLightPosition(i, v);
    light->SetPosition(v);
    s->GetLightFocalPoint(i, v);
    light->SetFocalPoint(v);
    s->GetLightColor(i, v);
    light->SetColor(v);
    light->SetIntensity(s->GetLightIntensity(i));
    light->SetPositional(s->GetLightPositional(i));
    light->SetConeAngle(s->GetLightConeAngle(i));
    ren->AddLight(light);
  }
}

void vtkSDFSceneBuilder::SetCamera(vtkRenderer* ren)
{
  vtkSDFScene* s = this->Scene;
  vtkCamera* cam = ren->GetActiveCamera();
  if (s->GetHasCamera())
  {
    cam->SetPosition(s->GetCameraPosition());
    cam->SetFocalPoint(s->GetCameraFocalPoint());
    cam->SetViewUp(s->GetCameraViewUp());
    cam->SetViewAngle(s->GetCameraViewAngle());
    cam->SetParallelProjection(s->GetCameraParallelProjection());
    cam->SetParallelScale(s->GetCameraParallelScale());
  }
  else
  {
    ren->ResetCamera();
  }
  ren->ResetCameraClippingRange();
}

void vtkSDFSceneBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scene: " << this->Scene << "\n";
  os << indent << "SDFMapper: " << this->SDFMapper << "\n";
}
