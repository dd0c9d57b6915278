/**
 * @file   SDFXDisplay.h
 * @brief  One X connection held for the life of a test process that renders (the
 *         rendering and the particle tests link the `sdftrace_test_xdisplay` library).
 */
#ifndef SDFXDisplay_h
#define SDFXDisplay_h

namespace sdftest
{

/**
 * Holds one X connection for the life of the process (SDFXDisplay.cxx): an X server
 * started without -noreset, as xvfb-run starts it, resets when its last client leaves and
 * drops the connections that arrive meanwhile, and VTK then aborts. Without X (a VTK for
 * OSMesa or EGL), and without DISPLAY, it does nothing.
 */
void HoldXDisplay();

}

#endif
