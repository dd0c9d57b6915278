/**
 * @file   SDFTestOutput.h
 * @brief  What a test sees of VTK's error reporting and of the files it writes, shared by
 *         every test folder: a catcher of the errors of the objects it watches, a capture of VTK's
 * output window, and paths in the test output folder.
 *
 * sdftrace_add_gtest (Testing/CMakeLists.txt) puts this folder on every test's include path.
 */
#ifndef SDFTestOutput_h
#define SDFTestOutput_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sdftest
{

/**
 * Collects the messages of the objects it watches while it lives: one event of the object
 * given to the constructor (ErrorEvent by default), the errors and warnings of each object
 * given to Watch(object), the event of Watch(object, event). An object may die first.
 */
class ErrorCatcher
{
public:
  ErrorCatcher() = default;
  explicit ErrorCatcher(vtkObject* object, unsigned long event = vtkCommand::ErrorEvent)
  {
    this->Watch(object, event);
  }
  ~ErrorCatcher()
  {
    for (const Observation& o : this->Observed)
    {
      if (o.Object)
      {
        o.Object->RemoveObserver(o.Tag);
      }
    }
  }
  ErrorCatcher(const ErrorCatcher&) = delete;
  ErrorCatcher& operator=(const ErrorCatcher&) = delete;

  /** Also collects the ErrorEvents and WarningEvents of object. */
  void Watch(vtkObject* object)
  {
    this->Watch(object, vtkCommand::ErrorEvent);
    this->Watch(object, vtkCommand::WarningEvent);
  }

  /** Also collects one event of object. */
  void Watch(vtkObject* object, unsigned long event)
  {
    if (!this->Command)
    {
      this->Command = vtkSmartPointer<vtkCallbackCommand>::New();
      this->Command->SetClientData(this);
      this->Command->SetCallback(&ErrorCatcher::Callback);
    }
    this->Observed.push_back({ object, object->AddObserver(event, this->Command) });
  }

  size_t Count() const { return this->Messages.size(); }
  bool Contains(const std::string& s) const
  {
    return std::any_of(this->Messages.begin(), this->Messages.end(),
      [&](const std::string& m) { return m.find(s) != std::string::npos; });
  }
  /** Every message, each followed by a newline. */
  std::string All() const
  {
    std::string all;
    for (const std::string& m : this->Messages)
    {
      all += m + "\n";
    }
    return all;
  }
  void Clear() { this->Messages.clear(); }
  std::vector<std::string> Messages;

private:
  struct Observation
  {
    vtkWeakPointer<vtkObject> Object;
    unsigned long Tag;
  };

  static void Callback(vtkObject*, unsigned long, void* client, void* call)
  {
    static_cast<ErrorCatcher*>(client)->Messages.emplace_back(
      call ? static_cast<const char*>(call) : "");
  }
  vtkSmartPointer<vtkCallbackCommand> Command;
  std::vector<Observation> Observed;
};

/** An output window that counts what reaches it and keeps the last text. */
class CountingOutputWindow : public vtkOutputWindow
{
public:
  static CountingOutputWindow* New() { VTK_STANDARD_NEW_BODY(CountingOutputWindow); }
  vtkTypeMacro(CountingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    ++this->Count;
    this->Last = text ? text : "";
  }
  int Count = 0;
  std::string Last;
};

/**
 * Installs a CountingOutputWindow for the lifetime of the guard, and silences the logger's
 * copy on stderr (expected errors would only be noise there).
 */
class OutputCapture
{
public:
  OutputCapture()
    : Verbosity(vtkLogger::GetCurrentVerbosityCutoff())
  {
    vtkOutputWindow::SetInstance(this->Window);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~OutputCapture()
  {
    vtkOutputWindow::SetInstance(nullptr);
    vtkLogger::SetStderrVerbosity(this->Verbosity);
  }
  OutputCapture(const OutputCapture&) = delete;
  OutputCapture& operator=(const OutputCapture&) = delete;
  int Count() const { return this->Window->Count; }
  const std::string& Last() const { return this->Window->Last; }

private:
  vtkNew<CountingOutputWindow> Window;
  vtkLogger::Verbosity Verbosity;
};

#ifdef SDFTRACE_TEST_OUTPUT_DIR
/** A file named name in the folder the tests write to (SDFTRACE_TEST_OUTPUT_DIR). */
inline std::string OutputPath(const std::string& name)
{
  return std::string(SDFTRACE_TEST_OUTPUT_DIR) + "/" + name;
}

/** The folder name in the test output folder, emptied (created when missing). */
inline std::filesystem::path FreshOutputDirectory(const std::string& name)
{
  const std::filesystem::path dir = std::filesystem::path(SDFTRACE_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
#endif

/** The text of each ```json block of the Markdown file at path, in order. */
inline std::vector<std::string> JsonBlocks(const std::filesystem::path& path)
{
  std::ifstream in(path);
  std::vector<std::string> blocks;
  std::string line;
  bool inBlock = false;
  while (std::getline(in, line))
  {
    if (!inBlock && line.rfind("```json", 0) == 0)
    {
      inBlock = true;
      blocks.emplace_back();
    }
    else if (inBlock && line.rfind("```", 0) == 0)
    {
      inBlock = false;
    }
    else if (inBlock)
    {
      blocks.back() += line + "\n";
    }
  }
  return blocks;
}

/** The whole content of the file at path ("" when it cannot be read). */
inline std::string ReadText(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/** The names in dir, sorted. */
inline std::vector<std::string> Listing(const std::filesystem::path& dir)
{
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
  {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/**
 * A file-size limit (RLIMIT_FSIZE) for one scope, with SIGXFSZ ignored: writes beyond it
 * fail with EFBIG as on a full disk instead of ending the process. Restores both.
 */
class FileSizeLimit
{
public:
  explicit FileSizeLimit(rlim_t bytes)
  {
    getrlimit(RLIMIT_FSIZE, &this->Saved);
    this->SavedHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = this->Saved;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit()
  {
    setrlimit(RLIMIT_FSIZE, &this->Saved);
    std::signal(SIGXFSZ, this->SavedHandler);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

private:
  rlimit Saved{};
  void (*SavedHandler)(int) = nullptr;
};

/** Whether something exists at path. */
inline bool FileExists(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

}

#endif
