// Tests of the SDF sources and SDF-to-SDF filters (vtkSDFSceneSource,
// vtkSDFPrimitiveSource, vtkSDFCombine, vtkSDFTransformFilter) and of the field data
// they carry (vtkSDFFieldData): the box, the JSON, the time, pieces and errors.
#include "SDFTestOutput.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include "vtkSDFCombine.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFNode.h"
#include "vtkSDFPrimitiveSource.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneIO.h"
#include "vtkSDFSceneSource.h"
#include "vtkSDFTransformFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace
{
using NodePtr = vtkSmartPointer<vtkSDFNode>;

// The ErrorEvents of an algorithm and of its executive (which reports a failed request),
// so that expected errors are checked instead of printed.
struct ErrorCatcher : sdftest::ErrorCatcher
{
  explicit ErrorCatcher(vtkAlgorithm* alg)
    : sdftest::ErrorCatcher(alg)
  {
    this->Watch(alg->GetExecutive(), vtkCommand::ErrorEvent);
  }
};

NodePtr ReadOutput(vtkAlgorithm* alg, double time = 0.0)
{
  std::string error;
  NodePtr node =
    vtk::TakeSmartPointer(vtkSDFFieldData::ReadNode(alg->GetOutputDataObject(0), time, error));
  EXPECT_TRUE(node) << error;
  if (node)
  {
    node->Update();
  }
  return node;
}

double Eval(vtkSDFNode* node, double x, double y, double z)
{
  double p[3] = { x, y, z };
  return node->EvaluateFunction(p);
}

double OutputTime(vtkAlgorithm* alg)
{
  double t = -1.0;
  EXPECT_TRUE(vtkSDFFieldData::GetTime(alg->GetOutputDataObject(0), t));
  return t;
}

void ExpectBox(vtkPolyData* pd, const double b[6], double tol = 1e-12)
{
  ASSERT_EQ(pd->GetNumberOfPoints(), 8);
  ASSERT_EQ(pd->GetNumberOfPolys(), 12);
  double pb[6];
  pd->GetBounds(pb);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(pb[i], b[i], tol) << "bound " << i;
  }
}

std::string Scene(const char* name)
{
  return std::string(SDFTRACE_SCENES_DIR) + "/" + name;
}
}

// The embedded default scene: the box of its SDF, the JSON of its SDF, its time.
TEST(SDFSceneSource, DefaultScene)
{
  vtkNew<vtkSDFSceneSource> source;
  source->Update();
  vtkPolyData* out = source->GetOutput();
  vtkSmartPointer<vtkSDFScene> scene = vtk::TakeSmartPointer(vtkSDFDefaultScene::CreateScene());
  double b[6];
  ASSERT_TRUE(scene->GetSDF()->ComputeBounds(b));
  ExpectBox(out, b);

  auto* text = vtkStringArray::SafeDownCast(
    out->GetFieldData()->GetAbstractArray(vtkSDFFieldData::GetSDFArrayName()));
  ASSERT_TRUE(text);
  ASSERT_EQ(text->GetNumberOfValues(), 1);
  EXPECT_EQ(text->GetValue(0), vtkSDFSceneIO::WriteNode(scene->GetSDF()));
  auto* t = vtkDoubleArray::SafeDownCast(
    out->GetFieldData()->GetArray(vtkSDFFieldData::GetTimeArrayName()));
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(t->GetValue(0), scene->GetTime());
  double region[6];
  ASSERT_TRUE(vtkSDFFieldData::GetRegion(out, region));
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_DOUBLE_EQ(region[i], b[i]);
  }
  // The box is closed and its triangles face outwards: their normals sum to zero and
  // each points away from the centre.
  double c[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  vtkCellArray* polys = out->GetPolys();
  polys->InitTraversal();
  vtkIdType n;
  const vtkIdType* ids;
  while (polys->GetNextCell(n, ids))
  {
    double p0[3], p1[3], p2[3], e1[3], e2[3], nn[3], m[3];
    out->GetPoint(ids[0], p0);
    out->GetPoint(ids[1], p1);
    out->GetPoint(ids[2], p2);
    for (int k = 0; k < 3; ++k)
    {
      e1[k] = p1[k] - p0[k];
      e2[k] = p2[k] - p0[k];
      m[k] = (p0[k] + p1[k] + p2[k]) / 3 - c[k];
    }
    vtkMath::Cross(e1, e2, nn);
    EXPECT_GT(vtkMath::Dot(nn, m), 0.0);
  }
  EXPECT_TRUE(source->IsTimeDependent());
}

namespace
{
// The source's advertised time steps, after UpdateInformation(); range its time range
// (false when it advertises none).
bool Advertised(vtkSDFSceneSource* source, double range[2], std::vector<double>& steps)
{
  source->UpdateInformation();
  vtkInformation* info = source->GetOutputInformation(0);
  steps.clear();
  if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const double* t = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    steps.assign(t, t + info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  }
  if (!info->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()))
  {
    return false;
  }
  std::copy_n(info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE()), 2, range);
  return true;
}
}

// A scene file; time from the request, advertised range and steps.
TEST(SDFSceneSource, FileAndTime)
{
  vtkNew<vtkSDFSceneSource> source;
  source->SetFileName(Scene("csg.json").c_str());
  source->SetNumberOfTimeSteps(5);
  double range[2];
  std::vector<double> steps;
  ASSERT_TRUE(Advertised(source, range, steps));
  EXPECT_DOUBLE_EQ(range[0], 0.0);
  EXPECT_DOUBLE_EQ(range[1], 2 * vtkMath::Pi());
  ASSERT_EQ(steps.size(), 5u);
  EXPECT_DOUBLE_EQ(steps[4], 2 * vtkMath::Pi());

  source->UpdateTimeStep(1.25);
  EXPECT_DOUBLE_EQ(OutputTime(source), 1.25);
  EXPECT_DOUBLE_EQ(
    source->GetOutput()->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 1.25);
  // The tree read back from the output is the scene's, evaluated at the same time.
  NodePtr node = ReadOutput(source, 1.25);
  vtkSmartPointer<vtkSDFScene> scene = vtkSmartPointer<vtkSDFScene>::New();
  ASSERT_TRUE(scene->ReadFromFile(Scene("csg.json").c_str()));
  scene->SetTime(1.25);
  scene->GetSDF()->Update();
  for (double x : { 0.0, 0.3, 0.9, 1.4 })
  {
    EXPECT_NEAR(Eval(node, x, 0.2, -0.1), Eval(scene->GetSDF(), x, 0.2, -0.1), 1e-6);
  }

  // A custom range (as given with UseSceneTime off; SceneTimeStartsTheRange covers the
  // range moved to the scene's time); a scene without time has no range at all.
  source->UseSceneTimeOff();
  source->SetTimeRange(1, 3);
  source->SetNumberOfTimeSteps(0);
  ASSERT_TRUE(Advertised(source, range, steps));
  EXPECT_EQ(range[1], 3);
  EXPECT_TRUE(steps.empty());
  source->SetSceneText(R"J({"type": "sphere", "radius": 2})J");
  EXPECT_FALSE(Advertised(source, range, steps));
}

// The scene's "time" starts the advertised range (its length kept) and the time steps;
// with UseSceneTime off the range is TimeRange itself.
TEST(SDFSceneSource, SceneTimeStartsTheRange)
{
  vtkNew<vtkSDFSceneSource> source;
  source->SetSceneText(R"J({"sdf": {"type": "sphere", "radius": "1+0.5*sin(t)"}, "time": 1.5})J");
  source->SetTimeRange(0, 4);
  source->SetNumberOfTimeSteps(3);
  double range[2];
  std::vector<double> steps;
  ASSERT_TRUE(Advertised(source, range, steps));
  EXPECT_DOUBLE_EQ(range[0], 1.5);
  EXPECT_DOUBLE_EQ(range[1], 5.5);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_DOUBLE_EQ(steps[0], 1.5);
  EXPECT_DOUBLE_EQ(steps[1], 3.5);
  source->UseSceneTimeOff();
  ASSERT_TRUE(Advertised(source, range, steps));
  EXPECT_DOUBLE_EQ(range[0], 0.0);
  EXPECT_DOUBLE_EQ(range[1], 4.0);
}

// Without pipeline time: the scene's "time" or, with UseSceneTime off, Time.
TEST(SDFSceneSource, TimeWithoutRequest)
{
  vtkNew<vtkSDFSceneSource> source;
  source->SetSceneText(
    R"J({"sdf": {"type": "sphere", "radius": "1+0.5*sin(t)"}, "time": 1.5707963267948966})J");
  source->Update();
  EXPECT_NEAR(OutputTime(source), vtkMath::Pi() / 2, 1e-12);
  double b[6];
  source->GetOutput()->GetBounds(b);
  EXPECT_NEAR(b[1], 1.5, 1e-6);
  source->UseSceneTimeOff();
  source->SetTime(0.0);
  source->Update();
  source->GetOutput()->GetBounds(b);
  EXPECT_NEAR(b[1], 1.0, 1e-6);
}

// SceneText wins over FileName; it may be a node or a whole scene.
TEST(SDFSceneSource, SceneText)
{
  vtkNew<vtkSDFSceneSource> source;
  source->SetFileName(Scene("csg.json").c_str());
  source->SetSceneText(R"J({"type": "sphere", "center": [1, 2, 3], "radius": 0.5})J");
  source->Update();
  const double b[6] = { 0.5, 1.5, 1.5, 2.5, 2.5, 3.5 };
  ExpectBox(source->GetOutput(), b, 1e-6);
  NodePtr node = ReadOutput(source);
  EXPECT_STREQ(node->GetNodeType(), "sphere");
  EXPECT_NEAR(Eval(node, 1, 2, 3), -0.5, 1e-6);

  source->SetSceneText(R"J({"sdf": {"type": "box", "size": [2, 4, 6]}})J");
  source->Update();
  EXPECT_STREQ(ReadOutput(source)->GetNodeType(), "box");
  source->SetSceneText("");
  source->Update();
  EXPECT_STREQ(ReadOutput(source)->GetNodeType(), "difference");
}

// Missing files, bad JSON and bad values are errors with an empty output; the source
// recovers once the input is fixed.
TEST(SDFSceneSource, Errors)
{
  vtkNew<vtkSDFSceneSource> source;
  ErrorCatcher errors(source);
  source->SetFileName("/nonexistent/scene.json");
  source->Update();
  EXPECT_TRUE(errors.Contains("/nonexistent/scene.json: cannot read the scene file"));
  EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(source->GetSDF(), nullptr);

  // A file's faults name the file; a device that never ends is refused past the size cap
  // (vtkSDFScene::GetMaximumFileSize), not read for ever.
  const std::string bad = std::string(SDFTRACE_TEST_OUTPUT_DIR) + "/bad-scene.json";
  {
    std::ofstream(bad) << R"J({"sdf": {"type": "sphere", "radius": -1}})J";
  }
  errors.Messages.clear();
  source->SetFileName(bad.c_str());
  source->Update();
  EXPECT_TRUE(errors.Contains(bad + ": /sdf/radius")) << source->GetLastError();
  errors.Messages.clear();
  source->SetFileName("/dev/zero");
  source->Update();
  EXPECT_TRUE(errors.Contains("/dev/zero: more than")) << source->GetLastError();
  EXPECT_EQ(source->GetSDF(), nullptr);

  errors.Messages.clear();
  source->SetSceneText("{ not json");
  source->Update();
  EXPECT_TRUE(errors.Contains("not a JSON object")) << source->GetLastError();
  EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 0);

  errors.Messages.clear();
  source->SetSceneText(
    R"J({"sdf": {"type": "union", "children": [{"type": "sphere", "radius": -1}]}})J");
  source->Update();
  EXPECT_TRUE(errors.Contains("/sdf/children/0/radius")) << source->GetLastError();
  EXPECT_FALSE(
    source->GetOutput()->GetFieldData()->GetAbstractArray(vtkSDFFieldData::GetSDFArrayName()));

  errors.Messages.clear();
  source->SetSceneText(R"J({"type": "teapot"})J");
  source->Update();
  EXPECT_FALSE(errors.Messages.empty());

  // Unbounded: an error without ProxyBounds, the given box with them.
  errors.Messages.clear();
  source->SetSceneText(R"J({"type": "plane"})J");
  source->Update();
  EXPECT_TRUE(errors.Contains("unbounded"));
  source->SetProxyBounds(-2, 2, -1, 1, -3, 3);
  source->Update();
  const double pb[6] = { -2, 2, -1, 1, -3, 3 };
  ExpectBox(source->GetOutput(), pb);

  errors.Messages.clear();
  source->SetProxyBounds(0, -1, 0, -1, 0, -1);
  source->SetSceneText(R"J({"type": "sphere"})J");
  source->Update();
  EXPECT_TRUE(errors.Messages.empty());
  EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 8);
}

// Pieces are slabs of the whole box along its longest side, each with the whole tree.
TEST(SDFSceneSource, Pieces)
{
  vtkNew<vtkSDFSceneSource> source;
  source->SetSceneText(R"J({"type": "box", "size": [1, 8, 2]})J");
  source->Update();
  double whole[6];
  source->GetOutput()->GetBounds(whole);
  const std::string json = vtkSDFFieldData::GetSDFText(source->GetOutput());
  double y = whole[2];
  for (int p = 0; p < 4; ++p)
  {
    source->UpdatePiece(p, 4, 0);
    vtkPolyData* out = source->GetOutput();
    double b[6];
    out->GetBounds(b);
    EXPECT_DOUBLE_EQ(b[0], whole[0]);
    EXPECT_DOUBLE_EQ(b[1], whole[1]);
    EXPECT_NEAR(b[2], y, 1e-12);
    EXPECT_NEAR(b[3] - b[2], (whole[3] - whole[2]) / 4, 1e-12);
    y = b[3];
    EXPECT_EQ(vtkSDFFieldData::GetSDFText(out), json);
    double region[6];
    ASSERT_TRUE(vtkSDFFieldData::GetRegion(out, region));
    EXPECT_DOUBLE_EQ(region[3], whole[3]);
  }
  EXPECT_DOUBLE_EQ(y, whole[3]);
}

// Each primitive with its parameters; bad values are errors.
TEST(SDFPrimitiveSource, Primitives)
{
  vtkNew<vtkSDFPrimitiveSource> source;
  source->SetNodeType("sphere");
  source->SetCenter(1, 0, 0);
  source->SetRadius(2);
  source->Update();
  NodePtr node = ReadOutput(source);
  EXPECT_NEAR(Eval(node, 1, 0, 0), -2, 1e-6);
  EXPECT_NEAR(Eval(node, 5, 0, 0), 2, 1e-6);

  source->SetNodeType("torus");
  source->SetCenter(0, 0, 0);
  source->SetMajorRadius(2);
  source->SetMinorRadius(0.5);
  source->Update();
  node = ReadOutput(source);
  EXPECT_STREQ(node->GetNodeType(), "torus");
  EXPECT_NEAR(node->GetParameter("majorRadius"), 2, 1e-12);
  EXPECT_NEAR(node->GetParameter("minorRadius"), 0.5, 1e-12);

  for (const char* type : { "box", "roundedBox", "capsule", "cappedCylinder", "cone", "ellipsoid" })
  {
    source->SetNodeType(type);
    source->Update();
    EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 8) << type;
    EXPECT_STREQ(ReadOutput(source)->GetNodeType(), type);
  }
  source->SetNodeType("plane");
  source->SetNormal(0, 0, 1);
  source->SetOffset(0.5);
  source->SetProxyBounds(-1, 1, -1, 1, -1, 1);
  source->Update();
  node = ReadOutput(source);
  EXPECT_NEAR(std::abs(Eval(node, 0, 0, 0)), 0.5, 1e-6);

  source->SetUseColor(true);
  source->SetColor(1, 0, 0);
  source->Update();
  node = ReadOutput(source);
  EXPECT_TRUE(node->GetHasColor());
  EXPECT_DOUBLE_EQ(node->GetColor()[0], 1.0);

  ErrorCatcher errors(source);
  source->SetNodeType("sphere");
  source->SetRadius(-1);
  source->Update();
  EXPECT_TRUE(errors.Contains("sphere.radius"))
    << (errors.Messages.empty() ? "" : errors.Messages[0]);
  EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 0);
  errors.Messages.clear();
  source->SetNodeType("union");
  source->Update();
  EXPECT_TRUE(errors.Contains("not an SDF primitive"));
}

// CSG of two primitives, checked against min/max of their distances.
TEST(SDFCombine, Operations)
{
  vtkNew<vtkSDFPrimitiveSource> a;
  a->SetNodeType("sphere");
  a->SetRadius(1);
  vtkNew<vtkSDFPrimitiveSource> b;
  b->SetNodeType("box");
  b->SetCenter(1, 0, 0);
  b->SetSize(1, 1, 1);
  a->Update();
  b->Update();
  NodePtr na = ReadOutput(a);
  NodePtr nb = ReadOutput(b);

  vtkNew<vtkSDFCombine> combine;
  combine->AddInputConnection(a->GetOutputPort());
  combine->AddInputConnection(b->GetOutputPort());
  const double pts[][3] = { { 0, 0, 0 }, { 1.2, 0.1, 0 }, { 0.6, 0.7, 0.2 }, { -2, 0, 1 } };

  combine->SetOperationToUnion();
  combine->Update();
  NodePtr u = ReadOutput(combine);
  EXPECT_STREQ(u->GetNodeType(), "union");
  for (const auto& p : pts)
  {
    EXPECT_NEAR(Eval(u, p[0], p[1], p[2]),
      std::min(Eval(na, p[0], p[1], p[2]), Eval(nb, p[0], p[1], p[2])), 1e-6);
  }
  double bounds[6];
  combine->GetOutput()->GetBounds(bounds);
  EXPECT_NEAR(bounds[0], -1, 1e-6);
  EXPECT_NEAR(bounds[1], 2, 1e-6); // the box's size is its half size

  combine->SetOperationToIntersection();
  combine->Update();
  NodePtr i = ReadOutput(combine);
  for (const auto& p : pts)
  {
    EXPECT_NEAR(Eval(i, p[0], p[1], p[2]),
      std::max(Eval(na, p[0], p[1], p[2]), Eval(nb, p[0], p[1], p[2])), 1e-6);
  }

  combine->SetOperationToDifference();
  combine->Update();
  NodePtr d = ReadOutput(combine);
  for (const auto& p : pts)
  {
    EXPECT_NEAR(Eval(d, p[0], p[1], p[2]),
      std::max(Eval(na, p[0], p[1], p[2]), -Eval(nb, p[0], p[1], p[2])), 1e-6);
  }

  // Smooth union lies below the union, by at most radius / 4 for this polynomial form.
  combine->SetOperationToSmoothUnion();
  combine->SetRadius(0.4);
  combine->Update();
  NodePtr s = ReadOutput(combine);
  EXPECT_STREQ(s->GetNodeType(), "smoothUnion");
  EXPECT_NEAR(s->GetParameter("radius"), 0.4, 1e-12);
  for (const auto& p : pts)
  {
    const double m = std::min(Eval(na, p[0], p[1], p[2]), Eval(nb, p[0], p[1], p[2]));
    EXPECT_LE(Eval(s, p[0], p[1], p[2]), m + 1e-6);
    EXPECT_GE(Eval(s, p[0], p[1], p[2]), m - 0.4);
  }

  // Blend with an expression: time-dependent output.
  combine->SetOperationToBlend();
  combine->SetFactorExpression("0.5+0.5*sin(t)");
  combine->UpdateTimeStep(0.0);
  NodePtr bl = ReadOutput(combine);
  EXPECT_STREQ(bl->GetParameterExpression("factor", 0), "0.5+0.5*sin(t)");
  EXPECT_TRUE(bl->IsTimeDependent());
  EXPECT_DOUBLE_EQ(OutputTime(combine), 0.0);
}

// Three inputs: difference subtracts the union of the others; blend refuses.
TEST(SDFCombine, ThreeInputsAndErrors)
{
  vtkNew<vtkSDFPrimitiveSource> a;
  a->SetNodeType("box");
  a->SetSize(4, 1, 1);
  vtkNew<vtkSDFPrimitiveSource> b;
  b->SetCenter(-2, 0, 0);
  b->SetRadius(0.5);
  vtkNew<vtkSDFPrimitiveSource> c;
  c->SetCenter(2, 0, 0);
  c->SetRadius(0.5);
  vtkNew<vtkSDFCombine> combine;
  combine->AddInputConnection(a->GetOutputPort());
  combine->AddInputConnection(b->GetOutputPort());
  combine->AddInputConnection(c->GetOutputPort());
  combine->SetOperationToDifference();
  combine->Update();
  NodePtr d = ReadOutput(combine);
  ASSERT_EQ(d->GetNumberOfChildren(), 2);
  EXPECT_STREQ(d->GetChild(1)->GetNodeType(), "union");
  EXPECT_GT(Eval(d, 2, 0, 0), 0.0);  // drilled out
  EXPECT_GT(Eval(d, -2, 0, 0), 0.0); // drilled out
  EXPECT_LT(Eval(d, 0, 0, 0), 0.0);  // kept

  ErrorCatcher errors(combine);
  combine->SetOperationToBlend();
  combine->Update();
  EXPECT_TRUE(errors.Contains("exactly two inputs"));
  EXPECT_EQ(combine->GetOutput()->GetNumberOfPoints(), 0);

  errors.Messages.clear();
  combine->SetOperationToSmoothUnion();
  combine->SetRadius(-1);
  combine->Update();
  EXPECT_TRUE(errors.Contains("smoothUnion.radius"));

  // An input without an SDF field.
  errors.Messages.clear();
  vtkNew<vtkPolyData> plain;
  vtkNew<vtkSDFCombine> bad;
  ErrorCatcher badErrors(bad);
  bad->AddInputData(plain);
  bad->Update();
  EXPECT_TRUE(badErrors.Contains("carries no SDF"));
}

// A composite input whose leaf carries the SDF (ParaView's multiblocks).
TEST(SDFFieldData, CompositeInput)
{
  vtkNew<vtkSDFPrimitiveSource> a;
  a->Update();
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetNumberOfBlocks(2);
  vtkNew<vtkPolyData> empty;
  mb->SetBlock(0, empty);
  mb->SetBlock(1, a->GetOutput());
  EXPECT_TRUE(vtkSDFFieldData::HasSDF(mb));
  EXPECT_EQ(vtkSDFFieldData::FindSDFData(mb), a->GetOutput());
  vtkNew<vtkSDFTransformFilter> t;
  t->SetInputData(mb);
  t->SetTranslation(0, 3, 0);
  t->Update();
  NodePtr n = ReadOutput(t);
  EXPECT_NEAR(Eval(n, 0, 3, 0), -1, 1e-6);
  EXPECT_FALSE(vtkSDFFieldData::HasSDF(empty));
}

// Each transform against the closed form of the transformed sphere or box.
TEST(SDFTransformFilter, Operations)
{
  vtkNew<vtkSDFPrimitiveSource> sphere;
  sphere->SetRadius(1);
  vtkNew<vtkSDFTransformFilter> t;
  t->SetInputConnection(sphere->GetOutputPort());

  t->SetOperationToTranslate();
  t->SetTranslation(2, 0, 0);
  t->Update();
  NodePtr n = ReadOutput(t);
  EXPECT_STREQ(n->GetNodeType(), "translate");
  EXPECT_NEAR(Eval(n, 2, 0, 0), -1, 1e-6);
  double b[6];
  t->GetOutput()->GetBounds(b);
  EXPECT_NEAR(b[0], 1, 1e-6);
  EXPECT_NEAR(b[1], 3, 1e-6);

  t->SetOperationToScale();
  t->SetScaleFactor(2);
  t->Update();
  n = ReadOutput(t);
  EXPECT_NEAR(Eval(n, 0, 0, 0), -2, 1e-6);
  EXPECT_NEAR(Eval(n, 3, 0, 0), 1, 1e-6);

  t->SetOperationToRound();
  t->SetRoundRadius(0.25);
  t->Update();
  EXPECT_NEAR(Eval(ReadOutput(t), 2, 0, 0), 0.75, 1e-6);

  t->SetOperationToOnion();
  t->SetOnionThickness(0.1);
  t->Update();
  EXPECT_NEAR(Eval(ReadOutput(t), 0, 0, 0), 0.9, 1e-6);

  // Rotating a box (half sizes 4, 1, 1) 90 degrees about z swaps its x and y extents.
  vtkNew<vtkSDFPrimitiveSource> box;
  box->SetNodeType("box");
  box->SetSize(4, 1, 1);
  t->SetInputConnection(box->GetOutputPort());
  t->SetOperationToRotate();
  t->SetRotationAxis(0, 0, 1);
  t->SetRotationAngle(90);
  t->Update();
  t->GetOutput()->GetBounds(b);
  EXPECT_NEAR(b[3] - b[2], 8, 1e-3);
  n = ReadOutput(t);
  EXPECT_NEAR(Eval(n, 0, 1.5, 0), -1, 1e-5);

  // Twist and bend are bounds: they divide by a constant of their own above 1.
  t->SetOperationToTwist();
  t->SetTwistAxis(1, 0, 0);
  t->SetTwistRate(0.5);
  t->Update();
  n = ReadOutput(t);
  EXPECT_STREQ(n->GetNodeType(), "twist");
  EXPECT_GT(n->GetLocalLipschitz(), 1.0);
  t->SetOperationToBend();
  t->SetBendRate(0.2);
  t->Update();
  EXPECT_STREQ(ReadOutput(t)->GetNodeType(), "bend");

  // A time expression: the pipeline time reaches it.
  t->SetOperationToRotate();
  t->SetExpression("90*t");
  t->UpdateTimeStep(1.0);
  n = ReadOutput(t, 1.0);
  EXPECT_TRUE(n->IsTimeDependent());
  EXPECT_NEAR(n->GetParameter("angle"), 90, 1e-9);
  t->GetOutput()->GetBounds(b);
  EXPECT_NEAR(b[3] - b[2], 8, 1e-3);
  EXPECT_DOUBLE_EQ(OutputTime(t), 1.0);

  ErrorCatcher errors(t);
  t->SetOperationToTranslate();
  t->Update();
  EXPECT_TRUE(errors.Contains("no scalar parameter"));
  errors.Messages.clear();
  t->SetExpression("");
  t->SetOperationToScale();
  t->SetScaleFactor(0);
  t->Update();
  EXPECT_TRUE(errors.Contains("scale.factor"));
  EXPECT_EQ(t->GetOutput()->GetNumberOfPoints(), 0);
}

// Filters chain: transform of a combination of a scene source, time flowing through.
TEST(SDFTransformFilter, PipelineTime)
{
  vtkNew<vtkSDFSceneSource> scene;
  scene->SetFileName(Scene("csg.json").c_str());
  vtkNew<vtkSDFPrimitiveSource> ball;
  ball->SetCenter(3, 0, 0);
  vtkNew<vtkSDFCombine> combine;
  combine->AddInputConnection(scene->GetOutputPort());
  combine->AddInputConnection(ball->GetOutputPort());
  vtkNew<vtkSDFTransformFilter> t;
  t->SetInputConnection(combine->GetOutputPort());
  t->SetTranslation(0, 0, 1);
  t->UpdateInformation();
  EXPECT_TRUE(t->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()));
  t->UpdateTimeStep(2.0);
  EXPECT_DOUBLE_EQ(OutputTime(scene), 2.0);
  EXPECT_DOUBLE_EQ(OutputTime(t), 2.0);
  NodePtr n = ReadOutput(t, 2.0);
  EXPECT_NEAR(Eval(n, 3, 0, 1), -1, 1e-6);
  EXPECT_TRUE(n->IsTimeDependent());
}
