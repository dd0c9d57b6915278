// sdftraceCommands.h -- the sub-commands of the sdftrace tool, one function each, so
// each lives in its own source file. Each takes the arguments after the command name
// and returns the process exit status (0 on success, non-zero with a message on error).
#ifndef sdftraceCommands_h
#define sdftraceCommands_h

int SampleCommand(int argc, char** argv);
int MeshCommand(int argc, char** argv);
int VdbCommand(int argc, char** argv);
int VdbImportCommand(int argc, char** argv);
int CompareCommand(int argc, char** argv);
int SimulateCommand(int argc, char** argv);

#endif
