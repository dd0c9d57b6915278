// One X connection held by every process that loads the plugin, for the life of the
// process.
//
// An X server started without -noreset (xvfb-run's default) resets when its last client
// disconnects and refuses the connections that arrive meanwhile; VTK then aborts
// ("bad X server connection. DISPLAY=... Aborting."). pvbatch opens and closes X
// connections as it goes (ParaView's OpenGL probe window, then the view's window), on
// every MPI rank, so a job's ranks can leave the server without clients for a moment and
// one of them aborts. The connection held here, from the plugin's load on, keeps every
// rank's server from resetting; the retries ride out a reset that a previous process
// left. A local display whose socket does not exist gets one attempt: no server is
// resetting there. Built without X, or run without DISPLAY, this does nothing.
// Test: sdftrace.paraview.mpi.xreset (Testing/ParaView/mpi_xreset.py).
#ifdef SDFTRACE_HAVE_X11
#include <X11/Xlib.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include <sys/stat.h>

namespace
{
// False for a local display (":N", ":N.S", "unix:N") without its server socket.
bool MayBeResetting(const std::string& display)
{
  std::string number;
  if (display.rfind(':', 0) == 0)
  {
    number = display.substr(1);
  }
  else if (display.rfind("unix:", 0) == 0)
  {
    number = display.substr(5);
  }
  else
  {
    return true; // a remote or unusual display: let the retries decide
  }
  number = number.substr(0, number.find('.'));
  struct stat info;
  return number.empty() || stat(("/tmp/.X11-unix/X" + number).c_str(), &info) == 0;
}

struct vtkSDFXDisplayHold
{
  Display* Held = nullptr;

  vtkSDFXDisplayHold()
  {
    const char* display = std::getenv("DISPLAY");
    if (!display)
    {
      return;
    }
    // Up to 5 s: a reset takes milliseconds; a missing server fails later in VTK anyway.
    const int attempts = MayBeResetting(display) ? 200 : 1;
    for (int attempt = 0; attempt < attempts && !this->Held; ++attempt)
    {
      this->Held = XOpenDisplay(nullptr);
      if (!this->Held)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
      }
    }
  }
  // Never closed: the process's exit closes it, after every window of the process.
  vtkSDFXDisplayHold(const vtkSDFXDisplayHold&) = delete;
  vtkSDFXDisplayHold& operator=(const vtkSDFXDisplayHold&) = delete;
};

const vtkSDFXDisplayHold Hold;
}
#endif
