// One X connection held for the life of a rendering test process.
//
// An X server started without -noreset (xvfb-run's default) resets when its last client
// disconnects and drops connections that arrive meanwhile; VTK then aborts with "bad X
// server connection". Holding a connection keeps the server from resetting between this
// process's windows, and retrying here rides out a reset left by the previous test
// process. Built without X (a VTK for OSMesa or EGL), this does nothing.
#include "SDFXDisplay.h"

#ifdef SDFTRACE_TEST_HAVE_X11
#include <X11/Xlib.h>

#include <chrono>
#include <thread>
#endif

#include <cstdlib>

void sdftest::HoldXDisplay()
{
#ifdef SDFTRACE_TEST_HAVE_X11
  static Display* held = nullptr;
  if (held || !std::getenv("DISPLAY"))
  {
    return;
  }
  // Up to 5 s: a reset takes milliseconds, a missing server fails later in VTK anyway.
  for (int attempt = 0; attempt < 200 && !held; ++attempt)
  {
    held = XOpenDisplay(nullptr);
    if (!held)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
  }
#endif
}
