// sdftraceIO.cxx -- see sdftraceIO.h.
#include "sdftraceIO.h"

#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>

namespace sdftrace_cli
{
namespace
{
void CannotWrite(const std::string& target, const std::string& why)
{
  std::cerr << "sdftrace: cannot write '" << Excerpt(target) << "'"
            << (why.empty() ? "" : ": " + why) << "\n";
}

// vtkXMLWriter writes to its protected Stream instead of a file when that is set (see
// vtkXMLWriter::OpenStream); a pointer to the member, formed through a subclass, reaches
// it on any XML writer. The class is never instantiated.
class XMLStreamAccess : public vtkXMLWriter
{
public:
  static void Set(vtkXMLWriter* writer, std::ostream* os)
  {
    writer->*(&XMLStreamAccess::Stream) = os;
  }
};

void WatchOnce(vtkAlgorithm* a, ErrorCounter& errors)
{
  if (!a->HasObserver(vtkCommand::ErrorEvent))
  {
    errors.WatchAlgorithm(a);
  }
}
}

//------------------------------------------------------------------------------
double NowMs()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

//------------------------------------------------------------------------------
std::string Extension(const std::string& path)
{
  std::string e = vtksys::SystemTools::GetFilenameLastExtension(path);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

//------------------------------------------------------------------------------
std::string Excerpt(const std::string& s, size_t keep)
{
  if (s.size() <= keep)
  {
    return s;
  }
  return s.substr(0, keep) + "... (" + std::to_string(s.size() - keep) + " more characters)";
}

void ErrorCounter::Callback(vtkObject*, unsigned long, void* self, void* data)
{
  ErrorCounter& counter = *static_cast<ErrorCounter*>(self);
  ++counter.Count;
  // VTK's messages may quote whole inputs (a corrupt file's strings, say): an excerpt.
  std::string text = Excerpt(data ? static_cast<const char*>(data) : "VTK error", 2000);
  for (const auto& name : counter.Names)
  {
    for (size_t at = text.find(name.first); at != std::string::npos;
         at = text.find(name.first, at + name.second.size()))
    {
      text.replace(at, name.first.size(), name.second);
    }
  }
  std::cerr << "sdftrace: " << text << "\n";
}

bool AtomicFile::Said(bool ok)
{
  if (!ok)
  {
    CannotWrite(this->GetTarget(), this->GetError());
  }
  return ok;
}

//------------------------------------------------------------------------------
bool CheckWritable(const std::string& target)
{
  AtomicFile probe;
  return probe.Open(target); // the destructor removes it
}

bool WriteAtomically(vtkXMLWriter* writer, const std::string& target, ErrorCounter& errors)
{
  AtomicFile file;
  if (!file.Open(target))
  {
    return false;
  }
  WatchOnce(writer, errors);
  const int before = errors.Count;
  XMLStreamAccess::Set(writer, &file.GetStream());
  const int ok = writer->Write();
  XMLStreamAccess::Set(writer, nullptr);
  if (!ok || errors.Count != before || writer->GetErrorCode() != vtkErrorCode::NoError)
  {
    CannotWrite(target, std::string());
    return false;
  }
  return file.Commit();
}

bool WriteAtomically(vtkPNGWriter* writer, const std::string& target, ErrorCounter& errors)
{
  if (!CheckWritable(target))
  {
    return false;
  }
  WatchOnce(writer, errors);
  const int before = errors.Count;
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* png = writer->GetResult();
  if (errors.Count != before || writer->GetErrorCode() != vtkErrorCode::NoError || !png ||
    png->GetNumberOfValues() == 0)
  {
    CannotWrite(target, std::string());
    return false;
  }
  return WriteBytesAtomically(
    png->GetPointer(0), static_cast<size_t>(png->GetNumberOfValues()), target);
}

bool WriteBytesAtomically(const void* data, size_t size, const std::string& target)
{
  AtomicFile file;
  if (!file.Open(target))
  {
    return false;
  }
  file.Write(data, size);
  return file.Commit(static_cast<long long>(size));
}

bool WriteTextAtomically(const std::string& text, const std::string& target)
{
  return WriteBytesAtomically(text.data(), text.size(), target);
}

//------------------------------------------------------------------------------
bool WriteImageData(vtkImageData* image, const std::string& target, ErrorCounter& errors)
{
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetDataModeToBinary();
  return WriteAtomically(writer.Get(), target, errors);
}
}
