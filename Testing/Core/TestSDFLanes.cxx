// Batch evaluation in structure-of-arrays lanes (vtkSDFNode::EvaluateLanes, and
// EvaluateBatch / EvaluateMany above it): for every node kind, at random points inside,
// outside and near the surface, and for batch lengths 1, 7, 256 and 1000, the values are
// Evaluate()'s bit for bit. The comparison itself is checked on a node whose batch path
// is wrong. The polynomial sine and cosine of the lanes (vtkSDFLanes.h) keep their
// stated error. CTest runs this file twice: as built (AVX2 where the processor has it)
// and with SDFTRACE_LANES=base (the build's own SSE2 loops).
#include "SDFTestUtilities.h"

#include "vtkSDFDefaultScene.h"
#include "vtkSDFLanes.h"
#include "vtkSDFNodeFactory.h"
#include "vtkSDFScene.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

using namespace sdftest;

namespace
{
// A node kind and a tree that holds it.
struct KindCase
{
  std::string Name;
  NodePtr Node;
};

// The children a node of the factory gets when it takes some: a box that is not centred
// (so that unary maps move it), then a sphere and a torus that overlap it.
void AddChildren(vtkSDFNode* node)
{
  const int most = node->GetMaximumNumberOfChildren();
  if (most == 0)
  {
    return;
  }
  node->AddChild(RoundedBox(dvec3(0.4, -0.3, 0.2), dvec3(0.7, 1.3, 0.5), 0.1));
  if (most == 1)
  {
    return;
  }
  node->AddChild(Sphere(dvec3(0.2, 0.1, 0.1), 1.0));
  if (most < 0 || most > 2)
  {
    node->AddChild(Torus(dvec3(0.3, 0.0, 0.0), 0.8, 0.35));
  }
}

// Parameters of the unary kinds away from their identity defaults.
void SetParameters(vtkSDFNode* node)
{
  const std::string type = node->GetNodeType();
  if (type == "twist" || type == "bend")
  {
    node->SetParameter("rate", 0.4);
  }
  else if (type == "rotate")
  {
    node->SetParameter("axis", 1, 1, 0);
    node->SetParameter("angle", 35.0);
  }
  else if (type == "scale")
  {
    node->SetParameter("factor", 1.7);
  }
  else if (type == "nonUniformScale")
  {
    node->SetParameter("factors", 1.0, 2.0, 0.5);
  }
  else if (type == "translate")
  {
    node->SetParameter("offset", 0.5, -1.0, 0.25);
  }
  else if (type == "affine")
  {
    node->SetParameter("row0", 1.0, 0.3, 0.0);
    node->SetParameter("row1", -0.2, 0.9, 0.1);
    node->SetParameter("offset", 0.2, 0.0, -0.3);
  }
  else if (type == "round" || type == "onion")
  {
    node->SetParameter(node->GetParameterName(0), 0.15);
  }
  else if (type == "smoothUnion" || type == "smoothIntersection" || type == "smoothDifference")
  {
    node->SetParameter("radius", 0.4);
  }
  else if (type == "blend")
  {
    node->SetParameter("factor", 0.35);
  }
  else if (type == "blobs")
  {
    auto* blobs = static_cast<vtkSDFBlobs*>(node);
    blobs->AddCenter(0.0, 0.0, 0.0);
    blobs->AddCenter(0.8, 0.3, 0.0);
    blobs->AddCenter(-0.2, -0.6, 0.5);
  }
}

// Every type of the factory with children and parameters, then the kinds outside it
// and trees that combine them.
std::vector<KindCase> Kinds()
{
  std::vector<KindCase> kinds;
  vtkNew<vtkStringArray> types;
  vtkSDFNodeFactory::GetNodeTypes(types);
  for (vtkIdType i = 0; i < types->GetNumberOfValues(); ++i)
  {
    NodePtr node;
    node.TakeReference(vtkSDFNodeFactory::CreateNode(types->GetValue(i).c_str()));
    AddChildren(node);
    SetParameters(node);
    kinds.push_back({ types->GetValue(i), node });
  }
  auto offAxis = Make<vtkSDFTwist>();
  AddChildren(offAxis);
  offAxis->SetParameter("rate", 0.6);
  offAxis->SetParameter("axis", 1.0, 1.0, 0.3);
  kinds.push_back({ "twist about a tilted axis", offAxis });
  // Angles beyond the polynomial's range: std::sin and std::cos, in both paths.
  auto fast = Make<vtkSDFTwist>();
  AddChildren(fast);
  fast->SetParameter("rate", 1.0e4);
  kinds.push_back({ "twist beyond the polynomial's range", fast });
  kinds.push_back({ "grid", SphereGrid(dvec3(0.2, 0.1, 0.0), 1.2, 2.0, 17) });
  kinds.push_back({ "implicit function", QuadricSphere(dvec3(0.1, 0.0, 0.3), 1.0, 2.0) });
  auto cloud = SphereCloud(40, 0.5, 16);
  kinds.push_back({ "data-driven union", cloud });
  kinds.push_back({ "every node type", EveryNodeTree() });
  vtkSmartPointer<vtkSDFScene> scene;
  scene.TakeReference(vtkSDFDefaultScene::CreateScene());
  kinds.push_back({ "default scene", scene->GetSDF() });
  return kinds;
}

// Random points over the node's box grown by half (inside and outside), and as many
// moved onto the surface by two Newton steps (near it), half of those then a little
// further, inside.
std::vector<glm::vec3> Points(vtkSDFNode* node, size_t n, unsigned seed)
{
  double b[6];
  if (!node->ComputeFiniteBounds(b))
  {
    const double cube[6] = { -3, 3, -3, 3, -3, 3 };
    std::copy(cube, cube + 6, b);
  }
  const std::array<double, 6> box = ScaledBox(b, 1.5, 0.5);
  const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  Sampler s(seed);
  std::vector<glm::vec3> points;
  for (size_t i = 0; i < n; ++i)
  {
    dvec3 x = s.InBox(box.data());
    if (i % 2 == 1)
    {
      for (int step = 0; step < 2; ++step)
      {
        const double inward = i % 4 == 3 && step == 1 ? 0.003 * size : 0.0;
        x = ToFloat(x - (Eval(node, x) + inward) * Gradient(node, x));
      }
    }
    points.emplace_back(x);
  }
  return points;
}

// The number of lanes of EvaluateMany(p + offset, n) that differ from Evaluate() in any
// bit (a NaN equals a NaN).
int Mismatches(vtkSDFNode* node, const std::vector<glm::vec3>& p, size_t offset, size_t n)
{
  std::vector<float> d(n);
  node->EvaluateMany(p.data() + offset, d.data(), n);
  int wrong = 0;
  for (size_t i = 0; i < n; ++i)
  {
    const float want = node->Evaluate(p[offset + i]);
    wrong += std::memcmp(&want, &d[i], sizeof(float)) != 0 ? 1 : 0;
  }
  return wrong;
}

// A tree's node whose batch path adds a small error to one lane in 17: what a wrong
// vectorised loop would do.
class vtkSDFWrongLanes : public vtkSDFBoolean
{
public:
  static vtkSDFWrongLanes* New();
  vtkTypeMacro(vtkSDFWrongLanes, vtkSDFBoolean);
  void EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const override
  {
    this->Superclass::EvaluateLanes(p, d, n);
    for (int i = 0; i < n; i += 17)
    {
      d[i] = std::nextafter(d[i], 1e30f);
    }
  }
};
vtkStandardNewMacro(vtkSDFWrongLanes);
}

//------------------------------------------------------------------------------
TEST(SDFLanes, EveryKindEqualsEvaluate)
{
  std::set<std::string> seen;
  for (const KindCase& kind : Kinds())
  {
    vtkSDFNode* node = kind.Node;
    node->SetTime(0.7);
    node->Update();
    seen.insert(node->GetNodeType());
    const std::vector<glm::vec3> points = Points(node, 1003, 91);
    // Inside, outside and near the surface: the comparison covers all three.
    int inside = 0;
    int outside = 0;
    int near = 0;
    double b[6] = { -3, 3, -3, 3, -3, 3 };
    node->ComputeFiniteBounds(b);
    const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
    for (const glm::vec3& p : points)
    {
      const float d = node->Evaluate(p);
      inside += d < 0.0f ? 1 : 0;
      outside += d > 0.0f ? 1 : 0;
      near += std::abs(d) < 0.01 * size ? 1 : 0;
    }
    EXPECT_GE(inside, 10) << kind.Name;
    EXPECT_GE(outside, 10) << kind.Name;
    EXPECT_GE(near, 10) << kind.Name;
    for (size_t n : { 1, 7, 256, 1000 })
    {
      EXPECT_EQ(Mismatches(node, points, 3, n), 0) << kind.Name << ", batch of " << n;
    }
    vtkSDFPointBatch batch;
    batch.Load(points.data(), vtkSDFNode::MaximumBatchSize);
    float d[vtkSDFNode::MaximumBatchSize];
    node->EvaluateLanes(batch, d, vtkSDFNode::MaximumBatchSize);
    for (int i = 0; i < vtkSDFNode::MaximumBatchSize; ++i)
    {
      ASSERT_EQ(d[i], node->Evaluate(points[static_cast<size_t>(i)])) << kind.Name << " lane " << i;
    }
  }
  vtkNew<vtkStringArray> types;
  vtkSDFNodeFactory::GetNodeTypes(types);
  for (vtkIdType i = 0; i < types->GetNumberOfValues(); ++i)
  {
    EXPECT_EQ(seen.count(types->GetValue(i)), 1u) << types->GetValue(i) << " was not compared";
  }
  EXPECT_EQ(seen.count("grid"), 1u);
}

//------------------------------------------------------------------------------
// The comparison finds a batch path that is wrong in one bit of one lane in 17, at the
// root or deep in a tree (a wrong union inside a twist inside a union).
TEST(SDFLanes, ComparisonFindsAWrongBatchPath)
{
  auto wrong = Make<vtkSDFWrongLanes>();
  AddChildren(wrong);
  auto deep = With<vtkSDFBoolean>(
    { Param(With<vtkSDFTwist>({ wrong }), "rate", 0.3), Sphere(dvec3(0.0, 3.0, 0.0), 0.5) });
  for (vtkSDFNode* node : { static_cast<vtkSDFNode*>(wrong), static_cast<vtkSDFNode*>(deep) })
  {
    node->Update();
    const std::vector<glm::vec3> points = Points(node, 1003, 5);
    EXPECT_GT(Mismatches(node, points, 3, 1000), 10);
  }
  // At the root, the first lane of a batch of 7 is wrong, and so is the whole batch of 1.
  const std::vector<glm::vec3> points = Points(wrong, 8, 5);
  EXPECT_EQ(Mismatches(wrong, points, 0, 7), 1);
  EXPECT_EQ(Mismatches(wrong, points, 0, 1), 1);
}

//------------------------------------------------------------------------------
// The stated error of the lanes' sine and cosine, against double precision, on a dense
// sample of [-limit, limit] and at the multiples of pi/4 (the reduction's edges); the
// vectorised loop gives the scalar call's bits.
TEST(SDFLanes, SineAndCosineKeepTheirError)
{
  const int n = vtkSDFNode::MaximumBatchSize;
  float a[n];
  float s[n];
  float c[n];
  double worst = 0.0;
  auto check = [&]()
  {
    sdftrace::ForLanes(
      [&]()
      {
        for (int i = 0; i < n; ++i)
        {
          sdftrace::LaneSinCos(a[i], s[i], c[i]);
        }
      });
    for (int i = 0; i < n; ++i)
    {
      float s1;
      float c1;
      sdftrace::LaneSinCos(a[i], s1, c1);
      ASSERT_EQ(s1, s[i]) << a[i];
      ASSERT_EQ(c1, c[i]) << a[i];
      const double x = static_cast<double>(a[i]);
      worst = std::max({ worst, std::abs(s[i] - std::sin(x)), std::abs(c[i] - std::cos(x)) });
    }
  };
  const double limit = static_cast<double>(sdftrace::LaneSinCosLimit);
  for (double x0 = -limit; x0 < limit; x0 += n * 0.00731)
  {
    for (int i = 0; i < n; ++i)
    {
      a[i] = static_cast<float>(std::min(x0 + i * 0.00731, limit));
    }
    check();
  }
  for (int k = -10430; k <= 10430; k += n)
  {
    for (int i = 0; i < n; ++i)
    {
      a[i] = static_cast<float>(std::min((k + i) * 0.78539816339744831, limit));
    }
    check();
  }
  EXPECT_LE(worst, 2e-7);
  EXPECT_GT(worst, 0.0);
}

//------------------------------------------------------------------------------
// The wide (AVX2) loops run where the processor has AVX2 and FMA, unless
// SDFTRACE_LANES=base asks for the base ones.
TEST(SDFLanes, WideLanesFollowTheProcessor)
{
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  const char* lanes = std::getenv("SDFTRACE_LANES");
  const bool base = lanes && std::strcmp(lanes, "base") == 0;
  __builtin_cpu_init();
  const bool cpu = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  EXPECT_EQ(sdftrace::HasWideLanes(), cpu && !base);
#else
  EXPECT_FALSE(sdftrace::HasWideLanes());
#endif
}
