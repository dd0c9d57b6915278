// sdftrace -- command-line front end of SDFTrace: `sdftrace COMMAND [options]`.
//
// The commands live in the sdftrace_commands library (sdftraceCommands.h); this only
// picks one. `sdftrace` alone lists them, `sdftrace COMMAND --help` gives a command's
// options. Every failure exits non-zero with a message.
#include "sdftraceCommands.h"
#include "sdftraceIO.h"

#include <cfenv>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <string>

namespace
{
void ListCommands(std::ostream& os)
{
  os << "commands:\n";
  for (const sdftrace_cli::Command& c : sdftrace_cli::GetCommands())
  {
    os << "  " << c.Name << std::string(12 - std::strlen(c.Name), ' ') << c.Summary << "\n";
  }
  os << "run 'sdftrace COMMAND --help' for a command's options\n";
}
}

int main(int argc, char** argv)
{
  // Mesa's software rasterizer raises floating-point exceptions that are harmless.
  std::feclearexcept(FE_ALL_EXCEPT);
  if (argc < 2)
  {
    std::cerr << "sdftrace: no command given\n";
    ListCommands(std::cerr);
    return 2;
  }
  vtkSDFAtomicFile::InstallSignalCleanup();
  const std::string command = argv[1];
  for (const sdftrace_cli::Command& c : sdftrace_cli::GetCommands())
  {
    if (command == c.Name)
    {
      // The commands check sizes before allocating; an allocation that fails anyway
      // (another process took the memory, an address-space limit) still ends in a
      // message and exit status 1, and unwinding removes the temporary files.
      try
      {
        return c.Run(argc - 2, argv + 2);
      }
      catch (const std::bad_alloc&)
      {
        std::cerr << "sdftrace: " << c.Name << ": out of memory\n";
      }
      catch (const std::exception& e)
      {
        std::cerr << "sdftrace: " << c.Name << ": " << sdftrace_cli::Excerpt(e.what()) << "\n";
      }
      return 1;
    }
  }
  if (command == "--help" || command == "-h" || command == "help")
  {
    std::cout << "usage: sdftrace COMMAND [options]\n";
    ListCommands(std::cout);
    return 0;
  }
  std::cerr << "sdftrace: unknown command '" << command << "'\n";
  ListCommands(std::cerr);
  return 2;
}
