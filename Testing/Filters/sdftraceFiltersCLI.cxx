// sdftraceFiltersCLI.cxx -- a test driver with sdftrace's sample, mesh and compare
// commands, used by test_filters_cli.py while Tools/sdftrace.cxx does not dispatch them
// (the commands' code is Tools/sdftraceSampleCommands.cxx either way).
#include "sdftraceCommands.h"

#include <cfenv>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  // Mesa's software rasterizer raises floating-point exceptions that are harmless.
  std::feclearexcept(FE_ALL_EXCEPT);
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "sample")
  {
    return SampleCommand(argc - 2, argv + 2);
  }
  if (command == "mesh")
  {
    return MeshCommand(argc - 2, argv + 2);
  }
  if (command == "compare")
  {
    return CompareCommand(argc - 2, argv + 2);
  }
  std::cerr << "sdftrace: unknown command '" << command << "' (sample, mesh, compare)\n";
  return 2;
}
