// sdftraceIO.h -- what every sdftrace sub-command needs to write its outputs: a counter
// of the VTK errors of the objects a command drives (so that any of them exits non-zero),
// writes through Core's vtkSDFAtomicFile (a temporary file beside the target, checked to
// the last byte, flushed to disk and renamed into place: a failed or interrupted write
// never leaves a half-written output and keeps an old one) that say why they failed, and
// a clock for the timings the commands print. (Options are read by sdftraceOptionParser.h.)
#ifndef sdftraceIO_h
#define sdftraceIO_h

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkSDFAtomicFile.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <unistd.h>

class vtkImageData;
class vtkPNGWriter;
class vtkXMLWriter;

namespace sdftrace_cli
{
/** A steady clock in milliseconds, for the timings the commands report. */
double NowMs();

/** The last extension of a file name, lower case and with its dot (".vti"), or "". */
std::string Extension(const std::string& path);

/**
 * s, or its first `keep` characters and how many more there were: a message quotes at
 * most a short excerpt of what it complains about.
 */
std::string Excerpt(const std::string& s, size_t keep = 200);

/**
 * Prints the VTK errors of the objects it watches (prefixed, cut short, with the class
 * properties they name replaced by the command's options) and counts them.
 */
struct ErrorCounter
{
  int Count = 0;
  std::vector<std::pair<std::string, std::string>> Names;
  /** Messages say option instead of property, e.g. "--dims" for "SampleDimensions". */
  void Rename(const std::string& property, const std::string& option)
  {
    this->Names.emplace_back(property, option);
  }
  static void Callback(vtkObject*, unsigned long, void* self, void* data);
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
 * The one way an output is written (vtkSDFAtomicFile: a temporary file beside the target,
 * checked to the last byte, flushed and renamed), saying "sdftrace: cannot write
 * 'TARGET': why" when Open() or Commit() fails.
 */
class AtomicFile : private vtkSDFAtomicFile
{
public:
  // Private base: the printing Open()/Commit() cannot be bypassed through a base pointer.
  using vtkSDFAtomicFile::Abort;
  using vtkSDFAtomicFile::GetError;
  using vtkSDFAtomicFile::GetStream;
  using vtkSDFAtomicFile::GetTarget;
  using vtkSDFAtomicFile::GetTemporaryName;
  using vtkSDFAtomicFile::Write;

  bool Open(const std::string& target) { return this->Said(vtkSDFAtomicFile::Open(target)); }
  bool Commit(long long expectedSize = -1)
  {
    return this->Said(vtkSDFAtomicFile::Commit(expectedSize));
  }

private:
  bool Said(bool ok);
};

/**
 * Fails early, before minutes of work, when the target cannot be created: its directory
 * is missing, it is a directory, or the directory is not writable.
 */
bool CheckWritable(const std::string& target);

/**
 * Writes through writer to target atomically: an XML writer streams into the temporary
 * file, a PNG writer writes to memory first (it does not check its writes). False after
 * printing why. (The mesh formats' writers are in sdftraceSampleCommands.cxx.)
 */
bool WriteAtomically(vtkXMLWriter* writer, const std::string& target, ErrorCounter& errors);
bool WriteAtomically(vtkPNGWriter* writer, const std::string& target, ErrorCounter& errors);

/**
 * Writes image to target (.vti) atomically as a VTK XML image with inline base64 data:
 * ParaView 5.11's reader misparses some appended blocks.
 */
bool WriteImageData(vtkImageData* image, const std::string& target, ErrorCounter& errors);

/** Writes size bytes (or text) to target atomically. */
bool WriteBytesAtomically(const void* data, size_t size, const std::string& target);
bool WriteTextAtomically(const std::string& text, const std::string& target);
}

#endif
