// Baseline images of vtkSDFMapper's colouring modes and shading extras, compared with
// Testing/Baselines/<name>.png through VTK's regression tester (vtkTesting).
//
// A missing baseline fails the test. With SDFTRACE_UPDATE_BASELINES=1 in the environment
// the test writes (or overwrites) the baseline instead and passes: render once that way,
// look at the images, commit them.
//
// Threshold: vtkTesting's image metric (vtkImageDifference, which forgives shifts of a
// pixel or two) at 0.05. Measured with llvmpipe on the shadow scene: turning the camera
// by 1 degree still passes (error below 0.05), by 3 degrees fails (2.05), and losing the
// shadows and occlusion fails by far (276); the negative controls below check the latter
// and another colouring mode.
#include "SDFRenderTestUtilities.h"

#include "vtkActorCollection.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkPNGWriter.h"
#include "vtkRendererCollection.h"
#include "vtkSDFSphere.h"
#include "vtkSDFTranslate.h"
#include "vtkTesting.h"
#include "vtkWindowToImageFilter.h"

#include <fstream>
#include <functional>
#include <sstream>

namespace
{
using namespace sdftest;

constexpr double Threshold = 0.05;

using SDFMapperBaseline = RenderTest;

std::string BaselinePath(const std::string& name)
{
  return std::string(SDFTRACE_TEST_DATA_DIR) + "/" + name + ".png";
}

/** Whether SDFTRACE_UPDATE_BASELINES=1 asks to write the baselines instead of comparing. */
bool UpdatingBaselines()
{
  const char* update = std::getenv("SDFTRACE_UPDATE_BASELINES");
  return update && std::string(update) == "1";
}

/** Compares the window with a baseline (vtkTesting); false with the tester's report. */
::testing::AssertionResult MatchesBaseline(vtkRenderWindow* win, const std::string& name)
{
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-T");
  testing->AddArgument(SDFTRACE_TEST_OUTPUT_DIR);
  testing->AddArgument("-V");
  testing->AddArgument(BaselinePath(name).c_str());
  testing->SetRenderWindow(win);
  std::ostringstream report;
  const int result = testing->RegressionTest(Threshold, report);
  if (result == vtkTesting::PASSED)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
    << "image differs from " << BaselinePath(name) << " (the test image and the difference are in "
    << SDFTRACE_TEST_OUTPUT_DIR << "):\n"
    << report.str();
}

/** The baseline check itself: compare, or write in update mode; missing fails. */
void CheckBaseline(vtkRenderWindow* win, const std::string& name)
{
  const std::string path = BaselinePath(name);
  if (UpdatingBaselines())
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(win);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(path.c_str());
    writer->Write();
    ASSERT_TRUE(FileExists(path)) << "could not write " << path;
    std::cout << "wrote baseline " << path << "\n";
    return;
  }
  ASSERT_TRUE(FileExists(path)) << "missing baseline " << path
                                << "; run with SDFTRACE_UPDATE_BASELINES=1 to write it";
  EXPECT_TRUE(MatchesBaseline(win, name));
}

/** Renders win and checks it against the baseline name. */
void RenderAndCheck(vtkRenderWindow* win, const std::string& name)
{
  win->Render();
  CheckBaseline(win, name);
}

//------------------------------------------------------------------------------
// Scenes.

/** The renderer of win, on the baselines' dark background. */
vtkSmartPointer<vtkRenderer> DarkRenderer(vtkRenderWindow* win)
{
  auto ren = AddRenderer(win);
  ren->SetBackground(0.1, 0.1, 0.15);
  return ren;
}

/** The active camera at eye, looking at focal with Y up, clipped to what ren shows. */
void LookAt(vtkRenderer* ren, const dvec3& eye, const dvec3& focal)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(eye.x, eye.y, eye.z);
  cam->SetFocalPoint(focal.x, focal.y, focal.z);
  cam->SetViewUp(0, 1, 0);
  ren->ResetCameraClippingRange();
}

/** A cube minus a ball (orange minus blue), ringed by a green torus: per-node colours. */
vtkSmartPointer<vtkRenderWindow> NodesScene()
{
  auto box = RoundedBox(dvec3(0.0), dvec3(0.7), 0.05);
  box->SetColor(1.0, 0.55, 0.1);
  auto ball = Sphere(dvec3(0.0), 0.9);
  ball->SetColor(0.2, 0.4, 1.0);
  auto torus = Torus(dvec3(0.0), 1.15, 0.12);
  torus->SetColor(0.2, 0.85, 0.3);
  auto scene =
    With<vtkSDFBoolean>({ WithOp<vtkSDFBoolean>(vtkSDFBoolean::DIFFERENCE, { box, ball }), torus });

  auto win = MakeWindow(200, 200);
  auto ren = DarkRenderer(win);
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(scene, &mapper);
  mapper->SetColoringModeToNodes();
  ren->AddActor(actor);
  LookAt(ren, dvec3(3.0, 2.7, 4.3), dvec3(0, 0, 0));
  return win;
}

/** The twisted rounded box coloured by the number of tracing steps per pixel. */
vtkSmartPointer<vtkRenderWindow> StepsScene()
{
  auto win = MakeWindow(200, 200);
  auto ren = DarkRenderer(win);
  auto scene = TwistScene(1.5);
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(scene, &mapper);
  mapper->SetColoringModeToSteps();
  mapper->SetColorRange(0.0, 32.0);
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0); // blue (few steps) to red (many)
  lut->Build();
  mapper->SetLookupTable(lut);
  ren->AddActor(actor);
  LookAt(ren, dvec3(3.6, 1.6, 3.6), dvec3(0, 0, 0));
  return win;
}

/** A sphere and a torus over a slab, lit by a scene light: soft shadows and occlusion. */
vtkSmartPointer<vtkRenderWindow> ShadowScene(bool shadows = true)
{
  auto scene = With<vtkSDFBoolean>({ Box(dvec3(0, -0.6, 0), dvec3(1.6, 0.1, 1.6)),
    Sphere(dvec3(-0.4, 0.0, 0.2), 0.45), Torus(dvec3(0.55, -0.3, -0.3), 0.35, 0.12) });

  auto win = MakeWindow(200, 200);
  auto ren = DarkRenderer(win);
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(scene, &mapper);
  mapper->SetShadows(shadows);
  mapper->SetAmbientOcclusion(shadows);
  actor->GetProperty()->SetColor(0.85, 0.85, 0.8);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.75);
  ren->AddActor(actor);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(-1.5, 3.0, 1.5);
  light->SetFocalPoint(0.0, -0.6, 0.0);
  ren->AddLight(light);
  LookAt(ren, dvec3(0.7, 3.0, 4.8), dvec3(0, -0.3, 0));
  return win;
}

TEST_F(SDFMapperBaseline, NodeColours)
{
  RenderAndCheck(NodesScene(), "SDFMapperNodes");
}

// The same scene in a window with VTK's default multisampling: antialiased silhouettes
// (TestSDFMapperMultisample checks their coverage against a mesh's and a disc's area).
TEST_F(SDFMapperBaseline, NodeColoursMultisampled)
{
  auto win = NodesScene();
  win->SetMultiSamples(8);
  RenderAndCheck(win, "SDFMapperNodesMultisampled");
}

TEST_F(SDFMapperBaseline, StepHeatMap)
{
  RenderAndCheck(StepsScene(), "SDFMapperSteps");
}

TEST_F(SDFMapperBaseline, ShadowsAndOcclusion)
{
  RenderAndCheck(ShadowScene(), "SDFMapperShadows");
}

// InlineConstants: the shadow scene's picture is the same with the constants written
// into the shader as with uniforms (its baseline too), and an edit of a constant
// rebuilds the shader: the edited scene renders as it does with uniforms, not as before.
TEST_F(SDFMapperBaseline, InlinedConstantsRenderTheSameAndFollowEdits)
{
  if (UpdatingBaselines())
  {
    GTEST_SKIP() << "updating baselines";
  }
  auto mapperOf = [](vtkRenderWindow* win)
  {
    vtkRenderer* ren = win->GetRenderers()->GetFirstRenderer();
    return vtkSDFMapper::SafeDownCast(ren->GetActors()->GetLastActor()->GetMapper());
  };
  auto uniforms = ShadowScene();
  auto inlined = ShadowScene();
  ASSERT_NE(mapperOf(inlined), nullptr);
  mapperOf(inlined)->InlineConstantsOn();
  uniforms->Render();
  inlined->Render();
  EXPECT_NE(
    std::string(mapperOf(inlined)->GetSceneSource()).find("(0.449999988)"), std::string::npos)
    << "the sphere's radius is not a literal";
  EXPECT_TRUE(MatchesBaseline(inlined, "SDFMapperShadows"));
  const RGBImage before = GrabRGB(inlined);
  const ImageDiff same = Compare(GrabRGB(uniforms), before, 8);
  EXPECT_LT(same.Mean, 0.5) << same;
  EXPECT_LT(same.FractionAbove(), 0.002) << same;

  for (vtkRenderWindow* win : { uniforms.GetPointer(), inlined.GetPointer() })
  {
    auto* ball = vtkSDFSphere::SafeDownCast(mapperOf(win)->GetSDF()->GetChild(1));
    ASSERT_NE(ball, nullptr);
    ball->SetRadius(0.6);
    win->Render();
  }
  const RGBImage after = GrabRGB(inlined);
  const ImageDiff edited = Compare(GrabRGB(uniforms), after, 8);
  EXPECT_LT(edited.Mean, 0.5) << edited;
  EXPECT_LT(edited.FractionAbove(), 0.002) << edited;
  const ImageDiff changed = Compare(before, after, 8);
  EXPECT_GT(changed.FractionAbove(), 0.02) << "the edit did not show: " << changed;
}

// Negative controls: the comparison rejects the shadow scene without shadows and
// occlusion, and the step heat map against the per-node baseline.
TEST_F(SDFMapperBaseline, DetectsDifferences)
{
  if (UpdatingBaselines())
  {
    GTEST_SKIP() << "updating baselines";
  }
  ASSERT_TRUE(FileExists(BaselinePath("SDFMapperShadows")));
  ASSERT_TRUE(FileExists(BaselinePath("SDFMapperNodes")));
  auto flat = ShadowScene(false);
  flat->Render();
  const ::testing::AssertionResult noShadows = MatchesBaseline(flat, "SDFMapperShadows");
  EXPECT_FALSE(noShadows);
  std::cout << noShadows.message() << "\n";
  auto steps = StepsScene();
  steps->Render();
  EXPECT_FALSE(MatchesBaseline(steps, "SDFMapperNodes"));
}
}
