// Bad inputs of the scene readers (vtkSDFScene, vtkSDFSceneIO) and of parameter
// expressions: huge and endless files, long strings, long and deeply nested expressions,
// deeply nested JSON, bytes that are not UTF-8. Each is a clear error (or a correct
// result), quickly, and never a crash; and a grid's and blobs' own JSON keys.
#include "vtkFieldData.h"
#include "vtkSmartPointer.h"

#include "SDFTestUtilities.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneIO.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

namespace
{
namespace fs = std::filesystem;
using NodePtr = vtkSmartPointer<vtkSDFNode>;
using sdftest::ErrorCatcher;

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

NodePtr Read(const std::string& json, std::string& error, vtkFieldData* arrays = nullptr)
{
  NodePtr n;
  n.TakeReference(vtkSDFSceneIO::ReadNode(json, error, "/sdf", 0.0, arrays));
  return n;
}

// Occurrences of `part` in `s`.
size_t CountOf(const std::string& s, const std::string& part)
{
  size_t n = 0;
  for (size_t at = s.find(part); at != std::string::npos; at = s.find(part, at + part.size()))
  {
    ++n;
  }
  return n;
}

// Whether s is valid UTF-8 (what Python's str needs).
bool IsUTF8(const std::string& s)
{
  for (size_t i = 0; i < s.size();)
  {
    const auto c = static_cast<unsigned char>(s[i]);
    const size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size())
    {
      return false;
    }
    for (size_t k = 1; k < n; ++k)
    {
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 2)
      {
        return false;
      }
    }
    i += n;
  }
  return true;
}

fs::path TemporaryFile(const std::string& name, const std::string& text)
{
  const fs::path path = fs::temp_directory_path() / ("sdftrace-limits-" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string Nested(int depth, const std::string& inner)
{
  return std::string(static_cast<size_t>(depth), '[') + inner +
    std::string(static_cast<size_t>(depth), ']');
}
}

//------------------------------------------------------------------------------
// A file over the cap is refused from its size, unread: 2 GB (sparse) take no time.
TEST(SDFSceneLimits, HugeFileIsRefusedUnread)
{
  const fs::path path = fs::temp_directory_path() / "sdftrace-limits-huge.json";
  {
    std::ofstream(path, std::ios::binary) << R"J({"sdf": {"type": "sphere"}})J";
  }
  fs::resize_file(path, std::uintmax_t(2) << 30);
  vtkNew<vtkSDFScene> scene;
  ErrorCatcher errors(scene);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(scene->ReadFromFile(path.string().c_str()));
  EXPECT_LT(Seconds(start), 1.0);
  const std::string error = scene->GetLastError();
  EXPECT_EQ(error,
    path.string() +
      ": 2147483648 bytes, more than the 67108864 bytes (64 MiB) a scene file may have");
  EXPECT_EQ(scene->GetMaximumFileSize(), 67108864);
  EXPECT_EQ(errors.Count(), 1u);
  fs::remove(path);
}

// An endless device is read one byte past the cap, then refused.
TEST(SDFSceneLimits, EndlessFileIsRefused)
{
  if (!fs::exists("/dev/zero"))
  {
    GTEST_SKIP() << "no /dev/zero";
  }
  vtkNew<vtkSDFScene> scene;
  ErrorCatcher errors(scene);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(scene->ReadFromFile("/dev/zero"));
  EXPECT_LT(Seconds(start), 5.0);
  EXPECT_STREQ(scene->GetLastError(),
    "/dev/zero: more than the 67108864 bytes (64 MiB) a scene file may have");
}

// Every way ReadFromFile() fails names the file once, in GetLastError() and in the error
// event alike.
TEST(SDFSceneLimits, FileErrorsNameTheFileOnce)
{
  const fs::path dir = fs::temp_directory_path();
  const std::vector<fs::path> files = { TemporaryFile("bad-node.json",
                                          R"J({"sdf": {"type": "sphere", "radius": -1}})J"),
    TemporaryFile("bad-syntax.json", "{\"sdf\": "), TemporaryFile("empty.json", ""),
    TemporaryFile("bad-key.json", R"J({"sdf": {"type": "sphere"}, "camra": {}})J"),
    dir / "sdftrace-limits-missing.json", dir };
  for (const fs::path& file : files)
  {
    vtkNew<vtkSDFScene> scene;
    ErrorCatcher errors(scene);
    const std::string name = file.string();
    EXPECT_FALSE(scene->ReadFromFile(name.c_str())) << name;
    EXPECT_EQ(CountOf(scene->GetLastError(), name), 1u) << scene->GetLastError();
    ASSERT_EQ(errors.Count(), 1u) << name;
    EXPECT_EQ(CountOf(errors.Messages[0], name), 1u) << errors.Messages[0];
    if (file != dir)
    {
      fs::remove(file);
    }
  }
}

//------------------------------------------------------------------------------
// Values echoed in error messages are excerpts: the first 60 characters and "...".
TEST(SDFSceneLimits, LongValuesAreQuotedShort)
{
  const std::string megabyte(1 << 20, 'a');
  const std::string excerpt = std::string(60, 'a') + "...";
  struct Case
  {
    std::string Json;
    std::string Expected;
  };
  const Case cases[] = {
    { "{\"sdf\": {\"type\": \"" + megabyte + "\"}}", "/sdf: unknown node type '" + excerpt + "'" },
    { "{\"sdf\": {\"type\": \"sphere\", \"" + megabyte + "\": 1}}",
      "/sdf/" + excerpt + ": unknown parameter '" + excerpt + "' for sphere" },
    { "{\"sdf\": {\"type\": \"sphere\", \"radius\": \"" + megabyte + "\"}}",
      "/sdf/radius: invalid expression '" + excerpt + "': 1048576 characters, more than the " +
        "1024 an expression may have" },
    { "{\"sdf\": {\"type\": \"grid\", \"" + megabyte + "\": 1}}",
      "/sdf/" + excerpt + ": unknown parameter '" + excerpt + "' for grid" },
    { "{\"" + megabyte + "\": 1, \"sdf\": {\"type\": \"sphere\"}}",
      "/" + excerpt + ": unknown scene key '" + excerpt + "'" },
    // A syntax error inside a long string quotes what was read of it, from its quote.
    { "{\"sdf\": {\"type\": \"" + megabyte + "\x01\"}}",
      "last read: '\"" + std::string(59, 'a') + "...'" },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkSDFScene> scene;
    ErrorCatcher errors(scene);
    EXPECT_FALSE(scene->ReadFromString(c.Json));
    const std::string error = scene->GetLastError();
    EXPECT_LT(error.size(), 400u) << error.substr(0, 400);
    EXPECT_NE(error.find(c.Expected), std::string::npos)
      << "expected: " << c.Expected << "\ngot:      " << error.substr(0, 400);
  }
  vtkNew<vtkSDFScene> scene;
  ErrorCatcher sceneErrors(scene);
  EXPECT_FALSE(scene->SetSection(megabyte.c_str(), "{}"));
  EXPECT_EQ(std::string(scene->GetLastError()),
    "SetSection: '" + excerpt +
      "' is not a scene section (camera, lights, material, coloring, render or props)");
  // Expressions set through the API are quoted short too.
  vtkNew<vtkSDFSphere> sphere;
  ErrorCatcher errors(sphere);
  EXPECT_FALSE(sphere->SetParameterExpression("radius", 0, ("1+" + megabyte).c_str()));
  ASSERT_EQ(errors.Count(), 1u);
  EXPECT_LT(errors.Messages[0].size(), 400u);
  EXPECT_NE(errors.Messages[0].find("sphere.radius: '1+" + std::string(58, 'a') +
              "...' has 1048578 characters, more than the 1024 an expression may have"),
    std::string::npos)
    << errors.Messages[0].substr(0, 400);
}

//------------------------------------------------------------------------------
// 100,000 terms or nested parentheses: refused at once, not parsed (vtkFunctionParser
// recurses per term); up to the limit an expression gives its correct value.
TEST(SDFSceneLimits, LongExpressionsAreRefusedQuickly)
{
  std::string terms = "t";
  for (int i = 1; i < 100000; ++i)
  {
    terms += "+t";
  }
  const std::string parentheses = std::string(100000, '(') + "t" + std::string(100000, ')');
  for (const std::string& expression : { terms, parentheses })
  {
    const auto start = std::chrono::steady_clock::now();
    std::string error;
    NodePtr n = Read("{\"type\": \"sphere\", \"radius\": \"" + expression + "\"}", error);
    EXPECT_FALSE(n);
    EXPECT_NE(error.find("an expression may have"), std::string::npos) << error;
    vtkNew<vtkSDFSphere> sphere;
    ErrorCatcher errors(sphere);
    EXPECT_FALSE(sphere->SetParameterExpression("radius", 0, expression.c_str()));
    EXPECT_TRUE(errors.Contains("more than the 1024 an expression may have")) << errors.All();
    EXPECT_LT(Seconds(start), 2.0);
  }
  // 512 terms (1023 characters) and 500 nested parentheses read, with their values.
  std::string within = "t";
  for (int i = 1; i < 512; ++i)
  {
    within += "+t";
  }
  std::string error;
  NodePtr n;
  n.TakeReference(vtkSDFSceneIO::ReadNode(
    "{\"type\": \"sphere\", \"radius\": \"" + within + "\"}", error, "/sdf", 0.5));
  ASSERT_TRUE(n) << error;
  EXPECT_DOUBLE_EQ(n->GetParameter("radius"), 256.0);
  const std::string deep = std::string(500, '(') + "t+1" + std::string(500, ')');
  n.TakeReference(vtkSDFSceneIO::ReadNode(
    "{\"type\": \"sphere\", \"radius\": \"" + deep + "\"}", error, "/sdf", 0.5));
  ASSERT_TRUE(n) << error;
  EXPECT_DOUBLE_EQ(n->GetParameter("radius"), 1.5);
}

//------------------------------------------------------------------------------
// nlohmann/json parses and frees a million nested arrays without recursion, but copying
// and printing a value recurse per level: whole scenes (which keep and print their
// sections) refuse text nested deeper than 1024 levels; a node read alone takes any
// nesting.
TEST(SDFSceneLimits, DeepJSONNestingIsAnError)
{
  const int depth = 200000;
  const std::string deep = Nested(depth, "1");
  const std::string scenes[] = {
    "{\"sdf\": {\"type\": \"sphere\", \"radius\": " + deep + "}}",
    "{\"sdf\": {\"type\": \"sphere\"}, \"coloring\": {\"colorSDF\": " + deep + "}}",
    "{\"sdf\": {\"type\": \"sphere\"}, \"props\": " + deep + "}",
    "{\"sdf\": " + deep + "}",
  };
  for (const std::string& text : scenes)
  {
    vtkNew<vtkSDFScene> scene;
    ErrorCatcher errors(scene);
    EXPECT_FALSE(scene->ReadFromString(text));
    EXPECT_NE(
      std::string(scene->GetLastError()).find("JSON nested deeper than 1024 levels at byte"),
      std::string::npos)
      << scene->GetLastError();
  }
  vtkNew<vtkSDFScene> scene;
  ErrorCatcher errors(scene);
  EXPECT_FALSE(scene->SetSection("props", deep));
  EXPECT_EQ(vtkSDFSceneIO::FormatJSON(deep), deep);
  // 1024 levels are fine, 1025 are not.
  EXPECT_TRUE(scene->SetSection("props", Nested(1024, "")));
  EXPECT_FALSE(scene->SetSection("props", Nested(1025, "")));
  EXPECT_STREQ(scene->GetLastError(), "/props: JSON nested deeper than 1024 levels at byte 1025");
  // Node JSON alone: the reader looks only as deep as the node it expects.
  for (const int d : { 100000, 1000000 })
  {
    std::string error;
    EXPECT_FALSE(Read("{\"type\": \"sphere\", \"radius\": " + Nested(d, "1") + "}", error));
    EXPECT_EQ(error, "/sdf/radius: expected a number or an expression string, got an array");
    EXPECT_FALSE(Read(Nested(d, ""), error));
    EXPECT_EQ(error, "/sdf: expected a node object, got an array");
  }
}

//------------------------------------------------------------------------------
// Bytes that are not UTF-8 (in the file, in its name) reach GetLastError() as \xNN, so
// that Python gets a str.
TEST(SDFSceneLimits, ErrorsAreValidUTF8)
{
  const fs::path file = TemporaryFile("latin1-\xE9.json", "{\"sdf\": {\"type\": \"sph\xE9re\"}}");
  vtkNew<vtkSDFScene> scene;
  ErrorCatcher errors(scene);
  EXPECT_FALSE(scene->ReadFromFile(file.string().c_str()));
  const std::string error = scene->GetLastError();
  EXPECT_TRUE(IsUTF8(error)) << error;
  EXPECT_NE(
    error.find("sdftrace-limits-latin1-\\xE9.json: invalid JSON at byte 23"), std::string::npos)
    << error;
  EXPECT_NE(error.find("last read: '\"sph\\xE9r'"), std::string::npos) << error;
  ASSERT_EQ(errors.Count(), 1u);
  EXPECT_TRUE(IsUTF8(errors.Messages[0])) << errors.Messages[0];
  std::string nodeError;
  EXPECT_FALSE(Read("{\"type\": \"sph\xE9re\"}", nodeError));
  EXPECT_TRUE(IsUTF8(nodeError)) << nodeError;
  // Valid UTF-8 is kept as it is.
  EXPECT_FALSE(scene->ReadFromString("{\"sdf\": {\"type\": \"sph\xC3\xA9re\"}}"));
  EXPECT_STREQ(
    scene->GetLastError(), "/sdf: unknown node type 'sph\xC3\xA9re' (did you mean 'sphere'?)");
  fs::remove(file);
}

//------------------------------------------------------------------------------
// A grid's "field" is the grid's own JSON: it names the field arrays that hold the values.
TEST(SDFSceneLimits, GridJSONNamesItsFieldArrays)
{
  auto grid = sdftest::SphereGrid(sdftest::dvec3(0.0), 0.8, 1.2, 9);
  grid->SetFieldName("SDFGrid0");
  vtkNew<vtkFieldData> arrays;
  ASSERT_TRUE(grid->WriteFieldArrays(arrays));
  grid->SetColor(1, 0, 0);
  const std::string text = vtkSDFSceneIO::WriteNode(grid);
  EXPECT_EQ(
    text, "{\n  \"type\": \"grid\",\n  \"field\": \"SDFGrid0\",\n  \"color\": [1, 0, 0]\n}\n");
  std::string error;
  const std::string json = R"J({"type": "grid", "field": "SDFGrid0"})J";
  NodePtr back = Read(json, error, arrays);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(
    vtkSDFSceneIO::WriteNode(back), "{\n  \"type\": \"grid\",\n  \"field\": \"SDFGrid0\"\n}\n");
  double p[3] = { 0.0, 0.0, 0.0 };
  EXPECT_NEAR(back->EvaluateFunction(p), -0.8, 0.05);
  const std::pair<std::string, std::string> faults[] = {
    { R"J({"type": "grid"})J", "/sdf/field: grid needs a \"field\" string naming its arrays" },
    { R"J({"type": "grid", "field": 3})J",
      "/sdf/field: grid needs a \"field\" string naming its arrays" },
    { R"J({"type": "grid", "field": "SDFGrid0", "color": [1, 0, 0]})J",
      "/sdf/color: unknown parameter 'color' for grid" },
    { R"J({"type": "grid", "fild": "SDFGrid0"})J", "/sdf/fild: unknown parameter 'fild' for grid" },
    { R"J({"type": "grid", "child": {"type": "sphere"}, "field": "SDFGrid0"})J",
      "/sdf/child: unknown parameter 'child' for grid" },
    { R"J({"type": "grid", "field": "Other"})J", "/sdf/field: " },
  };
  for (const auto& fault : faults)
  {
    EXPECT_FALSE(Read(fault.first, error, arrays)) << fault.first;
    EXPECT_EQ(error.compare(0, fault.second.size(), fault.second), 0)
      << fault.first << "\nexpected: " << fault.second << "\ngot:      " << error;
  }
  EXPECT_FALSE(Read(json, error));
  EXPECT_EQ(error, "/sdf: a grid node can only be read with the field data that holds its values");
  // A long field name is quoted short.
  const std::string megabyte(1 << 20, 'f');
  EXPECT_FALSE(Read("{\"type\": \"grid\", \"field\": \"" + megabyte + "\"}", error, arrays));
  EXPECT_LT(error.size(), 400u) << error.substr(0, 400);
  EXPECT_EQ(
    error.compare(0, 98, "/sdf/field: grid field '" + std::string(60, 'f') + "...': the data"), 0)
    << error.substr(0, 400);
}

// Blobs' "centers" are the blobs' own JSON, listed in "did you mean" hints.
TEST(SDFSceneLimits, BlobsJSONListsItsCentres)
{
  std::string error;
  EXPECT_FALSE(Read(R"J({"type": "blobs", "centres": [[0, 0, 0]]})J", error));
  EXPECT_EQ(error, "/sdf/centres: unknown parameter 'centres' for blobs (did you mean 'centers'?)");
  EXPECT_FALSE(Read(R"J({"type": "blobs", "centers": 3})J", error));
  EXPECT_EQ(error, "/sdf/centers: expected an array of centres [x, y, z], got a number");
  NodePtr n =
    Read(R"J({"type": "blobs", "threshold": -0.5, "centers": [[0, 0, 0], [1, "t", 2]]})J", error);
  ASSERT_TRUE(n) << error;
  EXPECT_EQ(vtkSDFSceneIO::WriteNode(n),
    "{\n  \"type\": \"blobs\",\n  \"threshold\": -0.5,\n  \"centers\": [\n    [0, 0, 0],\n"
    "    [1, \"t\", 2]\n  ]\n}\n");
}
