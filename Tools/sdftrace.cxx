// sdftrace -- command-line front end of SDFTrace: `sdftrace COMMAND [options]`.
//
// The commands live in the sdftrace_commands library (sdftraceCommands.h); this only
// picks one. `sdftrace` alone lists them, `sdftrace COMMAND --help` gives a command's
// options. Every failure exits non-zero with a message.
#include "sdftraceCommands.h"

#include <cfenv>
#include <cstring>
#include <iostream>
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
  const std::string command = argv[1];
  for (const sdftrace_cli::Command& c : sdftrace_cli::GetCommands())
  {
    if (command == c.Name)
    {
      return c.Run(argc - 2, argv + 2);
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
