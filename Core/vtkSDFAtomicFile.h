/**
 * @class   vtkSDFAtomicFile
 * @brief   A file written under a temporary name beside its target and renamed onto it
 *          once every byte is known to be on disk.
 *
 * Every file SDFTrace writes (scenes, OpenVDB level sets, the command-line tool's
 * meshes, images and series) goes through this class: readers see the old file or the
 * new one, never a part, and a failed write (a full disk, the file-size limit, a missing
 * directory) keeps an existing target and leaves no temporary file behind.
 *
 * The temporary name is "<stem>.tmp<pid><ext>" beside the target (writers that append
 * their extension keep the name given). It is removed by the destructor, by Abort(), and
 * by the signal handlers of InstallSignalCleanup() when the process is ended by SIGINT,
 * SIGTERM or SIGHUP. Failures leave the reason in GetError().
 *
 * Example:
 * @code
 * vtkSDFAtomicFile file;
 * if (!file.Open("out.bin")) { std::cerr << file.GetError(); }
 * file.GetStream() << bytes;
 * if (!file.Commit()) { std::cerr << file.GetError(); }
 * @endcode
 *
 * Not a vtkObject and not wrapped: a C++ helper of the writers.
 */
#ifndef vtkSDFAtomicFile_h
#define vtkSDFAtomicFile_h

#include "SDFTraceCoreModule.h" // export macro

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <string>

class SDFTRACECORE_EXPORT vtkSDFAtomicFile
{
public:
  vtkSDFAtomicFile();
  ~vtkSDFAtomicFile();
  vtkSDFAtomicFile(const vtkSDFAtomicFile&) = delete;
  vtkSDFAtomicFile& operator=(const vtkSDFAtomicFile&) = delete;

  /**
   * Creates the temporary file for target; false with the reason (the directory is
   * missing, the target is a directory, the directory is not writable).
   */
  bool Open(const std::string& target);

  /**
   * The temporary file as a seekable stream. It never enters a failed state, so that a
   * writer streaming into it does not take its own error path; the first failed write is
   * remembered and reported by Commit().
   */
  std::ostream& GetStream();
  /** Appends bytes (through the stream's buffer). */
  void Write(const void* data, size_t size);

  /**
   * Flushes the stream, fails on any failed write, fsync()s and closes the file, checks
   * its size against expectedSize when that is not negative (for a writer that wrote the
   * temporary file by name), then renames it onto the target. False with the reason; the
   * temporary file is then gone and an existing target untouched.
   */
  bool Commit(long long expectedSize = -1);
  /** Removes the temporary file (nothing when none is open). */
  void Abort();

  /** The target of the last Open(). */
  const std::string& GetTarget() const;
  /** The temporary file's name while one is open, else empty. */
  const std::string& GetTemporaryName() const;
  /** Why the last Open() or Commit() failed. */
  const std::string& GetError() const;

  /** Empty when a file can be created at target, else why not. */
  static std::string WhyNotWritable(const std::string& target);

  /** Writes size bytes to target atomically; false with the reason in why. */
  static bool WriteBytes(
    const void* data, size_t size, const std::string& target, std::string& why);

  /**
   * From now on SIGINT, SIGTERM and SIGHUP first remove the temporary files still open,
   * then end the process as the signal would have (its exit status names the signal);
   * SIGXFSZ is ignored, so that a write beyond the file-size limit (ulimit -f) fails like
   * a full disk instead of killing the process. Signals ignored when it is called stay
   * ignored. For programs (the command-line tool calls it from main()); a library does
   * not take over a process's signals.
   */
  static void InstallSignalCleanup();

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
