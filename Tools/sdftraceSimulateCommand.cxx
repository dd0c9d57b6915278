// sdftraceSimulateCommand.cxx -- the `simulate` sub-command of the sdftrace tool: balls
// dropped onto a scene (seed items 13-15), as a .pvd time series and PNG frames.
//
//   sdftrace simulate [SCENE.json] [--count N] [--steps S] [--out-dir DIR] [--dt DT]
//                     [--substeps K] [--radius R | --radius RMIN RMAX] [--restitution E]
//                     [--friction MU] [--damping C] [--seed N]
//                     [--emitter X0 X1 Y0 Y1 Z0 Z1] [--gpu on|off] [--ground on|off]
//                     [--frames on|off] [--frame-every F] [--size W H]
//
// Without SCENE.json it uses the embedded default scene. The balls (vtkSDFParticleFilter)
// start in a box above the SDF's bounds (or --emitter) and fall onto the SDF; with
// --ground on (the default) the scene's plane props are collision half-spaces too, so the
// balls land on the drawn ground. The SDF's time-dependent parameters follow the
// simulation from the scene's own time. DIR receives particles_<step>.vtp for steps
// 0..S (points, Velocity, Radius, Id), particles.pvd listing them with their times, and
// frame_<step>.png every F steps: the scene as `sdftrace render` draws it
// (vtkSDFSceneBuilder) plus the balls as sphere impostors (vtkOpenGLSphereMapper), both
// depth-tested in one renderer. Files are written to a temporary name and renamed;
// every error exits non-zero with a message.
#include "sdftraceCommands.h"
#include "sdftraceIO.h"
#include "sdftraceScene.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkOpenGLSphereMapper.h"
#include "vtkPNGWriter.h"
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
#include "vtkSDFSceneBuilder.h"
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
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace
{
using namespace sdftrace_cli;

int Usage(const char* message = nullptr)
{
  if (message)
  {
    std::cerr << "sdftrace simulate: " << message << "\n";
  }
  std::cerr
    << "usage: sdftrace simulate [SCENE.json] [--count N] [--steps S] [--out-dir DIR]\n"
       "                         [--dt DT] [--substeps K] [--radius R | --radius RMIN RMAX]\n"
       "                         [--restitution E] [--friction MU] [--damping C] [--seed N]\n"
       "                         [--emitter X0 X1 Y0 Y1 Z0 Z1] [--gpu on|off]\n"
       "                         [--ground on|off] [--frames on|off] [--frame-every F]\n"
       "                         [--size W H]\n";
  return 2;
}

std::string Numbered(const std::string& dir, const char* stem, int k, const char* ext)
{
  std::ostringstream s;
  s << stem << "_" << std::setw(6) << std::setfill('0') << k << ext;
  return (std::filesystem::path(dir) / s.str()).string();
}
}

int SimulateCommand(int argc, char** argv)
{
  std::string scenePath;
  std::string outDir = "sdftrace-simulation";
  long long count = 1000;
  long long steps = 100;
  long long substeps = 4;
  long long seed = 1;
  long long frameEvery = 1;
  double dt = 1.0 / 60.0;
  double radius[2] = { -1.0, -1.0 };
  double restitution = 0.5;
  double friction = 0.3;
  double damping = 0.0;
  std::vector<double> emitter;
  bool gpu = true;
  bool ground = true;
  bool frames = true;
  int size[2] = { 0, 0 };
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto need = [&](int n) { return i + n < argc; };
    double v;
    if (a == "--help" || a == "-h")
    {
      Usage();
      return 0;
    }
    else if (a == "--count" && need(1))
    {
      if (!ParseInteger(argv[++i], 1, 1LL << 31, count))
      {
        return Usage("--count needs an integer in [1, 2^31]");
      }
    }
    else if (a == "--steps" && need(1))
    {
      if (!ParseInteger(argv[++i], 0, 1000000, steps))
      {
        return Usage("--steps needs an integer in [0, 1000000]");
      }
    }
    else if (a == "--substeps" && need(1))
    {
      if (!ParseInteger(argv[++i], 1, 1000, substeps))
      {
        return Usage("--substeps needs an integer in [1, 1000]");
      }
    }
    else if (a == "--seed" && need(1))
    {
      if (!ParseInteger(argv[++i], 0, 2147483647, seed))
      {
        return Usage("--seed needs an integer in [0, 2^31)");
      }
    }
    else if (a == "--frame-every" && need(1))
    {
      if (!ParseInteger(argv[++i], 1, 1000000, frameEvery))
      {
        return Usage("--frame-every needs a positive integer");
      }
    }
    else if (a == "--dt" && need(1))
    {
      if (!ParseNumber(argv[++i], dt) || !(dt > 0.0))
      {
        return Usage("--dt needs a positive number");
      }
    }
    else if (a == "--radius" && need(1))
    {
      if (!ParseNumber(argv[++i], radius[0]) || !(radius[0] > 0.0))
      {
        return Usage("--radius needs positive numbers");
      }
      radius[1] = radius[0];
      if (need(1) && ParseNumber(argv[i + 1], v))
      {
        radius[1] = v;
        ++i;
        if (!(radius[1] >= radius[0]))
        {
          return Usage("--radius RMIN RMAX needs 0 < RMIN <= RMAX");
        }
      }
    }
    else if ((a == "--restitution" || a == "--friction" || a == "--damping") && need(1))
    {
      if (!ParseNumber(argv[++i], v) || v < 0.0 || (a == "--restitution" && v > 1.0))
      {
        return Usage(
          (a + (a == "--restitution" ? " needs a number in [0, 1]" : " needs a number >= 0"))
            .c_str());
      }
      (a == "--restitution" ? restitution : a == "--friction" ? friction : damping) = v;
    }
    else if (a == "--emitter" && need(6))
    {
      for (int k = 1; k <= 6; ++k)
      {
        if (!ParseNumber(argv[i + k], v))
        {
          return Usage("--emitter needs 6 numbers");
        }
        emitter.push_back(v);
      }
      i += 6;
      if (emitter[0] > emitter[1] || emitter[2] > emitter[3] || emitter[4] > emitter[5])
      {
        return Usage("--emitter needs X0 <= X1, Y0 <= Y1, Z0 <= Z1");
      }
    }
    else if ((a == "--gpu" || a == "--ground" || a == "--frames") && need(1))
    {
      if (!ParseSwitch(argv[++i], a == "--gpu" ? gpu : a == "--ground" ? ground : frames))
      {
        return Usage((a + " is on or off").c_str());
      }
    }
    else if (a == "--size" && need(2))
    {
      double w, h;
      if (!ParseNumber(argv[i + 1], w) || !ParseNumber(argv[i + 2], h) || !(w >= 1) || !(h >= 1) ||
        !(w <= 16384) || !(h <= 16384))
      {
        return Usage("--size needs two integers in [1, 16384]");
      }
      size[0] = static_cast<int>(w);
      size[1] = static_cast<int>(h);
      i += 2;
    }
    else if (a == "--out-dir" && need(1))
    {
      outDir = argv[++i];
    }
    else if (!a.empty() && a[0] != '-' && scenePath.empty())
    {
      scenePath = a;
    }
    else
    {
      return Usage(("unknown or incomplete option '" + a + "'").c_str());
    }
  }

  vtkSmartPointer<vtkSDFScene> scene = LoadSceneOrDefault(scenePath);
  if (!scene)
  {
    return 1;
  }
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec || !std::filesystem::is_directory(outDir))
  {
    std::cerr << "sdftrace: cannot create the output directory '" << outDir
              << "': " << (ec ? ec.message() : "not a directory") << "\n";
    return 1;
  }

  // What the balls collide with: the SDF, and the plane props as half-spaces.
  vtkSDFNode* sdf = scene->GetSDF();
  const double sceneTime = scene->GetTime();
  sdf->SetTime(sceneTime);
  double b[6];
  const bool bounded = sdf->ComputeBounds(b);
  vtkSmartPointer<vtkSDFNode> collider = sdf;
  int planes = 0;
  if (ground)
  {
    auto both = vtkSmartPointer<vtkSDFBoolean>::New();
    both->AddChild(sdf);
    for (int i = 0; i < scene->GetNumberOfProps(); ++i)
    {
      if (scene->GetPropType(i) != vtkSDFScene::PLANE_PROP)
      {
        continue;
      }
      double c[3], n[3];
      scene->GetPropCenter(i, c);
      scene->GetPropNormal(i, n);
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
    if (planes > 0)
    {
      collider = both;
    }
  }

  // Defaults from the scene's size: radii 0.4% of its diagonal, an emitter above it.
  double diag = 2.0;
  if (bounded)
  {
    diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  }
  if (radius[0] < 0.0)
  {
    radius[0] = 0.003 * diag;
    radius[1] = 0.005 * diag;
  }
  if (emitter.empty())
  {
    if (bounded)
    {
      const double h = b[3] - b[2];
      emitter = { b[0], b[1], b[3] + 0.05 * h, b[3] + 0.35 * h, b[4], b[5] };
    }
    else
    {
      emitter = { -1.0, 1.0, 1.0, 2.0, -1.0, 1.0 };
    }
  }

  ErrorCounter errors;
  vtkNew<vtkSDFParticleFilter> filter;
  errors.Watch(filter);
  filter->SetSDF(collider);
  filter->SetUseGPU(gpu);
  filter->SetNumberOfParticles(static_cast<vtkIdType>(count));
  filter->SetEmitterBounds(emitter.data());
  filter->SetRadiusRange(radius);
  filter->SetRandomSeed(static_cast<int>(seed));
  filter->SetTimeStep(dt);
  filter->SetSubSteps(static_cast<int>(substeps));
  filter->SetNumberOfTimeSteps(static_cast<int>(steps));
  filter->SetRestitution(restitution);
  filter->SetFriction(friction);
  filter->SetDamping(damping);
  filter->SetSDFTimeOffset(sceneTime);
  filter->SetCheckpointInterval(0); // only forward: no checkpoints needed

  // One window for rendering and for the GPU simulation: one OpenGL context.
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->AddRenderer(ren);
  vtkNew<vtkSDFSceneBuilder> builder;
  vtkNew<vtkActor> balls;
  vtkNew<vtkOpenGLSphereMapper> ballMapper;
  if (frames)
  {
    builder->SetScene(scene);
    errors.Watch(builder);
    errors.Watch(builder->GetSDFMapper());
    if (!builder->Build(ren))
    {
      return 1;
    }
    if (size[0] == 0)
    {
      scene->GetSize(size);
    }
    win->SetSize(size[0], size[1]);
    ballMapper->SetInputConnection(filter->GetOutputPort());
    ballMapper->SetScaleArray("Radius");
    ballMapper->ScalarVisibilityOff();
    errors.Watch(ballMapper);
    balls->SetMapper(ballMapper);
    balls->GetProperty()->SetColor(0.85, 0.88, 0.95);
    balls->GetProperty()->SetSpecular(0.4);
    balls->GetProperty()->SetSpecularPower(40.0);
    ren->AddActor(balls);
    if (gpu)
    {
      filter->SetRenderWindow(win);
    }
  }

  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  pvd << std::setprecision(17);
  vtkNew<vtkXMLPolyDataWriter> writer;
  // Inline base64 data: ParaView's 5.11 reader misparses some appended blocks.
  writer->SetDataModeToBinary();
  int written = 0;
  int pictures = 0;
  for (int k = 0; k <= steps; ++k)
  {
    const double t = k * dt;
    if (!filter->UpdateTimeStep(t) || errors.Count)
    {
      std::cerr << "sdftrace: the simulation failed at step " << k << "\n";
      return 1;
    }
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(filter->GetOutput());
    writer->SetInputData(copy);
    const std::string file = Numbered(outDir, "particles", k, ".vtp");
    if (!WriteAtomically(writer.Get(), file, errors))
    {
      return 1;
    }
    pvd << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\""
        << std::filesystem::path(file).filename().string() << "\"/>\n";
    ++written;
    if (frames && k % frameEvery == 0)
    {
      builder->SetTime(sceneTime + t);
      ren->ResetCameraClippingRange();
      win->Render();
      if (errors.Count)
      {
        return 1;
      }
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(win);
      grab->ReadFrontBufferOff();
      vtkNew<vtkPNGWriter> png;
      png->SetInputConnection(grab->GetOutputPort());
      if (!WriteAtomically(png.Get(), Numbered(outDir, "frame", k, ".png"), errors))
      {
        return 1;
      }
      ++pictures;
    }
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  const std::string pvdPath = (std::filesystem::path(outDir) / "particles.pvd").string();
  if (!WriteTextAtomically(pvd.str(), pvdPath))
  {
    return 1;
  }
  std::cout << "sdftrace: simulated " << filter->GetNumberOfBalls() << " balls for " << steps
            << " steps of " << dt << " s on the " << (gpu ? "GPU" : "CPU") << " (" << planes
            << " ground plane" << (planes == 1 ? "" : "s") << "); wrote " << pvdPath << ", "
            << written << " .vtp files and " << pictures << " frames\n";
  return 0;
}
