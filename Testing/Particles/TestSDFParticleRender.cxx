// Balls from vtkSDFParticleFilter drawn as sphere impostors (vtkOpenGLSphereMapper) in the
// same renderer as a sphere-traced SDF (vtkSDFMapper) and a polydata quad: each occludes
// the others by depth, and the GPU simulation running inside the render (the balls'
// mapper updates the filter, which shares the window's context) leaves the frame intact.
#include "SDFParticleTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkOpenGLSphereMapper.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFMapper.h"
#include "vtkUnsignedCharArray.h"

using namespace sdfptest;

namespace
{
const int Size = 300;
const double Scale = 2.5; // parallel scale: y in [-2.5, 2.5] fills the window

void Flat(vtkProperty* p, double r, double g, double b)
{
  p->SetColor(r, g, b);
  p->SetAmbient(1.0);
  p->SetDiffuse(0.0);
  p->SetSpecular(0.0);
}

// Which flat colour a world point (x, y) on the view plane shows: 'r' (SDF sphere),
// 'g' (quad), 'b' (balls), '0' (background) or '?'.
char ColorAt(const std::vector<unsigned char>& rgb, double x, double y)
{
  const int i = static_cast<int>(std::floor(Size / 2.0 + x / Scale * Size / 2.0));
  const int j = static_cast<int>(std::floor(Size / 2.0 + y / Scale * Size / 2.0));
  const unsigned char* p = &rgb[3 * (static_cast<size_t>(j) * Size + i)];
  if (p[0] < 30 && p[1] < 30 && p[2] < 30)
  {
    return '0';
  }
  if (p[0] > 200 && p[1] < 60 && p[2] < 60)
  {
    return 'r';
  }
  if (p[1] > 200 && p[0] < 60 && p[2] < 60)
  {
    return 'g';
  }
  if (p[2] > 200 && p[0] < 60 && p[1] < 60)
  {
    return 'b';
  }
  return '?';
}

std::vector<unsigned char> Grab(vtkRenderWindow* win)
{
  vtkNew<vtkUnsignedCharArray> data;
  win->GetPixelData(0, 0, Size - 1, Size - 1, 0, data);
  return std::vector<unsigned char>(data->GetPointer(0), data->GetPointer(0) + 3 * Size * Size);
}
}

TEST_F(GPUOnly, BallsSDFAndPolyDataShareTheDepthBuffer)
{
  auto win = vtkSmartPointer<vtkRenderWindow>::Take(vtkRenderWindow::New());
  win->SetOffScreenRendering(1);
  win->SetSize(Size, Size);
  win->SetMultiSamples(0);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0, 0, 0);
  win->AddRenderer(ren);

  // The SDF: a unit sphere at the origin, sphere traced.
  auto sphere = vtkSmartPointer<vtkSDFSphere>::New();
  sphere->SetCenter(0, 0, 0);
  sphere->SetRadius(1.0);
  vtkNew<vtkSDFMapper> sdfMapper;
  sdfMapper->SetSDF(sphere);
  sdfMapper->SetShadows(false);
  sdfMapper->SetAmbientOcclusion(false);
  vtkNew<vtkActor> sdfActor;
  sdfActor->SetMapper(sdfMapper);
  Flat(sdfActor->GetProperty(), 1, 0, 0);
  ren->AddActor(sdfActor);

  // A polydata quad at z = 0.5 over x in [1.5, 2.5], |y| < 0.1.
  vtkNew<vtkPlaneSource> quad;
  quad->SetOrigin(1.5, -0.1, 0.5);
  quad->SetPoint1(2.5, -0.1, 0.5);
  quad->SetPoint2(1.5, 0.1, 0.5);
  vtkNew<vtkPolyDataMapper> quadMapper;
  quadMapper->SetInputConnection(quad->GetOutputPort());
  vtkNew<vtkActor> quadActor;
  quadActor->SetMapper(quadMapper);
  Flat(quadActor->GetProperty(), 0, 1, 0);
  ren->AddActor(quadActor);

  // The balls (no gravity: they stay where they are put).
  Seeds s;
  s.Add(0.0, 1.0, 0.0, 0, 0, 0, 0.3);  // half inside the top of the SDF sphere
  s.Add(0.0, 0.5, -1.5, 0, 0, 0, 0.3); // behind the SDF sphere
  s.Add(-2.0, 0.0, 0.0, 0, 0, 0, 0.3); // alone
  s.Add(2.0, 0.0, 0.0, 0, 0, 0, 0.3);  // behind the quad's strip
  auto filter = MakeFilter(sphere, true);
  filter->SetSeedsData(s.ToPolyData());
  filter->SetGravity(0, 0, 0);
  filter->SetRenderWindow(win);
  vtkNew<vtkOpenGLSphereMapper> ballMapper;
  ballMapper->SetInputConnection(filter->GetOutputPort());
  ballMapper->SetScaleArray("Radius");
  ballMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> ballActor;
  ballActor->SetMapper(ballMapper);
  Flat(ballActor->GetProperty(), 0, 0, 1);
  ren->AddActor(ballActor);

  vtkCamera* cam = ren->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetParallelScale(Scale);
  cam->SetPosition(0, 0, 10);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  ren->ResetCameraClippingRange(-3, 3, -3, 3, -3, 3);

  ErrorCatcher errors(filter);
  // Ten steps inside the render: the balls' mapper pulls the filter, on the GPU.
  filter->UpdateTimeStep(10 * filter->GetTimeStep());
  win->Render();
  EXPECT_EQ(filter->GetCurrentStep(), 10);
  const std::vector<unsigned char> rgb = Grab(win);
  WritePNG(rgb, Size, Size, "SDFParticleDepth");
  EXPECT_EQ(errors.Count(), 0u) << errors.All();

  EXPECT_EQ(ColorAt(rgb, 0.0, 0.0), 'r');  // the SDF sphere
  EXPECT_EQ(ColorAt(rgb, 0.0, 1.1), 'b');  // the top ball, out of the sphere
  EXPECT_EQ(ColorAt(rgb, 0.0, 0.85), 'r'); // ... its lower half inside the sphere
  EXPECT_EQ(ColorAt(rgb, 0.0, 0.5), 'r');  // the ball behind the sphere is hidden
  EXPECT_EQ(ColorAt(rgb, -2.0, 0.0), 'b'); // the lone ball
  EXPECT_EQ(ColorAt(rgb, 2.0, 0.0), 'g');  // the quad in front of the ball
  EXPECT_EQ(ColorAt(rgb, 2.0, 0.2), 'b');  // the ball beside the quad's strip
  EXPECT_EQ(ColorAt(rgb, 2.3, 0.0), 'g');  // the quad beside the ball
  EXPECT_EQ(ColorAt(rgb, -1.5, 1.5), '0'); // background

  // Stepping on the GPU between renders in the same context changes nothing drawn
  // (the balls do not move without gravity) and breaks nothing.
  filter->UpdateTimeStep(20 * filter->GetTimeStep());
  win->Render();
  EXPECT_EQ(filter->GetCurrentStep(), 20);
  const std::vector<unsigned char> again = Grab(win);
  EXPECT_EQ(rgb, again);
  EXPECT_EQ(errors.Count(), 0u) << errors.All();
}
