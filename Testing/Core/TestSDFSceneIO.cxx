// Tests of the JSON scene format: vtkSDFSceneIO (node trees), vtkSDFScene (whole scenes:
// trees, time and sections) and vtkSDFDefaultScene (the embedded default scene). Expected values
// are worked out by hand from the closed-form distances where they are simple.
#include "SDFTestNodes.h"
#include "SDFTestOutput.h"

#include "vtkLogger.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include "vtkSDFBlobs.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFNode.h"
#include "vtkSDFNodeFactory.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneIO.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifndef _WIN32
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace
{
namespace fs = std::filesystem;
using NodePtr = vtkSmartPointer<vtkSDFNode>;

using sdftest::OutputCapture;
using sdftest::ReadText;

NodePtr Read(const std::string& json, std::string& error, const std::string& path = "/sdf")
{
  NodePtr n;
  n.TakeReference(vtkSDFSceneIO::ReadNode(json, error, path, 0.0));
  return n;
}

double Eval(vtkSDFNode* n, double x, double y, double z)
{
  double p[3] = { x, y, z };
  return n->EvaluateFunction(p);
}

std::vector<std::string> NodeTypes()
{
  vtkNew<vtkStringArray> names;
  vtkSDFNodeFactory::GetNodeTypes(names);
  std::vector<std::string> out;
  for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
  {
    out.push_back(names->GetValue(i));
  }
  return out;
}

// A fresh directory under the test output directory.
fs::path TempDir(const std::string& name)
{
  return sdftest::FreshOutputDirectory("sceneio-" + name);
}

using sdftest::Listing;

// One example per node type (the same as in docs/scene-format.md), with time
// expressions and colours in some of them.
const std::map<std::string, std::string>& Examples()
{
  static const std::map<std::string, std::string> examples = {
    { "affine",
      R"J({"type": "affine", "row0": [1, 0, 0], "row1": [0, 2, 0], "row2": [0, 0, 1], "offset": [0, "0.5*t", 0], "child": {"type": "sphere"}})J" },
    { "bend",
      R"J({"type": "bend", "rate": 0.2, "child": {"type": "box", "size": [4, 0.5, 0.5]}})J" },
    { "blend",
      R"J({"type": "blend", "factor": "sin(t)*0.5+0.5", "children": [{"type": "roundedBox", "size": [6, 3, 3], "radius": 0.5}, {"type": "torus", "majorRadius": 5, "minorRadius": 3}]})J" },
    { "blobs",
      R"J({"type": "blobs", "threshold": -1, "centers": [[-1, 0, 0], ["0.8*sin(t)", 0, 0]], "color": [0.2, 0.6, 1]})J" },
    { "box", R"J({"type": "box", "center": [0, 0, 0], "size": [1, 2, 3]})J" },
    { "cappedCylinder", R"J({"type": "cappedCylinder", "radius": 1, "halfHeight": 2})J" },
    { "capsule",
      R"J({"type": "capsule", "pointA": [0, -1, 0], "pointB": [0, 1, 0], "radius": 0.5})J" },
    { "cone", R"J({"type": "cone", "halfHeight": 1, "radius1": 1, "radius2": 0.2})J" },
    { "cylinder", R"J({"type": "cylinder", "center": [0, 0, 0], "radius": 1})J" },
    { "difference",
      R"J({"type": "difference", "children": [{"type": "box"}, {"type": "sphere", "radius": 1.2}]})J" },
    { "ellipsoid", R"J({"type": "ellipsoid", "radii": [2, 1, 0.5]})J" },
    { "hexPrism",
      R"J({"type": "hexPrism", "center": [0, 1, 0], "radius": 0.5, "halfHeight": 1})J" },
    { "intersection",
      R"J({"type": "intersection", "children": [{"type": "sphere"}, {"type": "box"}]})J" },
    { "nonUniformScale",
      R"J({"type": "nonUniformScale", "factors": [2, 1, 0.5], "child": {"type": "sphere"}})J" },
    { "onion", R"J({"type": "onion", "thickness": 0.1, "child": {"type": "sphere"}})J" },
    { "plane", R"J({"type": "plane", "normal": [0, 1, 0], "offset": "0.5*sin(t)"})J" },
    { "rotate",
      R"J({"type": "rotate", "axis": [0, 0, 1], "angle": "45*t", "child": {"type": "box"}})J" },
    { "round", R"J({"type": "round", "radius": 0.2, "child": {"type": "box"}})J" },
    { "roundedBox", R"J({"type": "roundedBox", "size": [3, 20, 3], "radius": 0.5})J" },
    { "scale", R"J({"type": "scale", "factor": 2, "child": {"type": "torus"}})J" },
    { "smoothDifference",
      R"J({"type": "smoothDifference", "radius": 0.2, "children": [{"type": "box"}, {"type": "sphere", "radius": 1.2}]})J" },
    { "smoothIntersection",
      R"J({"type": "smoothIntersection", "radius": 0.3, "children": [{"type": "sphere"}, {"type": "box"}]})J" },
    { "smoothUnion",
      R"J({"type": "smoothUnion", "radius": 0.5, "children": [{"type": "sphere", "color": [1, 0, 0]}, {"type": "box", "center": [1, 0, 0]}]})J" },
    { "sphere",
      R"J({"type": "sphere", "center": [0, 5, 0], "radius": "3+0.5*sin(t)", "color": [1, 0, 0]})J" },
    { "torus", R"J({"type": "torus", "majorRadius": 5, "minorRadius": 3})J" },
    { "translate",
      R"J({"type": "translate", "offset": [0, 5, 0], "child": {"type": "sphere", "radius": 3}})J" },
    { "twist",
      R"J({"type": "twist", "rate": "sin(4*t)/10", "child": {"type": "roundedBox", "size": [3, 20, 3], "radius": 0.5}})J" },
    { "union", R"J({"type": "union", "children": [{"type": "sphere"}, {"type": "box"}]})J" },
  };
  return examples;
}

// Evaluates two trees at the same seeded random points and times.
void ExpectSameValues(vtkSDFNode* a, vtkSDFNode* b, const std::string& what)
{
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> coordinate(-8.0, 8.0);
  for (double t : { 0.0, 0.7, 2.5 })
  {
    a->SetTime(t);
    b->SetTime(t);
    for (int i = 0; i < 200; ++i)
    {
      double p[3] = { coordinate(random), coordinate(random), coordinate(random) };
      ASSERT_EQ(a->EvaluateFunction(p), b->EvaluateFunction(p))
        << what << " at t = " << t << ", (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    }
  }
}
}

//------------------------------------------------------------------------------
// Each type listed here has an example here and in the docs; a type the factory gains
// later is still round-tripped generically by RoundTripEveryParameter.
TEST(SDFSceneIO, EveryNodeTypeHasAnExample)
{
  const std::vector<std::string> types = NodeTypes();
  EXPECT_EQ(Examples().size(), types.size());
  for (const auto& example : Examples())
  {
    EXPECT_NE(std::find(types.begin(), types.end(), example.first), types.end())
      << "the factory does not know " << example.first;
  }
  for (const auto& type : types)
  {
    EXPECT_EQ(Examples().count(type), 1u) << type << " has no example";
  }
}

//------------------------------------------------------------------------------
TEST(SDFSceneIO, RoundTripEveryNodeType)
{
  OutputCapture output;
  for (const auto& example : Examples())
  {
    std::string error;
    NodePtr first = Read(example.second, error);
    ASSERT_TRUE(first) << example.first << ": " << error;
    EXPECT_STREQ(first->GetNodeType(), example.first.c_str());
    const std::string text = vtkSDFSceneIO::WriteNode(first);
    EXPECT_NE(text.find("\"type\": \"" + example.first + "\""), std::string::npos) << text;
    NodePtr second = Read(text, error);
    ASSERT_TRUE(second) << example.first << ": " << error << "\n" << text;
    EXPECT_EQ(vtkSDFSceneIO::WriteNode(second), text) << example.first;
    EXPECT_EQ(first->GetStructureKey(), second->GetStructureKey()) << example.first;
    ExpectSameValues(first, second, example.first);
  }
  EXPECT_EQ(output.Count(), 0) << output.Last();
}

//------------------------------------------------------------------------------
// The batched evaluation the filters and the CPU particles use gives, bit for bit, what
// the point-wise one gives: for every node type, the default scene, every batch length.
TEST(SDFNodes, BatchEvaluationEqualsPointwise)
{
  std::vector<std::pair<std::string, std::string>> trees(Examples().begin(), Examples().end());
  trees.emplace_back("default scene", vtkSDFDefaultScene::GetJSON());
  std::mt19937 random(777);
  std::uniform_real_distribution<float> coordinate(-12.0f, 12.0f);
  std::vector<glm::vec3> points(1000);
  for (glm::vec3& p : points)
  {
    p = glm::vec3(coordinate(random), coordinate(random), coordinate(random));
  }
  for (const auto& tree : trees)
  {
    std::string error;
    NodePtr node;
    if (tree.first == "default scene")
    {
      vtkSmartPointer<vtkSDFScene> scene;
      scene.TakeReference(vtkSDFDefaultScene::CreateScene());
      ASSERT_TRUE(scene);
      node = scene->GetSDF();
    }
    else
    {
      node = Read(tree.second, error);
    }
    ASSERT_TRUE(node) << tree.first << ": " << error;
    node->SetTime(0.7);
    node->Update();
    std::vector<float> many(points.size());
    node->EvaluateMany(points.data(), many.data(), points.size());
    for (int n : { 1, 7, 64, vtkSDFNode::MaximumBatchSize })
    {
      std::vector<float> batch(static_cast<size_t>(n));
      node->EvaluateBatch(points.data() + 3, batch.data(), n);
      for (int i = 0; i < n; ++i)
      {
        ASSERT_EQ(batch[i], node->Evaluate(points[i + 3])) << tree.first << ", n = " << n;
      }
    }
    for (size_t i = 0; i < points.size(); ++i)
    {
      ASSERT_EQ(many[i], node->Evaluate(points[i])) << tree.first << " at point " << i;
    }
  }
}

//------------------------------------------------------------------------------
// Every parameter of every type, set to a non-default value through the C++ API,
// survives writing and reading.
TEST(SDFSceneIO, RoundTripEveryParameter)
{
  for (const std::string& type : NodeTypes())
  {
    NodePtr node;
    node.TakeReference(vtkSDFNodeFactory::CreateNode(type.c_str()));
    ASSERT_TRUE(node) << type;
    if (auto* blobs = vtkSDFBlobs::SafeDownCast(node))
    {
      blobs->AddCenter(-1.0, 0.0, 0.0);
      blobs->AddCenter(1.0, 0.5, 0.0);
    }
    for (int i = 0; i < node->GetNumberOfParameters(); ++i)
    {
      const char* name = node->GetParameterName(i);
      const int constraint = node->GetParameterConstraint(i);
      for (int c = 0; c < node->GetParameterSize(i); ++c)
      {
        // The first candidate that satisfies the constraint; distinct per parameter, and
        // diagonally dominant should parameters form a matrix.
        for (double v :
          { 0.3 + 0.1 * c + 0.07 * i + (c == i % 3 ? 0.5 : 0.0), -0.75 - 0.1 * c, 1.25 + 0.1 * c })
        {
          if (vtkSDFNode::IsValidValue(constraint, v))
          {
            ASSERT_TRUE(node->SetParameterComponent(name, c, v)) << type << "." << name;
            break;
          }
        }
      }
    }
    const int children = std::max(node->GetMinimumNumberOfChildren(),
      node->GetMaximumNumberOfChildren() < 0 ? 3 : node->GetMaximumNumberOfChildren());
    for (int i = 0; i < children; ++i)
    {
      std::string error;
      NodePtr child =
        Read(R"J({"type": "sphere", "radius": 0.5, "center": [)J" + std::to_string(i) + ", 0, 0]}",
          error);
      node->AddChild(child);
    }
    node->SetColor(0.25, 0.5, 0.75);
    const std::string text = vtkSDFSceneIO::WriteNode(node);
    std::string error;
    NodePtr back = Read(text, error);
    ASSERT_TRUE(back) << type << ": " << error << "\n" << text;
    ASSERT_EQ(back->GetNumberOfParameters(), node->GetNumberOfParameters()) << type;
    for (int i = 0; i < node->GetNumberOfParameters(); ++i)
    {
      const char* name = node->GetParameterName(i);
      EXPECT_STREQ(back->GetParameterName(i), name);
      for (int c = 0; c < node->GetParameterSize(i); ++c)
      {
        EXPECT_EQ(back->GetParameter(name, c), node->GetParameter(name, c))
          << type << "." << name << "[" << c << "]";
      }
    }
    EXPECT_TRUE(back->GetHasColor());
    EXPECT_EQ(back->GetColor()[2], 0.75);
    EXPECT_EQ(back->GetNumberOfChildren(), children);
    EXPECT_EQ(vtkSDFSceneIO::WriteNode(back), text);
    ExpectSameValues(node, back, type);
  }
}

//------------------------------------------------------------------------------
TEST(SDFSceneIO, ExpressionsSurviveRoundTrip)
{
  std::string error;
  NodePtr twist = Read(R"J({"type": "twist", "rate": "sin(4*t)/10", "child": {"type": "sphere",
    "center": ["2*cos(t)", 0, "0.5"], "radius": "1+0.25*sin(t)"
}
})J",
    error);
  ASSERT_TRUE(twist) << error;
  const std::string text = vtkSDFSceneIO::WriteNode(twist);
  EXPECT_NE(text.find(R"J("rate": "sin(4*t)/10")J"), std::string::npos) << text;
  EXPECT_NE(text.find(R"J("center": ["2*cos(t)", 0, "0.5"])J"), std::string::npos) << text;
  NodePtr back = Read(text, error);
  ASSERT_TRUE(back) << error;
  EXPECT_STREQ(back->GetParameterExpression("rate", 0), "sin(4*t)/10");
  vtkSDFNode* sphere = back->GetChild(0);
  EXPECT_STREQ(sphere->GetParameterExpression("radius", 0), "1+0.25*sin(t)");
  EXPECT_STREQ(sphere->GetParameterExpression("center", 1), "");
  for (double t : { 0.0, 1.3, -2.0 })
  {
    back->SetTime(t);
    EXPECT_NEAR(back->GetParameter("rate"), std::sin(4 * t) / 10, 1e-12);
    EXPECT_NEAR(sphere->GetParameter("radius"), 1 + 0.25 * std::sin(t), 1e-12);
    EXPECT_NEAR(sphere->GetParameter("center", 0), 2 * std::cos(t), 1e-12);
    // On the twist axis the twist does nothing: the distance to the sphere's surface,
    // made a bound by the twist's constants (TwistValue at radius 0).
    const double cx = 2 * std::cos(t);
    const double expected = std::sqrt(cx * cx + 0.25) - (1 + 0.25 * std::sin(t));
    EXPECT_NEAR(Eval(back, 0, 0, 0),
      sdftest::TwistValue(expected, back->GetLocalLipschitz(), 0.0, std::sin(4 * t) / 10), 1e-5)
      << "t = " << t;
  }

  // Blobs: an expression in one centre component; two centres melt together as t
  // brings them close.
  NodePtr blobs = Read(Examples().at("blobs"), error);
  ASSERT_TRUE(blobs) << error;
  EXPECT_STREQ(blobs->GetParameterExpression("center1", 0), "0.8*sin(t)");
  const std::string blobsText = vtkSDFSceneIO::WriteNode(blobs);
  EXPECT_NE(blobsText.find(R"J("centers": [)J"), std::string::npos) << blobsText;
  EXPECT_NE(blobsText.find(R"J(["0.8*sin(t)", 0, 0])J"), std::string::npos) << blobsText;
  EXPECT_EQ(blobsText.find("center0"), std::string::npos) << blobsText;
  blobs->SetTime(1.0);
  double c[3];
  vtkSDFBlobs::SafeDownCast(blobs)->GetCenter(1, c);
  EXPECT_NEAR(c[0], 0.8 * std::sin(1.0), 1e-12);
}

//------------------------------------------------------------------------------
TEST(SDFSceneIO, ExpressionsAreCheckedAtTheGivenTime)
{
  std::string error;
  // A radius of t is not positive at t = 0 but is at t = 1.
  NodePtr n;
  n.TakeReference(
    vtkSDFSceneIO::ReadNode(R"J({"type": "sphere", "radius": "t"})J", error, "/sdf", 0.0));
  EXPECT_FALSE(n);
  EXPECT_NE(error.find("/sdf/radius: expression 't' gives 0 at t = 0"), std::string::npos) << error;
  n.TakeReference(
    vtkSDFSceneIO::ReadNode(R"J({"type": "sphere", "radius": "t"})J", error, "/sdf", 1.0));
  ASSERT_TRUE(n) << error;
  EXPECT_EQ(n->GetTime(), 1.0);
  EXPECT_NEAR(Eval(n, 0, 0, 0), -1.0, 1e-6);
}

//------------------------------------------------------------------------------
TEST(SDFSceneIO, WriterFormat)
{
  std::string error;
  NodePtr n = Read(Examples().at("translate"), error);
  ASSERT_TRUE(n) << error;
  EXPECT_EQ(vtkSDFSceneIO::WriteNode(n),
    "{\n"
    "  \"type\": \"translate\",\n"
    "  \"offset\": [0, 5, 0],\n"
    "  \"child\": {\n"
    "    \"type\": \"sphere\",\n"
    "    \"center\": [0, 0, 0],\n"
    "    \"radius\": 3\n"
    "  }\n"
    "}\n");
  EXPECT_EQ(vtkSDFSceneIO::FormatJSON(R"J({"b": [1, [2, 3]], "a": {}, "c": [], "d": 0.1})J"),
    "{\n  \"b\": [\n    1,\n    [2, 3]\n  ],\n  \"a\": {},\n  \"c\": [],\n  \"d\": 0.1\n}\n");
  EXPECT_EQ(vtkSDFSceneIO::FormatJSON("{not json"), "{not json");
  EXPECT_EQ(vtkSDFSceneIO::WriteNode(nullptr), "null\n");
}

//------------------------------------------------------------------------------
namespace
{
struct BadInput
{
  const char* Json;     // a whole scene
  const char* Expected; // a substring of the error: JSON pointer and message
};

// One case per class of fault. Node faults are given as the scene's "sdf".
const BadInput BadScenes[] = {
  // values
  { R"J({"sdf": {"type": "union", "children": [{"type": "sphere"}, {"type": "sphere", "radius": -1}]}})J",
    "/sdf/children/1/radius: must be a positive number, got -1" },
  { R"J({"sdf": {"type": "sphere", "radius": [1]}})J",
    "/sdf/radius: expected a number or an expression string" },
  { R"J({"sdf": {"type": "sphere", "radius": true}})J",
    "/sdf/radius: expected a number or an expression string, got a boolean" },
  { R"J({"sdf": {"type": "sphere", "radius": null}})J",
    "/sdf/radius: expected a number or an expression string, got null" },
  { R"J({"sdf": {"type": "sphere", "center": [0, 1]}})J",
    "/sdf/center: expected an array of 3 numbers or expression strings, got 2 items" },
  { R"J({"sdf": {"type": "sphere", "center": 1}})J",
    "/sdf/center: expected an array of 3 numbers or expression strings, got a number" },
  { R"J({"sdf": {"type": "sphere", "center": [0, {}, 0]}})J",
    "/sdf/center/1: expected a number or an expression string, got an object" },
  { R"J({"sdf": {"type": "blend", "factor": 1.5, "children": [{"type": "box"}, {"type": "sphere"}]}})J",
    "/sdf/factor: must be a number in [0, 1], got 1.5" },
  { R"J({"sdf": {"type": "rotate", "axis": [0, 0, 0], "child": {"type": "box"}}})J",
    "/sdf/axis: must not be the zero vector" },
  { R"J({"sdf": {"type": "plane", "normal": [0, 0, 0]}})J",
    "/sdf/normal: must not be the zero vector" },
  { R"J({"sdf": {"type": "sphere", "color": [1, 2, 0]}})J",
    "/sdf/color/1: must be a number in [0, 1], got 2" },
  { R"J({"sdf": {"type": "sphere", "color": [1, 0]}})J",
    "/sdf/color: expected an array of 3 numbers" },
  { R"J({"sdf": {"type": "sphere", "color": "red"}})J",
    "/sdf/color: expected an array of 3 numbers in [0, 1], got a string" },
  // expressions: bad syntax, unknown names, not finite, outside the constraint
  { R"J({"sdf": {"type": "twist", "rate": "sin(4*", "child": {"type": "sphere"}}})J",
    "/sdf/rate: invalid expression 'sin(4*'" },
  { R"J({"sdf": {"type": "sphere", "radius": "nan"}})J", "/sdf/radius: invalid expression 'nan'" },
  { R"J({"sdf": {"type": "sphere", "radius": "x+1"}})J", "/sdf/radius: invalid expression 'x+1'" },
  { R"J({"sdf": {"type": "sphere", "radius": "0/0"}})J",
    "/sdf/radius: invalid expression '0/0': Trying to divide by zero" },
  { R"J({"sdf": {"type": "sphere", "radius": "sqrt(t-1)"}})J",
    "/sdf/radius: invalid expression 'sqrt(t-1)'" },
  { R"J({"sdf": {"type": "sphere", "center": ["10^400", 0, 0]}})J",
    "/sdf/center/0: expression '10^400' gives inf at t = 0; it must be a finite number" },
  { R"J({"sdf": {"type": "sphere", "radius": 1e300}})J",
    "/sdf/radius: must fit a float (magnitude at most 3.4e38), got 1e+300" },
  { R"J({"sdf": {"type": "sphere", "radius": "10^300"}})J",
    "/sdf/radius: expression '10^300' gives 1e+300 at t = 0; it must fit a float" },
  { R"J({"sdf": {"type": "sphere", "radius": "sin(t)-2"}})J",
    "/sdf/radius: expression 'sin(t)-2' gives -2 at t = 0; it must be a positive number" },
  { R"J({"sdf": {"type": "union", "children": [{"type": "sphere", "center": [0, "t*", 0]}]}})J",
    "/sdf/children/0/center/1: invalid expression 't*'" },
  // keys and types
  { R"J({"sdf": {"type": "union", "children": [{"type": "sphre"}]}})J",
    "/sdf/children/0: unknown node type 'sphre' (did you mean 'sphere'?)" },
  { R"J({"sdf": {"type": "sphere", "radus": 2}})J",
    "/sdf/radus: unknown parameter 'radus' for sphere (did you mean 'radius'?)" },
  { R"J({"sdf": {"type": "sphere", "a/b~": 2}})J",
    "/sdf/a~1b~0: unknown parameter 'a/b~' for sphere" },
  { R"J({"sdf": {"radius": 1}})J", "/sdf: missing node \"type\"" },
  { R"J({"sdf": {"type": 3}})J", "/sdf/type: expected a node type string, got a number" },
  { R"J({"sdf": [1, 2]})J", "/sdf: expected a node object, got an array" },
  { R"J({"sdf": {"type": "union", "children": [{"type": "sphere"}, 7]}})J",
    "/sdf/children/1: expected a node object, got a number" },
  // children
  { R"J({"sdf": {"type": "twist", "rate": 0}})J", "/sdf/child: twist needs exactly 1 child" },
  { R"J({"sdf": {"type": "twist", "children": [{"type": "sphere"}]}})J",
    "/sdf/children: twist takes one \"child\" object, not \"children\"" },
  { R"J({"sdf": {"type": "twist", "child": [{"type": "sphere"}]}})J",
    "/sdf/child: expected a node object, got an array" },
  { R"J({"sdf": {"type": "union", "children": []}})J",
    "/sdf/children: union needs at least 1 child, got 0" },
  { R"J({"sdf": {"type": "union"}})J", "/sdf/children: union needs at least 1 child" },
  { R"J({"sdf": {"type": "union", "children": {"type": "sphere"}}})J",
    "/sdf/children: expected an array of nodes, got an object" },
  { R"J({"sdf": {"type": "union", "child": {"type": "sphere"}}})J",
    "/sdf/child: union takes a \"children\" array" },
  { R"J({"sdf": {"type": "blend", "children": [{"type": "sphere"}]}})J",
    "/sdf/children: blend needs exactly 2 children, got 1" },
  { R"J({"sdf": {"type": "difference", "children": [{"type": "sphere"}, {"type": "box"}, {"type": "box"}]}})J",
    "/sdf/children: difference needs exactly 2 children, got 3" },
  { R"J({"sdf": {"type": "sphere", "child": {"type": "sphere"}}})J",
    "/sdf/child: sphere takes no children" },
  { R"J({"sdf": {"type": "sphere", "children": []}})J", "/sdf/children: sphere takes no children" },
  { R"J({"sdf": {"type": "twist", "child": {"type": "plane"}}})J",
    "/sdf/child: twist needs a bounded child; plane is unbounded" },
  { R"J({"sdf": {"type": "bend", "child": {"type": "union", "children": [{"type": "box"}, {"type": "cylinder"}]}}})J",
    "/sdf/child: bend needs a bounded child; union is unbounded" },
  { R"J({"sdf": {"type": "translate", "child": {"type": "union", "children": [{"type": "sphere"}, {"type": "rotate", "child": {"type": "bnd"}}]}}})J",
    "/sdf/child/children/1/child: unknown node type 'bnd' (did you mean 'bend'?)" },
  // blobs
  { R"J({"sdf": {"type": "blobs"}})J", "/sdf/centers: blobs needs at least one centre" },
  { R"J({"sdf": {"type": "blobs", "centers": []}})J",
    "/sdf/centers: blobs needs at least one centre" },
  { R"J({"sdf": {"type": "blobs", "centers": [[0, 0, 0], [1, 2]]}})J",
    "/sdf/centers/1: expected an array of 3 numbers or expression strings, got 2 items" },
  { R"J({"sdf": {"type": "blobs", "centers": [[0, 0, "t/0"]]}})J",
    "/sdf/centers/0/2: invalid expression 't/0'" },
  { R"J({"sdf": {"type": "blobs", "threshold": 1, "centers": [[0, 0, 0]]}})J",
    "/sdf/threshold: must be a negative number, got 1" },
  { R"J({"sdf": {"type": "blobs", "center0": [0, 0, 0], "centers": [[0, 0, 0]]}})J",
    "/sdf/center0: unknown parameter 'center0' for blobs" },
  // JSON syntax and numbers JSON cannot hold
  { R"J({"sdf": {"type": "sphere",}})J",
    "invalid JSON at byte 27: parse error at line 1, column 27" },
  { "{\"sdf\":\n  {\"type\": \"sphere\", \"radius\": NaN}}",
    "invalid JSON at byte 40: parse error at line 2, column 32" },
  { R"J({"sdf": {"type": "sphere", "radius": 1e999}})J",
    "invalid JSON: number overflow parsing '1e999'" },
  { "", "invalid JSON at byte 1" },
  // scene keys, time, and the colour SDF: the world sections are the importer's
  // (Testing/Rendering/TestSDFSceneImporter.cxx)
  { R"J([1])J", "(root): expected a scene object, got an array" },
  { R"J({"time": 1})J", "/sdf: missing: a scene needs an \"sdf\" node" },
  { R"J({"sdf": {"type": "sphere"}, "camra": {}})J", "/camra: unknown scene key 'camra'" },
  { R"J({"sdf": {"type": "sphere"}, "time": "soon"})J",
    "/time: expected a finite number, got a string" },
  { R"J({"sdf": {"type": "sphere"}, "coloring": {"mode": "distance", "colorSDF": {"type": "sphere", "radius": 0}}})J",
    "/coloring/colorSDF/radius: must be a positive number, got 0" },
};
}

TEST(SDFScene, MalformedInputNamesThePath)
{
  OutputCapture output;
  for (const BadInput& bad : BadScenes)
  {
    vtkNew<vtkSDFScene> scene;
    const int before = output.Count();
    EXPECT_FALSE(scene->ReadFromString(bad.Json)) << bad.Json;
    const std::string error = scene->GetLastError();
    EXPECT_NE(error.find(bad.Expected), std::string::npos)
      << "input:    " << bad.Json << "\nexpected: " << bad.Expected << "\ngot:      " << error;
    // Scene errors go through vtkErrorMacro as well, once.
    EXPECT_EQ(output.Count(), before + 1) << bad.Json;
    EXPECT_NE(output.Last().find(bad.Expected), std::string::npos) << output.Last();
    EXPECT_EQ(scene->GetSDF(), nullptr);
  }
}

// The node faults again, through vtkSDFSceneIO directly: the same messages, and
// nothing at all in VTK's output window.
TEST(SDFSceneIO, MalformedNodesAreReportedQuietly)
{
  OutputCapture output;
  int tested = 0;
  for (const BadInput& bad : BadScenes)
  {
    const std::string json = bad.Json;
    const std::string prefix = R"J({"sdf": )J";
    const std::string expected = bad.Expected;
    if (json.compare(0, prefix.size(), prefix) != 0 ||
      (expected.compare(0, 5, "/sdf/") != 0 && expected.compare(0, 5, "/sdf:") != 0) ||
      json.find("}, \"") != std::string::npos)
    {
      continue; // not a node fault
    }
    const std::string node = json.substr(prefix.size(), json.size() - prefix.size() - 1);
    std::string error = "stale";
    NodePtr n = Read(node, error);
    EXPECT_FALSE(n) << node;
    EXPECT_NE(error.find(expected), std::string::npos)
      << "input:    " << node << "\nexpected: " << expected << "\ngot:      " << error;
    ++tested;
  }
  EXPECT_GT(tested, 30);
  // Without a path prefix, faults of the root node name "(root)".
  std::string error;
  NodePtr n;
  n.TakeReference(vtkSDFSceneIO::ReadNode(R"J({"type": "sphre"})J", error));
  EXPECT_FALSE(n);
  EXPECT_EQ(error, "(root): unknown node type 'sphre' (did you mean 'sphere'?)");
  n.TakeReference(vtkSDFSceneIO::ReadNode(R"J({"type": "sphere", "radius": 2})J", error));
  ASSERT_TRUE(n);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(output.Count(), 0) << output.Last();
}

// With VTK's warnings off no error messages are raised at all: every fault must still
// be found, at the same path (only the wording of expression faults may be shorter).
TEST(SDFScene, FaultsAreFoundWithWarningsOff)
{
  const int display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  for (const BadInput& bad : BadScenes)
  {
    vtkNew<vtkSDFScene> scene;
    EXPECT_FALSE(scene->ReadFromString(bad.Json)) << bad.Json;
    const std::string expected = bad.Expected;
    const std::string where = expected.substr(0, expected.find(": "));
    EXPECT_EQ(std::string(scene->GetLastError()).compare(0, where.size(), where), 0)
      << "input:    " << bad.Json << "\nexpected: " << expected
      << "\ngot:      " << scene->GetLastError();
  }
  vtkObject::SetGlobalWarningDisplay(display);
}

TEST(SDFSceneIO, DeepNestingIsAnErrorNotACrash)
{
  OutputCapture output;
  std::string json;
  const int depth = 5000;
  for (int i = 0; i < depth; ++i)
  {
    json += R"J({"type": "translate", "child": )J";
  }
  json += R"J({"type": "sphere"})J" + std::string(depth, '}');
  std::string error;
  NodePtr n = Read(json, error);
  EXPECT_FALSE(n);
  EXPECT_NE(error.find("nodes nested deeper than 256 levels"), std::string::npos)
    << error.substr(0, 200);
  EXPECT_EQ(error.compare(0, 10, "/sdf/child"), 0);
  // A tree just within the limit reads.
  json.clear();
  for (int i = 0; i < 200; ++i)
  {
    json += R"J({"type": "translate", "offset": [0.01, 0, 0], "child": )J";
  }
  json += R"J({"type": "sphere"})J" + std::string(200, '}');
  n = Read(json, error);
  ASSERT_TRUE(n) << error;
  EXPECT_NEAR(Eval(n, 2, 0, 0), -1.0, 1e-4);
  EXPECT_EQ(output.Count(), 0) << output.Last();
}

//------------------------------------------------------------------------------
TEST(SDFScene, FailedReadLeavesTheSceneUnchanged)
{
  OutputCapture output;
  vtkNew<vtkSDFScene> scene;
  ASSERT_TRUE(scene->ReadFromString(R"J({"sdf": {"type": "sphere", "radius": 2}, "time": 3,
    "render": {"maxSteps": 99}})J"))
    << scene->GetLastError();
  vtkSDFNode* sdf = scene->GetSDF();
  EXPECT_FALSE(scene->ReadFromString(R"J({"sdf": {"type": "box", "size": [1, -2, 1]}})J"));
  EXPECT_EQ(scene->GetSDF(), sdf);
  EXPECT_EQ(scene->GetSection("render"), R"J({"maxSteps":99})J");
  EXPECT_EQ(scene->GetTime(), 3.0);
  EXPECT_STRNE(scene->GetLastError(), "");
  ASSERT_TRUE(scene->ReadFromString(R"J({"sdf": {"type": "box"}})J"));
  EXPECT_STREQ(scene->GetLastError(), "");
  EXPECT_STREQ(scene->GetSDF()->GetNodeType(), "box");
  // Missing sections are missing; the time takes its default.
  EXPECT_EQ(scene->GetSection("render"), "");
  EXPECT_EQ(scene->GetTime(), 0.0);
}

//------------------------------------------------------------------------------
// The scene keeps the trees, the time and the world sections; writing gives the trees as
// they are now and the sections as read (the importer's test checks what they mean).
TEST(SDFScene, RoundTripEverySection)
{
  const char* json = R"J({
    "sdf": {"type": "sphere", "radius": "2+sin(t)", "color": [0.5, 0.25, 1]},
    "time": 1.25,
    "camera": {"position": [1, 2, 30], "focalPoint": [0, 1, 0], "viewUp": [0, 0, 1],
      "viewAngle": 40, "parallel": true, "parallelScale": 12.5},
    "lights": [{"type": "headlight", "color": [1, 0.9, 0.8], "intensity": 0.5}],
    "material": {"color": [0.1, 0.2, 0.3], "specularPower": 64},
    "coloring": {"mode": "distance", "colorSDF": {"type": "plane", "offset": -1},
      "scalarRange": [-2, 5.5]},
    "render": {"size": [1024, 768], "shadows": "both", "bounds": [-1, 1, -2, 2, -3, 3]},
    "props": [{"type": "file", "path": "meshes/bunny.vtp", "color": [1, 1, 0], "opacity": 0.25}]
})J";
  vtkNew<vtkSDFScene> scene;
  ASSERT_TRUE(scene->ReadFromString(json)) << scene->GetLastError();
  EXPECT_EQ(scene->GetTime(), 1.25);
  EXPECT_EQ(scene->GetSDF()->GetTime(), 1.25);
  EXPECT_NEAR(scene->GetSDF()->GetParameter("radius"), 2 + std::sin(1.25), 1e-12);
  ASSERT_TRUE(scene->GetColorSDF());
  EXPECT_STREQ(scene->GetColorSDF()->GetNodeType(), "plane");
  EXPECT_EQ(scene->GetColorSDF()->GetTime(), 1.25);
  EXPECT_EQ(scene->GetSection("camera"),
    R"J({"position":[1,2,30],"focalPoint":[0,1,0],"viewUp":[0,0,1],"viewAngle":40,"parallel":true,"parallelScale":12.5})J");
  EXPECT_EQ(scene->GetSection("render"),
    R"J({"size":[1024,768],"shadows":"both","bounds":[-1,1,-2,2,-3,3]})J");
  // The coloring section gives its colour SDF as the tree writes it.
  EXPECT_NE(scene->GetSection("coloring").find(R"J("colorSDF":{"type":"plane","normal")J"),
    std::string::npos)
    << scene->GetSection("coloring");
  EXPECT_EQ(scene->GetSection("nonsense"), "");

  const std::string text = scene->WriteToString();
  vtkNew<vtkSDFScene> back;
  ASSERT_TRUE(back->ReadFromString(text)) << back->GetLastError() << "\n" << text;
  EXPECT_EQ(back->WriteToString(), text);
  EXPECT_NE(text.find(R"J("radius": "2+sin(t)")J"), std::string::npos) << text;
  for (const char* name : { "camera", "lights", "material", "coloring", "render", "props" })
  {
    EXPECT_EQ(back->GetSection(name), scene->GetSection(name)) << name;
  }
  // Sections are written in the format's order, after the tree and the time.
  EXPECT_LT(text.find("\"sdf\""), text.find("\"time\""));
  EXPECT_LT(text.find("\"time\""), text.find("\"camera\""));
  EXPECT_LT(text.find("\"material\""), text.find("\"props\""));

  // SetTime reaches both trees, and what is written follows.
  back->SetTime(2.0);
  EXPECT_EQ(back->GetSDF()->GetTime(), 2.0);
  EXPECT_EQ(back->GetColorSDF()->GetTime(), 2.0);
  EXPECT_NEAR(Eval(back->GetSDF(), 0, 0, 0), -(2 + std::sin(2.0)), 1e-5);
  EXPECT_NE(back->WriteToString().find("\"time\": 2,"), std::string::npos);
}

TEST(SDFScene, BuiltInCode)
{
  OutputCapture output;
  vtkNew<vtkSDFScene> scene;
  std::string error;
  NodePtr sphere = Read(R"J({"type": "sphere", "radius": "1+t"})J", error);
  ASSERT_TRUE(sphere) << error;
  scene->SetTime(1.0);
  scene->SetSDF(sphere);
  EXPECT_EQ(sphere->GetTime(), 1.0); // the scene's time is imposed on its tree
  EXPECT_NEAR(Eval(sphere, 0, 0, 0), -2.0, 1e-6);
  EXPECT_TRUE(scene->SetSection("lights", R"J([{"type": "headlight", "intensity": 0.75}])J"));
  EXPECT_TRUE(scene->SetSection("camera", R"J({"position": [0, 0, 10]})J"));
  // A coloring section's colorSDF becomes the colour SDF, at the scene's time.
  EXPECT_TRUE(scene->SetSection(
    "coloring", R"J({"mode": "distance", "colorSDF": {"type": "sphere", "radius": "2*t"}})J"));
  ASSERT_TRUE(scene->GetColorSDF());
  EXPECT_EQ(scene->GetColorSDF()->GetParameter("radius"), 2.0);
  vtkNew<vtkSDFScene> back;
  ASSERT_TRUE(back->ReadFromString(scene->WriteToString())) << back->GetLastError();
  EXPECT_EQ(back->GetSection("lights"), R"J([{"type":"headlight","intensity":0.75}])J");
  EXPECT_EQ(back->GetSection("camera"), R"J({"position":[0,0,10]})J");
  EXPECT_EQ(back->GetTime(), 1.0);
  ASSERT_TRUE(back->GetColorSDF());
  EXPECT_STREQ(back->GetColorSDF()->GetParameterExpression("radius", 0), "2*t");
  EXPECT_EQ(output.Count(), 0) << output.Last();

  // Bad names, bad JSON and bad colour SDFs are refused with the pointer, the scene kept.
  EXPECT_FALSE(scene->SetSection("camra", "{}"));
  EXPECT_NE(
    std::string(scene->GetLastError()).find("'camra' is not a scene section"), std::string::npos)
    << scene->GetLastError();
  EXPECT_FALSE(scene->SetSection("camera", "{\"position\": [0, 0,"));
  EXPECT_EQ(std::string(scene->GetLastError()).compare(0, 27, "/camera: invalid JSON at by"), 0)
    << scene->GetLastError();
  EXPECT_FALSE(scene->SetSection("coloring", R"J({"colorSDF": {"type": "sphre"}})J"));
  EXPECT_EQ(std::string(scene->GetLastError()),
    "/coloring/colorSDF: unknown node type 'sphre' (did you mean 'sphere'?)");
  EXPECT_EQ(scene->GetSection("camera"), R"J({"position":[0,0,10]})J");
  ASSERT_TRUE(scene->GetColorSDF());
  EXPECT_STREQ(scene->GetColorSDF()->GetNodeType(), "sphere");
  EXPECT_EQ(output.Count(), 3);
  // "" removes a section; removing the coloring removes its colour SDF.
  EXPECT_TRUE(scene->SetSection("coloring", ""));
  EXPECT_EQ(scene->GetColorSDF(), nullptr);
  EXPECT_EQ(scene->WriteToString().find("coloring"), std::string::npos);
  EXPECT_TRUE(vtkSDFScene::IsSectionName("props"));
  EXPECT_FALSE(vtkSDFScene::IsSectionName("sdf"));
}

//------------------------------------------------------------------------------
TEST(SDFDefaultScene, ParsesAndMatchesTheSeed)
{
  vtkSmartPointer<vtkSDFScene> scene;
  scene.TakeReference(vtkSDFDefaultScene::CreateScene());
  ASSERT_TRUE(scene);
  vtkSDFNode* sdf = scene->GetSDF();
  ASSERT_TRUE(sdf);
  EXPECT_STREQ(sdf->GetNodeType(), "union");
  EXPECT_TRUE(sdf->IsTimeDependent());
  EXPECT_EQ(scene->GetTime(), 0.5);

  // The embedded text is Examples/scenes/default.json.
  EXPECT_EQ(
    vtkSDFDefaultScene::GetJSON(), ReadText(fs::path(SDFTRACE_SCENES_DIR) / "default.json"));

  // The tree: a lifted sphere, and a twist of a column joined with a box/torus blend.
  ASSERT_EQ(sdf->GetNumberOfChildren(), 2);
  vtkSDFNode* lifted = sdf->GetChild(0);
  vtkSDFNode* twist = sdf->GetChild(1);
  EXPECT_STREQ(lifted->GetNodeType(), "translate");
  EXPECT_STREQ(lifted->GetChild(0)->GetNodeType(), "sphere");
  EXPECT_EQ(lifted->GetChild(0)->GetParameter("radius"), 3.0);
  EXPECT_STREQ(twist->GetNodeType(), "twist");
  EXPECT_STREQ(twist->GetParameterExpression("rate", 0), "sin(4*t)/10");
  vtkSDFNode* inner = twist->GetChild(0);
  EXPECT_STREQ(inner->GetNodeType(), "union");
  EXPECT_STREQ(inner->GetChild(0)->GetNodeType(), "roundedBox");
  vtkSDFNode* blend = inner->GetChild(1);
  EXPECT_STREQ(blend->GetNodeType(), "blend");
  EXPECT_STREQ(blend->GetParameterExpression("factor", 0), "sin(t)*0.5+0.5");
  EXPECT_STREQ(blend->GetChild(1)->GetNodeType(), "torus");

  // At t = 0 the twist rate sin(0)/10 is 0 and the blend factor 0.5.
  scene->SetTime(0.0);
  // At the sphere's centre the sphere gives -3; the column (half sizes 3, 20, 3 rounded
  // by 0.5, so 3.5 from the axis) contains it and gives -3.5.
  EXPECT_NEAR(Eval(lifted, 0, 5, 0), -3.0, 1e-5);
  EXPECT_NEAR(Eval(sdf, 0, 5, 0), -3.5, 1e-5);
  // Inside below the column's top (y = 20.5); above it, outside the twist's region
  // (the column's box plus a small margin), the twist gives a lower bound of 9.5.
  EXPECT_NEAR(Eval(sdf, 0, 20, 0), -0.5, 1e-5);
  EXPECT_LE(Eval(sdf, 0, 30, 0), 9.5 + 1e-5);
  EXPECT_GT(Eval(sdf, 0, 30, 0), 9.4);
  // On the Z axis at z = 9: box 6 - 0.5 = 5.5, torus 4 - 3 = 1, blend (5.5 + 1) / 2.
  EXPECT_NEAR(Eval(sdf, 0, 0, 9), 3.25, 1e-4);

  // At the scene's time, along +X in the plane y = 0 (where the twist is the identity):
  // box x - 6.5, torus x - 8, factor f = sin(0.5)/2 + 1/2.
  scene->SetTime(0.5);
  const double f = std::sin(0.5) * 0.5 + 0.5;
  // The twist makes its child's value a bound by its own constants (TwistValue), here at
  // radius 9 from its axis.
  const double twistL = twist->GetLocalLipschitz();
  const double rate = std::sin(2.0) / 10;
  EXPECT_NEAR(
    Eval(sdf, 9, 0, 0), sdftest::TwistValue((1 - f) * 2.5 + f * 1.0, twistL, 9.0, rate), 1e-4);
  // The twist turns the child right-handedly about Y by rate * y, so a child point
  // (x, y, z) lands at (x cos a + z sin a, y, -x sin a + z cos a) with a = rate * y. At
  // y = 10 and t = 0.5, a = 10 * sin(2)/10: there is the centre line of the column's +X
  // face (3.5 from the axis); turned the other way it is not.
  const double a10 = std::sin(2.0);
  EXPECT_NEAR(Eval(sdf, 3.5 * std::cos(a10), 10, -3.5 * std::sin(a10)), 0.0, 1e-4);
  EXPECT_LT(Eval(sdf, 3.5 * std::cos(a10), 10, 3.5 * std::sin(a10)), -0.05);
  // The blend is inside the twist, so it is evaluated in twisted coordinates: at y = 2 the
  // child point (9, 2, 0) has box 9 - 6.5 and torus sqrt(4^2 + 2^2) - 3.
  const double a2 = 2 * std::sin(2.0) / 10;
  const double blendValue = (1 - f) * 2.5 + f * (std::sqrt(20.0) - 3);
  const double twisted = sdftest::TwistValue(blendValue, twistL, 9.0, rate);
  EXPECT_NEAR(Eval(sdf, 9 * std::cos(a2), 2, -9 * std::sin(a2)), twisted, 1e-4);
  EXPECT_GT(std::fabs(Eval(sdf, 9, 2, 0) - twisted), 1e-3);

  // Its ground plane (a prop) is where the column stands; the props, camera and lights
  // are the importer's (Testing/Rendering/TestSDFSceneImporter.cxx).
  EXPECT_NE(scene->GetSection("props").find(R"J("center":[0,-20.5,0])J"), std::string::npos);
  EXPECT_NEAR(Eval(sdf, 0, -20.5, 0), 0.0, 1e-4);

  // Writing the default scene gives its text back.
  EXPECT_EQ(scene->WriteToString(), vtkSDFDefaultScene::GetJSON());
}

//------------------------------------------------------------------------------
TEST(SDFScene, WriteToFileIsAtomic)
{
  OutputCapture output;
  const fs::path dir = TempDir("atomic");
  vtkSmartPointer<vtkSDFScene> scene;
  scene.TakeReference(vtkSDFDefaultScene::CreateScene());
  ASSERT_TRUE(scene);

  // A directory that does not exist: a clean failure, nothing created.
  const fs::path missing = dir / "missing" / "scene.json";
  EXPECT_FALSE(scene->WriteToFile(missing.string().c_str()));
  EXPECT_NE(std::string(scene->GetLastError()).find("missing' does not exist"), std::string::npos)
    << scene->GetLastError();
  EXPECT_FALSE(fs::exists(dir / "missing"));

  // A target that is a directory: refused, nothing created beside it or in it.
  fs::create_directory(dir / "adir");
  EXPECT_FALSE(scene->WriteToFile((dir / "adir").string().c_str()));
  EXPECT_NE(std::string(scene->GetLastError()).find("it is a directory"), std::string::npos)
    << scene->GetLastError();
  EXPECT_EQ(Listing(dir), std::vector<std::string>{ "adir" });
  EXPECT_TRUE(fs::is_empty(dir / "adir"));

  // Success: the file holds the scene, and replacing it leaves no temporary behind.
  const fs::path target = dir / "scene.json";
  ASSERT_TRUE(scene->WriteToFile(target.string().c_str())) << scene->GetLastError();
  EXPECT_STREQ(scene->GetLastError(), "");
  EXPECT_EQ(ReadText(target), scene->WriteToString());
  scene->SetTime(2.0);
  ASSERT_TRUE(scene->WriteToFile(target.string().c_str())) << scene->GetLastError();
  EXPECT_EQ((Listing(dir)), (std::vector<std::string>{ "adir", "scene.json" }));
  vtkNew<vtkSDFScene> back;
  ASSERT_TRUE(back->ReadFromFile(target.string().c_str())) << back->GetLastError();
  EXPECT_EQ(back->GetTime(), 2.0);
  EXPECT_EQ(back->WriteToString(), scene->WriteToString());

#ifndef _WIN32
  // A read-only directory (root ignores permissions, so only as another user): the old
  // file stays as it was.
  if (geteuid() != 0)
  {
    const fs::path locked = dir / "locked";
    fs::create_directory(locked);
    scene->SetTime(0.5);
    ASSERT_TRUE(scene->WriteToFile((locked / "scene.json").string().c_str()));
    const std::string before = ReadText(locked / "scene.json");
    chmod(locked.string().c_str(), 0555);
    scene->SetTime(7.0);
    EXPECT_FALSE(scene->WriteToFile((locked / "scene.json").string().c_str()));
    chmod(locked.string().c_str(), 0755);
    EXPECT_EQ(ReadText(locked / "scene.json"), before);
    EXPECT_EQ(Listing(locked), std::vector<std::string>{ "scene.json" });
  }
#endif

  // Nothing to write without an SDF; a missing file does not read.
  vtkNew<vtkSDFScene> empty;
  EXPECT_FALSE(empty->WriteToFile((dir / "empty.json").string().c_str()));
  EXPECT_FALSE(fs::exists(dir / "empty.json"));
  EXPECT_FALSE(empty->ReadFromFile((dir / "nothing.json").string().c_str()));
  EXPECT_NE(std::string(empty->GetLastError()).find("nothing.json: cannot read"), std::string::npos)
    << empty->GetLastError();
  EXPECT_FALSE(empty->ReadFromFile(dir.string().c_str()));
  EXPECT_NE(std::string(empty->GetLastError()).find("is a directory"), std::string::npos);
  std::ofstream(dir / "blank.json").close();
  EXPECT_FALSE(empty->ReadFromFile((dir / "blank.json").string().c_str()));
  EXPECT_NE(std::string(empty->GetLastError()).find("the file is empty"), std::string::npos)
    << empty->GetLastError();
  // Errors from files name the file and the JSON path.
  std::ofstream(dir / "bad.json") << R"J({"sdf": {"type": "sphere", "radius": -2}})J";
  EXPECT_FALSE(empty->ReadFromFile((dir / "bad.json").string().c_str()));
  EXPECT_NE(std::string(empty->GetLastError()).find("bad.json: /sdf/radius: must be a positive"),
    std::string::npos)
    << empty->GetLastError();
}

//------------------------------------------------------------------------------
TEST(SDFScene, RelativePathsFollowTheSceneFile)
{
  const fs::path dir = TempDir("paths");
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / "scene.json") << R"J({"sdf": {"type": "sphere"}, "props": [
    {"type": "file", "path": "meshes/bunny.vtp"}]})J";
  vtkNew<vtkSDFScene> scene;
  ASSERT_TRUE(scene->ReadFromFile((dir / "sub" / "scene.json").string().c_str()))
    << scene->GetLastError();
  const fs::path base = fs::absolute(dir / "sub").lexically_normal();
  EXPECT_EQ(fs::path(scene->GetBaseDirectory()), base);
  EXPECT_EQ(fs::path(scene->GetFullPath("meshes/bunny.vtp")),
    (base / "meshes" / "bunny.vtp").lexically_normal());
  EXPECT_EQ(fs::path(scene->GetFullPath("../up.stl")), (base / ".." / "up.stl").lexically_normal());
  EXPECT_EQ(scene->GetFullPath("/abs/olute.obj"), "/abs/olute.obj");
  EXPECT_EQ(scene->GetFullPath(""), "");
  // Written back as given, relative.
  EXPECT_NE(scene->WriteToString().find(R"J("path": "meshes/bunny.vtp")J"), std::string::npos);
  // From a string, relative paths stay relative to the base directory set by the caller.
  vtkNew<vtkSDFScene> fromString;
  ASSERT_TRUE(fromString->ReadFromString(scene->WriteToString()));
  EXPECT_EQ(fromString->GetFullPath("meshes/bunny.vtp"), "meshes/bunny.vtp");
  fromString->SetBaseDirectory("/data");
  EXPECT_EQ(
    fs::path(fromString->GetFullPath("meshes/bunny.vtp")), fs::path("/data/meshes/bunny.vtp"));
}

//------------------------------------------------------------------------------
TEST(SDFScene, ExampleScenes)
{
  const fs::path scenes(SDFTRACE_SCENES_DIR);
  int count = 0;
  for (const auto& entry : fs::directory_iterator(scenes))
  {
    if (entry.path().extension() != ".json")
    {
      continue;
    }
    ++count;
    vtkNew<vtkSDFScene> scene;
    ASSERT_TRUE(scene->ReadFromFile(entry.path().string().c_str())) << scene->GetLastError();
    const std::string text = scene->WriteToString();
    vtkNew<vtkSDFScene> back;
    ASSERT_TRUE(back->ReadFromString(text)) << back->GetLastError();
    EXPECT_EQ(back->WriteToString(), text) << entry.path();
    EXPECT_TRUE(std::isfinite(Eval(scene->GetSDF(), 0.1, 0.2, 0.3))) << entry.path();
  }
  EXPECT_GE(count, 4);
}

TEST(SDFScene, ExampleSceneValues)
{
  const fs::path scenes(SDFTRACE_SCENES_DIR);
  vtkNew<vtkSDFScene> scene;

  // csg.json: (box of half size 1) & (sphere r 1.35) minus three cylinders of radius
  // 0.5 along X, Y and Z. The centre is in the holes, 0.5 from their walls; (3, 0, 0) is
  // 2 from the face x = 1.
  ASSERT_TRUE(scene->ReadFromFile((scenes / "csg.json").string().c_str())) << scene->GetLastError();
  EXPECT_NEAR(Eval(scene->GetSDF(), 0, 0, 0), 0.5, 1e-5);
  EXPECT_NEAR(Eval(scene->GetSDF(), 3, 0, 0), 2.0, 1e-5);
  // Near an edge the sphere is nearest: inside by 1.35 - |(0.9, 0.9, 0)|.
  EXPECT_NEAR(Eval(scene->GetSDF(), 0.9, 0.9, 0), std::sqrt(1.62) - 1.35, 1e-5);

  // blobs.json: two blobs that meet at t = 0 and part later.
  ASSERT_TRUE(scene->ReadFromFile((scenes / "blobs.json").string().c_str()))
    << scene->GetLastError();
  scene->SetTime(0.0);
  EXPECT_LT(Eval(scene->GetSDF(), 0, 0, 0), 0.0);

  // twist.json: a twisted bar whose rate grows with t.
  ASSERT_TRUE(scene->ReadFromFile((scenes / "twist.json").string().c_str()))
    << scene->GetLastError();
  scene->SetTime(0.0);
  EXPECT_NEAR(Eval(scene->GetSDF(), 0, 0, 0), -0.5, 1e-5);
}

//------------------------------------------------------------------------------
// Every ```json block of docs/scene-format.md reads: nodes as nodes, scenes as scenes,
// and section snippets as scenes with a sphere added.
TEST(SDFScene, DocumentationExamplesRead)
{
  const fs::path doc = fs::path(SDFTRACE_SCENES_DIR) / ".." / ".." / "docs" / "scene-format.md";
  ASSERT_TRUE(fs::exists(doc)) << doc;
  const std::vector<std::string> blocks = sdftest::JsonBlocks(doc);
  std::map<std::string, bool> typesSeen;
  for (const std::string& block : blocks)
  {
    std::string error;
    if (block.find("\"sdf\"") == std::string::npos && block.find("\"type\"") != std::string::npos &&
      block.find_first_not_of(" \n") == block.find("{\"type\""))
    {
      NodePtr node = Read(block, error);
      EXPECT_TRUE(node) << error << "\n" << block;
      if (node)
      {
        typesSeen[node->GetNodeType()] = true;
      }
      continue;
    }
    std::string scene = block;
    if (block.find("\"sdf\"") == std::string::npos)
    {
      // A section snippet {"camera": {...}}: give it an SDF.
      const size_t open = scene.find('{');
      ASSERT_NE(open, std::string::npos) << block;
      scene.insert(open + 1, R"J("sdf": {"type": "sphere"}, )J");
    }
    vtkNew<vtkSDFScene> s;
    EXPECT_TRUE(s->ReadFromString(scene)) << s->GetLastError() << "\n" << block;
  }
  EXPECT_GT(blocks.size(), 30u);
  for (const auto& example : Examples())
  {
    EXPECT_TRUE(typesSeen.count(example.first))
      << "docs/scene-format.md has no example of " << example.first;
  }
}
