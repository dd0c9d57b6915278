// sdftraceCommands.cxx -- the table of the sub-commands this build has.
#include "sdftraceCommands.h"

namespace sdftrace_cli
{
const std::vector<Command>& GetCommands()
{
  static const std::vector<Command> commands = {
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
    { "simulate", SimulateCommand,
      "balls bouncing off the SDF (.pvd series, PNG frames on request)" },
#endif
  };
  return commands;
}
}
