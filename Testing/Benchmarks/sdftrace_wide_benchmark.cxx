// sdftrace_wide_benchmark -- wide scenes: a union of N spheres, N = 10, 100, 1,000 and
// 10,000, traced by vtkSDFMapper, in one run.
//
//   sdftrace_wide_benchmark [--size S] [--frames F] [--plain N]
//
// Each row is one union: centres uniform in [-1, 1]^3 and radii uniform in [0.5, 1] times
// 0.25 (100 / N)^(1/3), so that the spheres fill about the same volume at every N. The
// union uses its defaults (DataDrivenThreshold 16: from 16 spheres on they are a
// data-driven run, a BVH over a data texture; 10 spheres are emitted one call each).
// Rows marked "plain" set the threshold to 0 (one function and uniforms per sphere), for
// N from 16 up to --plain (default 100; the plain emission of 1,000 spheres takes minutes
// to compile here). Columns: the shader build, the first frame (GLSL emission, compile and
// link, data upload) less the second, both at 16 x 16, wall and CPU, with Mesa's shader
// cache off (MESA_SHADER_CACHE_DISABLE, unless the environment sets it); the frame at
// S x S (default 512, no multisampling), wall and CPU, mean of F frames (default 5) after
// one more; Evaluate() ns per point on the CPU (one thread, random points in the box).
// Then the ratios of the 10,000-sphere row to the 100-sphere row. Not a test: numbers
// depend on the machine; quote them with the machine named.
#include "SDFBenchmarkClock.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFMapper.h"
#include "vtkSDFSphere.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
using sdfbench::CpuNow;
using sdfbench::Now;
using sdfbench::ThreadCpuNow;

vtkSmartPointer<vtkSDFBoolean> Spheres(int n, int threshold)
{
  auto u = vtkSmartPointer<vtkSDFBoolean>::New();
  u->SetDataDrivenThreshold(threshold);
  std::mt19937 engine(7);
  std::uniform_real_distribution<double> centre(-1.0, 1.0);
  std::uniform_real_distribution<double> radius(0.5, 1.0);
  const double scale = 0.25 * std::cbrt(100.0 / n);
  for (int i = 0; i < n; ++i)
  {
    vtkNew<vtkSDFSphere> s;
    s->SetCenter(centre(engine), centre(engine), centre(engine));
    s->SetRadius(scale * radius(engine));
    u->AddChild(s);
  }
  return u;
}

// Milliseconds of the shader build and of one frame (wall and CPU), and the CPU cost of
// one Evaluate() in ns.
struct Row
{
  double BuildWall = 0.0, BuildCpu = 0.0;
  double FrameWall = 0.0, FrameCpu = 0.0;
  double EvaluateNs = 0.0;
};

Row Measure(vtkSDFBoolean* sdf, int size, int frames)
{
  Row r;
  {
    std::mt19937 engine(3);
    std::uniform_real_distribution<float> x(-1.2f, 1.2f);
    std::vector<glm::vec3> points(20000);
    for (glm::vec3& p : points)
    {
      p = glm::vec3(x(engine), x(engine), x(engine));
    }
    sdf->Update();
    volatile float sink = 0.0f;
    const double c0 = ThreadCpuNow();
    for (const glm::vec3& p : points)
    {
      sink = sink + sdf->Evaluate(p);
    }
    r.EvaluateNs = (ThreadCpuNow() - c0) * 1e6 / points.size();
  }
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  vtkNew<vtkRenderer> ren;
  win->AddRenderer(ren);
  vtkNew<vtkSDFMapper> mapper;
  mapper->SetSDF(sdf);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  ren->AddActor(actor);
  ren->ResetCamera();
  ren->GetActiveCamera()->Azimuth(30.0);
  ren->GetActiveCamera()->Elevation(20.0);
  ren->ResetCameraClippingRange();
  // The build at 16 x 16, where a frame costs next to nothing: the first frame less the
  // second; then the same window (the same shader) at size x size.
  win->SetSize(16, 16);
  const double w0 = Now();
  const double c0 = CpuNow();
  win->Render();
  const double firstWall = Now() - w0;
  const double firstCpu = CpuNow() - c0;
  const double w2 = Now();
  const double c2 = CpuNow();
  win->Render();
  r.BuildWall = firstWall - (Now() - w2);
  r.BuildCpu = firstCpu - (CpuNow() - c2);
  win->SetSize(size, size);
  win->Render();
  const double w1 = Now();
  const double c1 = CpuNow();
  for (int i = 0; i < frames; ++i)
  {
    win->Render();
  }
  r.FrameWall = (Now() - w1) / frames;
  r.FrameCpu = (CpuNow() - c1) / frames;
  return r;
}
}

int main(int argc, char** argv)
{
  // Mesa's on-disk shader cache would make every build after the first a cache hit.
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
  int size = 512;
  int frames = 5;
  int plainUpTo = 100;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if ((a != "--size" && a != "--frames" && a != "--plain") || v < (a == "--plain" ? 0 : 1))
    {
      std::fprintf(stderr, "usage: %s [--size S] [--frames F] [--plain N]\n", argv[0]);
      return 1;
    }
    (a == "--size" ? size : a == "--frames" ? frames : plainUpTo) = v;
  }
  std::printf("| spheres | emission | build ms (wall) | build ms (CPU) | frame ms (wall) | "
              "frame ms (CPU) | Evaluate() ns/point |\n|---|---|---|---|---|---|---|\n");
  Row at100;
  Row at10k;
  for (int n : { 10, 100, 1000, 10000 })
  {
    for (bool plain : { false, true })
    {
      if (plain && (n > plainUpTo || n < 16))
      {
        continue;
      }
      auto sdf = Spheres(n, plain ? 0 : 16);
      const Row r = Measure(sdf, size, frames);
      const char* emission = sdf->GetNumberOfDataDrivenChildren() > 0 ? "data-driven run"
        : plain                                                       ? "plain (threshold 0)"
                                                                      : "plain (below 16)";
      std::printf("| %d | %s | %.0f | %.0f | %.1f | %.1f | %.0f |\n", n, emission, r.BuildWall,
        r.BuildCpu, r.FrameWall, r.FrameCpu, r.EvaluateNs);
      std::fflush(stdout);
      if (!plain && n == 100)
      {
        at100 = r;
      }
      if (!plain && n == 10000)
      {
        at10k = r;
      }
    }
  }
  std::printf("\n10,000 spheres / 100 spheres (data-driven runs, %d x %d): build %.2fx wall, "
              "%.2fx CPU; frame %.2fx wall, %.2fx CPU; Evaluate() %.2fx\n",
    size, size, at10k.BuildWall / at100.BuildWall, at10k.BuildCpu / at100.BuildCpu,
    at10k.FrameWall / at100.FrameWall, at10k.FrameCpu / at100.FrameCpu,
    at10k.EvaluateNs / at100.EvaluateNs);
  return 0;
}
