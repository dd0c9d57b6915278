#include "vtkSDFScene.h"

#include "vtkObjectFactory.h"
#include "vtkSDFAtomicFile.h"
#include "vtkSDFJSON.h"
#include "vtkSDFNode.h"
#include "vtkSDFNodeReader.h"
#include "vtkSDFSceneIO.h"
#include "vtkSDFText.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkSDFScene);

namespace
{
using sdftrace::json::Json;
using sdftrace::json::Member;
using sdftrace::json::TypeName;

// The world sections in the order a scene file lists them.
const char* const SectionNames[] = { "camera", "lights", "material", "coloring", "render",
  "props" };

// Makes `slot`, a node held (registered) by `owner`, hold `node` instead, set to the
// owner's time; false when it already did.
bool HoldNode(vtkObject* owner, vtkSDFNode*& slot, vtkSDFNode* node, double time)
{
  if (node == slot)
  {
    return false;
  }
  vtkSDFNode* old = slot;
  slot = node;
  if (node)
  {
    node->Register(owner);
    node->SetTime(time);
  }
  if (old)
  {
    old->UnRegister(owner);
  }
  return true;
}

// Reads the scene file at path whole, refusing one over `cap` bytes before reading it (a
// regular file) or after reading one byte past it (a device or pipe, e.g. /dev/zero).
// Empty on success, else the reason.
std::string ReadText(const char* path, std::uintmax_t cap, std::string& text)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    return "is a directory, not a scene file";
  }
  const std::string limit = "the " + std::to_string(cap) + " bytes (" + std::to_string(cap >> 20) +
    " MiB) a scene file may have";
  const std::uintmax_t size = fs::is_regular_file(path, ec) ? fs::file_size(path, ec) : 0;
  if (!ec && size > cap)
  {
    return std::to_string(size) + " bytes, more than " + limit;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot read the scene file";
  }
  text.clear();
  char buffer[65536];
  while (in && text.size() <= cap)
  {
    in.read(buffer, sizeof(buffer));
    text.append(buffer, static_cast<size_t>(in.gcount()));
  }
  if (in.bad())
  {
    return "cannot read the scene file";
  }
  if (text.size() > cap)
  {
    return "more than " + limit;
  }
  return text.empty() ? "the file is empty" : std::string();
}

// What a scene document holds once read: the parts Core knows and the sections as given.
struct Document
{
  vtkSmartPointer<vtkSDFNode> SDF;
  vtkSmartPointer<vtkSDFNode> ColorSDF;
  double Time = 0.0;
  Json Sections = Json::object();
};

// The colorSDF of a "coloring" section, when it is an object that has one.
bool ReadColorSDF(
  const Json& coloring, double time, vtkSmartPointer<vtkSDFNode>& node, std::string& error)
{
  node = nullptr;
  if (!coloring.is_object() || !coloring.contains("colorSDF"))
  {
    return true;
  }
  node = sdftrace::ReadNodeTree(coloring["colorSDF"], "/coloring/colorSDF", time, nullptr, error);
  return node != nullptr;
}

bool ReadDocument(const Json& root, Document& doc, std::string& error)
{
  if (!root.is_object())
  {
    error = "(root): expected a scene object, got " + TypeName(root);
    return false;
  }
  for (auto it = root.begin(); it != root.end(); ++it)
  {
    if (it.key() != "sdf" && it.key() != "time" && !vtkSDFScene::IsSectionName(it.key().c_str()))
    {
      error = Member("", it.key()) + ": unknown scene key '" + sdftrace::Excerpt(it.key()) +
        "' (expected sdf, time, camera, lights, material, coloring, render or props)";
      return false;
    }
  }
  if (root.contains("time"))
  {
    // JSON numbers are finite: the parser refuses anything else.
    if (!root["time"].is_number())
    {
      error = "/time: expected a finite number, got " + TypeName(root["time"]);
      return false;
    }
    doc.Time = root["time"].get<double>();
  }
  if (!root.contains("sdf"))
  {
    error = "/sdf: missing: a scene needs an \"sdf\" node";
    return false;
  }
  doc.SDF = sdftrace::ReadNodeTree(root["sdf"], "/sdf", doc.Time, nullptr, error);
  if (!doc.SDF)
  {
    return false;
  }
  for (const char* name : SectionNames)
  {
    if (root.contains(name))
    {
      doc.Sections[name] = root[name];
    }
  }
  return !doc.Sections.contains("coloring") ||
    ReadColorSDF(doc.Sections["coloring"], doc.Time, doc.ColorSDF, error);
}

// Parses scene text into doc; false and `error` on failure.
bool ParseScene(const std::string& text, Document& doc, std::string& error)
{
  Json root;
  if (!sdftrace::json::Parse(text, root, error))
  {
    return false;
  }
  try
  {
    return ReadDocument(root, doc, error);
  }
  catch (const std::exception& e)
  {
    // Types are checked before every access; this only guards against the unforeseen.
    error = std::string("(root): ") + e.what();
    return false;
  }
}
}

struct vtkSDFScene::Internals
{
  Json Sections = Json::object();
  std::string LastError;

  // Makes `scene` hold what `doc` read: its time, its trees and its sections.
  static bool Adopt(vtkSDFScene* scene, const Document& doc)
  {
    scene->Time = doc.Time;
    scene->SetSDF(doc.SDF);
    scene->SetColorSDF(doc.ColorSDF);
    scene->Internal->Sections = doc.Sections;
    scene->Internal->LastError.clear();
    scene->Modified();
    return true;
  }
};

//------------------------------------------------------------------------------
vtkSDFScene::vtkSDFScene()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkSDFScene::~vtkSDFScene()
{
  this->SetSDF(nullptr);
  this->SetColorSDF(nullptr);
}

//------------------------------------------------------------------------------
bool vtkSDFScene::Fail(const std::string& message)
{
  // File names and JSON syntax errors may quote bytes that are not UTF-8; Python would
  // then get bytes instead of a str.
  this->Internal->LastError = sdftrace::ValidUTF8(message);
  vtkErrorMacro(<< this->Internal->LastError);
  return false;
}

const char* vtkSDFScene::GetLastError()
{
  return this->Internal->LastError.c_str();
}

//------------------------------------------------------------------------------
bool vtkSDFScene::ReadFromString(const std::string& json)
{
  Document doc;
  std::string error;
  if (!ParseScene(json, doc, error))
  {
    return this->Fail(error);
  }
  return Internals::Adopt(this, doc);
}

//------------------------------------------------------------------------------
bool vtkSDFScene::ReadFromFile(const char* path)
{
  namespace fs = std::filesystem;
  if (!path || !*path)
  {
    return this->Fail("ReadFromFile: no file name given");
  }
  std::string text;
  const std::string unread = vtkSDFScene::ReadSceneText(path, text);
  if (!unread.empty())
  {
    return this->Fail(std::string(path) + ": " + unread);
  }
  std::error_code ec;
  Document doc;
  std::string error;
  if (!ParseScene(text, doc, error))
  {
    return this->Fail(std::string(path) + ": " + error);
  }
  const fs::path directory = fs::absolute(fs::path(path), ec).parent_path();
  this->BaseDirectory = (ec ? fs::path(path).parent_path() : directory).lexically_normal().string();
  return Internals::Adopt(this, doc);
}

//------------------------------------------------------------------------------
std::string vtkSDFScene::ReadSceneText(const char* path, std::string& text)
{
  return ReadText(path, static_cast<std::uintmax_t>(vtkSDFScene::GetMaximumFileSize()), text);
}

//------------------------------------------------------------------------------
std::string vtkSDFScene::WriteToString()
{
  Json root = Json::object();
  if (this->SDF)
  {
    root["sdf"] = Json::parse(vtkSDFSceneIO::WriteNode(this->SDF));
  }
  root["time"] = sdftrace::json::NumberJson(this->Time);
  for (const char* name : SectionNames)
  {
    const bool coloring = std::strcmp(name, "coloring") == 0;
    if (!this->Internal->Sections.contains(name) && !(coloring && this->ColorSDF))
    {
      continue;
    }
    Json section =
      this->Internal->Sections.contains(name) ? this->Internal->Sections[name] : Json::object();
    // The colour SDF is written as it is now, in its place in the section.
    if (coloring && section.is_object())
    {
      if (this->ColorSDF)
      {
        section["colorSDF"] = Json::parse(vtkSDFSceneIO::WriteNode(this->ColorSDF));
      }
      else
      {
        section.erase("colorSDF");
      }
    }
    root[name] = section;
  }
  return vtkSDFSceneIO::FormatJSON(root.dump(-1, ' ', false, Json::error_handler_t::replace));
}

//------------------------------------------------------------------------------
bool vtkSDFScene::WriteToFile(const char* path)
{
  if (!path || !*path)
  {
    return this->Fail("WriteToFile: no file name given");
  }
  if (!this->SDF)
  {
    return this->Fail(std::string(path) + ": the scene has no sdf node; nothing written");
  }
  const std::string text = this->WriteToString();
  std::string why;
  if (!vtkSDFAtomicFile::WriteBytes(text.data(), text.size(), path, why))
  {
    return this->Fail(std::string(path) + ": cannot write the file: " + why);
  }
  this->Internal->LastError.clear();
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFScene::IsSectionName(const char* name)
{
  return name &&
    std::any_of(std::begin(SectionNames), std::end(SectionNames),
      [name](const char* s) { return std::strcmp(s, name) == 0; });
}

std::string vtkSDFScene::GetSection(const char* name)
{
  if (!IsSectionName(name) || !this->Internal->Sections.contains(name))
  {
    return std::string();
  }
  Json section = this->Internal->Sections[name];
  if (std::strcmp(name, "coloring") == 0 && section.is_object() && this->ColorSDF)
  {
    section["colorSDF"] = Json::parse(vtkSDFSceneIO::WriteNode(this->ColorSDF));
  }
  return section.dump(-1, ' ', false, Json::error_handler_t::replace);
}

bool vtkSDFScene::SetSection(const char* name, const std::string& json)
{
  if (!IsSectionName(name))
  {
    return this->Fail(std::string("SetSection: '") + (name ? sdftrace::Excerpt(name) : "(null)") +
      "' is not a scene section (camera, lights, material, coloring, render or props)");
  }
  const bool coloring = std::strcmp(name, "coloring") == 0;
  if (json.empty())
  {
    this->Internal->Sections.erase(name);
    if (coloring)
    {
      this->SetColorSDF(nullptr);
    }
    this->Modified();
    return true;
  }
  Json section;
  std::string error;
  vtkSmartPointer<vtkSDFNode> colorSDF;
  if (!sdftrace::json::Parse(json, section, error))
  {
    return this->Fail(Member("", name) + ": " + error);
  }
  if (coloring && !ReadColorSDF(section, this->Time, colorSDF, error))
  {
    return this->Fail(error); // names /coloring/colorSDF already
  }
  if (coloring)
  {
    this->SetColorSDF(colorSDF);
  }
  this->Internal->Sections[name] = section;
  this->Internal->LastError.clear();
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
std::string vtkSDFScene::GetFullPath(const std::string& path)
{
  const std::filesystem::path p(path);
  if (p.empty() || p.is_absolute() || this->BaseDirectory.empty())
  {
    return path;
  }
  return (std::filesystem::path(this->BaseDirectory) / p).lexically_normal().string();
}

//------------------------------------------------------------------------------
void vtkSDFScene::SetSDF(vtkSDFNode* node)
{
  if (HoldNode(this, this->SDF, node, this->Time))
  {
    this->Modified();
  }
}

void vtkSDFScene::SetColorSDF(vtkSDFNode* node)
{
  if (HoldNode(this, this->ColorSDF, node, this->Time))
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkSDFScene::SetTime(double t)
{
  if (this->SDF)
  {
    this->SDF->SetTime(t);
  }
  if (this->ColorSDF)
  {
    this->ColorSDF->SetTime(t);
  }
  if (this->Time != t)
  {
    this->Time = t;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkSDFScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "BaseDirectory: " << this->BaseDirectory << "\n";
  os << indent << "SDF: " << (this->SDF ? this->SDF->GetNodeType() : "(none)") << "\n";
  os << indent << "ColorSDF: " << (this->ColorSDF ? this->ColorSDF->GetNodeType() : "(none)")
     << "\n";
  os << indent << "Sections:";
  for (auto it = this->Internal->Sections.begin(); it != this->Internal->Sections.end(); ++it)
  {
    os << " " << it.key();
  }
  os << "\n" << indent << "LastError: " << this->Internal->LastError << "\n";
}
