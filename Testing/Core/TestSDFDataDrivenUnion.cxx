// Data-driven unions: a union's run of at least DataDrivenThreshold same-kind primitives
// is folded through a BVH, in C++ and in GLSL from a data texture. Its values are the
// plain union's bit for bit, its source and uniform array do not grow with the run, and
// its data follows every edit.
#include "SDFTestUtilities.h"

#include "vtkSDFGLSLWriter.h"

#include <gtest/gtest.h>

using namespace sdftest;

namespace
{
// A cloud of n spheres (SphereCloud), optionally beside a twisted box (a costly child,
// culled by its box) and a ground plane (unbounded).
vtkSmartPointer<vtkSDFBoolean> SphereUnion(int n, bool others, int threshold)
{
  auto u = SphereCloud(n, 1.0, threshold);
  if (others)
  {
    u->AddChild(Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(0.4, 2.0, 0.4)) }), "rate", 1.5));
    u->AddChild(Plane(dvec3(0, 1, 0), 4.5));
  }
  return u;
}

// Values (and batches, and colours' distances) of two trees at random points, which must
// agree bit for bit.
void ExpectSameValues(vtkSDFNode* a, vtkSDFNode* b, unsigned seed)
{
  a->Update();
  b->Update();
  Sampler s(seed);
  std::vector<glm::vec3> points(vtkSDFNode::MaximumBatchSize);
  for (int round = 0; round < 8; ++round)
  {
    for (glm::vec3& p : points)
    {
      p = glm::vec3(s.InCube(round < 6 ? 4.5 : 12.0));
    }
    std::vector<float> da(points.size());
    std::vector<float> db(points.size());
    a->EvaluateBatch(points.data(), da.data(), static_cast<int>(points.size()));
    b->EvaluateBatch(points.data(), db.data(), static_cast<int>(points.size()));
    for (size_t i = 0; i < points.size(); ++i)
    {
      const glm::vec3& p = points[i];
      ASSERT_EQ(a->Evaluate(p), b->Evaluate(p)) << p.x << " " << p.y << " " << p.z;
      ASSERT_EQ(da[i], a->Evaluate(p)) << i;
      ASSERT_EQ(db[i], b->Evaluate(p)) << i;
      ASSERT_EQ(a->EvaluateColor(p).x, b->EvaluateColor(p).x) << i;
    }
  }
}

std::string Emit(vtkSDFNode* root, int& uniforms, int& data)
{
  vtkNew<vtkSDFGLSLWriter> w;
  EXPECT_TRUE(w->AddScene(root, "sdfMap"));
  uniforms = w->GetNumberOfUniformValues();
  data = w->GetNumberOfData();
  return w->GetSource();
}
}

//------------------------------------------------------------------------------
// The largest group of centred, bounded primitives of one kind becomes the run, from the
// threshold on; planes (unbounded), transformed primitives and other operators do not.
TEST(SDFDataDrivenUnion, TheLargestSameKindGroupFromTheThresholdOn)
{
  EXPECT_EQ(SphereUnion(15, false, 16)->GetNumberOfDataDrivenChildren(), 0);
  EXPECT_EQ(SphereUnion(16, false, 16)->GetNumberOfDataDrivenChildren(), 16);
  EXPECT_EQ(SphereUnion(40, true, 16)->GetNumberOfDataDrivenChildren(), 40);
  EXPECT_EQ(SphereUnion(40, true, 0)->GetNumberOfDataDrivenChildren(), 0);
  EXPECT_EQ(SphereUnion(40, true, 41)->GetNumberOfDataDrivenChildren(), 0);

  auto mixed = SphereUnion(20, false, 16);
  for (int i = 0; i < 24; ++i)
  {
    mixed->AddChild(Box(dvec3(i, 0, 0), dvec3(0.2)));
    mixed->AddChild(With<vtkSDFTranslate>({ Sphere(dvec3(0.0), 0.1) }));
  }
  EXPECT_EQ(mixed->GetNumberOfDataDrivenChildren(), 24);
  auto planes = Make<vtkSDFBoolean>();
  auto intersection = MakeOp<vtkSDFBoolean>(vtkSDFBoolean::INTERSECTION);
  for (int i = 0; i < 20; ++i)
  {
    planes->AddChild(Plane(dvec3(0, 1, 0), i));
    intersection->AddChild(Sphere(dvec3(0.01 * i, 0, 0), 1.0));
  }
  EXPECT_EQ(planes->GetNumberOfDataDrivenChildren(), 0);
  EXPECT_EQ(intersection->GetNumberOfDataDrivenChildren(), 0);
}

//------------------------------------------------------------------------------
// Scalar, batch and colour-distance values equal the plain union's, with and without
// other children (evaluated before the run, and behind a box test after it).
TEST(SDFDataDrivenUnion, ValuesAreThePlainUnionsBitForBit)
{
  for (int n : { 16, 200, 3000 })
  {
    for (bool others : { false, true })
    {
      SCOPED_TRACE(std::to_string(n) + (others ? " with others" : ""));
      auto run = SphereUnion(n, others, 16);
      auto plain = SphereUnion(n, others, 0);
      ASSERT_EQ(run->GetNumberOfDataDrivenChildren(), n);
      ExpectSameValues(run, plain, 5 + static_cast<unsigned>(n));
    }
  }
  // Another kind, with parameters after the centre of both sizes.
  auto tori = Make<vtkSDFBoolean>();
  auto plainTori = MakeOp<vtkSDFBoolean>(vtkSDFBoolean::UNION);
  plainTori->SetDataDrivenThreshold(0);
  Sampler s(3);
  for (int i = 0; i < 100; ++i)
  {
    const dvec3 c = s.InCube(4.0);
    const double r = s.Uniform(0.05, 0.2);
    tori->AddChild(Torus(c, 2.5 * r, r));
    plainTori->AddChild(Torus(c, 2.5 * r, r));
  }
  ASSERT_EQ(tori->GetNumberOfDataDrivenChildren(), 100);
  ExpectSameValues(tori, plainTori, 9);
}

//------------------------------------------------------------------------------
// The colour is the nearest child's, as the plain union's (away from exact ties).
TEST(SDFDataDrivenUnion, ColoursAreTheNearestChilds)
{
  auto run = SphereUnion(300, true, 16);
  auto plain = SphereUnion(300, true, 0);
  for (auto* u : { run.Get(), plain.Get() })
  {
    for (int i = 0; i < u->GetNumberOfChildren(); ++i)
    {
      u->GetChild(i)->SetColor((i % 7) / 7.0, (i % 5) / 5.0, (i % 3) / 3.0);
    }
  }
  run->Update();
  plain->Update();
  Sampler s(8);
  for (int i = 0; i < 2000; ++i)
  {
    const glm::vec3 p(s.InCube(4.5));
    const glm::vec4 a = run->EvaluateColor(p);
    const glm::vec4 b = plain->EvaluateColor(p);
    ASSERT_EQ(a.x, b.x);
    ASSERT_EQ(glm::vec3(a.y, a.z, a.w), glm::vec3(b.y, b.z, b.w)) << i;
  }
}

//------------------------------------------------------------------------------
// Time-dependent and edited children: the BVH follows, so values stay the plain union's.
TEST(SDFDataDrivenUnion, EditsAndTimeMoveTheRun)
{
  auto run = SphereUnion(64, false, 16);
  auto plain = SphereUnion(64, false, 0);
  for (auto* u : { run.Get(), plain.Get() })
  {
    u->GetChild(3)->SetParameterExpression("center", 0, "3*sin(t)");
    u->GetChild(7)->SetParameter("radius", 1.5);
  }
  for (double t : { 0.0, 0.7, 2.0 })
  {
    run->SetTime(t);
    plain->SetTime(t);
    ExpectSameValues(run, plain, 21);
  }
}

//------------------------------------------------------------------------------
// The emitted source and the uniform array do not grow with the run; an edit changes
// the data texels but not the source (TestSDFGLSL compiles it).
TEST(SDFDataDrivenUnion, SourceIsBoundedAndEditsChangeOnlyData)
{
  int uniforms100 = 0, uniforms10k = 0, data = 0, plainUniforms = 0;
  auto small = SphereUnion(100, true, 16);
  auto large = SphereUnion(10000, true, 16);
  const std::string s100 = Emit(small, uniforms100, data);
  EXPECT_EQ(data, 1);
  const std::string s10k = Emit(large, uniforms10k, data);
  EXPECT_EQ(data, 1);
  EXPECT_EQ(uniforms100, uniforms10k);
  EXPECT_LT(uniforms10k, 200);
  EXPECT_LT(s10k.size(), s100.size() + 100) << "the source must not grow with the run";
  const std::string plain = Emit(SphereUnion(100, true, 0), plainUniforms, data);
  EXPECT_EQ(data, 0);
  EXPECT_GT(plainUniforms, 700);
  EXPECT_NE(small->GetStructureKey(), SphereUnion(100, true, 0)->GetStructureKey());

  vtkNew<vtkSDFGLSLWriter> w;
  ASSERT_TRUE(w->AddScene(small, "sdfMap"));
  const std::string key = small->GetStructureKey();
  std::vector<float> before, after;
  w->CollectData(0, before);
  const size_t row = 4 * static_cast<size_t>(vtkSDFGLSLWriter::GetDataWidth());
  ASSERT_GT(before.size(), 0u);
  EXPECT_EQ(before.size() % row, 0u);
  small->GetChild(5)->SetParameter("radius", 0.9);
  w->CollectData(0, after);
  EXPECT_NE(before, after);
  EXPECT_EQ(small->GetStructureKey(), key);
}
