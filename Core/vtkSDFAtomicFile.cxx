#include "vtkSDFAtomicFile.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <streambuf>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
// The temporary files the signal handler removes, in fixed storage: the handler only
// reads memory and calls unlink(), sigaction() and raise(), all async-signal-safe. A
// slot is FREE, then CLAIMED while its path is copied, then ACTIVE.
constexpr int Slots = 32;
constexpr size_t SlotPathSize = 4096;
enum SlotState
{
  FREE,
  CLAIMED,
  ACTIVE
};
char SlotPaths[Slots][SlotPathSize];
std::atomic<int> SlotStates[Slots];

const int CleanupSignals[] = { SIGINT, SIGTERM, SIGHUP };
struct sigaction PreviousActions[3];

extern "C" void RemoveTemporariesAndResignal(int sig)
{
  for (int i = 0; i < Slots; ++i)
  {
    if (SlotStates[i].load() == ACTIVE)
    {
      unlink(SlotPaths[i]);
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    if (CleanupSignals[k] == sig)
    {
      sigaction(sig, &PreviousActions[k], nullptr);
    }
  }
  // Delivered when the handler returns (the signal is blocked until then), with the
  // disposition the process had before: by default it ends the process.
  raise(sig);
}

/** A slot holding path, or -1 when none is free or the path is too long. */
int Register(const std::string& path)
{
  if (path.size() >= SlotPathSize)
  {
    return -1;
  }
  for (int i = 0; i < Slots; ++i)
  {
    int expected = FREE;
    if (SlotStates[i].compare_exchange_strong(expected, CLAIMED))
    {
      std::memcpy(SlotPaths[i], path.c_str(), path.size() + 1);
      SlotStates[i].store(ACTIVE);
      return i;
    }
  }
  return -1;
}

void Unregister(int& slot)
{
  if (slot >= 0)
  {
    SlotStates[slot].store(FREE);
    slot = -1;
  }
}

/**
 * A stream buffer over a file descriptor whose writes are all checked: the first
 * failure is remembered in Error and later output is dropped, but the stream is never
 * told, so that writers streaming into it do not take their own error paths.
 */
class CheckedFileBuffer : public std::streambuf
{
public:
  int Fd = -1;
  int Error = 0; // the errno of the first failed write or seek

  CheckedFileBuffer()
    : Buffer(size_t(1) << 20)
  {
    this->setp(this->Buffer.data(), this->Buffer.data() + this->Buffer.size());
  }

  /** Writes out the buffered bytes; false once any write has failed. */
  bool Flush()
  {
    const bool ok = this->WriteOut(this->pbase(), this->pptr() - this->pbase());
    this->setp(this->Buffer.data(), this->Buffer.data() + this->Buffer.size());
    return ok;
  }

  /** Forgets the buffered bytes. */
  void Discard() { this->setp(this->Buffer.data(), this->Buffer.data() + this->Buffer.size()); }

protected:
  int_type overflow(int_type c) override
  {
    this->Flush();
    if (!traits_type::eq_int_type(c, traits_type::eof()))
    {
      *this->pptr() = traits_type::to_char_type(c);
      this->pbump(1);
    }
    return traits_type::not_eof(c);
  }

  std::streamsize xsputn(const char* s, std::streamsize n) override
  {
    if (n > this->epptr() - this->pptr())
    {
      this->Flush();
      if (n >= static_cast<std::streamsize>(this->Buffer.size()))
      {
        this->WriteOut(s, n);
        return n;
      }
    }
    std::memcpy(this->pptr(), s, static_cast<size_t>(n));
    this->pbump(static_cast<int>(n));
    return n;
  }

  int sync() override
  {
    this->Flush();
    return 0;
  }

  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override
  {
    this->Flush();
    const int whence = dir == std::ios_base::beg ? SEEK_SET
      : dir == std::ios_base::cur                ? SEEK_CUR
                                                 : SEEK_END;
    const off_t at = lseek(this->Fd, static_cast<off_t>(off), whence);
    if (at < 0)
    {
      this->Error = this->Error ? this->Error : errno;
      return pos_type(off_type(-1));
    }
    return pos_type(static_cast<off_type>(at));
  }

  pos_type seekpos(pos_type pos, std::ios_base::openmode which) override
  {
    return this->seekoff(off_type(pos), std::ios_base::beg, which);
  }

private:
  bool WriteOut(const char* data, std::streamsize n)
  {
    while (n > 0 && this->Error == 0)
    {
      const ssize_t done = ::write(this->Fd, data, static_cast<size_t>(n));
      if (done < 0 && errno == EINTR)
      {
        continue;
      }
      if (done <= 0)
      {
        this->Error = done < 0 ? errno : EIO;
        break;
      }
      data += done;
      n -= done;
    }
    return this->Error == 0;
  }

  std::vector<char> Buffer;
};

/** "<stem>.tmp<pid><ext>": writers that append their extension keep the name given. */
std::string TempName(const std::string& target)
{
  const std::filesystem::path p(target);
  return (p.parent_path() /
    (p.stem().string() + ".tmp" + std::to_string(getpid()) + p.extension().string()))
    .string();
}

}

//------------------------------------------------------------------------------
std::string vtkSDFAtomicFile::WhyNotWritable(const std::string& target)
{
  if (target.empty())
  {
    return "no file name";
  }
  std::string dir = std::filesystem::path(target).parent_path().string();
  dir = dir.empty() ? "." : dir;
  struct stat st;
  if (stat(dir.c_str(), &st) != 0)
  {
    return errno == ENOENT ? "the directory '" + dir + "' does not exist"
                           : "'" + dir + "': " + std::strerror(errno);
  }
  if (!S_ISDIR(st.st_mode))
  {
    return "'" + dir + "' is not a directory";
  }
  if (stat(target.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
  {
    return "it is a directory";
  }
  return std::string();
}

void vtkSDFAtomicFile::InstallSignalCleanup()
{
  std::signal(SIGXFSZ, SIG_IGN);
  for (int k = 0; k < 3; ++k)
  {
    struct sigaction old;
    if (sigaction(CleanupSignals[k], nullptr, &old) != 0 || old.sa_handler == SIG_IGN)
    {
      continue; // e.g. SIGHUP under nohup
    }
    PreviousActions[k] = old;
    struct sigaction action;
    std::memset(&action, 0, sizeof(action));
    action.sa_handler = &RemoveTemporariesAndResignal;
    sigemptyset(&action.sa_mask);
    sigaction(CleanupSignals[k], &action, nullptr);
  }
}

//------------------------------------------------------------------------------
struct vtkSDFAtomicFile::Internals
{
  std::string Target;
  std::string Temp;
  int Slot = -1;
  CheckedFileBuffer Buffer;
  std::ostream Stream{ &this->Buffer };
  std::string Error;
};

vtkSDFAtomicFile::vtkSDFAtomicFile()
  : Internal(new Internals)
{
}

vtkSDFAtomicFile::~vtkSDFAtomicFile()
{
  this->Abort();
}

bool vtkSDFAtomicFile::Open(const std::string& target)
{
  this->Abort();
  Internals& in = *this->Internal;
  in.Target = target;
  in.Error = WhyNotWritable(target);
  if (!in.Error.empty())
  {
    return false;
  }
  in.Temp = TempName(target);
  // Registered before it exists: a signal in between removes nothing, or a new file.
  in.Slot = Register(in.Temp);
  in.Buffer.Error = 0;
  in.Buffer.Fd = ::open(in.Temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (in.Buffer.Fd < 0)
  {
    in.Error = std::strerror(errno);
    Unregister(in.Slot);
    in.Temp.clear();
    return false;
  }
  return true;
}

const std::string& vtkSDFAtomicFile::GetTemporaryName() const
{
  return this->Internal->Temp;
}

std::ostream& vtkSDFAtomicFile::GetStream()
{
  return this->Internal->Stream;
}

void vtkSDFAtomicFile::Write(const void* data, size_t size)
{
  this->Internal->Stream.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

bool vtkSDFAtomicFile::Commit(long long expectedSize)
{
  Internals& in = *this->Internal;
  if (in.Buffer.Fd < 0)
  {
    in.Error = in.Error.empty() ? "the file is not open" : in.Error;
    return false;
  }
  std::string& why = in.Error;
  why.clear();
  if (!in.Buffer.Flush())
  {
    why = std::strerror(in.Buffer.Error);
  }
  else if (fsync(in.Buffer.Fd) != 0)
  {
    why = std::strerror(errno);
  }
  const int fd = in.Buffer.Fd;
  in.Buffer.Fd = -1;
  if (::close(fd) != 0 && why.empty())
  {
    why = std::strerror(errno);
  }
  if (why.empty() && expectedSize >= 0)
  {
    struct stat st;
    const long long size = stat(in.Temp.c_str(), &st) == 0 ? st.st_size : -1;
    if (size != expectedSize)
    {
      why = "the file holds " + std::to_string(size) + " of " + std::to_string(expectedSize) +
        " bytes (a full disk or the file-size limit?)";
    }
  }
  if (why.empty() && std::rename(in.Temp.c_str(), in.Target.c_str()) != 0)
  {
    why = std::strerror(errno);
  }
  if (!why.empty())
  {
    ::unlink(in.Temp.c_str());
    Unregister(in.Slot);
    in.Temp.clear();
    return false;
  }
  Unregister(in.Slot);
  // The rename itself reaches the disk with the directory (best effort).
  std::string dir = std::filesystem::path(in.Target).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0)
  {
    fsync(dfd);
    ::close(dfd);
  }
  in.Temp.clear();
  return true;
}

void vtkSDFAtomicFile::Abort()
{
  Internals& in = *this->Internal;
  if (in.Buffer.Fd >= 0)
  {
    ::close(in.Buffer.Fd);
    in.Buffer.Fd = -1;
  }
  if (!in.Temp.empty())
  {
    ::unlink(in.Temp.c_str());
    in.Temp.clear();
  }
  Unregister(in.Slot);
  // Drop what a failed writer left in the buffer.
  in.Buffer.Discard();
  in.Stream.clear();
}

const std::string& vtkSDFAtomicFile::GetTarget() const
{
  return this->Internal->Target;
}

const std::string& vtkSDFAtomicFile::GetError() const
{
  return this->Internal->Error;
}

bool vtkSDFAtomicFile::WriteBytes(
  const void* data, size_t size, const std::string& target, std::string& why)
{
  vtkSDFAtomicFile file;
  const bool ok =
    file.Open(target) && (file.Write(data, size), file.Commit(static_cast<long long>(size)));
  why = ok ? std::string() : file.GetError();
  return ok;
}
