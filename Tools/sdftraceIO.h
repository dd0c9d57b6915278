// sdftraceIO.h -- what every sdftrace sub-command needs to write its outputs: a counter
// of the VTK errors of the objects a command drives (so that any of them exits non-zero),
// writes through a temporary file beside the target that is renamed into place (a failed
// or interrupted write never leaves a half-written output), and a clock for the timings
// the commands print. (Options are read by sdftraceOptionParser.h.)
#ifndef sdftraceIO_h
#define sdftraceIO_h

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace sdftrace_cli
{
/** A steady clock in milliseconds, for the timings the commands report. */
inline double NowMs()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

/** Prints the VTK errors of the objects it watches (prefixed) and counts them. */
struct ErrorCounter
{
  int Count = 0;
  static void Callback(vtkObject*, unsigned long, void* self, void* data)
  {
    ++static_cast<ErrorCounter*>(self)->Count;
    std::cerr << "sdftrace: " << (data ? static_cast<const char*>(data) : "VTK error") << "\n";
  }
  void Watch(vtkObject* o)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetClientData(this);
    cb->SetCallback(&ErrorCounter::Callback);
    o->AddObserver(vtkCommand::ErrorEvent, cb);
  }
  /** An algorithm's own errors, and its executive's (which only repeat them): one count. */
  void WatchAlgorithm(vtkAlgorithm* a)
  {
    this->Watch(a);
    vtkNew<vtkCallbackCommand> quiet;
    a->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  }
};

/**
 * "<stem>.tmp<pid><ext>" beside the target: writers that append their extension to names
 * without it (vtkPLYWriter) keep the name they were given.
 */
inline std::string TempName(const std::string& target)
{
  const std::filesystem::path p(target);
  return (p.parent_path() /
    (p.stem().string() + ".tmp" + std::to_string(getpid()) + p.extension().string()))
    .string();
}

/** Fails early, before minutes of work, when the output cannot be created. */
inline bool CheckWritable(const std::string& target)
{
  const std::string temp = TempName(target);
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f)
  {
    std::cerr << "sdftrace: cannot write '" << target << "': " << std::strerror(errno) << "\n";
    return false;
  }
  std::fclose(f);
  std::remove(temp.c_str());
  return true;
}

/** Writes through writer (a vtkWriter or vtkImageWriter) to a temporary name, then renames. */
template <class Writer>
bool WriteAtomically(Writer* writer, const std::string& target, ErrorCounter& errors)
{
  const std::string temp = TempName(target);
  writer->SetFileName(temp.c_str());
  const int before = errors.Count;
  errors.Watch(writer);
  writer->Write(); // vtkWriter returns a status, vtkImageWriter does not: check the file
  std::error_code ec;
  if (errors.Count != before || writer->GetErrorCode() != 0 ||
    std::filesystem::file_size(temp, ec) == 0 || ec ||
    std::rename(temp.c_str(), target.c_str()) != 0)
  {
    std::remove(temp.c_str());
    std::cerr << "sdftrace: cannot write '" << target << "'\n";
    return false;
  }
  return true;
}

/** Writes text to a temporary name, then renames. */
inline bool WriteTextAtomically(const std::string& text, const std::string& target)
{
  const std::string temp = TempName(target);
  std::ofstream f(temp, std::ios::binary);
  f << text;
  f.close();
  if (!f || std::rename(temp.c_str(), target.c_str()) != 0)
  {
    std::remove(temp.c_str());
    std::cerr << "sdftrace: cannot write '" << target << "'\n";
    return false;
  }
  return true;
}
}

#endif
