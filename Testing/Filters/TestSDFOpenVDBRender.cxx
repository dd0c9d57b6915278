// Sphere tracing a level set: sphere.vdb -> vtkSDFOpenVDBReader -> vtkSDFGrid (a 3D
// texture) -> vtkSDFMapper, against vtkSDFMapper tracing the analytic vtkSDFSphere
// through the same camera. Every hit of the level set lies within half a voxel of the
// analytic sphere; the eye distances of the two depth buffers agree within a voxel
// wherever both hit, except along the silhouette, where the rays graze the surface and
// the grid's small value errors move the crossing along them; hit/miss may differ only
// along the silhouette.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatingPointExceptions.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFGrid.h"
#include "vtkSDFMapper.h"
#include "vtkSDFOpenVDBReader.h"
#include "vtkSDFOpenVDBWriter.h"
#include "vtkSDFSphere.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <array>
#include <cfenv>
#include <cmath>
#include <string>
#include <vector>

namespace
{
struct Frame
{
  std::vector<double> Eye;                // eye distance per pixel, negative for a miss
  std::vector<std::array<double, 3>> Hit; // world point per pixel where Eye >= 0
  double Lipschitz = 0.0;
};

/** Renders sdf at 200x200 through a fixed camera; eye distance per pixel. */
Frame Render(vtkSDFNode* sdf, bool parallel)
{
  const int size = 200;
  auto win = vtkSmartPointer<vtkRenderWindow>::Take(vtkRenderWindow::New());
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  win->SetSize(size, size);
  vtkNew<vtkRenderer> ren;
  win->AddRenderer(ren);
  vtkNew<vtkSDFMapper> mapper;
  mapper->SetSDF(sdf);
  mapper->SetMaximumSteps(1000);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  ren->AddActor(actor);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(1.5, 2.0, 4.0);
  cam->SetFocalPoint(0.1, 0.0, -0.2);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(30.0);
  cam->SetParallelProjection(parallel);
  cam->SetParallelScale(1.3);
  // The same clipping range for both SDFs (their boxes differ by the band).
  cam->SetClippingRange(2.0, 8.0);
  win->Render();

  std::vector<float> z(static_cast<size_t>(size) * size);
  win->GetZbufferData(0, 0, size - 1, size - 1, z.data());
  Frame f;
  f.Lipschitz = mapper->GetLastLipschitz();
  f.Eye.resize(z.size(), -1.0);
  f.Hit.resize(z.size());
  double eye[3];
  cam->GetPosition(eye);
  double dir[3];
  cam->GetDirectionOfProjection(dir);
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const size_t k = static_cast<size_t>(j) * size + i;
      if (z[k] >= 1.0f)
      {
        continue;
      }
      ren->SetDisplayPoint(i + 0.5, j + 0.5, z[k]);
      ren->DisplayToWorld();
      double w[4];
      ren->GetWorldPoint(w);
      const double p[3] = { w[0] / w[3], w[1] / w[3], w[2] / w[3] };
      // Distance along the view direction (a parallel view has no eye point).
      f.Eye[k] = (p[0] - eye[0]) * dir[0] + (p[1] - eye[1]) * dir[1] + (p[2] - eye[2]) * dir[2];
      f.Hit[k] = { p[0], p[1], p[2] };
    }
  }
  return f;
}

class OpenVDBRender : public ::testing::TestWithParam<bool>
{
protected:
  void SetUp() override
  {
    // Mesa's llvmpipe trips floating-point exceptions.
    vtkFloatingPointExceptions::Disable();
    std::feclearexcept(FE_ALL_EXCEPT);
  }
};

TEST_P(OpenVDBRender, LevelSetMatchesAnalyticSphere)
{
  const bool parallel = GetParam();
  const double h = 2.0 / 64.0;
  vtkNew<vtkSDFSphere> sphere;
  sphere->SetCenter(0.1, 0.0, -0.2);
  sphere->SetRadius(1.0);
  const std::string path = std::string(SDFTRACE_TEST_OUTPUT_DIR) + "/render_sphere.vdb";
  vtkNew<vtkSDFOpenVDBWriter> writer;
  writer->SetSDF(sphere);
  writer->SetVoxelSize(h);
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  vtkNew<vtkSDFOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSDFGrid* grid = reader->GetSDF();
  ASSERT_TRUE(grid);

  const Frame analytic = Render(sphere, parallel);
  const Frame traced = Render(grid, parallel);
  EXPECT_DOUBLE_EQ(analytic.Lipschitz, 1.0);
  EXPECT_NEAR(traced.Lipschitz, grid->GetLipschitz(), 1e-6);

  size_t hitsA = 0;
  size_t hitsB = 0;
  size_t mismatch = 0;
  size_t far = 0;
  double worst = 0.0;
  double offSurface = 0.0; // the level set's hits' distance to the analytic sphere
  for (size_t k = 0; k < analytic.Eye.size(); ++k)
  {
    const bool a = analytic.Eye[k] >= 0.0;
    const bool b = traced.Eye[k] >= 0.0;
    hitsA += a;
    hitsB += b;
    if (a != b)
    {
      ++mismatch;
      continue;
    }
    if (b)
    {
      const auto& p = traced.Hit[k];
      const double r =
        std::sqrt((p[0] - 0.1) * (p[0] - 0.1) + p[1] * p[1] + (p[2] + 0.2) * (p[2] + 0.2));
      offSurface = std::max(offSurface, std::abs(r - 1.0));
    }
    if (a)
    {
      const double e = std::abs(analytic.Eye[k] - traced.Eye[k]);
      worst = std::max(worst, e);
      far += e > h ? 1 : 0;
    }
  }
  std::cout << (parallel ? "parallel" : "perspective") << ": hits analytic " << hitsA
            << ", level set " << hitsB << ", hit/miss differ at " << mismatch
            << ", largest eye-distance difference " << worst << " (" << worst / h << " voxels), "
            << far << " pixels differ by more than a voxel, largest distance "
            << "of a level-set hit to the sphere " << offSurface / h << " voxels, Lipschitz "
            << traced.Lipschitz << "\n";
  EXPECT_GT(hitsA, 10000u);
  // The silhouette is about 2 pi r ~ 600 pixels long; a sliver of it may differ.
  EXPECT_LT(mismatch, 150u);
  EXPECT_LT(offSurface, 0.5 * h);
  // Grazing silhouette pixels only: a few dozen of the ~600 along it.
  EXPECT_LT(far, 50u);
  EXPECT_LT(worst, 4.0 * h);
}

INSTANTIATE_TEST_SUITE_P(Projections, OpenVDBRender, ::testing::Bool(),
  [](const ::testing::TestParamInfo<bool>& info)
  { return std::string(info.param ? "Parallel" : "Perspective"); });
}
