// Unbounded SDFs without ProxyBounds: a ground plane alone and beside bounded objects is
// traced to the far clipping plane. Checked against the closed-form ray-plane
// intersection per pixel (hit or miss, and eye distance), in perspective and parallel
// projection; the mapper's bounds are the bounded part; an empty SDF is one error.
#include "SDFCPUTracer.h"
#include "SDFRenderTestUtilities.h"

#include "vtkMatrix4x4.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFPlane.h"
#include "vtkSDFSphere.h"

#include <sstream>

namespace
{
using namespace sdftest;

using SDFMapperUnbounded = RenderTest;

/** Agreement of the depth buffer with the plane y = height seen through `ren`'s camera. */
struct PlaneAgreement
{
  size_t Pixels = 0;
  size_t Agree = 0;
  size_t ExpectedHits = 0;
  size_t ExpectedMisses = 0;
  double MaxError = 0.0;
  double Fraction() const { return this->Pixels ? double(this->Agree) / this->Pixels : 0.0; }
};

std::ostream& operator<<(std::ostream& os, const PlaneAgreement& a)
{
  return os << a.Agree << " of " << a.Pixels << " pixels agree; expected hits " << a.ExpectedHits
            << ", misses " << a.ExpectedMisses << "; largest eye-distance error " << a.MaxError;
}

PlaneAgreement CompareWithPlane(
  vtkRenderer* ren, const std::vector<float>& depth, const RGBImage& image, double height)
{
  int w, h;
  vtkNew<vtkMatrix4x4> clipToWorld;
  SDFCPUTracer::ClipToWorld(ren, w, h, clipToWorld);
  vtkCamera* cam = ren->GetActiveCamera();
  const double* range = cam->GetClippingRange();
  double view[3];
  cam->GetDirectionOfProjection(view);
  PlaneAgreement a;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      // The pixel centre's ray: from its point on the near plane to its point on the far.
      double ends[2][4];
      SDFCPUTracer::PixelPoint(clipToWorld, w, h, i, j, -1.0, ends[0]);
      SDFCPUTracer::PixelPoint(clipToWorld, w, h, i, j, 1.0, ends[1]);
      // Where the segment crosses y = height, and that point's eye distance; a ray that
      // starts inside the solid (below the ground) hits where it starts, on the near plane.
      const double y0p = ends[0][1] - height;
      const double y1p = ends[1][1] - height;
      bool hit = y0p > 0.0 && y1p < 0.0;
      double eye = range[0];
      if (y0p <= 0.0)
      {
        hit = true;
      }
      else if (hit)
      {
        const double s = y0p / (y0p - y1p);
        double p[3];
        for (int k = 0; k < 3; ++k)
        {
          p[k] = ends[0][k] + s * (ends[1][k] - ends[0][k]);
        }
        const double* e = cam->GetPosition();
        eye = (p[0] - e[0]) * view[0] + (p[1] - e[1]) * view[1] + (p[2] - e[2]) * view[2];
        hit = eye >= range[0] && eye <= range[1];
      }
      const float d = depth[static_cast<size_t>(j) * w + i];
      ++a.Pixels;
      a.ExpectedHits += hit;
      a.ExpectedMisses += !hit;
      if (hit != (d < 1.0f))
      {
        continue;
      }
      if (!hit)
      {
        // A miss draws nothing: a hit past the far plane would show with depth 1.
        a.Agree += image.IsBackground(i, j) ? 1 : 0;
        continue;
      }
      // Through the projection: the GPU's eye distance along the same pixel's ray.
      double ndc[4] = { 2.0 * (i + 0.5) / w - 1.0, 2.0 * (j + 0.5) / h - 1.0, 2.0 * d - 1.0, 1.0 };
      double wc[4];
      clipToWorld->MultiplyPoint(ndc, wc);
      const double* e = cam->GetPosition();
      double gpuEye = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        gpuEye += (wc[k] / wc[3] - e[k]) * view[k];
      }
      const double err = std::abs(gpuEye - eye);
      a.MaxError = std::max(a.MaxError, err);
      // 1e-3 of the distance: far beyond float and 24-bit depth rounding at these ranges,
      // far below the 2 % a pixel row moves the ground at the farthest hit.
      if (err <= 1e-3 * eye)
      {
        ++a.Agree;
      }
    }
  }
  return a;
}

PlaneAgreement RenderGround(bool parallel, const std::string& name)
{
  auto win = MakeWindow(200, 160);
  auto ren = AddRenderer(win);
  auto plane = vtkSmartPointer<vtkSDFPlane>::New();
  plane->SetNormal(0.0, 2.0, 0.0); // not unit: the node normalizes it
  plane->SetOffset(-0.5);
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(plane, &mapper);
  ren->AddActor(actor);
  EXPECT_EQ(mapper->GetBounds(), nullptr) << "a plane alone has no bounded part";
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetParallelProjection(parallel);
  cam->SetParallelScale(5.0);
  // Looking slightly down: the horizon (in parallel, the rows whose ground lies beyond the
  // far plane), the ground up to the far plane and the sky; in parallel the lowest rows
  // start below the ground.
  cam->SetPosition(0.0, 1.0, 8.0);
  cam->SetFocalPoint(0.0, 0.2, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetClippingRange(0.5, 40.0);
  ErrorCatcher errors(mapper);
  win->Render();
  EXPECT_EQ(errors.Count(), 0u) << errors.All();
  const RGBImage image = GrabRGB(win);
  WritePNG(image, "SDFMapperUnbounded_" + name);
  return CompareWithPlane(ren, GrabDepth(win), image, -0.5);
}

void ExpectGround(bool parallel, const std::string& name)
{
  const PlaneAgreement a = RenderGround(parallel, name);
  std::cout << a << "\n";
  // Both hits and misses are in the picture, the misses both sky and beyond the far plane.
  EXPECT_GT(a.ExpectedHits, a.Pixels / 4) << a;
  EXPECT_GT(a.ExpectedMisses, a.Pixels / 10) << a;
  EXPECT_GE(a.Fraction(), 0.995) << a;
}

TEST_F(SDFMapperUnbounded, GroundPlanePerspective)
{
  ExpectGround(false, "Perspective");
}

TEST_F(SDFMapperUnbounded, GroundPlaneParallel)
{
  ExpectGround(true, "Parallel");
}

// A ball on the ground: the mapper reports the ball's box, a camera reset frames the ball,
// and both the ball and the ground around it are drawn.
TEST_F(SDFMapperUnbounded, BoundedPartIsFramed)
{
  auto ball = vtkSmartPointer<vtkSDFSphere>::New();
  ball->SetCenter(2.0, 1.0, 0.0);
  ball->SetRadius(1.0);
  auto ground = vtkSmartPointer<vtkSDFPlane>::New();
  auto scene = vtkSmartPointer<vtkSDFBoolean>::New();
  scene->AddChild(ball);
  scene->AddChild(ground);
  auto win = MakeWindow(160, 160);
  auto ren = AddRenderer(win);
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(scene, &mapper);
  FlatMaterial(actor->GetProperty(), 1.0, 1.0, 1.0);
  ren->AddActor(actor);
  const double* b = mapper->GetBounds();
  ASSERT_NE(b, nullptr);
  const double expected[6] = { 1.0, 3.0, 0.0, 2.0, -1.0, 1.0 };
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(b[i], expected[i], 1e-6) << "bounds[" << i << "]";
  }
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0.0, 3.0, 10.0);
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  ren->ResetCamera();
  const double* focal = cam->GetFocalPoint();
  EXPECT_NEAR(focal[0], 2.0, 1e-6);
  EXPECT_NEAR(focal[1], 1.0, 1e-6);
  ErrorCatcher errors(mapper);
  win->Render();
  EXPECT_EQ(errors.Count(), 0u) << errors.All();
  const RGBImage img = GrabRGB(win);
  WritePNG(img, "SDFMapperUnbounded_Ball");
  EXPECT_FALSE(img.IsBackground(80, 80)) << "the ball is missing";
  EXPECT_FALSE(img.IsBackground(80, 2)) << "the ground below the ball is missing";
}

// An SDF with nothing to trace (ProxyBounds that miss a bounded SDF) is one error over
// several frames, not one per frame.
TEST_F(SDFMapperUnbounded, EmptySDFIsOneError)
{
  auto win = MakeWindow(80, 80);
  auto ren = AddRenderer(win);
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(SphereScene(1.0), &mapper);
  mapper->SetProxyBounds(5.0, 6.0, 5.0, 6.0, 5.0, 6.0);
  ren->AddActor(actor);
  ErrorCatcher errors(mapper);
  for (int i = 0; i < 3; ++i)
  {
    win->Render();
  }
  EXPECT_EQ(errors.Count(), 1u) << errors.All();
  EXPECT_NE(errors.All().find("empty"), std::string::npos) << errors.All();
}
}
