// Local bounds: a node that is no isometry divides only its own value by its own constant,
// so exact objects beside it keep exact distances; outside its box every node's value is
// at least the distance to the box, which lets unions and differences skip (cull) a
// costly child whose box is far without changing their value; batches cull the same.
#include "SDFTestUtilities.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cfloat>
#include <cstdlib>
#include <fstream>
#include <unistd.h>

using namespace sdftest;

namespace
{
// Signed distance to the box b (vtkSDFNode::ComputeBounds layout), in double.
double BoxBoundsDistance(const double b[6], const dvec3& p)
{
  const dvec3 lo(b[0], b[2], b[4]);
  const dvec3 hi(b[1], b[3], b[5]);
  return BoxDistance(p, 0.5 * (lo + hi), 0.5 * (hi - lo));
}

/**
 * A sphere whose evaluations are counted, declared as costly as a subtree, so that an
 * operator tests its box before evaluating it.
 */
class CountingSphere : public vtkSDFNode
{
public:
  static CountingSphere* New();
  vtkTypeMacro(CountingSphere, vtkSDFNode);
  const char* GetNodeType() override { return "countingSphere"; }
  bool ComputeBounds(double b[6]) override
  {
    const double r = this->Radius;
    const double box[6] = { this->C.x - r, this->C.x + r, this->C.y - r, this->C.y + r,
      this->C.z - r, this->C.z + r };
    std::copy(box, box + 6, b);
    return true;
  }
  float Evaluate(const glm::vec3& p) const override
  {
    ++this->Count;
    return glm::length(p - glm::vec3(this->C)) - static_cast<float>(this->Radius);
  }
  dvec3 C = dvec3(0.0);
  double Radius = 1.0;
  mutable std::atomic<long> Count{ 0 };

protected:
  CountingSphere() = default;
  int GetOwnEvaluationCost() override { return vtkSDFNode::GetCullingCost(); }
  void WriteGLSL(vtkSDFGLSLWriter*, int, const std::vector<std::string>&, std::string& body,
    std::string&) override
  {
    body = "  return length(p) - 1.0f;\n";
  }
};
vtkStandardNewMacro(CountingSphere);

vtkSmartPointer<CountingSphere> Counting(dvec3 c, double r)
{
  auto n = Make<CountingSphere>();
  n->C = c;
  n->Radius = r;
  return n;
}

// The value of a fold node computed from its children's values without any culling: the
// operator folded over every child in order (and an intersection's box clamp).
double Unculled(vtkSDFNode* n, const dvec3& p)
{
  using glm::max;
  using glm::min;
  const glm::vec3 q(p);
  std::vector<float> v;
  for (int i = 0; i < n->GetNumberOfChildren(); ++i)
  {
    v.push_back(n->GetChild(i)->Evaluate(q));
  }
  const std::string type = n->GetNodeType();
  const float k =
    n->GetNumberOfParameters() > 0 ? static_cast<float>(n->GetParameter("radius")) : 0;
  float d = v[0];
  for (size_t i = 1; i < v.size(); ++i)
  {
    if (type == "union")
    {
      d = min(d, v[i]);
    }
    else if (type == "difference")
    {
      d = max(d, -v[i]);
    }
    else if (type == "smoothUnion" || type == "smoothDifference")
    {
      // The smooth minimum, written out; a smooth difference is -smin(-d, v).
      const float a = type == "smoothUnion" ? d : -d;
      const float h = max(k - std::abs(a - v[i]), 0.0f) / k;
      const float s = min(a, v[i]) - h * h * k * 0.25f;
      d = type == "smoothUnion" ? s : -s;
    }
  }
  return d;
}
}

//------------------------------------------------------------------------------
// Outside its box, every node's value is at least the distance to the box: the property
// the culling rests on (and round, onion and smooth union's padded boxes).
TEST(SDFLocalBounds, OutsideItsBoxTheValueIsAtLeastTheBoxDistance)
{
  int checked = 0;
  for (const Case& c : Catalogue())
  {
    SCOPED_TRACE(c.Name);
    NodePtr n = c.Build();
    n->SetTime(c.Time);
    n->Update();
    double b[6];
    if (!n->ComputeBounds(b))
    {
      continue;
    }
    const auto shell = ScaledBox(b, 3.0, 1.0);
    Sampler s(99);
    int outside = 0;
    for (int i = 0; i < 4000; ++i)
    {
      const dvec3 p = s.InBox(shell.data());
      const double a = BoxBoundsDistance(b, p);
      if (a <= 0.0)
      {
        continue;
      }
      ++outside;
      ASSERT_GE(n->Evaluate(glm::vec3(p)), a * (1.0 - 1e-5) - 1e-5)
        << p.x << " " << p.y << " " << p.z;
    }
    EXPECT_GT(outside, 1000);
    ++checked;
  }
  EXPECT_GE(checked, 50);
}

//------------------------------------------------------------------------------
// An exact box beside a twist keeps its exact distance, and so does what the tracer
// steps by (the value over the tree's constant): the twist's constant divides only the
// twist's value.
TEST(SDFLocalBounds, ExactBoxBesideATwistKeepsItsDistance)
{
  const dvec3 c(3.0, 0.0, 0.0);
  const dvec3 h(0.5, 0.7, 0.4);
  auto twist = Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(0.4, 2.0, 0.4)) }), "rate", 1.5);
  auto root = With<vtkSDFBoolean>({ twist, Box(c, h) });
  root->Update();
  ASSERT_GT(twist->GetLocalLipschitz(), 1.5);
  EXPECT_DOUBLE_EQ(root->GetLipschitz(), 1.0);
  double tb[6];
  ASSERT_TRUE(twist->ComputeBounds(tb));
  Sampler s(5);
  int near = 0;
  for (int i = 0; i < 3000; ++i)
  {
    const dvec3 p = c + s.InCube(1.5);
    const double exact = BoxDistance(p, c, h);
    if (BoxBoundsDistance(tb, p) <= exact)
    {
      continue; // the twist may be nearer
    }
    ++near;
    ASSERT_NEAR(Eval(root, p) / root->GetLipschitz(), exact, 2e-6 * (1.0 + std::abs(exact)));
  }
  EXPECT_GT(near, 1000);
  // Inside the twist's region the value is the twisted child's over the twist's constant.
  const dvec3 q(0.2, 1.0, 0.1);
  const double angle = 1.5 * q.y * 180.0 / Pi;
  const dvec3 r = glm::transpose(Rotation(dvec3(0, 1, 0), angle)) * q;
  EXPECT_NEAR(Eval(twist, q),
    BoxDistance(r, dvec3(0.0), dvec3(0.4, 2.0, 0.4)) / twist->GetLocalLipschitz(), 1e-5);
}

//------------------------------------------------------------------------------
// Culling changes no value: every union, difference and smooth union of the catalogue
// equals its operator folded over all of its children, evaluated point by point and in
// batches (bit for bit the same).
TEST(SDFLocalBounds, CullingChangesNoValue)
{
  int folds = 0;
  for (const Case& c : Catalogue())
  {
    SCOPED_TRACE(c.Name);
    NodePtr n = c.Build();
    n->SetTime(c.Time);
    n->Update();
    const std::string type = n->GetNodeType();
    if (type != "union" && type != "difference" && type != "smoothUnion" &&
      type != "smoothDifference")
    {
      continue;
    }
    ++folds;
    const double box[6] = { -4, 4, -4, 4, -4, 4 };
    Sampler s(3);
    std::vector<glm::vec3> points(vtkSDFNode::MaximumBatchSize);
    for (glm::vec3& p : points)
    {
      const dvec3 x = s.InBox(box);
      p = glm::vec3(x);
      const double want = Unculled(n, x);
      ASSERT_NEAR(n->Evaluate(p), want, 1e-6 * (1.0 + std::abs(want)))
        << x.x << " " << x.y << " " << x.z;
    }
    std::vector<float> batch(points.size());
    n->EvaluateBatch(points.data(), batch.data(), static_cast<int>(points.size()));
    for (size_t i = 0; i < points.size(); ++i)
    {
      ASSERT_EQ(batch[i], n->Evaluate(points[i])) << i;
    }
  }
  EXPECT_GE(folds, 6);
}

//------------------------------------------------------------------------------
// A costly child is evaluated only where its box comes nearer than the value so far; a
// union evaluates its cheap children first whatever their order; a difference skips its
// subtracted child where the first is far; the result is the plain fold's.
TEST(SDFLocalBounds, FarCostlyChildrenAreNotEvaluated)
{
  auto far = Counting(dvec3(10.0, 0.0, 0.0), 1.0);
  auto u = With<vtkSDFBoolean>({ far, Sphere(dvec3(0.0), 1.0) }); // the costly child first
  u->Update();
  Sampler s(8);
  const int n = 2000;
  std::vector<glm::vec3> points;
  for (int i = 0; i < n; ++i)
  {
    const dvec3 p = s.InCube(3.0);
    points.emplace_back(p);
    ASSERT_NEAR(u->Evaluate(glm::vec3(p)),
      std::min(SphereDistance(p, dvec3(0.0), 1.0), SphereDistance(p, far->C, 1.0)), 1e-5);
  }
  // Points within 3 of the origin are at least 6 from the far sphere's box, farther than
  // the near sphere (at most 4.2 away): the far one is never evaluated, but by the check.
  EXPECT_EQ(far->Count.load(), 0) << "the far child was evaluated";
  std::vector<float> d(points.size());
  u->EvaluateMany(points.data(), d.data(), points.size());
  EXPECT_EQ(far->Count.load(), 0) << "a batch evaluated the far child";
  // Near it, it is evaluated (and gives the value).
  EXPECT_NEAR(u->Evaluate(glm::vec3(10.5f, 0.0f, 0.0f)), -0.5, 1e-6);
  EXPECT_EQ(far->Count.load(), 1);

  // A difference: the subtracted costly child only where the first operand's value is
  // below minus its box distance, i.e. near or inside the first operand.
  auto hole = Counting(dvec3(0.0, 0.0, 0.0), 0.5);
  auto diff =
    WithOp<vtkSDFBoolean>(vtkSDFBoolean::DIFFERENCE, { Box(dvec3(0.0), dvec3(1.0)), hole });
  diff->Update();
  EXPECT_NEAR(diff->Evaluate(glm::vec3(5.0f, 0.0f, 0.0f)), 4.0, 1e-6);
  EXPECT_EQ(hole->Count.load(), 0);
  EXPECT_NEAR(diff->Evaluate(glm::vec3(0.0f)), 0.5, 1e-6);
  EXPECT_EQ(hole->Count.load(), 1);

  // A smooth union keeps its order (the fold depends on it) and culls beyond d + radius.
  auto blob = Counting(dvec3(3.0, 0.0, 0.0), 1.0);
  auto su = Param(With<vtkSDFSmoothBoolean>({ Sphere(dvec3(0.0), 1.0), blob }), "radius", 0.5);
  su->Update();
  EXPECT_NEAR(su->Evaluate(glm::vec3(-2.0f, 0.0f, 0.0f)), 1.0, 1e-6); // box 4 away > 1 + 0.5
  EXPECT_EQ(blob->Count.load(), 0);
  su->Evaluate(glm::vec3(1.2f, 0.0f, 0.0f)); // box 0.8 away >= 0.2 + 0.5
  EXPECT_EQ(blob->Count.load(), 0);
  su->Evaluate(glm::vec3(1.5f, 0.0f, 0.0f)); // box 0.5 away < 0.5 + 0.5
  EXPECT_EQ(blob->Count.load(), 1);
}

//------------------------------------------------------------------------------
// With CullChildren on, the GLSL tests the same boxes: a costly child's call sits behind
// sdfBoxNearer, a cheap one's does not, and the union calls its cheap children first; off
// (the default), no call is behind a test. Both compile.
TEST(SDFLocalBounds, EmittedGLSLTestsTheCostlyChildrensBoxes)
{
  auto twist = Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(0.4, 2.0, 0.4)) }), "rate", 1.5);
  auto root = With<vtkSDFBoolean>({ twist, Sphere(dvec3(2.0, 0, 0), 0.5) });
  auto emit = [&](bool cull)
  {
    vtkNew<vtkSDFGLSLWriter> w;
    w->SetCullChildren(cull);
    EXPECT_TRUE(w->AddScene(root, "sdfMap"));
    return w->GetSource();
  };
  const std::string src = emit(true);
  // Functions are numbered in pre-order: sdfN0 the union, sdfN1 the twist, sdfN2 its box,
  // sdfN3 the sphere.
  auto body = [](const std::string& source, const std::string& name)
  {
    const size_t at = source.find("float " + name + "(vec3 p)");
    EXPECT_NE(at, std::string::npos) << name;
    return at == std::string::npos ? std::string()
                                   : source.substr(at, source.find("\n}\n", at) - at);
  };
  const std::string union0 = body(src, "sdfN0");
  EXPECT_NE(union0.find("float d = sdfN3(p);"), std::string::npos) << union0;
  EXPECT_NE(union0.find("if (sdfBoxNearer(p, "), std::string::npos) << union0;
  EXPECT_LT(union0.find("sdfBoxNearer"), union0.find("sdfN1(p)")) << union0;
  EXPECT_EQ(union0.find("sdfBoxNearer", union0.find("sdfBoxNearer") + 1), std::string::npos);
  EXPECT_EQ(body(emit(false), "sdfN0").find("sdfBoxNearer"), std::string::npos);
  // The twist divides its child's value by its own constant (a uniform), the box clamp
  // with 1.
  const std::string twist1 = body(src, "sdfN1");
  EXPECT_NE(twist1.find("sdfClampToRegion(d * sdfP["), std::string::npos) << twist1;
  EXPECT_NE(twist1.find(", 1.0f)"), std::string::npos) << twist1;

  // Every culling rule (union, smooth union, difference, smooth difference) compiles.
  std::string validator;
  for (const char* dir : { "/usr/bin", "/usr/local/bin" })
  {
    const std::string candidate = std::string(dir) + "/glslangValidator";
    if (access(candidate.c_str(), X_OK) == 0)
    {
      validator = candidate;
    }
  }
  if (validator.empty())
  {
    GTEST_SKIP() << "glslangValidator not found: the compile check is skipped";
  }
  vtkNew<vtkSDFGLSLWriter> w;
  w->CullChildrenOn();
  ASSERT_TRUE(w->AddScene(EveryNodeTree(), "sdfMap"));
  const std::string every = w->GetSource();
  const std::string frag = std::string(SDFTRACE_TEST_OUTPUT_DIR) + "/culled_every_node.frag";
  {
    std::ofstream f(frag);
    f << "#version 150\nout vec4 fragColor;\n"
      << every << "\nvoid main(){ fragColor = vec4(sdfMap(vec3(0.0)), sdfMapc(vec3(1.0)).yzw); }\n";
  }
  const std::string cmd = "\"" + validator + "\" \"" + frag + "\" > \"" + frag + ".log\" 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "see " << frag << ".log";
  size_t tests = 0;
  for (size_t at = every.find("sdfBoxNearer(p, "); at != std::string::npos;
       at = every.find("sdfBoxNearer(p, ", at + 1))
  {
    ++tests;
  }
  EXPECT_GE(tests, 5u) << every;
}
