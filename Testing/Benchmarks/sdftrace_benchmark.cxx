// sdftrace_benchmark -- frame time of the sphere-traced default scene against a fine
// marching-cubes mesh of the same scene rendered by VTK, side by side in one run.
//
//   sdftrace_benchmark [--size N] [--width W] [--height H] [--frames F] [--grid G]
//                      [--scenes DIR]
//
// The frame rows render a W x H window (default N x N), the local-bounds rows N x N. The
// first line names the OpenGL renderer. Rows: the scene's defaults (soft shadows, VTK shadow maps,
// ambient occlusion), the same with the maps re-baked every frame, without maps, maps only, plain,
// plain with InlineConstants. Prints a Markdown table: ms per frame (mean over F frames after a
// warm-up), mean and
// 99th-percentile sphere-tracing steps per pixel (read back from a STEPS render through
// a grey ramp), and for the mesh its triangle count and build time. Not a test: numbers
// depend on the machine; quote them as ratios with the machine named.
//
// Then, for local bounds: Evaluate() and EvaluateMany() ns per point (one thread, wall and
// CPU) of the default tree and of a twist beside 20 spheres, and steps per pixel of those
// and of the example scenes (--scenes DIR, default the source tree's Examples/scenes) from
// a fixed camera, by a STEPS render and by the CPU tracer (Testing/Rendering).
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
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
#include "vtkSDFSceneImporter.h"
#include "vtkSampleFunction.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <ctime>
#include <random>

#include "../Rendering/SDFCPUTracer.h"
#include "SDFBenchmarkClock.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFRoundedBox.h"
#include "vtkSDFSphere.h"
#include "vtkSDFTwist.h"

#include <glm/vec3.hpp>

namespace
{
using sdfbench::CpuNow;
using sdfbench::Now;
using sdfbench::ThreadCpuNow;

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

// Sphere-tracing steps per pixel that a STEPS render of a w x h window shows (red is
// steps / maxSteps; black pixels miss): how many pixels hit, their mean and 99th percentile.
struct StepCounts
{
  size_t Hits = 0;
  double Mean = 0;
  double P99 = 0;
};

// Colours mapper's pixels by sphere-tracing steps through a grey ramp (0 black, the maximum
// white), as ReadSteps reads them back; returns the maximum.
int ShowSteps(vtkSDFMapper* mapper)
{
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
  return maxSteps;
}

StepCounts ReadSteps(vtkRenderWindow* win, int w, int h, int maxSteps)
{
  vtkNew<vtkUnsignedCharArray> pixels;
  win->GetPixelData(0, 0, w - 1, h - 1, 1, pixels);
  std::vector<double> steps;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
  {
    const double v = pixels->GetComponent(i, 0);
    if (v > 0)
    {
      steps.push_back(v / 255.0 * maxSteps);
    }
  }
  StepCounts c;
  c.Hits = steps.size();
  if (!steps.empty())
  {
    std::sort(steps.begin(), steps.end());
    for (double v : steps)
    {
      c.Mean += v;
    }
    c.Mean /= steps.size();
    c.P99 = steps[static_cast<size_t>(0.99 * (steps.size() - 1))];
  }
  return c;
}
}

//------------------------------------------------------------------------------
// Local bounds rows: Evaluate() cost and sphere-tracing steps on trees where a bound sits
// beside exact objects.
namespace
{
// A twisted rounded box beside 20 spheres on a helix around it.
vtkSmartPointer<vtkSDFNode> TwistBesideSpheres()
{
  auto root = vtkSmartPointer<vtkSDFBoolean>::New();
  vtkNew<vtkSDFRoundedBox> box;
  box->SetSize(1.0, 4.0, 1.0);
  box->SetRadius(0.2);
  vtkNew<vtkSDFTwist> twist;
  twist->SetInput(box);
  twist->SetRate(0.3);
  root->AddChild(twist);
  for (int i = 0; i < 20; ++i)
  {
    const double a = 2.0 * 3.14159265358979 * i / 20.0;
    vtkNew<vtkSDFSphere> s;
    s->SetCenter(6.0 * std::cos(a), -4.0 + 0.4 * i, 6.0 * std::sin(a));
    s->SetRadius(0.8);
    root->AddChild(s);
  }
  return root;
}

// Wall and thread CPU ns per point of Evaluate() and EvaluateMany() on random points of
// the SDF's (finite) box grown by a tenth on each side; the best of three runs each.
void EvaluationRow(const char* name, vtkSDFNode* sdf)
{
  sdf->Update();
  double b[6] = { -1, 1, -1, 1, -1, 1 };
  sdf->ComputeFiniteBounds(b);
  std::mt19937 random(5);
  std::vector<glm::vec3> points(1 << 20);
  for (glm::vec3& p : points)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double pad = 0.1 * (b[2 * k + 1] - b[2 * k]);
      p[k] = static_cast<float>(
        std::uniform_real_distribution<double>(b[2 * k] - pad, b[2 * k + 1] + pad)(random));
    }
  }
  std::vector<float> d(points.size());
  auto best = [&](auto&& run)
  {
    Timing t{ 1e300, 1e300 };
    for (int r = 0; r < 3; ++r)
    {
      const double w0 = Now();
      const double c0 = ThreadCpuNow();
      run();
      t.Wall = std::min(t.Wall, (Now() - w0) * 1e6 / points.size());
      t.Cpu = std::min(t.Cpu, (ThreadCpuNow() - c0) * 1e6 / points.size());
    }
    return t;
  };
  const Timing scalar = best(
    [&]()
    {
      for (size_t i = 0; i < points.size(); ++i)
      {
        d[i] = sdf->Evaluate(points[i]);
      }
    });
  const Timing batch = best([&]() { sdf->EvaluateMany(points.data(), d.data(), points.size()); });
  std::printf("| %s | %.1f | %.1f | %.1f | %.1f | %.3f |\n", name, scalar.Wall, scalar.Cpu,
    batch.Wall, batch.Cpu, sdf->GetLipschitz());
}

// Steps per hit pixel of a STEPS render (grey ramp, read back) and of the CPU tracer
// (exact counts; its mean over all rays that enter the box too), the camera along
// (1, 0.6, 1.4) framing the finite bounds; and the fraction of pixels hit.
void StepsRow(const char* name, vtkSDFNode* sdf, double time, int size)
{
  vtkNew<vtkSDFMapper> mapper;
  mapper->SetSDF(sdf);
  mapper->SetTime(time);
  const int maxSteps = ShowSteps(mapper);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetSpecular(0.0);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetBackground(0, 0, 0);
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->AddRenderer(ren);
  win->SetSize(size, size);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(1.0, 0.6, 1.4);
  cam->SetViewUp(0, 1, 0);
  sdf->SetTime(time);
  double b[6];
  if (sdf->ComputeFiniteBounds(b))
  {
    ren->ResetCamera(b);
  }
  const Timing frame = TimeFrames(win, 5);
  const StepCounts steps = ReadSteps(win, size, size, maxSteps);
  const double mean = steps.Mean;
  const double p99 = steps.P99;

  const double c0 = ThreadCpuNow();
  const sdftest::CPUTraceImage cpu = sdftest::SDFCPUTracer::Trace(sdf, ren, actor->GetMatrix());
  const double cpuMs = ThreadCpuNow() - c0;
  double hitSteps = 0, raySteps = 0;
  size_t hits = 0, rays = 0;
  for (size_t i = 0; i < cpu.Steps.size(); ++i)
  {
    if (cpu.Steps[i] > 0)
    {
      raySteps += cpu.Steps[i];
      ++rays;
    }
    if (cpu.Depth[i] < 1.0f)
    {
      hitSteps += cpu.Steps[i];
      ++hits;
    }
  }
  std::printf("| %s | %.2f | %.0f | %.2f | %.2f | %.4f | %.1f | %.1f | %.0f |\n", name, mean, p99,
    hits ? hitSteps / hits : 0.0, rays ? raySteps / rays : 0.0,
    static_cast<double>(steps.Hits) / (static_cast<double>(size) * size), frame.Wall, frame.Cpu,
    cpuMs);
}

void LocalBoundRows(
  vtkSDFNode* defaultTree, double defaultTime, int size, const std::string& scenes)
{
  std::printf("\n| Evaluate, one thread | wall ns/point | CPU ns/point | EvaluateMany wall "
              "ns/point | CPU ns/point | GetLipschitz() |\n|---|---|---|---|---|---|\n");
  defaultTree->SetTime(defaultTime);
  EvaluationRow("default scene", defaultTree);
  vtkSmartPointer<vtkSDFNode> spheres = TwistBesideSpheres();
  EvaluationRow("twist beside 20 spheres", spheres);

  std::printf("\n| %dx%d, camera along (1, 0.6, 1.4) | steps/hit pixel mean | p99 | CPU tracer "
              "steps/hit | steps/ray | pixels hit | STEPS frame wall ms | CPU ms | CPU tracer ms "
              "|\n|---|---|---|---|---|---|---|---|---|\n",
    size, size);
  StepsRow("default scene", defaultTree, defaultTime, size);
  StepsRow("twist beside 20 spheres", spheres, 0.0, size);
  for (const char* file : { "default", "csg", "twist", "blobs" })
  {
    vtkNew<vtkSDFScene> s;
    const std::string path = scenes + "/" + file + ".json";
    if (s->ReadFromFile(path.c_str()) && s->GetSDF())
    {
      StepsRow((std::string(file) + ".json").c_str(), s->GetSDF(), s->GetTime(), size);
    }
  }
}
}

// The capability report's "OpenGL renderer string: ..." line (the GPU the rows ran on).
std::string RendererLine(vtkRenderWindow* win)
{
  auto* ogl = vtkOpenGLRenderWindow::SafeDownCast(win);
  if (!ogl)
  {
    return "OpenGL renderer string: unknown (not an OpenGL window)";
  }
  ogl->Initialize();
  std::istringstream caps(ogl->ReportCapabilities());
  std::string line;
  while (std::getline(caps, line))
  {
    if (line.find("OpenGL renderer string:") != std::string::npos)
    {
      return line;
    }
  }
  return "OpenGL renderer string: unknown (no capability report)";
}

int main(int argc, char** argv)
{
  int size = 512;
  int width = 0; // 0: size
  int height = 0;
  int frames = 10;
  int grid = 256;
  // The example scenes, next to this file in the source tree.
  std::string scenes = __FILE__;
  scenes = scenes.substr(0, scenes.rfind('/')) + "/../../Examples/scenes";
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    if (a == "--scenes")
    {
      scenes = argv[i + 1];
      continue;
    }
    const int v = std::atoi(argv[i + 1]);
    if (v <= 0)
    {
      std::fprintf(stderr, "sdftrace_benchmark: %s needs a positive integer\n", a.c_str());
      return 2;
    }
    if (a != "--size" && a != "--width" && a != "--height" && a != "--frames" && a != "--grid")
    {
      std::fprintf(stderr, "sdftrace_benchmark: unknown option %s\n", a.c_str());
      return 2;
    }
    (a == "--size"        ? size
        : a == "--width"  ? width
        : a == "--height" ? height
        : a == "--frames" ? frames
                          : grid) = v;
  }

  width = width > 0 ? width : size;
  height = height > 0 ? height : size;
  vtkSmartPointer<vtkSDFScene> scene;
  scene.TakeReference(vtkSDFDefaultScene::CreateScene());

  // Sphere-traced scene, exactly as `sdftrace render` draws it.
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->AddRenderer(ren);
  vtkNew<vtkSDFSceneImporter> importer;
  importer->SetScene(scene);
  importer->SetRenderWindow(win);
  importer->Read();
  if (*importer->GetLastError())
  {
    return 1;
  }
  win->SetSize(width, height);
  std::printf("%s\n", RendererLine(win).c_str());
  vtkCamera* cam = ren->GetActiveCamera();
  // The scene's own settings: soft shadows, VTK's shadow maps, ambient occlusion. Nothing
  // moves between frames, so the maps are baked once (in the warm-up) and then read.
  const Timing traceMs = TimeFrames(win, frames);
  vtkSDFMapper* mapper = importer->GetSDFMapper();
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
  mapper->SetShadows(false);
  mapper->SetAmbientOcclusion(false);
  const Timing plainMs = TimeFrames(win, frames);
  // The window is multisampled (VTK's default): one ray per pixel instead of per sample at
  // silhouettes.
  mapper->SetMultisampleCoverage(false);
  const Timing oneRayMs = TimeFrames(win, frames);
  mapper->SetMultisampleCoverage(true);
  vtkSDFSceneImporter::UseShadowMaps(ren);
  const Timing mapMs = TimeFrames(win, frames);
  ren->GetPass()->ReleaseGraphicsResources(win);
  ren->SetPass(nullptr);
  // The same with the scene's constants compiled into the shader (the first frame, which
  // rebuilds it, is TimeFrames' warm-up), then back to uniforms.
  mapper->InlineConstantsOn();
  const Timing inlinedMs = TimeFrames(win, frames);
  mapper->InlineConstantsOff();

  // Steps per pixel: a STEPS render through a grey ramp, unlit so colour = table value.
  const int maxSteps = ShowSteps(mapper);
  vtkProperty* prop = importer->GetSDFActor()->GetProperty();
  prop->SetAmbient(1.0);
  prop->SetDiffuse(0.0);
  prop->SetSpecular(0.0);
  ren->RemoveAllViewProps();
  ren->AddActor(importer->GetSDFActor());
  ren->SetBackground(0, 0, 0);
  win->Render();
  const StepCounts steps = ReadSteps(win, width, height, maxSteps);
  const double mean = steps.Mean;
  const double p99 = steps.P99;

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
  vtkNew<vtkSDFSceneImporter> importer2;
  importer2->SetScene(scene);
  importer2->SetRenderWindow(win2);
  importer2->Read();
  // The scene's props and lights, without its SDF and shadow maps (a mesh has neither
  // soft shadows nor occlusion to compare with).
  ren2->RemoveActor(importer2->GetSDFActor());
  ren2->SetPass(nullptr);
  win2->SetSize(width, height);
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
    width, height);
  std::printf("|---|---|---|---|---|---|---|\n");
  auto row = [&](const char* name, const Timing& t)
  { std::printf("| %s | %.1f | %.1f | %.1f | %.0f | - | - |\n", name, t.Wall, t.Cpu, mean, p99); };
  row("sphere tracing, scene defaults: soft shadows + shadow maps + AO", traceMs);
  row("the same, shadow maps re-baked every frame (SDF time changes)", bakedMs);
  row("sphere tracing, soft shadows + AO, no shadow maps", softMs);
  row("sphere tracing, shadow maps only", mapMs);
  row("sphere tracing, plain", plainMs);
  row("sphere tracing, plain, InlineConstants", inlinedMs);
  row("sphere tracing, plain, MultisampleCoverage off", oneRayMs);
  std::printf(
    "| marching cubes %d^3 (vtkSampleFunction + vtkFlyingEdges3D) | %.1f | %.1f | - | - | "
    "%lld | %.0f |\n",
    grid, meshMs.Wall, meshMs.Cpu, static_cast<long long>(triangles), meshBuildMs);
  std::printf("\nratio plain sphere tracing / mesh frame time: %.2f (CPU %.2f)\n",
    plainMs.Wall / meshMs.Wall, plainMs.Cpu / meshMs.Cpu);
  std::printf("ratio multisample coverage on / off (plain): %.2f (CPU %.2f)\n",
    plainMs.Wall / oneRayMs.Wall, plainMs.Cpu / oneRayMs.Cpu);
  std::printf("ratio with shadow maps / without (plain): %.2f (CPU %.2f); re-baked every frame / "
              "soft shadows only: %.2f (CPU %.2f)\n",
    mapMs.Wall / plainMs.Wall, mapMs.Cpu / plainMs.Cpu, bakedMs.Wall / softMs.Wall,
    bakedMs.Cpu / softMs.Cpu);
  LocalBoundRows(scene->GetSDF(), scene->GetTime(), size, scenes);
  return 0;
}
