// sdftraceIO.h -- what every sdftrace sub-command needs to write its outputs: a counter
// of the VTK errors of the objects a command drives (so that any of them exits non-zero),
// writes through a temporary file beside the target that is checked to the last byte,
// flushed to disk and renamed into place (a failed or interrupted write never leaves a
// half-written output and keeps an old one), the removal of those temporary files when
// the process is killed by SIGINT, SIGTERM or SIGHUP, and a clock for the timings the
// commands print. (Options are read by sdftraceOptionParser.h.)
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
 * From now on SIGINT, SIGTERM and SIGHUP first remove the temporary files of the
 * AtomicFiles still open, then end the process as the signal would have (its exit
 * status names the signal); SIGXFSZ is ignored, so that a write beyond the file-size
 * limit (ulimit -f) fails like a full disk instead of killing the process. Signals
 * ignored when the process started stay ignored. Called once by main().
 */
void InstallSignalCleanup();

/**
 * A file written under a temporary name beside its target ("<stem>.tmp<pid><ext>") and
 * renamed onto it by Commit() once every byte is known to be on disk. Until then the
 * temporary name is removed by the destructor, by Abort() and by the handlers of
 * InstallSignalCleanup(). Errors are printed ("sdftrace: cannot write 'TARGET': why").
 */
class AtomicFile
{
public:
  AtomicFile();
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /** Creates the temporary file; false after saying why (e.g. a missing directory). */
  bool Open(const std::string& target);
  const std::string& GetTemporaryName() const;

  /**
   * The temporary file as a seekable stream. It never enters a failed state, so that a
   * writer streaming into it does not take its own (in VTK 9.2 sometimes crashing)
   * error path; the first failed write is remembered and reported by Commit().
   */
  std::ostream& GetStream();
  /** Appends bytes (through the stream's buffer). */
  void Write(const void* data, size_t size);

  /**
   * Flushes the stream, fails on any failed write, fsync()s and closes the file, checks
   * its size against expectedSize when that is not negative (for a writer that wrote
   * the temporary file by name), then renames it onto the target. False after saying
   * why; the temporary file is gone and an existing target is untouched.
   */
  bool Commit(long long expectedSize = -1);
  /** Removes the temporary file (nothing when not open). */
  void Abort();

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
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
