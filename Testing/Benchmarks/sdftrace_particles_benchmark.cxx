// sdftrace_particles_benchmark -- ball-steps per second of vtkSDFParticleFilter in the
// default scene, GPU ping-pong path and CPU reference side by side in one run.
//
//   sdftrace_particles_benchmark [--counts 1024,16384,262144,1048576] [--seconds S]
//                                [--substeps N] [--max-steps M] [--paths gpu,cpu]
//                                [--animate on|off] [--collisions off|on|both]
//
// Balls (radius 0.1 .. 0.2) are emitted in and around the default scene's SDF (outside
// it), so they fall onto, bounce off and roll on the sphere, the twisted column and the
// box/torus blend. After a warm-up step (shader compilation, upload) each path is timed
// over as many steps as fit in S seconds (at least 2, at most M), requested in one
// update: the steps run back to back and the state is read back once at the end, as in
// an animation that renders every few steps. A ball-step is one ball advanced by one
// time step of N sub-steps (default 1). With --animate off the scene's time-dependent
// parameters stay put, so the balls' cached clearance bounds survive from step to step
// (conservative advancement); on (the default) the scene moves and voids them each step.
// --collisions on adds the ball-ball pass (BallCollisions, its default restitution and
// passes); both measures every count without it (the anchor row) and with it, in one run.
// Every measurement runs in a child process of its own (its own scene and, for the GPU,
// its own window): in one process the CPU path measured after the GPU one ran 10-20%
// slower per CPU-second. Prints a Markdown table. Not a test: numbers
// depend on the machine; name the machine (and that the "GPU" may be llvmpipe).
#include "vtkFloatingPointExceptions.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindow.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFNode.h"
#include "vtkSDFParticleFilter.h"
#include "vtkSDFScene.h"
#include "vtkSmartPointer.h"

#include <cfenv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// User + system time of the whole process (llvmpipe's threads and the SMP threads
// included): on a shared machine this measures the work, the wall clock the waiting too.
double CPUSeconds()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
    1e-6 * u.ru_stime.tv_usec;
}

struct Result
{
  double BallSteps = 0.0;    // per second of wall-clock time
  double BallStepsCPU = 0.0; // per second of CPU time (all threads)
  double MsPerStep = 0.0;
  int Steps = 0;
  bool OK = false;
};

Result Run(vtkSDFNode* sdf, vtkIdType n, bool gpu, int substeps, double seconds, int maxSteps,
  bool animate, bool collisions, vtkRenderWindow* win)
{
  Result res;
  vtkNew<vtkSDFParticleFilter> f;
  f->SetSDF(sdf);
  f->SetUseGPU(gpu);
  if (gpu)
  {
    f->SetRenderWindow(win);
  }
  f->SetNumberOfParticles(n);
  f->SetEmitterBounds(-9.0, 9.0, -4.0, 12.0, -9.0, 9.0);
  f->SetRadiusRange(0.1, 0.2);
  f->SetRandomSeed(1);
  f->SetTimeStep(1.0 / 60.0);
  f->SetSubSteps(substeps);
  f->SetRestitution(0.5);
  f->SetFriction(0.3);
  f->SetCheckpointInterval(0);
  f->SetNumberOfTimeSteps(100000);
  f->SetAnimateSDF(animate);
  f->SetBallCollisions(collisions);
  // Warm-up: emission, shader build, upload and one step.
  if (!f->UpdateTimeStep(f->GetTimeStep()))
  {
    return res;
  }
  // One short timed run to size the measured one.
  double t0 = Now();
  if (!f->UpdateTimeStep(3 * f->GetTimeStep()))
  {
    return res;
  }
  const double perStep = (Now() - t0) / 2.0;
  int steps = static_cast<int>(seconds / std::max(perStep, 1e-6));
  steps = std::max(2, std::min(steps, maxSteps));
  const int start = f->GetCurrentStep();
  t0 = Now();
  const double c0 = CPUSeconds();
  if (!f->UpdateTimeStep((start + steps) * f->GetTimeStep()))
  {
    return res;
  }
  const double elapsed = Now() - t0;
  const double cpu = CPUSeconds() - c0;
  res.Steps = f->GetCurrentStep() - start;
  res.MsPerStep = 1000.0 * elapsed / res.Steps;
  res.BallSteps = static_cast<double>(n) * res.Steps / elapsed;
  res.BallStepsCPU = static_cast<double>(n) * res.Steps / std::max(cpu, 1e-9);
  res.OK = true;
  return res;
}

// The renderer's name, from the capability report ("OpenGL renderer string: <name>").
std::string RendererName(vtkRenderWindow* win)
{
  auto* ogl = vtkOpenGLRenderWindow::SafeDownCast(win);
  if (!ogl)
  {
    return "not run";
  }
  ogl->Initialize();
  const std::string caps = ogl->ReportCapabilities();
  const std::string key = "OpenGL renderer string:";
  const size_t at = caps.find(key);
  if (at == std::string::npos)
  {
    return "unknown";
  }
  const size_t end = caps.find('\n', at);
  return caps.substr(
    at + key.size() + 1, end == std::string::npos ? end : end - at - key.size() - 1);
}

// What a child process sends back.
struct ChildResult
{
  Result Measured;
  char Renderer[160] = "not run";
};

// Run() in a forked child with its own default scene and, for the GPU, its own window.
ChildResult RunIsolated(
  vtkIdType n, bool gpu, int substeps, double seconds, int maxSteps, bool animate, bool collisions)
{
  ChildResult out;
  int fds[2];
  if (pipe(fds) != 0)
  {
    return out;
  }
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fds[0]);
    ChildResult cr;
    vtkSmartPointer<vtkSDFScene> scene;
    scene.TakeReference(vtkSDFDefaultScene::CreateScene());
    vtkSmartPointer<vtkRenderWindow> win;
    if (gpu)
    {
      win = vtkSmartPointer<vtkRenderWindow>::Take(vtkRenderWindow::New());
      win->SetOffScreenRendering(1);
      win->SetSize(1, 1);
      std::snprintf(cr.Renderer, sizeof(cr.Renderer), "%s", RendererName(win).c_str());
    }
    cr.Measured =
      Run(scene->GetSDF(), n, gpu, substeps, seconds, maxSteps, animate, collisions, win);
    const ssize_t written = write(fds[1], &cr, sizeof(cr));
    _exit(written == static_cast<ssize_t>(sizeof(cr)) ? 0 : 1);
  }
  close(fds[1]);
  if (pid > 0)
  {
    size_t got = 0;
    auto* bytes = reinterpret_cast<char*>(&out);
    while (got < sizeof(out))
    {
      const ssize_t r = read(fds[0], bytes + got, sizeof(out) - got);
      if (r <= 0)
      {
        break;
      }
      got += static_cast<size_t>(r);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (got != sizeof(out))
    {
      out = ChildResult();
    }
  }
  close(fds[0]);
  return out;
}

std::string Format(const Result& r)
{
  if (!r.OK)
  {
    return "- | - | -";
  }
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%.3g | %.3g | %.2f", r.BallSteps, r.BallStepsCPU, r.MsPerStep);
  return buf;
}
}

int main(int argc, char** argv)
{
  vtkFloatingPointExceptions::Disable();
  std::feclearexcept(FE_ALL_EXCEPT);
  std::vector<long long> counts = { 1024, 16384, 262144, 1048576 };
  double seconds = 2.0;
  int substeps = 1;
  int maxSteps = 200;
  bool runGPU = true;
  bool runCPU = true;
  bool animate = true;
  std::vector<bool> collisions = { false };
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    const std::string v = argv[i + 1];
    if (a == "--counts")
    {
      counts.clear();
      std::stringstream s(v);
      std::string item;
      while (std::getline(s, item, ','))
      {
        counts.push_back(std::atoll(item.c_str()));
      }
    }
    else if (a == "--seconds")
    {
      seconds = std::atof(v.c_str());
    }
    else if (a == "--substeps")
    {
      substeps = std::atoi(v.c_str());
    }
    else if (a == "--max-steps")
    {
      maxSteps = std::atoi(v.c_str());
    }
    else if (a == "--animate")
    {
      animate = v == "on";
    }
    else if (a == "--collisions" && (v == "off" || v == "on" || v == "both"))
    {
      collisions = v == "both" ? std::vector<bool>{ false, true } : std::vector<bool>{ v == "on" };
    }
    else if (a == "--paths")
    {
      runGPU = v.find("gpu") != std::string::npos;
      runCPU = v.find("cpu") != std::string::npos;
    }
    else
    {
      std::fprintf(stderr, "sdftrace_particles_benchmark: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  for (long long c : counts)
  {
    if (c <= 0)
    {
      std::fprintf(stderr, "sdftrace_particles_benchmark: counts must be positive\n");
      return 2;
    }
  }

  // No window here: each GPU measurement opens its own in its child process.
  {
    vtkSmartPointer<vtkRenderWindow> probe =
      vtkSmartPointer<vtkRenderWindow>::Take(vtkRenderWindow::New());
    if (runGPU && probe->IsA("vtkXOpenGLRenderWindow") && !std::getenv("DISPLAY"))
    {
      std::fprintf(stderr,
        "sdftrace_particles_benchmark: no DISPLAY: run under xvfb-run, or "
        "--paths cpu\n");
      return 1;
    }
  }
  double load[3] = { 0.0, 0.0, 0.0 };
  if (FILE* f = std::fopen("/proc/loadavg", "r"))
  {
    if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3)
    {
      load[0] = -1.0;
    }
    std::fclose(f);
  }
  std::string renderer = "not run";
  std::vector<ChildResult> gpuRuns;
  if (runGPU)
  {
    // The GPU rows first, so that the header can name the renderer.
    for (long long c : counts)
    {
      for (bool on : collisions)
      {
        gpuRuns.push_back(RunIsolated(c, true, substeps, seconds, maxSteps, animate, on));
        if (gpuRuns.back().Measured.OK)
        {
          renderer = gpuRuns.back().Renderer;
        }
      }
    }
  }

  std::printf("Default scene (%s), balls of radius 0.1-0.2 emitted in and around it, "
              "dt = 1/60 s, %d sub-step(s) per step.\n",
    animate ? "animated" : "at rest", substeps);
  std::printf("GPU: %s; CPU reference: vtkSMPTools STDThread, %u hardware threads.\n",
    renderer.c_str(), std::thread::hardware_concurrency());
  std::printf("Load average at start: %.2f (wall-clock rates share the cores with that load; "
              "the per-CPU-second rates do not).\n\n",
    load[0]);
  std::printf("| balls | GPU ball-steps/s | GPU ball-steps/CPU-s | GPU ms/step | "
              "CPU ball-steps/s | CPU ball-steps/CPU-s | CPU ms/step | GPU/CPU |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (size_t i = 0; i < counts.size() * collisions.size(); ++i)
  {
    const long long c = counts[i / collisions.size()];
    const bool on = collisions[i % collisions.size()];
    const Result g = runGPU ? gpuRuns[i].Measured : Result();
    const Result p =
      runCPU ? RunIsolated(c, false, substeps, seconds, maxSteps, animate, on).Measured : Result();
    char ratio[32] = "-";
    if (g.OK && p.OK)
    {
      std::snprintf(ratio, sizeof(ratio), "%.2f", g.BallSteps / p.BallSteps);
    }
    std::printf("| %lld%s | %s | %s | %s |\n", c, on ? " + ball collisions" : "", Format(g).c_str(),
      Format(p).c_str(), ratio);
    std::fflush(stdout);
  }
  return 0;
}
