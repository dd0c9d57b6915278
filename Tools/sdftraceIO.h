// sdftraceIO.h -- what every sdftrace sub-command needs to read its options and write its
// outputs: number and switch parsing that refuses trailing text and non-finite values, a
// counter of the VTK errors of the objects a command drives (so that any of them exits
// non-zero), and writes through a temporary file beside the target that is renamed into
// place (a failed or interrupted write never leaves a half-written output). Header-only
// so that the tests that compile a command's source file need nothing more.
#ifndef sdftraceIO_h
#define sdftraceIO_h

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"

#include <cerrno>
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
/** A finite number, the whole of s. */
inline bool ParseNumber(const char* s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s, &end);
  return end && end != s && *end == '\0' && std::isfinite(v);
}

/** A whole number in [lo, hi], the whole of s. */
inline bool ParseInteger(const char* s, long long lo, long long hi, long long& v)
{
  double d;
  if (!ParseNumber(s, d) || d != std::floor(d) || d < double(lo) || d > double(hi))
  {
    return false;
  }
  v = static_cast<long long>(d);
  return true;
}

inline bool ParseInt(const char* s, int lo, int hi, int& v)
{
  long long w;
  if (!ParseInteger(s, lo, hi, w))
  {
    return false;
  }
  v = static_cast<int>(w);
  return true;
}

/** "on" or "off". */
inline bool ParseSwitch(const char* s, bool& v)
{
  const std::string m = s;
  if (m != "on" && m != "off")
  {
    return false;
  }
  v = m == "on";
  return true;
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
