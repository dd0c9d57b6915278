// sdftraceCommands.h -- the sub-commands of the sdftrace tool, one function each, built
// into the sdftrace_commands library that the tool and the tests link. Each takes the
// arguments after the command name and returns the process exit status: 0 on success
// and after --help, 2 on a usage error, 1 on any other failure, always with a message.
#ifndef sdftraceCommands_h
#define sdftraceCommands_h

#include <vector>

int RenderCommand(int argc, char** argv);
int SampleCommand(int argc, char** argv);
int MeshCommand(int argc, char** argv);
int CompareCommand(int argc, char** argv);
int VdbCommand(int argc, char** argv);
int VdbImportCommand(int argc, char** argv);
int SimulateCommand(int argc, char** argv);

namespace sdftrace_cli
{
struct Command
{
  const char* Name;
  int (*Run)(int, char**);
  const char* Summary;
};

/** The commands of this build (see Tools/CMakeLists.txt), in the order `sdftrace` lists them. */
const std::vector<Command>& GetCommands();
}

#endif
