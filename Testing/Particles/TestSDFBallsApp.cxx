// The interactive physics-then-render app (Examples/Cxx/SDFBallsApp), driven the way its
// window drives it: timer events advance the balls and the SDF's time together, key presses
// pause, reset and drop balls, and each frame shows the balls and the sphere-traced SDF.
#include "SDFBallsApp.h"
#include "SDFParticleTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSDFMapper.h"
#include "vtkSDFSceneImporter.h"
#include "vtkUnsignedCharArray.h"

using namespace sdfptest;

namespace
{
const int Width = 320;
const int Height = 240;
const vtkIdType BallCount = 300;

SDFBallsApp::Options CPUOptions()
{
  SDFBallsApp::Options o;
  o.Offscreen = true;
  o.GPU = false;
  o.Balls = BallCount;
  o.DropCount = 100;
  o.Width = Width;
  o.Height = Height;
  return o;
}

void FireTimer(SDFBallsApp& app, int n)
{
  for (int i = 0; i < n; ++i)
  {
    app.GetInteractor()->InvokeEvent(vtkCommand::TimerEvent);
  }
}

void Press(SDFBallsApp& app, char key)
{
  vtkRenderWindowInteractor* iren = app.GetInteractor();
  iren->SetKeyCode(key);
  iren->InvokeEvent(vtkCommand::CharEvent);
}

// The balls of a filter of the app's settings run directly to step n.
Balls Reference(const SDFBallsApp& app, int n)
{
  auto direct = vtkSmartPointer<vtkSDFParticleFilter>::New();
  app.ConfigureFilter(direct, BallCount);
  return StepTo(direct, n);
}

void ExpectSame(const Balls& a, const Balls& b)
{
  EXPECT_EQ(a.P, b.P);
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.R, b.R);
  EXPECT_EQ(a.Id, b.Id);
}

std::vector<unsigned char> Frame(SDFBallsApp& app)
{
  vtkRenderWindow* win = app.GetRenderWindow();
  win->Render();
  vtkNew<vtkUnsignedCharArray> data;
  win->GetPixelData(0, 0, Width - 1, Height - 1, 0, data);
  return std::vector<unsigned char>(data->GetPointer(0), data->GetPointer(0) + 3 * Width * Height);
}

int DifferentPixels(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  int n = 0;
  for (size_t i = 0; i + 2 < a.size(); i += 3)
  {
    n += (a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2]) ? 1 : 0;
  }
  return n;
}

class BallsApp : public GPUOnly // GPUOnly: the app renders, so it holds the X display
{
protected:
  void SetUp() override
  {
    GPUOnly::SetUp();
    ASSERT_TRUE(this->App.Initialize()) << this->App.GetError();
  }
  SDFBallsApp App{ CPUOptions() };
};
}

TEST_F(BallsApp, TimerEventsStepBallsAndSDFTogether)
{
  const double dt = this->App.GetTimeStep();
  const double t0 = this->App.GetImporter()->GetSDFMapper()->GetTime();
  EXPECT_EQ(this->App.GetStep(), 0);
  EXPECT_DOUBLE_EQ(t0, this->App.GetSDFTime()); // the scene's own time
  FireTimer(this->App, 12);
  EXPECT_EQ(this->App.GetStep(), 12);
  EXPECT_EQ(this->App.GetFilter()->GetCurrentStep(), 12);
  EXPECT_DOUBLE_EQ(this->App.GetSDFTime(), t0 + 12 * dt);
  EXPECT_DOUBLE_EQ(this->App.GetImporter()->GetSDFMapper()->GetTime(), t0 + 12 * dt);
  // Bit for bit the balls of a direct 12-step run of the same filter (CPU path).
  ExpectSame(Read(this->App.GetFilter()), Reference(this->App, 12));
  EXPECT_TRUE(this->App.GetError().empty()) << this->App.GetError();
}

TEST_F(BallsApp, SpacePausesAndResumes)
{
  FireTimer(this->App, 3);
  Press(this->App, ' ');
  EXPECT_TRUE(this->App.IsPaused());
  const Balls before = Read(this->App.GetFilter());
  FireTimer(this->App, 4);
  EXPECT_EQ(this->App.GetStep(), 3);
  ExpectSame(Read(this->App.GetFilter()), before);
  Press(this->App, ' ');
  EXPECT_FALSE(this->App.IsPaused());
  FireTimer(this->App, 2);
  EXPECT_EQ(this->App.GetStep(), 5);
  ExpectSame(Read(this->App.GetFilter()), Reference(this->App, 5));
}

TEST_F(BallsApp, RResetsToTheFirstBallsAndTime)
{
  const double t0 = this->App.GetSDFTime();
  const Balls seeds = Read(this->App.GetFilter());
  FireTimer(this->App, 6);
  vtkCamera* cam = this->App.GetImporter()->GetRenderer()->GetActiveCamera();
  const double x = cam->GetPosition()[0] + 100.0; // a camera the user moved
  cam->SetPosition(x, cam->GetPosition()[1], cam->GetPosition()[2]);
  Press(this->App, 'r');
  EXPECT_EQ(this->App.GetStep(), 0);
  EXPECT_DOUBLE_EQ(this->App.GetSDFTime(), t0);
  EXPECT_DOUBLE_EQ(this->App.GetImporter()->GetSDFMapper()->GetTime(), t0);
  ExpectSame(Read(this->App.GetFilter()), seeds);
  // 'r' is the app's, not the interactor style's camera reset.
  EXPECT_EQ(cam->GetPosition()[0], x);
  FireTimer(this->App, 4);
  ExpectSame(Read(this->App.GetFilter()), Reference(this->App, 4));
}

TEST_F(BallsApp, DDropsMoreBallsAndTheOthersGoOn)
{
  FireTimer(this->App, 5);
  const Balls before = Read(this->App.GetFilter());
  Press(this->App, 'd');
  const Balls after = Read(this->App.GetFilter());
  ASSERT_EQ(after.Size(), before.Size() + 100);
  EXPECT_EQ(this->App.GetStep(), 5);
  // The first balls are where they were, with their velocities; the new ones start in the
  // emitter box, above every scene part.
  EXPECT_EQ(std::vector<float>(after.P.begin(), after.P.begin() + before.P.size()), before.P);
  EXPECT_EQ(std::vector<float>(after.V.begin(), after.V.begin() + before.V.size()), before.V);
  for (size_t i = before.Size(); i < after.Size(); ++i)
  {
    EXPECT_GE(after.P[3 * i + 1], 22.0f);
  }
  FireTimer(this->App, 3);
  EXPECT_EQ(this->App.GetStep(), 8);
  EXPECT_EQ(this->App.GetFilter()->GetOutput()->GetNumberOfPoints(), BallCount + 100);
  EXPECT_TRUE(this->App.GetError().empty()) << this->App.GetError();
}

TEST_F(BallsApp, TheFrameShowsBallsAndTheSDF)
{
  FireTimer(this->App, 30); // the balls fall into view
  const std::vector<unsigned char> all = Frame(this->App);
  WritePNG(all, Width, Height, "SDFBallsApp");
  this->App.GetBallActor()->VisibilityOff();
  const std::vector<unsigned char> noBalls = Frame(this->App);
  this->App.GetBallActor()->VisibilityOn();
  this->App.GetSDFActor()->VisibilityOff();
  const std::vector<unsigned char> noSDF = Frame(this->App);
  this->App.GetSDFActor()->VisibilityOn();
  EXPECT_GT(DifferentPixels(all, noBalls), 50);
  EXPECT_GT(DifferentPixels(all, noSDF), 1000);
  EXPECT_EQ(Frame(this->App), all); // the same state draws the same frame
}
