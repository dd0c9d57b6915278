// Lipschitz tests: for every node type and for nested trees, the reported constant L (1 for
// every node but grids, whose values are their data: bounds are local) bounds
// |f(x) - f(y)| / |x - y| on random pairs inside and outside the node's bounds, and
// |f(p)| / L is a distance bound: no surface lies within it.
#include "SDFTestUtilities.h"

#include <gtest/gtest.h>

#include <cfloat>

using namespace sdftest;

namespace
{
// The glm evaluation (after Update()) is what the tracer and the filters use; it equals
// EvaluateFunction() and avoids the per-call Update() of the tree in these long loops.
double Fast(vtkSDFNode* n, const dvec3& p)
{
  return n->Evaluate(glm::vec3(p));
}

std::array<double, 6> SampleBox(vtkSDFNode* n, double scale = 3.0)
{
  double b[6];
  if (!n->ComputeBounds(b))
  {
    const double cube[6] = { -4, 4, -4, 4, -4, 4 };
    return ScaledBox(cube, scale / 3.0);
  }
  return ScaledBox(b, scale, 0.5);
}

// Grids report the constant measured from their data, which their values are.
bool HasGrid(vtkSDFNode* n)
{
  bool found = std::string(n->GetNodeType()) == "grid";
  for (int i = 0; i < n->GetNumberOfChildren() && !found; ++i)
  {
    found = HasGrid(n->GetChild(i));
  }
  return found;
}

// The values are floats: besides the 1e-5 floor, allow a few float ulps of the values
// compared (a 60-unit value carries ~4e-6 of rounding of its own).
double RoundingSlack(double fx, double fy)
{
  return 1e-5 + 4.0 * FLT_EPSILON * (std::abs(fx) + std::abs(fy));
}

// Largest observed |f(x) - f(y)| / |x - y| over pairs far apart and close together
// (close pairs probe the local slope, far pairs the global constant).
void CheckLipschitz(const Case& c, double& worstRatio)
{
  SCOPED_TRACE(c.Name);
  NodePtr n = c.Build();
  n->SetTime(c.Time);
  n->Update();
  const double L = n->GetLipschitz();
  ASSERT_TRUE(std::isfinite(L));
  ASSERT_GE(L, 1.0 - 1e-6);
  // The deformations and blobs are steepest at their region's far corners: sample the
  // bounds themselves as densely as the shell three times their size.
  const std::array<double, 6> boxes[] = { SampleBox(n, 1.0), SampleBox(n, 1.2), SampleBox(n, 3.0) };
  const double size =
    std::max({ boxes[0][1] - boxes[0][0], boxes[0][3] - boxes[0][2], boxes[0][5] - boxes[0][4] });
  Sampler s(2024);
  worstRatio = 0.0;
  const double steps[] = { 1e-3, 1e-2, 1e-1 };
  for (int i = 0; i < 15000; ++i)
  {
    const std::array<double, 6>& box = boxes[i % 3];
    const dvec3 x = s.InBox(box.data());
    dvec3 y;
    if (i % 4 == 0)
    {
      y = s.InBox(box.data());
    }
    else
    {
      y = ToFloat(x + s.Direction() * (steps[i % 4 - 1] * size));
    }
    const double dist = glm::length(x - y);
    if (dist == 0.0)
    {
      continue;
    }
    const double fx = Fast(n, x);
    const double fy = Fast(n, y);
    ASSERT_LE(std::abs(fx - fy), L * dist * (1 + 1e-4) + RoundingSlack(fx, fy))
      << "L = " << L << " x = " << x.x << " " << x.y << " " << x.z << " y = " << y.x << " " << y.y
      << " " << y.z;
    if (dist > 1e-4 * size)
    {
      worstRatio = std::max(worstRatio, std::abs(fx - fy) / dist);
    }
  }
}

// |f(p)| / L is a distance bound: the ball of that radius about p holds no point of the
// other sign (dense samples in the ball and marches along rays), and where the true
// distance is known in closed form it is at least the bound.
void CheckDistanceBound(const Case& c)
{
  SCOPED_TRACE(c.Name);
  NodePtr n = c.Build();
  n->SetTime(c.Time);
  n->Update();
  const double L = n->GetLipschitz();
  const auto box = SampleBox(n);
  Sampler s(77);
  int balls = 0;
  for (int i = 0; i < 200; ++i)
  {
    const dvec3 p = s.InBox(box.data());
    const double f = Fast(n, p);
    const double r = std::abs(f) / L;
    if (c.Distance)
    {
      ASSERT_LE(r, std::abs(c.Distance(p)) + 1e-5) << p.x << " " << p.y << " " << p.z;
    }
    if (r < 1e-4)
    {
      continue;
    }
    ++balls;
    const double sign = f > 0 ? 1.0 : -1.0;
    const double inner = r * (1.0 - 1e-3);
    for (int k = 0; k < 150; ++k)
    {
      // Half inside the ball, half on its (slightly shrunk) sphere where a too-large
      // bound shows first.
      const dvec3 q = ToFloat(p + (k % 2 ? s.InBall(inner) : s.Direction() * inner));
      ASSERT_GT(sign * Fast(n, q), -1e-6)
        << "sign change within " << r << " of " << p.x << " " << p.y << " " << p.z;
    }
    for (int k = 0; k < 12; ++k)
    {
      const dvec3 d = s.Direction();
      for (int j = 1; j <= 24; ++j)
      {
        const dvec3 q = ToFloat(p + d * (inner * j / 24.0));
        ASSERT_GT(sign * Fast(n, q), -1e-6)
          << "root along a ray within " << r << " of " << p.x << " " << p.y << " " << p.z;
      }
    }
  }
  EXPECT_GT(balls, 100);
}
}

//------------------------------------------------------------------------------
TEST(SDFLipschitz, ConstantHoldsOnRandomPairs)
{
  for (const Case& c : Catalogue())
  {
    double worst = 0.0;
    CheckLipschitz(c, worst);
    if (c.Exact)
    {
      // An exact distance has slope 1 almost everywhere: the sampling must find it, or
      // it could not find a violation either.
      EXPECT_GT(worst, 0.95) << c.Name;
    }
    else
    {
      EXPECT_GT(worst, 0.3) << c.Name << ": the sampling saw almost no slope";
    }
  }
}

TEST(SDFLipschitz, ValueOverLipschitzIsADistanceBound)
{
  for (const Case& c : Catalogue())
  {
    CheckDistanceBound(c);
  }
}

//------------------------------------------------------------------------------
// Every value is 1-Lipschitz: the nodes that are no isometries divide their own value by
// their own constant (GetLocalLipschitz()), which follows their parameters; the others
// report 1 for both.
TEST(SDFLipschitz, ReportedConstants)
{
  for (const Case& c : Catalogue())
  {
    NodePtr n = c.Build();
    if (!HasGrid(n))
    {
      EXPECT_DOUBLE_EQ(n->GetLipschitz(), 1.0) << c.Name;
    }
    if (c.Exact)
    {
      EXPECT_DOUBLE_EQ(c.Build()->GetLocalLipschitz(), 1.0) << c.Name;
    }
  }
  EXPECT_DOUBLE_EQ(Ellipsoid(dvec3(0.0), dvec3(3, 1, 0.2))->GetLocalLipschitz(), 1.0);
  // Twist: the constant grows with |rate| and is 1 without a twist.
  auto child = RoundedBox(dvec3(0.0), dvec3(3, 20, 3), 0.5);
  auto twist = With<vtkSDFTwist>({ child });
  EXPECT_NEAR(twist->GetLocalLipschitz(), 1.0, 1e-6);
  double last = 1.0;
  for (double k : { 0.02, 0.05, 0.1, 0.3 })
  {
    twist->SetRate(-k); // the sign of the rate does not matter
    const double l = twist->GetLocalLipschitz();
    EXPECT_GT(l, last) << k;
    EXPECT_DOUBLE_EQ(twist->GetLipschitz(), 1.0) << k;
    twist->SetRate(k);
    EXPECT_NEAR(twist->GetLocalLipschitz(), l, 1e-6) << k;
    last = l;
  }
  // With the constant of the shear (s + sqrt(s^2 + 4)) / 2 at the region's largest radius
  // rho, the region is at least the child's (rho >= the child's corner radius 3.5 sqrt 2)
  // and not absurdly larger.
  twist->SetRate(0.1);
  const double l = twist->GetLocalLipschitz();
  const double s = l - 1.0 / l; // inverts l = (s + sqrt(s^2 + 4)) / 2
  EXPECT_GE(s / 0.1, 3.5 * std::sqrt(2.0) - 1e-3);
  EXPECT_LE(s / 0.1, 3.5 * std::sqrt(2.0) * 2.0);
  // A twisted bound divides by the map's constant only: the child divided by its own.
  auto blobs = Blobs({ { 0, 0, 0 }, { 0.6, 0, 0 } }, -0.5);
  EXPECT_GT(blobs->GetLocalLipschitz(), 1.2);
  auto tb = With<vtkSDFTwist>({ blobs });
  EXPECT_NEAR(tb->GetLocalLipschitz(), 1.0, 1e-6);
  tb->SetRate(1.0);
  EXPECT_GT(tb->GetLocalLipschitz(), 1.2);
  EXPECT_DOUBLE_EQ(tb->GetLipschitz(), 1.0);
  // Bend: 1 without a bend, larger with it.
  auto bend = With<vtkSDFBend>({ Box(dvec3(0.0), dvec3(2, 0.3, 0.3)) });
  EXPECT_NEAR(bend->GetLocalLipschitz(), 1.0, 1e-6);
  bend->SetRate(0.5);
  EXPECT_GT(bend->GetLocalLipschitz(), 1.5);
  // One blob centre: 2 r over the region, whose farthest corner is sqrt(3) times its
  // half-size from the centre; the half-size is the reach sqrt(-T) and a margin of 10 %.
  auto one = Blobs({ { 1, 2, 3 } }, -0.6);
  EXPECT_NEAR(one->GetLocalLipschitz(), 2.0 * std::sqrt(3.0) * 1.1 * std::sqrt(0.6), 1e-2);
  // Operators and the non-uniform scale divide by nothing of their own.
  auto u = With<vtkSDFBoolean>({ Sphere(dvec3(0.0), 1), blobs });
  EXPECT_DOUBLE_EQ(u->GetLocalLipschitz(), 1.0);
  EXPECT_DOUBLE_EQ(u->GetLipschitz(), 1.0);
  auto blend = Param(With<vtkSDFBlend>({ Sphere(dvec3(0.0), 1), blobs }), "factor", 0.25);
  EXPECT_DOUBLE_EQ(blend->GetLipschitz(), 1.0);
  auto nus = Param(With<vtkSDFNonUniformScale>({ blobs }), "factors", dvec3(3, 1, 0.5));
  EXPECT_DOUBLE_EQ(nus->GetLipschitz(), 1.0);
  EXPECT_DOUBLE_EQ(nus->GetLocalLipschitz(), 1.0);
  // An affine map: its largest singular value.
  auto affine = Make<vtkSDFAffine>();
  affine->SetInput(Sphere(dvec3(0.0), 1));
  affine->SetParameter("row0", 0, 3, 0);
  affine->SetParameter("row1", 0.5, 0, 0);
  EXPECT_NEAR(affine->GetLocalLipschitz(), 3.0, 1e-6);
  EXPECT_DOUBLE_EQ(affine->GetLipschitz(), 1.0);
}

//------------------------------------------------------------------------------
// The twist's own constant follows the time: the default scene's twist rate sin(4t)/10
// changes it, and the empirical check holds at each time.
TEST(SDFLipschitz, TimeDependentTwist)
{
  auto twist = Expr(
    With<vtkSDFTwist>({ RoundedBox(dvec3(0.0), dvec3(3, 20, 3), 0.5) }), "rate", 0, "sin(4*t)/10");
  std::vector<double> constants;
  for (double t : { 0.0, 0.2, 0.39, 0.8, 1.5 })
  {
    twist->SetTime(t);
    constants.push_back(twist->GetLocalLipschitz());
    EXPECT_DOUBLE_EQ(twist->GetLipschitz(), 1.0);
  }
  EXPECT_NEAR(constants[0], 1.0, 1e-6);
  EXPECT_GT(constants[2], constants[1]); // |sin(4t)| grows up to t = pi / 8
  EXPECT_GT(constants[1], constants[0]);
  // sin(3.2) ~ -0.058 and sin(1.6) ~ 1: the constant depends on |rate|.
  EXPECT_LT(constants[3], constants[2]);
  EXPECT_LT(constants[4], constants[2]); // |sin(6)| ~ 0.28
  EXPECT_GT(constants[4], constants[3]);
}

//------------------------------------------------------------------------------
// The twist's value follows the shear's constant at the point's own radius: beside a
// column on the axis (half-width 3.5) it is over 0.65 of the child's value, though the
// region (a torus of radius 8 shares it) reaches radius 16 where the constant is 2.08. The catalogue's
// twists check that the value stays 1-Lipschitz and a distance bound.
TEST(SDFLipschitz, TwistBoundFollowsTheRadius)
{
  auto column = RoundedBox(dvec3(0.0), dvec3(3, 20, 3), 0.5);
  auto child = With<vtkSDFBoolean>({ column, Torus(dvec3(0.0), 5.0, 3.0) });
  auto twist = Param(With<vtkSDFTwist>({ child }), "rate", 0.1);
  twist->Update();
  EXPECT_GT(twist->GetLocalLipschitz(), 1.9);
  Sampler s(31);
  int checked = 0;
  for (int i = 0; i < 500; ++i)
  {
    // Beside the column, above the torus: radius 5.5 to 6.5, height 4 to 9.
    const double a = s.Uniform(0.0, 6.283185307179586);
    const double r = s.Uniform(5.5, 6.5);
    const dvec3 p(r * std::cos(a), s.Uniform(4.0, 9.0), r * std::sin(a));
    // The child's point: p rotated about Y by -0.1 y (sdfTwistY).
    const double c = std::cos(-0.1 * p.y);
    const double sn = std::sin(-0.1 * p.y);
    const dvec3 q(c * p.x + sn * p.z, p.y, c * p.z - sn * p.x);
    const double childValue = Fast(child, q);
    ASSERT_GT(childValue, 0.0);
    const double value = Fast(twist, p);
    // The constant at radius r + value: (s + sqrt(s^2 + 4)) / 2 with s = 0.1 (r + value).
    const double shear = 0.1 * (r + value);
    EXPECT_GE(value, childValue / (0.5 * (shear + std::sqrt(shear * shear + 4.0))) - 1e-5);
    EXPECT_GT(value, 0.65 * childValue) << p.x << " " << p.y << " " << p.z;
    ++checked;
  }
  EXPECT_EQ(checked, 500);
}

//------------------------------------------------------------------------------
// A large non-uniform scale, a strong bend and a twist nested: the composed constants
// still hold far outside the bounds too.
TEST(SDFLipschitz, FarOutsideTheBounds)
{
  auto t = Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(0.5, 2.0, 0.2)) }), "rate", 2.0);
  auto b = Param(With<vtkSDFBend>({ t }), "rate", 0.7);
  auto n = Param(With<vtkSDFNonUniformScale>({ b }), "factors", dvec3(4, 0.5, 1));
  n->Update();
  const double L = n->GetLipschitz();
  Sampler s(5);
  for (int i = 0; i < 20000; ++i)
  {
    const dvec3 x = s.InCube(60.0);
    const dvec3 y = i % 2 ? s.InCube(60.0) : ToFloat(x + s.Direction() * 0.05);
    const double fx = Fast(n, x);
    const double fy = Fast(n, y);
    ASSERT_LE(std::abs(fx - fy), L * glm::length(x - y) * (1 + 1e-4) + RoundingSlack(fx, fy));
    if (glm::length(x) > 15.0)
    {
      ASSERT_GT(fx, 0.0); // nothing is inside that far out
    }
  }
}
