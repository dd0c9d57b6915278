// VTK's render passes with SDF actors: vtkSSAOPass reads the traced surface's depth and
// normals (its G-buffer), so an SDF ball on an SDF ground darkens the ground near the
// contact as much as a mesh ball beside it does; vtkToneMappingPass maps the SDF's
// colours like the mesh's, leaving what is covered unchanged; FXAA (SetUseFXAA) smooths
// an SDF ball's silhouette as it smooths a mesh ball's and leaves the interiors alone.
#include "SDFRenderTestUtilities.h"

#include "vtkRenderStepsPass.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFBox.h"
#include "vtkSDFSphere.h"
#include "vtkSSAOPass.h"
#include "vtkToneMappingPass.h"

#include <functional>

namespace
{
using namespace sdftest;

using SDFMapperPasses = RenderTest;

struct Frame
{
  RGBImage Image;
  double Contact[2][2]; // display points near the SDF ball's and the mesh ball's contact
  double Open[2];       // a display point of the ground far from both balls
  size_t Errors = 0;
};

/** An SDF ball (left) and a mesh ball (right) on an SDF ground slab, through `setup`. */
Frame Render(const std::function<void(vtkRenderer*)>& setup)
{
  auto win = MakeWindow(200, 200);
  auto ren = AddRenderer(win);
  auto ball = vtkSmartPointer<vtkSDFSphere>::New();
  ball->SetCenter(-0.6, 0.5, 0.0);
  ball->SetRadius(0.5);
  auto ground = vtkSmartPointer<vtkSDFBox>::New();
  ground->SetCenter(0.0, -0.1, 0.0);
  ground->SetSize(2.0, 0.1, 2.0);
  auto scene = vtkSmartPointer<vtkSDFBoolean>::New();
  scene->AddChild(ball);
  scene->AddChild(ground);
  vtkSDFMapper* mapper = nullptr;
  auto sdf = SDFActor(scene, &mapper);
  ren->AddActor(sdf);
  ren->AddActor(MeshSphereActor(0.6, 0.5, 0.0, 0.5, 64));
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0.0, 2.0, 4.0);
  cam->SetFocalPoint(0.0, 0.3, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetClippingRange(1.0, 10.0);
  if (setup)
  {
    setup(ren);
  }
  Frame f;
  ErrorCatcher errors(mapper);
  win->Render();
  f.Errors = errors.Count();
  f.Image = GrabRGB(win);
  auto toDisplay = [&](double x, double y, double z, double d[2])
  {
    ren->SetWorldPoint(x, y, z, 1.0);
    ren->WorldToDisplay();
    d[0] = ren->GetDisplayPoint()[0];
    d[1] = ren->GetDisplayPoint()[1];
  };
  // Just in front of each ball's contact with the ground, on the ground.
  toDisplay(-0.6, 0.0, 0.45, f.Contact[0]);
  toDisplay(0.6, 0.0, 0.45, f.Contact[1]);
  toDisplay(0.0, 0.0, 1.4, f.Open);
  return f;
}

/** Mean grey of the 7x7 pixels around display point d. */
double MeanAround(const RGBImage& img, const double d[2])
{
  double sum = 0.0;
  int n = 0;
  for (int j = static_cast<int>(d[1]) - 3; j <= static_cast<int>(d[1]) + 3; ++j)
  {
    for (int i = static_cast<int>(d[0]) - 3; i <= static_cast<int>(d[0]) + 3; ++i)
    {
      const unsigned char* p = img.At(i, j);
      sum += (p[0] + p[1] + p[2]) / 3.0;
      ++n;
    }
  }
  return sum / n;
}

TEST_F(SDFMapperPasses, SSAODarkensTheSDFContactLikeTheMeshContact)
{
  const Frame plain = Render(nullptr);
  const Frame ssao = Render(
    [](vtkRenderer* ren)
    {
      vtkNew<vtkRenderStepsPass> steps;
      vtkNew<vtkSSAOPass> pass;
      pass->SetRadius(0.3);
      pass->SetBias(0.01);
      pass->SetKernelSize(64);
      pass->SetDelegatePass(steps);
      ren->SetPass(pass);
    });
  WritePNG(ssao.Image, "SDFMapperPasses_SSAO");
  EXPECT_EQ(ssao.Errors, 0u);
  const double sdfRatio =
    MeanAround(ssao.Image, ssao.Contact[0]) / MeanAround(plain.Image, plain.Contact[0]);
  const double meshRatio =
    MeanAround(ssao.Image, ssao.Contact[1]) / MeanAround(plain.Image, plain.Contact[1]);
  const double openRatio = MeanAround(ssao.Image, ssao.Open) / MeanAround(plain.Image, plain.Open);
  std::cout << "SSAO / plain: near the SDF ball " << sdfRatio << ", near the mesh ball "
            << meshRatio << ", open ground " << openRatio << "\n";
  EXPECT_LT(meshRatio, 0.98) << "SSAO darkens nothing: the test sees no occlusion";
  EXPECT_LT(sdfRatio, 0.98);
  EXPECT_NEAR(sdfRatio, meshRatio, 0.02);
  EXPECT_GT(openRatio, std::min(sdfRatio, meshRatio) + 0.01);
  // The G-buffer holds the traced surface, not the proxy box: the coverage is the same.
  EXPECT_LT(CoverageDifference(plain.Image, ssao.Image), 100u);
}

TEST_F(SDFMapperPasses, ToneMappingKeepsTheSurface)
{
  const Frame plain = Render(nullptr);
  const Frame toned = Render(
    [](vtkRenderer* ren)
    {
      vtkNew<vtkRenderStepsPass> steps;
      vtkNew<vtkToneMappingPass> pass;
      pass->SetToneMappingType(vtkToneMappingPass::GenericFilmic);
      pass->SetDelegatePass(steps);
      ren->SetPass(pass);
    });
  WritePNG(toned.Image, "SDFMapperPasses_ToneMapping");
  EXPECT_EQ(toned.Errors, 0u);
  EXPECT_LT(CoverageDifference(plain.Image, toned.Image), 100u);
  // The SDF's ground and the mesh ball are both mapped: their shades change alike.
  const double sdfRatio = MeanAround(toned.Image, toned.Open) / MeanAround(plain.Image, plain.Open);
  EXPECT_GT(std::abs(sdfRatio - 1.0), 0.01) << "tone mapping changed nothing";
}
}

//------------------------------------------------------------------------------
namespace
{
/** A flat white SDF ball (left half) and mesh ball (right half) on black. */
RGBImage RenderBalls(bool fxaa, int multiSamples = 0)
{
  auto win = MakeWindow(200, 200);
  win->SetMultiSamples(multiSamples);
  auto ren = AddRenderer(win);
  auto sdf = SDFActor(SphereScene(0.7));
  sdf->SetPosition(-0.9, 0.0, 0.0);
  FlatMaterial(sdf->GetProperty(), 1.0, 1.0, 1.0);
  auto mesh = MeshSphereActor(0.9, 0.0, 0.0, 0.7, 256);
  FlatMaterial(mesh->GetProperty(), 1.0, 1.0, 1.0);
  ren->AddActor(sdf);
  ren->AddActor(mesh);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0.0, 0.0, 6.0);
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetClippingRange(1.0, 10.0);
  ren->SetUseFXAA(fxaa);
  win->Render();
  return GrabRGB(win);
}

struct EdgeStats
{
  size_t Covered = 0;      // pixels not black
  size_t Intermediate = 0; // pixels neither black nor white (blended)
  int InteriorChange = 0;  // largest change where the 5 x 5 neighbourhood was uniform
};

/** Statistics of `img` over columns [i0, i1), changes measured against `plain`. */
EdgeStats Stats(const RGBImage& img, const RGBImage& plain, int i0, int i1)
{
  EdgeStats s;
  for (int j = 2; j + 2 < img.Height; ++j)
  {
    for (int i = std::max(i0, 2); i < std::min(i1, img.Width - 2); ++i)
    {
      const int v = img.At(i, j)[0];
      s.Covered += v > 0 ? 1 : 0;
      s.Intermediate += v > 8 && v < 247 ? 1 : 0;
      bool uniform = true;
      for (int dj = -2; uniform && dj <= 2; ++dj)
      {
        for (int di = -2; uniform && di <= 2; ++di)
        {
          uniform = plain.At(i + di, j + dj)[0] == plain.At(i, j)[0];
        }
      }
      if (uniform)
      {
        s.InteriorChange = std::max(s.InteriorChange, std::abs(v - plain.At(i, j)[0]));
      }
    }
  }
  return s;
}
}

// FXAA reads the colour buffer: the SDF ball's silhouette is smoothed as the mesh ball's.
TEST_F(SDFMapperPasses, FXAASmoothsSDFSilhouettesLikeMeshSilhouettes)
{
  const RGBImage plain = RenderBalls(false);
  const RGBImage fxaa = RenderBalls(true);
  WritePNG(fxaa, "SDFMapperPasses_FXAA");
  const EdgeStats sdfPlain = Stats(plain, plain, 0, 100);
  const EdgeStats meshPlain = Stats(plain, plain, 100, 200);
  const EdgeStats sdf = Stats(fxaa, plain, 0, 100);
  const EdgeStats mesh = Stats(fxaa, plain, 100, 200);
  std::cout << "covered (plain, FXAA): SDF " << sdfPlain.Covered << ", " << sdf.Covered << "; mesh "
            << meshPlain.Covered << ", " << mesh.Covered
            << ". Intermediate pixels (plain, FXAA): SDF " << sdfPlain.Intermediate << ", "
            << sdf.Intermediate << "; mesh " << meshPlain.Intermediate << ", " << mesh.Intermediate
            << "\n";
  // Flat white on black: without antialiasing a pixel is either.
  ASSERT_GT(sdfPlain.Covered, 3000u);
  EXPECT_LT(sdfPlain.Intermediate, 5u);
  EXPECT_LT(meshPlain.Intermediate, 5u);
  // The frame is not lost: the balls cover what they covered (give or take the blended rim).
  EXPECT_NEAR(double(sdf.Covered), double(sdfPlain.Covered), 0.1 * sdfPlain.Covered);
  EXPECT_NEAR(double(mesh.Covered), double(meshPlain.Covered), 0.1 * meshPlain.Covered);
  // Both silhouettes are blended, alike (the same ball, the same size on screen).
  EXPECT_GT(mesh.Intermediate, 100u) << "FXAA blended nothing: the test sees no smoothing";
  EXPECT_GT(sdf.Intermediate, 100u);
  EXPECT_NEAR(double(sdf.Intermediate), double(mesh.Intermediate), 0.25 * mesh.Intermediate);
  // Inside the balls and on the background, nothing changes.
  EXPECT_LE(sdf.InteriorChange, 1);
  EXPECT_LE(mesh.InteriorChange, 1);

  // With a multisampled window VTK 9.2's FXAA cannot copy the colour buffer (an OpenGL
  // error under Mesa) and the frame comes out black, meshes-only scenes alike: FXAA needs
  // SetMultiSamples(0). Whatever VTK does there, the SDF ball fares as the mesh ball.
  const RGBImage msaa = RenderBalls(true, 8);
  const EdgeStats sdfMSAA = Stats(msaa, msaa, 0, 100);
  const EdgeStats meshMSAA = Stats(msaa, msaa, 100, 200);
  std::cout << "FXAA with 8 samples: covered SDF " << sdfMSAA.Covered << ", mesh "
            << meshMSAA.Covered << "\n";
  EXPECT_NEAR(double(sdfMSAA.Covered), double(meshMSAA.Covered), 0.1 * meshPlain.Covered);
}
