// InteractiveBalls -- balls falling into the animated default scene, physics then rendering
// on every tick of the window's timer (SDFBallsApp). Keys: space pause/resume, r reset,
// d drop more balls, q quit.
// Usage: InteractiveBalls [--offscreen] [--steps N] [--cpu] [--balls N] [--png out.png]
// With --steps N the program fires N timer events itself, writes the PNG if asked and exits.
#include "SDFBallsApp.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSDFParticleFilter.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace
{
bool ReadCount(int argc, char* argv[], int& i, long& value)
{
  if (i + 1 >= argc)
  {
    return false;
  }
  char* end = nullptr;
  value = std::strtol(argv[++i], &end, 10);
  return *end == '\0' && value >= 0;
}

int Usage(const std::string& problem)
{
  std::cerr << "InteractiveBalls: " << problem << "\nusage: InteractiveBalls [--offscreen] "
            << "[--steps N] [--cpu] [--balls N] [--png out.png]\n";
  return EXIT_FAILURE;
}
}

int main(int argc, char* argv[])
{
  SDFBallsApp::Options options;
  long steps = -1;
  std::string png;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    long value = 0;
    if (arg == "--offscreen")
    {
      options.Offscreen = true;
    }
    else if (arg == "--cpu")
    {
      options.GPU = false;
    }
    else if (arg == "--steps" || arg == "--balls")
    {
      if (!ReadCount(argc, argv, i, value))
      {
        return Usage(arg + " needs a non-negative whole number");
      }
      if (arg == "--steps")
      {
        steps = value;
      }
      else
      {
        options.Balls = value;
      }
    }
    else if (arg == "--png" && i + 1 < argc)
    {
      png = argv[++i];
    }
    else
    {
      return Usage("unknown argument " + arg);
    }
  }
  if (options.Balls < 1)
  {
    return Usage("--balls must be positive");
  }

  SDFBallsApp app(options);
  if (!app.Initialize())
  {
    std::cerr << "InteractiveBalls: " << app.GetError() << "\n";
    return EXIT_FAILURE;
  }
  if (steps < 0)
  {
    return app.Start();
  }
  for (long i = 0; i < steps; ++i)
  {
    app.GetInteractor()->InvokeEvent(vtkCommand::TimerEvent);
  }
  if (!app.GetError().empty())
  {
    std::cerr << "InteractiveBalls: " << app.GetError() << "\n";
    return EXIT_FAILURE;
  }
  if (!png.empty())
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(app.GetRenderWindow());
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(png.c_str());
    writer->Write();
  }
  std::cout << "InteractiveBalls: " << app.GetStep() << " steps, "
            << app.GetFilter()->GetOutput()->GetNumberOfPoints() << " balls, SDF time "
            << app.GetSDFTime() << "\n";
  return EXIT_SUCCESS;
}
