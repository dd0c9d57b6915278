// sdftrace -- command-line front end of SDFTrace.
//
//   sdftrace render [SCENE.json] [--size W H] [--camera PX PY PZ FX FY FZ [UX UY UZ]]
//                   [--parallel] [--time T] [--coloring solid|nodes|steps]
//                   [--shadows on|off] [--ao on|off] [--steps N]
//                   [--out image.png] [--depth depth.vti]
//
// Renders offscreen through VTK's own window factory; without a scene it renders the
// embedded default (the seed's scene). Every failure exits non-zero with a message.
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFMapper.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneBuilder.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataWriter.h"

#include "sdftraceCommands.h"
#include "sdftraceIO.h"
#include "sdftraceScene.h"

#include <cfenv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
using namespace sdftrace_cli;

int Usage(const char* message = nullptr)
{
  if (message)
  {
    std::cerr << "sdftrace: " << message << "\n";
  }
  std::cerr << "usage: sdftrace render [SCENE.json] [--size W H] [--camera PX PY PZ FX FY FZ "
               "[UX UY UZ]]\n"
               "                        [--parallel] [--time T] [--coloring solid|nodes|steps]\n"
               "                        [--shadows on|off] [--ao on|off] [--steps N]\n"
               "                        [--out image.png] [--depth depth.vti]\n";
  return 2;
}

int Render(int argc, char** argv)
{
  std::string scenePath;
  std::string out = "sdftrace.png";
  std::string depth;
  int size[2] = { 0, 0 };
  std::vector<double> camera;
  bool parallel = false;
  bool haveTime = false;
  double time = 0.0;
  int coloring = -1;
  int shadows = -1;
  int ao = -1;
  int steps = 0;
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
    if (a == "--size" && need(2))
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
    else if (a == "--camera" && need(6))
    {
      int n = (need(9) && ParseNumber(argv[i + 7], v)) ? 9 : 6;
      for (int k = 1; k <= n; ++k)
      {
        if (!ParseNumber(argv[i + k], v))
        {
          return Usage("--camera needs 6 or 9 numbers");
        }
        camera.push_back(v);
      }
      i += n;
    }
    else if (a == "--parallel")
    {
      parallel = true;
    }
    else if (a == "--time" && need(1))
    {
      if (!ParseNumber(argv[++i], time) || !std::isfinite(time))
      {
        return Usage("--time needs a number");
      }
      haveTime = true;
    }
    else if (a == "--coloring" && need(1))
    {
      const std::string m = argv[++i];
      coloring = m == "solid" ? 0 : m == "nodes" ? 1 : m == "steps" ? 2 : -2;
      if (coloring == -2)
      {
        return Usage("--coloring is solid, nodes or steps");
      }
    }
    else if ((a == "--shadows" || a == "--ao") && need(1))
    {
      const std::string m = argv[++i];
      if (m != "on" && m != "off")
      {
        return Usage((a + " is on or off").c_str());
      }
      (a == "--shadows" ? shadows : ao) = m == "on" ? 1 : 0;
    }
    else if (a == "--steps" && need(1))
    {
      if (!ParseNumber(argv[++i], v) || !(v >= 1) || !(v <= 100000))
      {
        return Usage("--steps needs an integer in [1, 100000]");
      }
      steps = static_cast<int>(v);
    }
    else if (a == "--out" && need(1))
    {
      out = argv[++i];
    }
    else if (a == "--depth" && need(1))
    {
      depth = argv[++i];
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
  if (haveTime)
  {
    scene->SetTime(time);
  }
  if (coloring >= 0)
  {
    scene->SetColoringMode(coloring);
  }
  if (shadows >= 0)
  {
    scene->SetShadows(shadows == 1);
  }
  if (ao >= 0)
  {
    scene->SetAmbientOcclusion(ao == 1);
  }
  if (steps > 0)
  {
    scene->SetMaxSteps(steps);
  }

  ErrorCounter errors;
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->AddRenderer(ren);
  vtkNew<vtkSDFSceneBuilder> builder;
  builder->SetScene(scene);
  errors.Watch(builder);
  errors.Watch(builder->GetSDFMapper());
  if (!builder->Build(ren))
  {
    return 1;
  }
  // Nothing edits the scene here: its constants can be compiled into the shader.
  builder->GetSDFMapper()->InlineConstantsOn();
  if (size[0] == 0)
  {
    scene->GetSize(size);
  }
  win->SetSize(size[0], size[1]);
  vtkCamera* cam = ren->GetActiveCamera();
  if (!camera.empty())
  {
    cam->SetPosition(camera[0], camera[1], camera[2]);
    cam->SetFocalPoint(camera[3], camera[4], camera[5]);
    if (camera.size() == 9)
    {
      cam->SetViewUp(camera[6], camera[7], camera[8]);
    }
  }
  if (parallel)
  {
    cam->ParallelProjectionOn();
    if (!scene->GetCameraParallelProjection())
    {
      // Frame the same region the perspective view showed at the focal distance.
      cam->SetParallelScale(cam->GetDistance() * std::tan(cam->GetViewAngle() * M_PI / 360.0));
    }
  }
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
  if (!WriteAtomically(png.Get(), out, errors))
  {
    return 1;
  }
  std::cout << "sdftrace: wrote " << out << " (" << size[0] << "x" << size[1] << ")\n";

  if (!depth.empty())
  {
    vtkNew<vtkFloatArray> z;
    win->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, z);
    z->SetName("Depth");
    vtkNew<vtkImageData> image;
    image->SetDimensions(size[0], size[1], 1);
    image->GetPointData()->SetScalars(z);
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(image);
    // Inline base64 data: ParaView's 5.11 reader misparses some appended blocks.
    writer->SetDataModeToBinary();
    if (!WriteAtomically(writer.Get(), depth, errors))
    {
      return 1;
    }
    std::cout << "sdftrace: wrote " << depth << " (window depth in [0, 1])\n";
  }
  return 0;
}
}

namespace
{
struct Command
{
  const char* Name;
  int (*Run)(int, char**);
  const char* Summary;
};

int RenderCommand(int argc, char** argv)
{
  return Render(argc, argv);
}

// Sub-commands whose sources are part of this build (see Tools/CMakeLists.txt).
const Command Commands[] = {
  { "render", RenderCommand, "render a scene offscreen to PNG (and depth .vti)" },
#ifdef SDFTRACE_HAVE_SAMPLE_COMMANDS
  { "sample", SampleCommand, "sample the SDF into a .vti image" },
  { "mesh", MeshCommand, "marching-cubes mesh of the SDF (.vtp, .stl, .ply)" },
  { "compare", CompareCommand, "sphere tracing vs marching cubes at several resolutions" },
#endif
#ifdef SDFTRACE_HAVE_VDB_COMMANDS
  { "vdb", VdbCommand, "narrow-band OpenVDB level set (.vdb)" },
  { "vdb-import", VdbImportCommand, "a .vdb level set to a .vti image" },
#endif
#ifdef SDFTRACE_HAVE_SIMULATE_COMMAND
  { "simulate", SimulateCommand, "balls bouncing off the SDF (.pvd series and PNG frames)" },
#endif
};

void ListCommands()
{
  std::cerr << "commands:\n";
  for (const Command& c : Commands)
  {
    std::cerr << "  " << c.Name << std::string(12 - std::strlen(c.Name), ' ') << c.Summary << "\n";
  }
  std::cerr << "run 'sdftrace COMMAND --help' for a command's options\n";
}
}

int main(int argc, char** argv)
{
  // Mesa's software rasterizer raises floating-point exceptions that are harmless.
  std::feclearexcept(FE_ALL_EXCEPT);
  if (argc < 2)
  {
    std::cerr << "sdftrace: no command given\n";
    ListCommands();
    return 2;
  }
  const std::string command = argv[1];
  for (const Command& c : Commands)
  {
    if (command == c.Name)
    {
      return c.Run(argc - 2, argv + 2);
    }
  }
  if (command == "--help" || command == "-h" || command == "help")
  {
    ListCommands();
    return 0;
  }
  std::cerr << "sdftrace: unknown command '" << command << "'\n";
  ListCommands();
  return 2;
}
