// Shadow maps across SDFs and meshes: VTK's vtkShadowMapPass with its baker, one
// directional light, a ball over a ground slab, for each caster/receiver pair (SDF or
// mesh each). Every ground pixel's shade is checked against the closed-form shadow of
// the ball along the light (a ground point is in shadow when the ray from it toward the
// light meets the ball), away from a band at the shadow's edge, where the map's texels
// and its filtering decide. The ball is sunk into the ground, so the light's rays through
// it leave the SDF's proxy box below the ground: a map holding the box's depth instead of
// the traced hit's would lose the shadow near the ball.
#include "SDFRenderTestUtilities.h"

#include "vtkCameraPass.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderPassCollection.h"
#include "vtkSDFBox.h"
#include "vtkSDFSphere.h"
#include "vtkSequencePass.h"
#include "vtkShadowMapBakerPass.h"
#include "vtkShadowMapPass.h"

namespace
{
using namespace sdftest;

using SDFMapperShadowMap = RenderTest;

constexpr double BallCenter[3] = { 0.0, 0.6, 0.0 }; // sunk 0.2 into the ground
constexpr double BallRadius = 0.8;
constexpr double LightDirection[3] = { 1.0, -1.0, 0.5 }; // light to scene

struct ShadowCheck
{
  size_t Ground = 0; // ground pixels outside the edge band
  size_t Agree = 0;
  size_t Shadowed = 0; // analytically shadowed among them
  size_t MissedShadow = 0;
  size_t FalseShadow = 0;
  double Fraction() const { return this->Ground ? double(this->Agree) / this->Ground : 0.0; }
};

std::ostream& operator<<(std::ostream& os, const ShadowCheck& c)
{
  return os << c.Agree << " of " << c.Ground << " ground pixels agree (" << c.Shadowed
            << " in the analytic shadow); lit where shadowed " << c.MissedShadow
            << ", shadowed where lit " << c.FalseShadow;
}

void GroundMaterial(vtkActor* a)
{
  vtkProperty* p = a->GetProperty();
  p->SetColor(1.0, 1.0, 1.0);
  p->SetAmbient(0.3);
  p->SetDiffuse(0.7);
  p->SetSpecular(0.0);
}

vtkSmartPointer<vtkActor> Ground(bool sdf)
{
  if (sdf)
  {
    auto slab = vtkSmartPointer<vtkSDFBox>::New();
    slab->SetCenter(0.0, -0.1, 0.0);
    slab->SetSize(4.0, 0.1, 4.0);
    auto a = SDFActor(slab);
    GroundMaterial(a);
    return a;
  }
  vtkNew<vtkPlaneSource> plane; // normal +y
  plane->SetOrigin(-4.0, 0.0, 4.0);
  plane->SetPoint1(4.0, 0.0, 4.0);
  plane->SetPoint2(-4.0, 0.0, -4.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(mapper);
  GroundMaterial(a);
  return a;
}

vtkSmartPointer<vtkActor> Ball(bool sdf)
{
  vtkSmartPointer<vtkActor> a;
  if (sdf)
  {
    auto ball = vtkSmartPointer<vtkSDFSphere>::New();
    ball->SetCenter(BallCenter[0], BallCenter[1], BallCenter[2]);
    ball->SetRadius(BallRadius);
    a = SDFActor(ball);
  }
  else
  {
    a = MeshSphereActor(BallCenter[0], BallCenter[1], BallCenter[2], BallRadius, 128);
  }
  GroundMaterial(a);
  return a;
}

/** The light's position: along -LightDirection, 8 units from the origin. */
void LightPosition(double p[3])
{
  double l[3] = { LightDirection[0], LightDirection[1], LightDirection[2] };
  vtkMath::Normalize(l);
  for (int k = 0; k < 3; ++k)
  {
    p[k] = -8.0 * l[k];
  }
}

struct Frame
{
  RGBImage Image;
  std::vector<float> Depth;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;
};

/** Renders the ground (and the ball) with VTK's shadow map passes and one light. */
Frame RenderScene(bool withBall, bool sdfCaster, bool sdfReceiver, bool spot)
{
  Frame f;
  f.Window = MakeWindow(200, 200);
  auto ren = AddRenderer(f.Window);
  f.Renderer = ren;
  ren->AddActor(Ground(sdfReceiver));
  if (withBall)
  {
    ren->AddActor(Ball(sdfCaster));
  }
  ren->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  double position[3];
  LightPosition(position);
  light->SetPosition(position);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetPositional(spot);
  light->SetConeAngle(40.0);
  light->SetAttenuationValues(1.0, 0.0, 0.0);
  ren->AddLight(light);

  vtkNew<vtkShadowMapPass> shadows;
  shadows->GetShadowMapBakerPass()->SetResolution(2048);
  vtkNew<vtkSequencePass> sequence;
  vtkNew<vtkRenderPassCollection> passes;
  passes->AddItem(shadows->GetShadowMapBakerPass());
  passes->AddItem(shadows);
  sequence->SetPasses(passes);
  vtkNew<vtkCameraPass> cameraPass;
  cameraPass->SetDelegatePass(sequence);
  ren->SetPass(cameraPass);

  // Straight down on the ground.
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0.0, 12.0, 0.0);
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetViewUp(0.0, 0.0, -1.0);
  cam->SetViewAngle(30.0);
  cam->SetClippingRange(5.0, 20.0);
  f.Window->Render();
  f.Image = GrabRGB(f.Window);
  f.Depth = GrabDepth(f.Window);
  return f;
}

/**
 * Renders the pair and checks the ground's shade: shadowed where it is darker than
 * halfway between the ambient shade and the same pixel's shade without the ball.
 */
ShadowCheck RenderPair(bool sdfCaster, bool sdfReceiver, bool spot, const std::string& name)
{
  const Frame lit = RenderScene(false, sdfCaster, sdfReceiver, spot);
  const Frame f = RenderScene(true, sdfCaster, sdfReceiver, spot);
  WritePNG(f.Image, "SDFMapperShadowMap_" + name);
  const RGBImage& image = f.Image;
  const std::vector<float>& depth = f.Depth;
  vtkCamera* cam = f.Renderer->GetActiveCamera();
  double light[3];
  LightPosition(light);
  double l[3] = { LightDirection[0], LightDirection[1], LightDirection[2] };
  vtkMath::Normalize(l);
  vtkNew<vtkMatrix4x4> clipToWorld;
  vtkMatrix4x4::Invert(
    cam->GetCompositeProjectionTransformMatrix(f.Renderer->GetTiledAspectRatio(), -1, 1),
    clipToWorld);
  const double dark = 255.0 * 0.3; // the white ground's ambient shade
  // The edge band: three pixels' worth of ground (the view spans 2 * 12 tan 15 deg).
  const double band = 3.0 * 2.0 * 12.0 * std::tan(vtkMath::RadiansFromDegrees(15.0)) / 200.0;
  ShadowCheck c;
  for (int j = 0; j < image.Height; ++j)
  {
    for (int i = 0; i < image.Width; ++i)
    {
      const float z = depth[static_cast<size_t>(j) * image.Width + i];
      double ndc[4] = { 2.0 * (i + 0.5) / image.Width - 1.0, 2.0 * (j + 0.5) / image.Height - 1.0,
        2.0 * z - 1.0, 1.0 };
      double p[4];
      clipToWorld->MultiplyPoint(ndc, p);
      for (int k = 0; k < 3; ++k)
      {
        p[k] /= p[3];
      }
      if (z >= 1.0f || std::abs(p[1]) > 1e-2)
      {
        continue; // not the ground's top (the ball, or nothing)
      }
      // The ray from p toward the light: its closest approach to the ball's centre.
      double toLight[3] = { -l[0], -l[1], -l[2] };
      if (spot)
      {
        for (int k = 0; k < 3; ++k)
        {
          toLight[k] = light[k] - p[k];
        }
        vtkMath::Normalize(toLight);
      }
      double v[3] = { BallCenter[0] - p[0], BallCenter[1] - p[1], BallCenter[2] - p[2] };
      const double s = vtkMath::Dot(v, toLight);
      const double closest = std::sqrt(std::max(vtkMath::Dot(v, v) - s * s, 0.0));
      if (s <= 0.0 || std::abs(closest - BallRadius) < band)
      {
        continue;
      }
      const bool expected = closest < BallRadius;
      const double shade = image.At(i, j)[0];
      const bool shadowed = shade < 0.5 * (lit.Image.At(i, j)[0] + dark);
      ++c.Ground;
      c.Shadowed += expected;
      c.Agree += expected == shadowed;
      c.MissedShadow += expected && !shadowed;
      c.FalseShadow += !expected && shadowed;
    }
  }
  return c;
}

void ExpectShadow(bool sdfCaster, bool sdfReceiver, const std::string& name, bool spot = false)
{
  const ShadowCheck c = RenderPair(sdfCaster, sdfReceiver, spot, name);
  std::cout << name << ": " << c << "\n";
  EXPECT_GT(c.Ground, 15000u) << c;
  EXPECT_GT(c.Shadowed, 800u) << c;
  EXPECT_GE(c.Fraction(), 0.995) << c;
}

TEST_F(SDFMapperShadowMap, SDFOnMesh)
{
  ExpectShadow(true, false, "SDFOnMesh");
}

TEST_F(SDFMapperShadowMap, MeshOnSDF)
{
  ExpectShadow(false, true, "MeshOnSDF");
}

TEST_F(SDFMapperShadowMap, SDFOnSDF)
{
  ExpectShadow(true, true, "SDFOnSDF");
}

TEST_F(SDFMapperShadowMap, MeshOnMesh)
{
  ExpectShadow(false, false, "MeshOnMesh");
}

// A spot light: the baker's camera is perspective, its map holds eye depths.
TEST_F(SDFMapperShadowMap, SDFOnMeshSpotLight)
{
  ExpectShadow(true, false, "SDFOnMeshSpot", true);
}

TEST_F(SDFMapperShadowMap, SDFOnSDFSpotLight)
{
  ExpectShadow(true, true, "SDFOnSDFSpot", true);
}
}
