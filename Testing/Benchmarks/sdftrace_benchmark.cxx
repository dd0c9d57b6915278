// sdftrace_benchmark -- frame time of the sphere-traced default scene against a fine
// marching-cubes mesh of the same scene rendered by VTK, side by side in one run.
//
//   sdftrace_benchmark [--size N] [--frames F] [--grid G]
//
// Rows: the scene's defaults (soft shadows, VTK shadow maps, ambient occlusion), the same
// with the maps re-baked every frame, without maps, maps only, plain, plain with
// InlineConstants. Prints a Markdown table: ms per frame (mean over F frames after a
// warm-up), mean and
// 99th-percentile sphere-tracing steps per pixel (read back from a STEPS render through
// a grey ramp), and for the mesh its triangle count and build time. Not a test: numbers
// depend on the machine; quote them as ratios with the machine named.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFMapper.h"
#include "vtkSDFNode.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneBuilder.h"
#include "vtkSampleFunction.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <sys/resource.h>

namespace
{
double Now()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

// CPU time of the process, all threads (llvmpipe's rasterizer threads included), in ms.
double CpuNow()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec * 1e-3; };
  return ms(u.ru_utime) + ms(u.ru_stime);
}

// What one row measures: wall and CPU ms per frame.
struct Timing
{
  double Wall = 0.0;
  double Cpu = 0.0;
};

Timing TimeFrames(vtkRenderWindow* win, int frames)
{
  win->Render(); // warm-up: shader compilation, buffer upload
  const double t0 = Now();
  const double c0 = CpuNow();
  for (int i = 0; i < frames; ++i)
  {
    win->Render();
  }
  return { (Now() - t0) / frames, (CpuNow() - c0) / frames };
}
}

int main(int argc, char** argv)
{
  int size = 512;
  int frames = 10;
  int grid = 256;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if (v <= 0)
    {
      std::fprintf(stderr, "sdftrace_benchmark: %s needs a positive integer\n", a.c_str());
      return 2;
    }
    (a == "--size" ? size : a == "--frames" ? frames : grid) = v;
  }

  vtkSmartPointer<vtkSDFScene> scene;
  scene.TakeReference(vtkSDFDefaultScene::CreateScene());

  // Sphere-traced scene, exactly as `sdftrace render` draws it.
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->AddRenderer(ren);
  win->SetSize(size, size);
  vtkNew<vtkSDFSceneBuilder> builder;
  builder->SetScene(scene);
  if (!builder->Build(ren))
  {
    return 1;
  }
  vtkCamera* cam = ren->GetActiveCamera();
  // The scene's own settings: soft shadows, VTK's shadow maps, ambient occlusion. Nothing
  // moves between frames, so the maps are baked once (in the warm-up) and then read.
  const Timing traceMs = TimeFrames(win, frames);
  vtkSDFMapper* mapper = builder->GetSDFMapper();
  // A shadow map re-baked every frame, as in an animation: the SDF's time changes.
  Timing bakedMs;
  {
    const double t = mapper->GetTime();
    mapper->SetTime(t + 1e-3);
    win->Render();
    const double t0 = Now();
    const double c0 = CpuNow();
    for (int i = 0; i < frames; ++i)
    {
      mapper->SetTime(t + 1e-3 * (i + 2));
      win->Render();
    }
    bakedMs = { (Now() - t0) / frames, (CpuNow() - c0) / frames };
    mapper->SetTime(t);
  }
  // A pass dropped while the window lives must give its OpenGL resources back first.
  ren->GetPass()->ReleaseGraphicsResources(win);
  ren->SetPass(nullptr);
  const Timing softMs = TimeFrames(win, frames);
  scene->SetShadows(false);
  scene->SetShadowMaps(false);
  scene->SetAmbientOcclusion(false);
  mapper->SetShadows(false);
  mapper->SetAmbientOcclusion(false);
  const Timing plainMs = TimeFrames(win, frames);
  vtkSDFSceneBuilder::UseShadowMaps(ren);
  const Timing mapMs = TimeFrames(win, frames);
  ren->GetPass()->ReleaseGraphicsResources(win);
  ren->SetPass(nullptr);
  // The same with the scene's constants compiled into the shader (the first frame, which
  // rebuilds it, is TimeFrames' warm-up), then back to uniforms.
  mapper->InlineConstantsOn();
  const Timing inlinedMs = TimeFrames(win, frames);
  mapper->InlineConstantsOff();

  // Steps per pixel: a STEPS render through a grey ramp, unlit so colour = table value.
  const int maxSteps = mapper->GetMaximumSteps();
  vtkNew<vtkLookupTable> grey;
  grey->SetNumberOfTableValues(256);
  grey->SetRange(0, maxSteps);
  for (int i = 0; i < 256; ++i)
  {
    grey->SetTableValue(i, i / 255.0, i / 255.0, i / 255.0, 1.0);
  }
  mapper->SetLookupTable(grey);
  mapper->SetColoringModeToSteps();
  mapper->SetColorRange(0, maxSteps);
  vtkProperty* prop = builder->GetSDFActor()->GetProperty();
  prop->SetAmbient(1.0);
  prop->SetDiffuse(0.0);
  prop->SetSpecular(0.0);
  ren->RemoveAllViewProps();
  ren->AddActor(builder->GetSDFActor());
  ren->SetBackground(0, 0, 0);
  win->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  win->GetPixelData(0, 0, size - 1, size - 1, 1, pixels);
  std::vector<double> steps;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
  {
    const double v = pixels->GetComponent(i, 0);
    if (v > 0)
    {
      steps.push_back(v / 255.0 * maxSteps);
    }
  }
  std::sort(steps.begin(), steps.end());
  double mean = 0;
  for (double s : steps)
  {
    mean += s;
  }
  mean = steps.empty() ? 0 : mean / steps.size();
  const double p99 = steps.empty() ? 0 : steps[static_cast<size_t>(0.99 * (steps.size() - 1))];

  // Marching-cubes mesh of the same SDF at the scene's time, rendered by VTK.
  vtkSDFNode* sdf = scene->GetSDF();
  sdf->SetTime(scene->GetTime());
  double b[6];
  sdf->ComputeBounds(b);
  const double t0 = Now();
  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(sdf);
  sample->SetModelBounds(b);
  sample->SetSampleDimensions(grid, grid, grid);
  sample->SetOutputScalarTypeToFloat();
  sample->ComputeNormalsOff();
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputConnection(sample->GetOutputPort());
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOn();
  contour->Update();
  const double meshBuildMs = Now() - t0;
  const vtkIdType triangles = contour->GetOutput()->GetNumberOfCells();

  vtkNew<vtkRenderer> ren2;
  vtkNew<vtkRenderWindow> win2;
  win2->SetOffScreenRendering(1);
  win2->AddRenderer(ren2);
  win2->SetSize(size, size);
  vtkNew<vtkSDFSceneBuilder> builder2;
  builder2->SetScene(scene);
  builder2->Build(ren2);
  ren2->RemoveActor(builder2->GetSDFActor());
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->SetInputConnection(contour->GetOutputPort());
  meshMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> meshActor;
  meshActor->SetMapper(meshMapper);
  ren2->AddActor(meshActor);
  ren2->GetActiveCamera()->DeepCopy(cam);
  const Timing meshMs = TimeFrames(win2, frames);

  std::printf("| %dx%d frame | wall ms/frame | CPU ms/frame | steps/pixel mean | "
              "steps/pixel p99 | triangles | build ms |\n",
    size, size);
  std::printf("|---|---|---|---|---|---|---|\n");
  auto row = [&](const char* name, const Timing& t)
  { std::printf("| %s | %.1f | %.1f | %.1f | %.0f | - | - |\n", name, t.Wall, t.Cpu, mean, p99); };
  row("sphere tracing, scene defaults: soft shadows + shadow maps + AO", traceMs);
  row("the same, shadow maps re-baked every frame (SDF time changes)", bakedMs);
  row("sphere tracing, soft shadows + AO, no shadow maps", softMs);
  row("sphere tracing, shadow maps only", mapMs);
  row("sphere tracing, plain", plainMs);
  row("sphere tracing, plain, InlineConstants", inlinedMs);
  std::printf(
    "| marching cubes %d^3 (vtkSampleFunction + vtkFlyingEdges3D) | %.1f | %.1f | - | - | "
    "%lld | %.0f |\n",
    grid, meshMs.Wall, meshMs.Cpu, static_cast<long long>(triangles), meshBuildMs);
  std::printf("\nratio plain sphere tracing / mesh frame time: %.2f (CPU %.2f)\n",
    plainMs.Wall / meshMs.Wall, plainMs.Cpu / meshMs.Cpu);
  std::printf("ratio with shadow maps / without (plain): %.2f (CPU %.2f); re-baked every frame / "
              "soft shadows only: %.2f (CPU %.2f)\n",
    mapMs.Wall / plainMs.Wall, mapMs.Cpu / plainMs.Cpu, bakedMs.Wall / softMs.Wall,
    bakedMs.Cpu / softMs.Cpu);
  return 0;
}
