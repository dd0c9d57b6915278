// sdftraceSimulateCommand.cxx -- the `simulate` sub-command of the sdftrace tool: balls
// dropped onto a scene, as a .pvd time series and, when asked for, PNG frames.
//
// Without SCENE.json it uses the embedded default scene. The balls (vtkSDFParticleFilter)
// start in a box above the SDF's bounds (or --emitter) and fall onto the SDF; with
// --ground on (the default) the scene's plane props are collision half-spaces too, so the
// balls land on the drawn ground. The SDF's time-dependent parameters follow the
// simulation from the scene's own time T0. DIR receives particles_<step>.vtp for steps
// 0..S (points, Velocity, Radius, Id), and particles.pvd listing them at the SDF's times
// T0 + k DT, so the series lines up with the scene's SDF source in ParaView (which shows
// the SDF at the scene's time); with --frames N also frame_<step>.png every N steps: the
// scene as `sdftrace render` draws it (vtkSDFSceneImporter) plus the balls as sphere
// impostors (vtkOpenGLSphereMapper), both depth-tested in one renderer. Runs of more
// than 100 steps report their progress on stderr. Files are written to a temporary name,
// checked to the last byte and renamed (sdftraceIO.h); a step whose balls are no longer
// finite (a --dt beyond the float range) ends the run; every error exits non-zero with a
// message. `sdftrace simulate --help`
// lists the options.
#include "sdftraceCommands.h"
#include "sdftraceIO.h"
#include "sdftraceOptionParser.h"
#include "sdftraceScene.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkOpenGLSphereMapper.h"
#include "vtkPNGWriter.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFMapper.h"
#include "vtkSDFNode.h"
#include "vtkSDFParticleFilter.h"
#include "vtkSDFPlane.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneImporter.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace
{
using namespace sdftrace_cli;

struct SimulateOptions
{
  std::string Scene;
  std::string OutDir = "sdftrace-simulation";
  long long Count = 1000;
  long long Steps = 100;
  long long SubSteps = 4;
  long long Seed = 1;
  long long FrameEvery = 0; // 0: no frames
  double Dt = 1.0 / 60.0;
  std::vector<double> Radius; // empty: from the scene's size
  double Restitution = 0.5;
  double Friction = 0.3;
  double Damping = 0.0;
  bool Collisions = false;
  double BallRestitution = 0.5;
  long long CollisionPasses = 4;
  std::vector<double> Emitter; // empty: above the scene
  bool GPU = true;
  bool Ground = true;
  int Size[2] = { 0, 0 };
};

bool ParseSimulateOptions(int argc, char** argv, SimulateOptions& o, int& status)
{
  OptionParser p("simulate",
    "Drops balls onto the scene's SDF (vtkSDFParticleFilter) and writes DIR/particles_<step>.vtp "
    "for steps 0..S and DIR/particles.pvd listing them at the SDF's times (the scene's time "
    "plus k DT), and with --frames N every N-th step as DIR/frame_<step>.png: the scene as "
    "`sdftrace render` draws it, with the balls.");
  p.Positional("SCENE.json", &o.Scene, "the scene (default: the embedded default scene)");
  p.Integer("--count", "N", &o.Count, "number of balls (default 1000)").Range(1, 2147483648.0);
  p.Integer("--steps", "S", &o.Steps, "time steps simulated (default 100)").Range(0, 1000000);
  p.String("--out-dir", "DIR", &o.OutDir, "where the files go (default sdftrace-simulation)")
    .NonEmpty();
  p.Number("--dt", "DT", &o.Dt, "time step in seconds (default 1/60)").Positive();
  p.Integer("--substeps", "K", &o.SubSteps, "collision sub-steps per step (default 4)")
    .Range(1, 1000);
  p.Numbers("--radius", "R [RMAX]", { 1, 2 }, &o.Radius,
     "ball radius, or radii drawn in [R, RMAX] (default: 0.3% to 0.5% of the scene's diagonal)")
    .Positive();
  p.Number("--restitution", "E", &o.Restitution, "bounce: normal velocity kept (default 0.5)")
    .Range(0.0, 1.0);
  p.Number("--friction", "MU", &o.Friction, "Coulomb friction coefficient (default 0.3)")
    .AtLeast(0.0);
  p.Number("--damping", "C", &o.Damping, "velocity damping per second (default 0)").AtLeast(0.0);
  p.Switch("--collisions", &o.Collisions, "balls collide with each other too (default off)");
  p.Number("--ball-restitution", "E", &o.BallRestitution,
     "with --collisions: normal velocity two balls keep (default 0.5)")
    .Range(0.0, 1.0);
  p.Integer("--collision-passes", "N", &o.CollisionPasses,
     "with --collisions: Jacobi passes per step (default 4)")
    .Range(1, 1000);
  p.Integer("--seed", "N", &o.Seed, "random seed of the start positions and radii (default 1)")
    .Range(0, 2147483647);
  p.Numbers("--emitter", "X0 X1 Y0 Y1 Z0 Z1", { 6 }, &o.Emitter,
    "the box the balls start in (default: above the SDF's bounds)");
  p.Switch("--gpu", &o.GPU, "simulate on the GPU (default on)");
  p.Switch("--ground", &o.Ground, "the scene's plane props collide too (default on)");
  p.Integer("--frames", "N", &o.FrameEvery, "a PNG frame every N steps (default 0: none)")
    .Range(0, 1000000);
  p.Integers(
     "--size", "W H", 2, o.Size, "frame size in pixels, with --frames (default: the scene's)")
    .Range(1, 16384);
  if (!p.Parse(argc, argv, status))
  {
    return false;
  }
  if (o.Radius.size() == 2 && !(o.Radius[1] >= o.Radius[0]))
  {
    status = p.Fail("--radius RMIN RMAX needs 0 < RMIN <= RMAX");
    return false;
  }
  const std::vector<double>& e = o.Emitter;
  if (!e.empty() && (e[0] > e[1] || e[2] > e[3] || e[4] > e[5]))
  {
    status = p.Fail("--emitter needs X0 <= X1, Y0 <= Y1, Z0 <= Z1");
    return false;
  }
  return true;
}

std::string Numbered(const std::string& dir, const char* stem, int k, const char* ext)
{
  std::ostringstream s;
  s << stem << "_" << std::setw(6) << std::setfill('0') << k << ext;
  return (std::filesystem::path(dir) / s.str()).string();
}

// What the balls collide with: the SDF, and with ground the plane props as half-spaces
// (planes receives how many).
vtkSmartPointer<vtkSDFNode> BuildCollider(vtkSDFScene* scene, bool ground, int& planes)
{
  vtkSDFNode* sdf = scene->GetSDF();
  planes = 0;
  if (!ground)
  {
    return sdf;
  }
  auto both = vtkSmartPointer<vtkSDFBoolean>::New();
  both->AddChild(sdf);
  // The plane props as the importer makes them (the scene is checked already).
  vtkNew<vtkSDFSceneImporter> props;
  props->SetScene(scene);
  props->ReadScene();
  for (int i = 0; i < props->GetNumberOfPropActors(); ++i)
  {
    vtkPlaneSource* source = vtkPlaneSource::SafeDownCast(props->GetPropSource(i));
    if (!source)
    {
      continue;
    }
    double c[3], n[3];
    source->GetCenter(c);
    source->GetNormal(n);
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0.0))
    {
      continue;
    }
    auto plane = vtkSmartPointer<vtkSDFPlane>::New();
    plane->SetNormal(n[0] / len, n[1] / len, n[2] / len);
    plane->SetOffset((c[0] * n[0] + c[1] * n[1] + c[2] * n[2]) / len);
    both->AddChild(plane);
    ++planes;
  }
  if (planes == 0)
  {
    return sdf;
  }
  return both;
}

// Defaults from the scene's size: radii 0.3% to 0.5% of its diagonal, an emitter above it.
void DefaultsFromBounds(vtkSDFNode* sdf, SimulateOptions& o)
{
  double b[6];
  const bool bounded = sdf->ComputeBounds(b);
  double diag = 2.0;
  if (bounded)
  {
    diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  }
  if (o.Radius.empty())
  {
    o.Radius = { 0.003 * diag, 0.005 * diag };
  }
  else if (o.Radius.size() == 1)
  {
    o.Radius.push_back(o.Radius[0]);
  }
  if (o.Emitter.empty())
  {
    if (bounded)
    {
      const double h = b[3] - b[2];
      o.Emitter = { b[0], b[1], b[3] + 0.05 * h, b[3] + 0.35 * h, b[4], b[5] };
    }
    else
    {
      o.Emitter = { -1.0, 1.0, 1.0, 2.0, -1.0, 1.0 };
    }
  }
}

void ConfigureFilter(
  vtkSDFParticleFilter* filter, vtkSDFNode* collider, const SimulateOptions& o, double sceneTime)
{
  filter->SetSDF(collider);
  filter->SetUseGPU(o.GPU);
  filter->SetNumberOfParticles(static_cast<vtkIdType>(o.Count));
  filter->SetEmitterBounds(o.Emitter.data());
  filter->SetRadiusRange(o.Radius.data());
  filter->SetRandomSeed(static_cast<int>(o.Seed));
  filter->SetTimeStep(o.Dt);
  filter->SetSubSteps(static_cast<int>(o.SubSteps));
  filter->SetNumberOfTimeSteps(static_cast<int>(o.Steps));
  filter->SetRestitution(o.Restitution);
  filter->SetFriction(o.Friction);
  filter->SetDamping(o.Damping);
  filter->SetBallCollisions(o.Collisions);
  filter->SetBallRestitution(o.BallRestitution);
  filter->SetBallCollisionIterations(static_cast<int>(o.CollisionPasses));
  filter->SetSDFTimeOffset(sceneTime);
  filter->SetCheckpointInterval(0); // only forward: no checkpoints needed
}

// The window of the frames: the scene as `sdftrace render` builds it, and the balls. One
// window also for the GPU simulation: one OpenGL context.
class FrameWriter
{
public:
  bool Setup(vtkSDFScene* scene, vtkSDFParticleFilter* filter, const SimulateOptions& o,
    ErrorCounter& errors)
  {
    this->Win->SetOffScreenRendering(1);
    this->Win->AddRenderer(this->Ren);
    this->Importer = ImportScene(scene, this->Win);
    if (!this->Importer)
    {
      return false;
    }
    errors.Watch(this->Importer->GetSDFMapper());
    if (o.Size[0] != 0)
    {
      this->Win->SetSize(o.Size[0], o.Size[1]);
    }
    this->BallMapper->SetInputConnection(filter->GetOutputPort());
    this->BallMapper->SetScaleArray("Radius");
    this->BallMapper->ScalarVisibilityOff();
    errors.Watch(this->BallMapper);
    this->Balls->SetMapper(this->BallMapper);
    this->Balls->GetProperty()->SetColor(0.85, 0.88, 0.95);
    this->Balls->GetProperty()->SetSpecular(0.4);
    this->Balls->GetProperty()->SetSpecularPower(40.0);
    this->Ren->AddActor(this->Balls);
    if (o.GPU)
    {
      filter->SetRenderWindow(this->Win);
    }
    return true;
  }

  /** The frame at scene time t to path. */
  bool Write(double t, const std::string& path, ErrorCounter& errors)
  {
    this->Importer->UpdateTimeStep(t);
    this->Ren->ResetCameraClippingRange();
    this->Win->Render();
    if (errors.Count)
    {
      return false;
    }
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Win);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> png;
    png->SetInputConnection(grab->GetOutputPort());
    return WriteAtomically(png.Get(), path, errors);
  }

private:
  vtkNew<vtkRenderer> Ren;
  vtkNew<vtkRenderWindow> Win;
  vtkSmartPointer<vtkSDFSceneImporter> Importer;
  vtkNew<vtkActor> Balls;
  vtkNew<vtkOpenGLSphereMapper> BallMapper;
};

struct SeriesCounts
{
  int Steps = 0;
  int Frames = 0;
};

// One line on stderr at every tenth of a long run: minutes pass without output otherwise.
class Progress
{
public:
  explicit Progress(long long steps)
    : Steps(steps)
    , Start(NowMs())
  {
  }

  void Step(long long k)
  {
    if (this->Steps <= 100 || k == 0 || k * 10 / this->Steps == (k - 1) * 10 / this->Steps)
    {
      return;
    }
    std::cerr << "sdftrace: simulate: step " << k << " of " << this->Steps << " ("
              << k * 100 / this->Steps << "%), " << std::fixed << std::setprecision(1)
              << (NowMs() - this->Start) / 1000.0 << " s" << std::defaultfloat << std::endl;
  }

private:
  long long Steps;
  double Start;
};

// A step that overflowed the float range (a huge --dt, say) gives infinite or NaN
// balls: an error, not a series of them.
bool CheckFinite(vtkPolyData* balls, int step)
{
  vtkPoints* points = balls->GetPoints();
  vtkDataArray* velocity = balls->GetPointData()->GetArray("Velocity");
  for (vtkIdType i = 0; points && i < points->GetNumberOfPoints(); ++i)
  {
    const double* p = points->GetPoint(i);
    const double* v = velocity ? velocity->GetTuple3(i) : p;
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) &&
          std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
    {
      std::cerr << "sdftrace: the simulation diverged at step " << step << ": ball " << i
                << " is at (" << p[0] << ", " << p[1] << ", " << p[2]
                << "); use a smaller --dt or more --substeps\n";
      return false;
    }
  }
  return true;
}

// Steps 0..S: each step's .vtp, a frame every N steps, then the .pvd listing them.
bool WriteSeries(vtkSDFParticleFilter* filter, FrameWriter* frames, const SimulateOptions& o,
  double sceneTime, const std::string& pvdPath, ErrorCounter& errors, SeriesCounts& counts)
{
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  pvd << std::setprecision(17);
  vtkNew<vtkXMLPolyDataWriter> writer;
  // Inline base64 data: ParaView's 5.11 reader misparses some appended blocks.
  writer->SetDataModeToBinary();
  Progress progress(o.Steps);
  for (int k = 0; k <= o.Steps; ++k)
  {
    // The filter's clock starts at 0; the SDF's (and the series') at the scene's time.
    const double t = k * o.Dt;
    const double sdfTime = sceneTime + t;
    if (!filter->UpdateTimeStep(t) || errors.Count)
    {
      std::cerr << "sdftrace: the simulation failed at step " << k << "\n";
      return false;
    }
    if (!CheckFinite(filter->GetOutput(), k))
    {
      return false;
    }
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(filter->GetOutput());
    // The .vtp's own TimeValue, which readers of a single file show, agrees with the .pvd.
    copy->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), sdfTime);
    writer->SetInputData(copy);
    const std::string file = Numbered(o.OutDir, "particles", k, ".vtp");
    if (!WriteAtomically(writer.Get(), file, errors))
    {
      return false;
    }
    pvd << "    <DataSet timestep=\"" << sdfTime << "\" group=\"\" part=\"0\" file=\""
        << std::filesystem::path(file).filename().string() << "\"/>\n";
    ++counts.Steps;
    if (frames && k % o.FrameEvery == 0)
    {
      if (!frames->Write(sdfTime, Numbered(o.OutDir, "frame", k, ".png"), errors))
      {
        return false;
      }
      ++counts.Frames;
    }
    progress.Step(k);
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  return WriteTextAtomically(pvd.str(), pvdPath);
}
}

//------------------------------------------------------------------------------
// `simulate` once its options are read.
static int RunSimulate(SimulateOptions& o)
{
  vtkSmartPointer<vtkSDFScene> scene = LoadSceneOrDefault(o.Scene);
  if (!scene)
  {
    return 1;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.OutDir, ec);
  if (ec || !std::filesystem::is_directory(o.OutDir))
  {
    std::cerr << "sdftrace: cannot create the output directory '" << o.OutDir
              << "': " << (ec ? ec.message() : "not a directory") << "\n";
    return 1;
  }

  vtkSDFNode* sdf = scene->GetSDF();
  const double sceneTime = scene->GetTime();
  sdf->SetTime(sceneTime);
  int planes = 0;
  vtkSmartPointer<vtkSDFNode> collider = BuildCollider(scene, o.Ground, planes);
  DefaultsFromBounds(sdf, o);

  ErrorCounter errors;
  errors.Rename("NumberOfParticles", "--count");
  errors.Rename("TimeStep", "--dt");
  errors.Rename("SubSteps", "--substeps");
  vtkNew<vtkSDFParticleFilter> filter;
  errors.WatchAlgorithm(filter);
  ConfigureFilter(filter, collider, o, sceneTime);
  std::unique_ptr<FrameWriter> frames;
  if (o.FrameEvery > 0)
  {
    frames.reset(new FrameWriter);
    if (!frames->Setup(scene, filter, o, errors))
    {
      return 1;
    }
  }
  const std::string pvdPath = (std::filesystem::path(o.OutDir) / "particles.pvd").string();
  SeriesCounts counts;
  if (!WriteSeries(filter, frames.get(), o, sceneTime, pvdPath, errors, counts))
  {
    return 1;
  }
  std::cout << "sdftrace: simulated " << filter->GetNumberOfBalls() << " balls for " << o.Steps
            << " steps of " << o.Dt << " s on the " << (o.GPU ? "GPU" : "CPU") << " (" << planes
            << " ground plane" << (planes == 1 ? "" : "s") << "); wrote " << pvdPath << ", "
            << counts.Steps << " .vtp files and " << counts.Frames << " frames\n";
  return 0;
}

//------------------------------------------------------------------------------
int SimulateCommand(int argc, char** argv)
{
  return RunWithOptions(argc, argv, ParseSimulateOptions, RunSimulate);
}
