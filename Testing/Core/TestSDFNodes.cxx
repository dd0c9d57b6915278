// Unit tests of the Core node classes: values against independent closed forms,
// gradients, bounds, time expressions, blobs, parameter validation and tree validation.
#include "SDFTestUtilities.h"

#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace sdftest;

namespace
{
// Float evaluation against a double closed form: a few float ulps of the magnitudes
// involved (coordinates and the value).
double Tolerance(const dvec3& p, double expected)
{
  return 2e-6 * (1.0 + glm::length(p) + std::abs(expected));
}

// Where to sample a case: three times its bounds, or a fixed cube when it is unbounded.
std::array<double, 6> SampleBox(vtkSDFNode* n)
{
  double b[6];
  if (!n->ComputeBounds(b))
  {
    const double cube[6] = { -4, 4, -4, 4, -4, 4 };
    return ScaledBox(cube, 1.0);
  }
  return ScaledBox(b, 3.0, 0.5);
}

// Runs check(c, n, box) for each catalogue case with a closed form (with exactOnly, an
// exact one): n is the case's node at its time, box where to sample it. Returns how many.
template <class Check>
int ForEachClosedForm(bool exactOnly, Check check)
{
  int run = 0;
  for (const Case& c : Catalogue())
  {
    if (!c.Distance || (exactOnly && !c.Exact))
    {
      continue;
    }
    SCOPED_TRACE(c.Name);
    NodePtr n = c.Build();
    n->SetTime(c.Time);
    check(c, n.Get(), SampleBox(n));
    ++run;
  }
  return run;
}
}

//------------------------------------------------------------------------------
TEST(SDFFactory, CreatesEveryTypeByName)
{
  vtkNew<vtkStringArray> names;
  vtkSDFNodeFactory::GetNodeTypes(names);
  ASSERT_GE(names->GetNumberOfValues(), 28);
  for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
  {
    const std::string type = names->GetValue(i);
    NodePtr n = vtkSmartPointer<vtkSDFNode>::Take(vtkSDFNodeFactory::CreateNode(type.c_str()));
    ASSERT_NE(n, nullptr) << type;
    EXPECT_EQ(type, n->GetNodeType());
  }
  EXPECT_EQ(vtkSDFNodeFactory::CreateNode("noSuchNode"), nullptr);
  EXPECT_EQ(vtkSDFNodeFactory::CreateNode(nullptr), nullptr);
}

//------------------------------------------------------------------------------
// Every case with an independent closed form: the node's value equals it at random points
// inside and outside the surface.
TEST(SDFNodes, ValuesMatchClosedForms)
{
  const int checked = ForEachClosedForm(false,
    [](const Case& c, vtkSDFNode* n, const std::array<double, 6>& box)
    {
      Sampler s(1234);
      int inside = 0;
      for (int i = 0; i < 3000; ++i)
      {
        const dvec3 p = s.InBox(box.data());
        const double expected = c.Distance(p);
        const double value = Eval(n, p);
        inside += expected < 0.0;
        ASSERT_NEAR(value, expected, Tolerance(p, expected))
          << "at " << p.x << " " << p.y << " " << p.z;
      }
      // The sampling must see both sides of the surface for the check to mean anything.
      EXPECT_GT(inside, 10);
      EXPECT_LT(inside, 2990);
    });
  EXPECT_GE(checked, 17);
}

//------------------------------------------------------------------------------
TEST(SDFNodes, PrimitiveSpotValues)
{
  // Values one can check by hand, so the closed forms above are anchored too.
  auto sphere = Sphere(dvec3(1, 2, 3), 2.0);
  EXPECT_NEAR(Eval(sphere, dvec3(1, 2, 3)), -2.0, 1e-6);
  EXPECT_NEAR(Eval(sphere, dvec3(1, 2, 8)), 3.0, 1e-6);

  auto box = Box(dvec3(0.0), dvec3(1, 2, 3));
  EXPECT_NEAR(Eval(box, dvec3(0.0)), -1.0, 1e-6);
  EXPECT_NEAR(Eval(box, dvec3(4, 6, 3)), 5.0, 1e-6); // corner (1, 2, 3) + (3, 4, 0)
  EXPECT_NEAR(Eval(box, dvec3(0, 0, 5)), 2.0, 1e-6);

  auto rbox = RoundedBox(dvec3(0.0), dvec3(1, 1, 1), 0.5);
  EXPECT_NEAR(Eval(rbox, dvec3(2, 0, 0)), 0.5, 1e-6);
  EXPECT_NEAR(Eval(rbox, dvec3(0.0)), -1.5, 1e-6);

  auto torus = Torus(dvec3(0.0), 2.0, 0.5);
  EXPECT_NEAR(Eval(torus, dvec3(2, 0, 0)), -0.5, 1e-6);
  EXPECT_NEAR(Eval(torus, dvec3(0, 0, 0)), 1.5, 1e-6);
  EXPECT_NEAR(Eval(torus, dvec3(0, 3, -2)), 2.5, 1e-6);

  auto capsule = Capsule(dvec3(0, -1, 0), dvec3(0, 1, 0), 0.5);
  EXPECT_NEAR(Eval(capsule, dvec3(2, 0.5, 0)), 1.5, 1e-6);
  EXPECT_NEAR(Eval(capsule, dvec3(0, 4, 0)), 2.5, 1e-6);

  auto cyl = CappedCylinder(dvec3(0.0), 1.0, 2.0);
  EXPECT_NEAR(Eval(cyl, dvec3(0, 0, 0)), -1.0, 1e-6);
  EXPECT_NEAR(Eval(cyl, dvec3(4, 6, 0)), 5.0, 1e-6); // rim (1, 2) + (3, 4)

  auto inf = Cylinder(dvec3(1, 0, 0), 1.0);
  EXPECT_NEAR(Eval(inf, dvec3(4, 100, 4)), 4.0, 1e-5);

  auto plane = Plane(dvec3(0, 0, 3), 1.0); // normal is normalized
  EXPECT_NEAR(Eval(plane, dvec3(5, 5, 4)), 3.0, 1e-6);
}

//------------------------------------------------------------------------------
// The cone by hand: along its axis the distance is to a cap or to the slanted side,
// far away it tends to the distance to the nearest rim point.
TEST(SDFNodes, ConeAxisAndFarValues)
{
  const double h = 1.0, r1 = 1.0, r2 = 0.0;
  auto cone = Cone(dvec3(0.0), h, r1, r2);
  // Outside on the axis: beyond the apex and below the base.
  EXPECT_NEAR(Eval(cone, dvec3(0, 3, 0)), 2.0, 1e-6);
  EXPECT_NEAR(Eval(cone, dvec3(0, -4, 0)), 3.0, 1e-6);
  // Inside on the axis at y: the base is 1 + y away, the side (the line from (1, -1) to
  // (0, 1) in the meridian) (1 - y) / sqrt(5) away.
  for (double y : { -0.9, -0.5, 0.0, 0.5, 0.9 })
  {
    const double expected = -std::min(1.0 + y, (1.0 - y) / std::sqrt(5.0));
    EXPECT_NEAR(Eval(cone, dvec3(0, y, 0)), expected, 1e-6) << y;
  }
  // Signs: the base centre region is inside, the apex region beside the axis outside.
  EXPECT_LT(Eval(cone, dvec3(0.8, -0.95, 0)), 0.0);
  EXPECT_GT(Eval(cone, dvec3(0.5, 0.9, 0)), 0.0);
  // Far away: the nearest point is the base rim (1, -1) or the apex (0, 1).
  const dvec3 far(300.0, -400.0, 0.0);
  EXPECT_NEAR(Eval(cone, far), glm::length(far - dvec3(1, -1, 0)), 1e-3);
  const dvec3 above(0.0, 500.0, 1.0);
  EXPECT_NEAR(Eval(cone, above), glm::length(above - dvec3(0, 1, 0)), 1e-3);
  // A cylinder-like cone (r1 == r2) is the capped cylinder.
  auto straight = Cone(dvec3(0.0), 1.0, 0.5, 0.5);
  Sampler s(7);
  for (int i = 0; i < 500; ++i)
  {
    const dvec3 p = s.InCube(2.0);
    EXPECT_NEAR(Eval(straight, p), CappedCylinderDistance(p, dvec3(0.0), 0.5, 1.0), 1e-5);
  }
}

//------------------------------------------------------------------------------
TEST(SDFNodes, EllipsoidIsASignCorrectBound)
{
  const dvec3 c(0.2, -0.1, 0.4);
  const dvec3 r(2.0, 1.0, 0.5);
  auto e = Ellipsoid(c, r);
  Sampler s(99);
  // The reference distance itself, against brute force over a dense parametrisation.
  for (int i = 0; i < 4; ++i)
  {
    const dvec3 p = c + s.InCube(3.0);
    double brute = std::numeric_limits<double>::max();
    const int n = 600;
    for (int a = 0; a <= n; ++a)
    {
      const double th = Pi * a / n;
      for (int b = 0; b < 2 * n; ++b)
      {
        const double ph = Pi * b / n;
        const dvec3 x =
          c + r * dvec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        brute = std::min(brute, glm::length(p - x));
      }
    }
    EXPECT_NEAR(EllipsoidTrueDistance(p, c, r), brute, 2e-2) << "reference distance is wrong";
    EXPECT_LE(EllipsoidTrueDistance(p, c, r), brute + 1e-9);
  }
  int tight = 0;
  for (int i = 0; i < 3000; ++i)
  {
    const dvec3 p = c + s.InCube(5.0);
    const double f = Eval(e, p);
    const double implicit = EllipsoidImplicit(p, c, r);
    if (std::abs(implicit) > 1e-5)
    {
      ASSERT_EQ(f < 0.0, implicit < 0.0) << p.x << " " << p.y << " " << p.z;
    }
    const double d = EllipsoidTrueDistance(p, c, r);
    ASSERT_LE(std::abs(f), d * (1.0 + 1e-5) + 1e-5) << p.x << " " << p.y << " " << p.z;
    tight += std::abs(f) > 0.2 * d;
  }
  // A bound that is always tiny would pass the test above and be useless for tracing.
  EXPECT_GT(tight, 2500);
  // Along the smallest semi-axis the bound is the exact distance.
  EXPECT_NEAR(Eval(e, c + dvec3(0, 0, 2.0)), 1.5, 1e-5);
  EXPECT_NEAR(Eval(e, c), -0.5, 1e-6);
}

//------------------------------------------------------------------------------
TEST(SDFNodes, NonUniformScaleIsASignCorrectBound)
{
  const dvec3 f(2.0, 1.0, 0.5);
  auto n = Param(With<vtkSDFNonUniformScale>({ Sphere(dvec3(0.0), 1.5) }), "factors", f);
  const dvec3 radii = 1.5 * f; // a scaled sphere is an ellipsoid
  Sampler s(5);
  for (int i = 0; i < 3000; ++i)
  {
    const dvec3 p = s.InCube(6.0);
    const double v = Eval(n, p);
    const double implicit = EllipsoidImplicit(p, dvec3(0.0), radii);
    if (std::abs(implicit) > 1e-5)
    {
      ASSERT_EQ(v < 0.0, implicit < 0.0);
    }
    ASSERT_LE(std::abs(v), EllipsoidTrueDistance(p, dvec3(0.0), radii) * (1 + 1e-5) + 1e-5);
  }
  // An unbounded child: min(s) F(p / s) without a box.
  auto np =
    Param(With<vtkSDFNonUniformScale>({ Plane(dvec3(0, 1, 0), 0.5) }), "factors", dvec3(1, 2, 3));
  EXPECT_NEAR(Eval(np, dvec3(7, 3, -5)), 1.0 * (3.0 / 2.0 - 0.5), 1e-6);
  EXPECT_NEAR(Eval(np, dvec3(0, -40, 0)), -20.5, 1e-5);
  // A non-uniform scale of a box is the scaled box (same zero set), by sign.
  auto nb = Param(With<vtkSDFNonUniformScale>({ Box(dvec3(0.5, 0, 0), dvec3(1.0)) }), "factors", f);
  for (int i = 0; i < 2000; ++i)
  {
    const dvec3 p = s.InCube(5.0);
    const double exact = BoxDistance(p, dvec3(1.0, 0, 0), f);
    const double v = Eval(nb, p);
    if (std::abs(exact) > 1e-5)
    {
      ASSERT_EQ(v < 0.0, exact < 0.0);
    }
    ASSERT_LE(std::abs(v), std::abs(exact) + 1e-5);
  }
}

//------------------------------------------------------------------------------
TEST(SDFNodes, BooleanOperatorsAreMinMax)
{
  auto a = Sphere(dvec3(-0.5, 0, 0), 1.0);
  auto b = Box(dvec3(0.5, 0.2, 0), dvec3(0.7, 0.5, 0.9));
  auto c = Torus(dvec3(0, 0.3, 0), 1.2, 0.3);
  auto u = With<vtkSDFBoolean>({ a, b, c });
  auto in = WithOp<vtkSDFBoolean>(vtkSDFBoolean::INTERSECTION, { a, b, c });
  auto d = WithOp<vtkSDFBoolean>(vtkSDFBoolean::DIFFERENCE, { a, b });
  Sampler s(11);
  for (int i = 0; i < 2000; ++i)
  {
    const dvec3 p = s.InCube(3.0);
    const double da = SphereDistance(p, dvec3(-0.5, 0, 0), 1.0);
    const double db = BoxDistance(p, dvec3(0.5, 0.2, 0), dvec3(0.7, 0.5, 0.9));
    const double dc = TorusDistance(p, dvec3(0, 0.3, 0), 1.2, 0.3);
    ASSERT_NEAR(Eval(u, p), std::min({ da, db, dc }), Tolerance(p, 1.0));
    // The intersection is also at least the distance to the intersection of the
    // children's boxes (which keeps its bounds valid under rotation and rounding).
    const double dbox = BoxDistance(p, dvec3(0.15, 0.3, 0.0), dvec3(0.35, 0.3, 0.9));
    ASSERT_NEAR(Eval(in, p), std::max({ da, db, dc, dbox }), Tolerance(p, 1.0));
    ASSERT_NEAR(Eval(d, p), std::max(da, -db), Tolerance(p, 1.0));
  }
  // Without a bounded child there is no box to respect: plain max (and min for union).
  auto plane = Plane(dvec3(0, 1, 0), 0.5);
  auto cyl = Cylinder(dvec3(0.0), 1.0);
  auto unbounded = WithOp<vtkSDFBoolean>(vtkSDFBoolean::INTERSECTION, { plane, cyl });
  auto sunbounded =
    Param(WithOp<vtkSDFSmoothBoolean>(vtkSDFSmoothBoolean::SMOOTH_INTERSECTION, { plane, cyl }),
      "radius", 0.2);
  for (int i = 0; i < 500; ++i)
  {
    const dvec3 p = s.InCube(20.0);
    const double e = std::max(p.y - 0.5, std::hypot(p.x, p.z) - 1.0);
    ASSERT_NEAR(Eval(unbounded, p), e, Tolerance(p, e));
    ASSERT_GE(Eval(sunbounded, p), e - Tolerance(p, e));
  }
  // A single child passes through unchanged.
  auto single = With<vtkSDFBoolean>({ c });
  EXPECT_FLOAT_EQ(Eval(single, dvec3(0.3, 0.4, 0.5)), Eval(c, dvec3(0.3, 0.4, 0.5)));
}

//------------------------------------------------------------------------------
TEST(SDFNodes, SmoothOperatorsBracketTheSharpOnes)
{
  auto a = Sphere(dvec3(-0.6, 0, 0), 0.9);
  auto b = Box(dvec3(0.6, 0, 0), dvec3(0.6, 0.7, 0.5));
  const double k = 0.5;
  auto su = Param(With<vtkSDFSmoothBoolean>({ a, b }), "radius", k);
  auto si = Param(
    WithOp<vtkSDFSmoothBoolean>(vtkSDFSmoothBoolean::SMOOTH_INTERSECTION, { a, b }), "radius", k);
  auto sd = Param(
    WithOp<vtkSDFSmoothBoolean>(vtkSDFSmoothBoolean::SMOOTH_DIFFERENCE, { a, b }), "radius", k);
  Sampler s(12);
  for (int i = 0; i < 4000; ++i)
  {
    const dvec3 p = s.InCube(2.5);
    const double da = Eval(a, p);
    const double db = Eval(b, p);
    const double eps = 1e-6;
    const double vu = Eval(su, p);
    const double vi = Eval(si, p);
    const double vd = Eval(sd, p);
    // Smooth union: at most min, at least min - k / 4, equal to min once |a - b| >= k.
    ASSERT_LE(vu, std::min(da, db) + eps);
    ASSERT_GE(vu, std::min(da, db) - 0.25 * k - eps);
    ASSERT_GE(vi, std::max(da, db) - eps);
    ASSERT_LE(vi, std::max(da, db) + 0.25 * k + eps);
    ASSERT_GE(vd, std::max(da, -db) - eps);
    ASSERT_LE(vd, std::max(da, -db) + 0.25 * k + eps);
    if (std::abs(da - db) >= k * (1 + 1e-4))
    {
      ASSERT_NEAR(vu, std::min(da, db), eps);
      ASSERT_NEAR(vi, std::max(da, db), eps);
    }
    if (std::abs(da + db) >= k * (1 + 1e-4))
    {
      ASSERT_NEAR(vd, std::max(da, -db), eps);
    }
  }
  // Where both are equal the blend is deepest: exactly k / 4 below (a child with itself).
  auto self = Param(With<vtkSDFSmoothBoolean>({ a, a }), "radius", k);
  auto selfi = Param(
    WithOp<vtkSDFSmoothBoolean>(vtkSDFSmoothBoolean::SMOOTH_INTERSECTION, { a, a }), "radius", k);
  for (int i = 0; i < 200; ++i)
  {
    const dvec3 p = s.InCube(2.5);
    ASSERT_NEAR(Eval(self, p), Eval(a, p) - 0.25 * k, 1e-6);
    ASSERT_NEAR(Eval(selfi, p),
      std::max(Eval(a, p) + 0.25 * k, BoxDistance(p, dvec3(-0.6, 0, 0), dvec3(0.9))), 1e-6);
  }
  // The smooth union is symmetric in its children.
  auto su2 = Param(With<vtkSDFSmoothBoolean>({ b, a }), "radius", k);
  for (int i = 0; i < 200; ++i)
  {
    const dvec3 p = s.InCube(2.5);
    ASSERT_NEAR(Eval(su, p), Eval(su2, p), 1e-6);
  }
  // Along the x axis the two shapes overlap: the union must be strictly below min there.
  const dvec3 mid(0.0, 0.75, 0.0);
  EXPECT_LT(Eval(su, mid), std::min(Eval(a, mid), Eval(b, mid)) - 1e-3);
}

//------------------------------------------------------------------------------
TEST(SDFNodes, BlendIsMix)
{
  auto a = RoundedBox(dvec3(0.0), dvec3(1.2, 0.6, 0.6), 0.2);
  auto b = Torus(dvec3(0.0), 1.0, 0.5);
  auto blend = With<vtkSDFBlend>({ a, b });
  Sampler s(13);
  for (double t : { 0.0, 0.25, 0.5, 0.9, 1.0 })
  {
    ASSERT_TRUE(blend->SetParameter("factor", t));
    for (int i = 0; i < 500; ++i)
    {
      const dvec3 p = s.InCube(2.5);
      const double da = BoxDistance(p, dvec3(0.0), dvec3(1.2, 0.6, 0.6)) - 0.2;
      const double db = TorusDistance(p, dvec3(0.0), 1.0, 0.5);
      ASSERT_NEAR(Eval(blend, p), (1 - t) * da + t * db, Tolerance(p, 2.0)) << t;
    }
  }
}

//------------------------------------------------------------------------------
TEST(SDFNodes, RoundOnionOfExactChildren)
{
  auto rs = Param(With<vtkSDFRound>({ Sphere(dvec3(1, 0, 0), 0.5) }), "radius", 0.25);
  auto rounded = Param(With<vtkSDFRound>({ Box(dvec3(0.0), dvec3(1, 0.5, 0.5)) }), "radius", 0.3);
  auto rb = RoundedBox(dvec3(0.0), dvec3(1, 0.5, 0.5), 0.3);
  auto shell = Param(With<vtkSDFOnion>({ Torus(dvec3(0.0), 1.0, 0.4) }), "thickness", 0.1);
  Sampler s(14);
  for (int i = 0; i < 2000; ++i)
  {
    const dvec3 p = s.InCube(2.5);
    ASSERT_NEAR(Eval(rs, p), SphereDistance(p, dvec3(1, 0, 0), 0.75), Tolerance(p, 1.0));
    // round(box) and roundedBox are the same shape.
    ASSERT_NEAR(Eval(rounded, p), Eval(rb, p), Tolerance(p, 1.0));
    ASSERT_NEAR(
      Eval(shell, p), std::abs(TorusDistance(p, dvec3(0.0), 1.0, 0.4)) - 0.1, Tolerance(p, 1.0));
  }
  // The shell's inside is hollow: the torus core is outside the onion.
  EXPECT_GT(Eval(shell, dvec3(1, 0, 0)), 0.0);
  EXPECT_LT(Eval(shell, dvec3(1.4, 0, 0)), 0.0);
}

//------------------------------------------------------------------------------
TEST(SDFNodes, TransformsMatchTransformedClosedForms)
{
  Sampler s(15);
  // A rotation about each coordinate axis by hand: 90 degrees about Z takes +X to +Y.
  auto rz = With<vtkSDFRotate>({ Box(dvec3(1.0, 0, 0), dvec3(0.5, 0.1, 0.1)) });
  rz->SetParameter("axis", 0, 0, 1);
  rz->SetParameter("angle", 90);
  EXPECT_LT(Eval(rz, dvec3(0, 1, 0)), 0.0);
  EXPECT_GT(Eval(rz, dvec3(1, 0, 0)), 0.0);
  EXPECT_NEAR(Eval(rz, dvec3(0, 1, 0)), -0.1, 1e-6);

  // A rotation with a time-dependent angle, against the closed form at several times.
  auto rt = With<vtkSDFRotate>({ Capsule(dvec3(0.0), dvec3(1.5, 0, 0), 0.2) });
  rt->SetParameter("axis", 0.3, 1, -0.2);
  ASSERT_TRUE(rt->SetParameterExpression("angle", 0, "40*t"));
  for (double t : { 0.0, 0.5, 2.0 })
  {
    rt->SetTime(t);
    const glm::dmat3 R = Rotation(dvec3(0.3, 1, -0.2), 40 * t);
    for (int i = 0; i < 300; ++i)
    {
      const dvec3 p = s.InCube(2.0);
      ASSERT_NEAR(
        Eval(rt, p), SegmentDistance(p, dvec3(0.0), R * dvec3(1.5, 0, 0)) - 0.2, Tolerance(p, 1.0))
        << t;
    }
  }

  // Nested transforms compose: translate(scale(rotate(torus))).
  auto rot = With<vtkSDFRotate>({ Torus(dvec3(0.0), 1.0, 0.25) });
  rot->SetParameter("axis", 1, 0, 0);
  rot->SetParameter("angle", 90);
  auto sc = Param(With<vtkSDFScale>({ rot }), "factor", 2.0);
  auto tr = Param(With<vtkSDFTranslate>({ sc }), "offset", dvec3(1, 2, 3));
  const glm::dmat3 R = Rotation(dvec3(1, 0, 0), 90);
  for (int i = 0; i < 1000; ++i)
  {
    const dvec3 p = dvec3(1, 2, 3) + s.InCube(4.0);
    const dvec3 q = glm::transpose(R) * ((p - dvec3(1, 2, 3)) / 2.0);
    ASSERT_NEAR(Eval(tr, p), 2.0 * TorusDistance(q, dvec3(0.0), 1.0, 0.25), Tolerance(p, 1.0));
  }
}

//------------------------------------------------------------------------------
// The twist rotates each slice of its child about the axis by rate * height, in the same
// (right-handed) sense as vtkSDFRotate and vtkSDFBend do; the child's value is divided by
// the twist's own constant.
TEST(SDFNodes, TwistRotatesSlicesLikeRotate)
{
  const dvec3 h(0.8, 1.5, 0.3);
  for (dvec3 axis : { dvec3(0, 1, 0), dvec3(1, 1, 0.3), dvec3(0, 0, -1) })
  {
    SCOPED_TRACE(testing::Message() << "axis " << axis.x << " " << axis.y << " " << axis.z);
    const double k = 0.7;
    auto twist = With<vtkSDFTwist>({ Box(dvec3(0.0), h) });
    twist->SetParameter("rate", k);
    twist->SetParameter("axis", axis.x, axis.y, axis.z);
    const dvec3 a = glm::normalize(axis);
    double region[6];
    ASSERT_TRUE(twist->ComputeBounds(region));
    const double L = twist->GetLocalLipschitz();
    EXPECT_GT(L, 1.5);
    Sampler s(16);
    for (int i = 0; i < 2000; ++i)
    {
      const dvec3 p = s.InBox(region);
      const double angle = k * glm::dot(p, a) * 180.0 / Pi;
      // The child evaluated in the frame rotated back by the slice's angle.
      const dvec3 q = glm::transpose(Rotation(a, angle)) * p;
      const double r = glm::length(p - a * glm::dot(p, a));
      ASSERT_NEAR(
        Eval(twist, p), TwistValue(BoxDistance(q, dvec3(0.0), h), L, r, k), Tolerance(p, 1.0))
        << p.x << " " << p.y << " " << p.z;
    }
    // And the slice at height 1 along the axis equals a vtkSDFRotate by k radians there.
    auto rot = With<vtkSDFRotate>({ Box(dvec3(0.0), h) });
    rot->SetParameter("axis", axis.x, axis.y, axis.z);
    rot->SetParameter("angle", k * 180.0 / Pi);
    for (int i = 0; i < 200; ++i)
    {
      dvec3 p = s.InCube(1.5);
      p += a * (1.0 - glm::dot(p, a)); // project onto the plane dot(p, a) = 1
      p = ToFloat(p);
      if (!InsideBox(region, p))
      {
        continue; // outside its region the twist is clamped to a bound
      }
      const double r = glm::length(p - a * glm::dot(p, a));
      ASSERT_NEAR(Eval(twist, p), TwistValue(Eval(rot, p), L, r, k), 2e-4);
    }
  }
  // Rate 0 leaves the child unchanged.
  auto flat = With<vtkSDFTwist>({ Box(dvec3(0.0), h) });
  double region[6];
  ASSERT_TRUE(flat->ComputeBounds(region));
  Sampler s(17);
  for (int i = 0; i < 500; ++i)
  {
    const dvec3 p = s.InBox(region);
    ASSERT_NEAR(Eval(flat, p), BoxDistance(p, dvec3(0.0), h), Tolerance(p, 1.0));
  }
}

//------------------------------------------------------------------------------
TEST(SDFNodes, BendRotatesAboutZByRateTimesX)
{
  const double k = 0.5;
  const dvec3 h(2.0, 0.3, 0.4);
  auto bend = Param(With<vtkSDFBend>({ Box(dvec3(0.0), h) }), "rate", k);
  double region[6];
  ASSERT_TRUE(bend->ComputeBounds(region));
  // The child's value is divided by the bend's own constant 1 + |k| rho_max.
  const double L = bend->GetLocalLipschitz();
  EXPECT_GT(L, 1.0 + k * 2.0);
  Sampler s(18);
  for (int i = 0; i < 2000; ++i)
  {
    const dvec3 p = s.InBox(region);
    const dvec3 q = glm::transpose(Rotation(dvec3(0, 0, 1), k * p.x * 180.0 / Pi)) * p;
    ASSERT_NEAR(Eval(bend, p), BoxDistance(q, dvec3(0.0), h) / L, Tolerance(p, 1.0));
  }
  // The bent bar's tip at x = 2 goes up for a positive rate (right-handed about Z).
  const dvec3 tip = Rotation(dvec3(0, 0, 1), k * 1.9 * 180.0 / Pi) * dvec3(1.9, 0, 0);
  EXPECT_GT(tip.y, 0.5);
}

//------------------------------------------------------------------------------
// |grad| = 1 for exact distances, and the direction agrees with the closed form's
// gradient (in double); points near a kink of the closed form (medial axes, edges of
// inside regions) are skipped.
TEST(SDFNodes, GradientOfExactNodesIsUnit)
{
  const int checked = ForEachClosedForm(true,
    [](const Case& c, vtkSDFNode* n, const std::array<double, 6>& box)
    {
      Sampler s(21);
      int used = 0;
      for (int i = 0; i < 2000; ++i)
      {
        const dvec3 p = s.InBox(box.data());
        dvec3 ref;
        bool smooth = true;
        const double f0 = c.Distance(p);
        for (int k = 0; k < 3; ++k)
        {
          dvec3 e(0.0);
          e[k] = 1e-6;
          ref[k] = (c.Distance(p + e) - c.Distance(p - e)) / 2e-6;
          dvec3 E(0.0);
          E[k] = 2e-3;
          const double second = c.Distance(p + E) + c.Distance(p - E) - 2 * f0;
          smooth = smooth && std::abs(second) < 2e-5;
        }
        if (!smooth || std::abs(glm::length(ref) - 1.0) > 1e-6)
        {
          continue;
        }
        const dvec3 g = Gradient(n, p);
        ASSERT_NEAR(glm::length(g), 1.0, 1e-3) << p.x << " " << p.y << " " << p.z;
        ASSERT_GT(glm::dot(g, ref) / glm::length(g), 1.0 - 1e-3);
        ++used;
      }
      EXPECT_GT(used, 1000);
    });
  EXPECT_GE(checked, 15);
}

//------------------------------------------------------------------------------
TEST(SDFNodes, PrimitiveBoundsAreTight)
{
  double b[6];
  auto expectBox = [&](vtkSDFNode* n, std::array<double, 6> e)
  {
    ASSERT_TRUE(n->ComputeBounds(b)) << n->GetNodeType();
    for (int i = 0; i < 6; ++i)
    {
      EXPECT_NEAR(b[i], e[i], 1e-5) << n->GetNodeType() << " " << i;
    }
  };
  expectBox(Sphere(dvec3(1, 2, 3), 0.5), { 0.5, 1.5, 1.5, 2.5, 2.5, 3.5 });
  expectBox(Box(dvec3(1, 0, 0), dvec3(1, 2, 3)), { 0, 2, -2, 2, -3, 3 });
  expectBox(RoundedBox(dvec3(0.0), dvec3(1, 2, 3), 0.5), { -1.5, 1.5, -2.5, 2.5, -3.5, 3.5 });
  expectBox(Torus(dvec3(0.0), 2, 0.5), { -2.5, 2.5, -0.5, 0.5, -2.5, 2.5 });
  expectBox(Capsule(dvec3(-1, 0, 0), dvec3(1, 2, 0), 0.5), { -1.5, 1.5, -0.5, 2.5, -0.5, 0.5 });
  expectBox(CappedCylinder(dvec3(0.0), 1, 2), { -1, 1, -2, 2, -1, 1 });
  expectBox(Cone(dvec3(0.0), 1, 0.3, 0.8), { -0.8, 0.8, -1, 1, -0.8, 0.8 });
  expectBox(Ellipsoid(dvec3(0.0), dvec3(1, 2, 3)), { -1, 1, -2, 2, -3, 3 });
  EXPECT_FALSE(Plane(dvec3(0, 1, 0), 0)->ComputeBounds(b));
  EXPECT_FALSE(Cylinder(dvec3(0.0), 1)->ComputeBounds(b));
  // Unbounded children make unions and differences unbounded; an intersection takes the
  // bounded child's box.
  EXPECT_FALSE(
    With<vtkSDFBoolean>({ Sphere(dvec3(0.0), 1), Plane(dvec3(0, 1, 0), 0) })->ComputeBounds(b));
  EXPECT_FALSE(WithOp<vtkSDFBoolean>(
    vtkSDFBoolean::DIFFERENCE, { Plane(dvec3(0, 1, 0), 0), Sphere(dvec3(0.0), 1) })
                 ->ComputeBounds(b));
  expectBox(WithOp<vtkSDFBoolean>(
              vtkSDFBoolean::INTERSECTION, { Plane(dvec3(0, 1, 0), 0), Sphere(dvec3(0.0), 1) }),
    { -1, 1, -1, 1, -1, 1 });
  expectBox(WithOp<vtkSDFBoolean>(
              vtkSDFBoolean::DIFFERENCE, { Sphere(dvec3(0.0), 1), Plane(dvec3(0, 1, 0), 0) }),
    { -1, 1, -1, 1, -1, 1 });
  EXPECT_FALSE(WithOp<vtkSDFBoolean>(
    vtkSDFBoolean::INTERSECTION, { Plane(dvec3(0, 1, 0), 0), Cylinder(dvec3(0.0), 1) })
                 ->ComputeBounds(b));
  // Transforms move the box: a 45 degree turn about Z of a unit cube.
  auto rot = With<vtkSDFRotate>({ Box(dvec3(0.0), dvec3(1.0)) });
  rot->SetParameter("axis", 0, 0, 1);
  rot->SetParameter("angle", 45);
  const double s2 = std::sqrt(2.0);
  expectBox(rot, { -s2, s2, -s2, s2, -1, 1 });
  expectBox(Param(With<vtkSDFTranslate>({ Sphere(dvec3(0.0), 1) }), "offset", dvec3(1, 2, 3)),
    { 0, 2, 1, 3, 2, 4 });
  expectBox(
    Param(With<vtkSDFScale>({ Sphere(dvec3(1, 0, 0), 1) }), "factor", 2.0), { 0, 4, -2, 2, -2, 2 });
}

//------------------------------------------------------------------------------
namespace
{
// Points outside the box (in a shell three times its size, and just beyond each face)
// must be outside the shape; ASSERTs end only this case.
void CheckBoundsContainSurface(const Case& c)
{
  SCOPED_TRACE(c.Name);
  NodePtr n = c.Build();
  n->SetTime(c.Time);
  double b[6];
  if (!n->ComputeBounds(b))
  {
    EXPECT_TRUE(c.Name == "plane" || c.Name == "cylinder") << "unexpectedly unbounded";
    return;
  }
  ASSERT_TRUE(b[0] < b[1] && b[2] < b[3] && b[4] < b[5]);
  const auto outer = ScaledBox(b, 3.0);
  Sampler s(31);
  int tested = 0;
  while (tested < 3000)
  {
    const dvec3 p = s.InBox(outer.data());
    if (InsideBox(b, p))
    {
      continue;
    }
    ASSERT_GT(Eval(n, p), 0.0) << p.x << " " << p.y << " " << p.z;
    ++tested;
  }
  // Just beyond each face, where a too-small box shows first.
  for (int i = 0; i < 3000; ++i)
  {
    dvec3 p = s.InBox(b);
    const int face = i % 6;
    const double size = b[2 * (face / 2) + 1] - b[2 * (face / 2)];
    p[face / 2] = b[face] + (face % 2 ? 1.0 : -1.0) * 1e-3 * size;
    ASSERT_GT(Eval(n, p), 0.0) << "face " << face << " at " << p.x << " " << p.y << " " << p.z;
  }
  // And the box is not empty of shape: some point inside it is inside.
  int inside = 0;
  for (int i = 0; i < 20000 && !inside; ++i)
  {
    inside += Eval(n, s.InBox(b)) < 0.0;
  }
  EXPECT_GT(inside, 0);
}
}

//------------------------------------------------------------------------------
// The box contains the surface: every point outside it (in a shell three times its size,
// and just beyond each face) is outside the shape.
TEST(SDFNodes, BoundsContainTheSurface)
{
  auto cases = Catalogue();
  // Operators that grow a surface (round, onion, smooth union) of bound-only children.
  cases.push_back({ "roundOfEllipsoid",
    []
    {
      return NodePtr(
        Param(With<vtkSDFRound>({ Ellipsoid(dvec3(0.0), dvec3(2.0, 0.5, 0.5)) }), "radius", 0.5));
    } });
  cases.push_back({ "smoothUnionOfEllipsoids",
    []
    {
      return NodePtr(Param(With<vtkSDFSmoothBoolean>({ Ellipsoid(dvec3(0.0), dvec3(2.0, 0.5, 0.5)),
                             Ellipsoid(dvec3(0.0, 0.05, 0), dvec3(2.0, 0.5, 0.5)) }),
        "radius", 0.8));
    } });
  cases.push_back({ "roundOfNonUniformScale",
    []
    {
      return NodePtr(
        Param(With<vtkSDFRound>({ Param(With<vtkSDFNonUniformScale>({ Sphere(dvec3(0.0), 1.0) }),
                "factors", dvec3(3, 1, 1)) }),
          "radius", 0.5));
    } });
  // Each further child of a smooth union can lower the value by up to another k / 4.
  cases.push_back({ "smoothUnionOfThreeSpheres",
    []
    {
      return NodePtr(
        Param(With<vtkSDFSmoothBoolean>({ Sphere(dvec3(0.0), 1.0), Sphere(dvec3(0.0), 1.0),
                Sphere(dvec3(0.01, 0, 0), 1.0), Sphere(dvec3(0.0), 1.0) }),
          "radius", 1.0));
    } });
  cases.push_back({ "smoothUnionOfFaintBlobs",
    []
    {
      return NodePtr(Param(With<vtkSDFSmoothBoolean>(
                             { Blobs({ { 0, 0, 0 } }, -0.01), Blobs({ { 0.05, 0, 0 } }, -0.01) }),
        "radius", 0.5));
    } });
  // Two crossing bars intersect in a square; turned 45 degrees and rounded, the rounded
  // corner along the diagonal sticks out sqrt(2) times the radius.
  auto crossing = [](bool smooth)
  {
    NodePtr inter;
    if (smooth)
    {
      inter = Param(
        WithOp<vtkSDFSmoothBoolean>(vtkSDFSmoothBoolean::SMOOTH_INTERSECTION,
          { Box(dvec3(5, 0.5, 0), dvec3(5, 0.5, 0.5)), Box(dvec3(0.5, 5, 0), dvec3(0.5, 5, 0.5)) }),
        "radius", 0.1);
    }
    else
    {
      inter = WithOp<vtkSDFBoolean>(vtkSDFBoolean::INTERSECTION,
        { Box(dvec3(5, 0.5, 0), dvec3(5, 0.5, 0.5)), Box(dvec3(0.5, 5, 0), dvec3(0.5, 5, 0.5)) });
    }
    auto rot = With<vtkSDFRotate>({ inter });
    rot->SetParameter("axis", 0, 0, 1);
    rot->SetParameter("angle", 45);
    return NodePtr(Param(With<vtkSDFRound>({ rot }), "radius", 1.0));
  };
  cases.push_back({ "roundOfRotatedIntersection", [=] { return crossing(false); } });
  cases.push_back({ "roundOfRotatedSmoothIntersection", [=] { return crossing(true); } });
  for (const Case& c : cases)
  {
    CheckBoundsContainSurface(c);
  }
}

//------------------------------------------------------------------------------
TEST(SDFTime, ExpressionsFollowTheTime)
{
  auto box = RoundedBox(dvec3(0.0), dvec3(3, 20, 3), 0.5);
  auto twist = With<vtkSDFTwist>({ box });
  auto sphere = Sphere(dvec3(0, 5, 0), 3.0);
  auto root = With<vtkSDFBoolean>({ twist, sphere });
  EXPECT_FALSE(root->IsTimeDependent());
  ASSERT_TRUE(twist->SetParameterExpression("rate", 0, "sin(4*t)/10"));
  EXPECT_STREQ(twist->GetParameterExpression("rate", 0), "sin(4*t)/10");
  EXPECT_STREQ(sphere->GetParameterExpression("radius", 0), "");
  EXPECT_TRUE(twist->IsTimeDependent());
  EXPECT_TRUE(root->IsTimeDependent());
  EXPECT_FALSE(sphere->IsTimeDependent());
  EXPECT_DOUBLE_EQ(twist->GetParameter("rate"), 0.0);

  const dvec3 p(2.5, 8.0, 1.0);
  const double v0 = Eval(twist, p);
  EXPECT_NEAR(v0, BoxDistance(p, dvec3(0.0), dvec3(3, 20, 3)) - 0.5, 1e-5);
  const vtkMTimeType m0 = root->GetMTime();
  const double l0 = twist->GetLocalLipschitz();

  // SetTime on the root reaches the twist.
  root->SetTime(0.3);
  EXPECT_DOUBLE_EQ(twist->GetTime(), 0.3);
  EXPECT_DOUBLE_EQ(sphere->GetTime(), 0.3);
  const double k = std::sin(1.2) / 10;
  EXPECT_NEAR(twist->GetParameter("rate"), k, 1e-12);
  EXPECT_GT(root->GetMTime(), m0);
  const double v1 = Eval(twist, p);
  EXPECT_GT(std::abs(v1 - v0), 1e-2);
  const dvec3 q = glm::transpose(Rotation(dvec3(0, 1, 0), k * p.y * 180 / Pi)) * p;
  // The twist's own constant follows, and divides the child's value; the union's follows.
  const double l1 = twist->GetLocalLipschitz();
  EXPECT_GT(l1, l0);
  EXPECT_NEAR(v1, (BoxDistance(q, dvec3(0.0), dvec3(3, 20, 3)) - 0.5) / l1, 1e-5);
  EXPECT_NEAR(Eval(root, p), std::min(v1, SphereDistance(p, dvec3(0, 5, 0), 3.0)), 1e-6);

  // The same time again changes nothing; time-independent subtrees are not modified.
  const vtkMTimeType m1 = root->GetMTime();
  const vtkMTimeType ms = sphere->GetMTime();
  root->SetTime(0.3);
  EXPECT_EQ(root->GetMTime(), m1);
  root->SetTime(0.7);
  EXPECT_EQ(sphere->GetMTime(), ms);
  EXPECT_GT(root->GetMTime(), m1);

  // A number replaces the expression.
  ASSERT_TRUE(twist->SetParameter("rate", 0.05));
  EXPECT_STREQ(twist->GetParameterExpression("rate", 0), "");
  EXPECT_FALSE(root->IsTimeDependent());
  root->SetTime(1.0);
  EXPECT_DOUBLE_EQ(twist->GetParameter("rate"), 0.05);

  // An expression set at a later time is evaluated at that time.
  ASSERT_TRUE(sphere->SetParameterExpression("center", 1, "2*t"));
  EXPECT_DOUBLE_EQ(sphere->GetParameter("center", 1), 2.0);
  EXPECT_NEAR(Eval(sphere, dvec3(0, 2, 0)), -3.0, 1e-6);
}

//------------------------------------------------------------------------------
// An expression valid when set but out of its constraint later keeps the last valid
// value (never handing a negative radius to the tracer) and says so.
TEST(SDFTime, ExpressionLeavingItsDomainKeepsTheLastValue)
{
  auto sphere = Sphere(dvec3(0.0), 1.0);
  ASSERT_TRUE(sphere->SetParameterExpression("radius", 0, "cos(t)"));
  sphere->SetTime(0.5);
  EXPECT_NEAR(sphere->GetRadius(), std::cos(0.5), 1e-12);
  ErrorCatcher errors(sphere);
  sphere->SetTime(Pi);
  EXPECT_NEAR(sphere->GetRadius(), std::cos(0.5), 1e-12);
  EXPECT_TRUE(errors.Contains("sphere.radius")) << errors.All();
  EXPECT_GT(Eval(sphere, dvec3(2, 0, 0)), 0.0);
  sphere->SetTime(0.1);
  EXPECT_NEAR(sphere->GetRadius(), std::cos(0.1), 1e-12);
}

//------------------------------------------------------------------------------
// An expression that cannot be evaluated at a later time (1/0, sqrt(-1), log(0)) makes
// vtkFunctionParser return a finite placeholder; it must not become the value.
TEST(SDFTime, ExpressionFailingToEvaluateKeepsTheLastValue)
{
  struct Probe
  {
    const char* Expression;
    double Bad; // a time where it cannot be evaluated
  };
  for (const Probe& e : { Probe{ "1/(t-1)", 1.0 }, Probe{ "sqrt(1-t)", 2.0 },
         Probe{ "log(1-t)", 1.0 }, Probe{ "t+0*sqrt(1-t)", 3.0 } })
  {
    SCOPED_TRACE(e.Expression);
    auto tr = Make<vtkSDFTranslate>();
    ErrorCatcher errors(tr);
    ASSERT_TRUE(tr->SetParameterExpression("offset", 0, e.Expression));
    tr->SetTime(0.5);
    const double good = tr->GetParameter("offset", 0);
    EXPECT_EQ(errors.Count(), 0u);
    tr->SetTime(e.Bad);
    EXPECT_EQ(tr->GetParameter("offset", 0), good);
    EXPECT_TRUE(errors.Contains("translate.offset")) << errors.All();
    // Valid again later: it follows the expression again.
    tr->SetTime(0.25);
    EXPECT_NE(tr->GetParameter("offset", 0), good);
  }
  // A radius: the tracer never sees the placeholder 1e38.
  auto sphere = Sphere(dvec3(0.0), 1.0);
  ErrorCatcher errors(sphere);
  ASSERT_TRUE(sphere->SetParameterExpression("radius", 0, "0.5+sqrt(1-t)"));
  sphere->SetTime(2.0);
  EXPECT_DOUBLE_EQ(sphere->GetRadius(), 1.5);
  EXPECT_NEAR(Eval(sphere, dvec3(3, 0, 0)), 1.5, 1e-6);
}

//------------------------------------------------------------------------------
TEST(SDFBlobs, OneCentreIsASphereOfRadiusSqrtMinusT)
{
  const dvec3 c(0.5, -1.0, 2.0);
  const double T = -2.25;
  auto blobs = Blobs({ c }, T);
  EXPECT_EQ(blobs->GetNumberOfCenters(), 1);
  double got[3];
  blobs->GetCenter(0, got);
  EXPECT_EQ(dvec3(got[0], got[1], got[2]), c);
  EXPECT_DOUBLE_EQ(blobs->GetThreshold(), T);
  const double r = std::sqrt(-T);
  double b[6];
  ASSERT_TRUE(blobs->ComputeBounds(b));
  const double L = blobs->GetLocalLipschitz();
  EXPECT_GT(L, 2.0 * r);
  Sampler s(41);
  for (int i = 0; i < 500; ++i)
  {
    const dvec3 d = s.Direction();
    EXPECT_LT(Eval(blobs, c + d * (r * 0.999)), 0.0);
    EXPECT_GT(Eval(blobs, c + d * (r * 1.001)), 0.0);
    EXPECT_NEAR(Eval(blobs, c + d * r), 0.0, 1e-5);
    // Inside its region the value is the field F = |p - s|^2 + T divided by its constant.
    const dvec3 p = s.InBox(b);
    EXPECT_NEAR(Eval(blobs, p), (glm::dot(p - c, p - c) + T) / L, 1e-5);
  }
  EXPECT_NEAR(Eval(blobs, c), T / L, 1e-6);
}

TEST(SDFBlobs, TwoCentresSeparateThenMelt)
{
  auto blobs = Blobs({ { -3, 0, 0 }, { 3, 0, 0 } }, -1.0);
  const double L = blobs->GetLocalLipschitz();
  // Far apart: two components, the midpoint is outside.
  EXPECT_NEAR(Eval(blobs, dvec3(0.0)), (1.0 / (2.0 / 9.0) - 1.0) / L, 1e-5);
  EXPECT_GT(Eval(blobs, dvec3(0.0)), 0.0);
  EXPECT_LT(Eval(blobs, dvec3(-3, 0, 0)), 0.0);
  EXPECT_LT(Eval(blobs, dvec3(3, 0, 0)), 0.0);
  int changes = 0;
  bool last = Eval(blobs, dvec3(-5, 0, 0)) < 0;
  for (int i = 1; i <= 1000; ++i)
  {
    const bool now = Eval(blobs, dvec3(-5 + 10.0 * i / 1000, 0, 0)) < 0;
    changes += now != last;
    last = now;
  }
  EXPECT_EQ(changes, 4); // in, out, in, out along the line through both centres
  // F = 1 / (sum_i 1 / |p - s_i|^2) + T between them, divided by its constant.
  Sampler s(42);
  double b[6];
  ASSERT_TRUE(blobs->ComputeBounds(b));
  for (int i = 0; i < 500; ++i)
  {
    const dvec3 p = s.InBox(b);
    const double f = 1.0 /
        (1.0 / glm::dot(p - dvec3(-3, 0, 0), p - dvec3(-3, 0, 0)) +
          1.0 / glm::dot(p - dvec3(3, 0, 0), p - dvec3(3, 0, 0))) -
      1.0;
    ASSERT_NEAR(Eval(blobs, p), f / L, 1e-5 * (1 + std::abs(f)));
  }
  // Moved close: they melt into one blob, the midpoint is inside.
  blobs->SetCenter(0, -0.5, 0, 0);
  blobs->SetCenter(1, 0.5, 0, 0);
  EXPECT_NEAR(Eval(blobs, dvec3(0.0)), (1.0 / 8.0 - 1.0) / blobs->GetLocalLipschitz(), 1e-6);
  changes = 0;
  last = Eval(blobs, dvec3(-5, 0, 0)) < 0;
  for (int i = 1; i <= 1000; ++i)
  {
    const bool now = Eval(blobs, dvec3(-5 + 10.0 * i / 1000, 0, 0)) < 0;
    changes += now != last;
    last = now;
  }
  EXPECT_EQ(changes, 2);
  // The bounds followed the centres.
  ASSERT_TRUE(blobs->ComputeBounds(b));
  EXPECT_LT(b[1] - b[0], 5.0);
}

TEST(SDFBlobs, TimeDependentCentreAndMoreCentres)
{
  auto blobs = Blobs({ { -1, 0, 0 } }, -0.5);
  const int i = blobs->AddCenter(0, 0, 0);
  EXPECT_EQ(i, 1);
  ASSERT_TRUE(blobs->SetParameterExpression("center1", 0, "0.8*sin(t)"));
  EXPECT_TRUE(blobs->IsTimeDependent());
  const double before = Eval(blobs, dvec3(0.8, 0, 0));
  blobs->SetTime(Pi / 2);
  double c[3];
  blobs->GetCenter(1, c);
  EXPECT_NEAR(c[0], 0.8, 1e-12);
  const double after = Eval(blobs, dvec3(0.8, 0, 0));
  EXPECT_LT(after, before);
  // On a centre: 1 / (1/d^2 + inf) -> 0, plus T, over the constant.
  EXPECT_NEAR(after, -0.5 / blobs->GetLocalLipschitz(), 1e-6);
  // A threshold must be negative: the field 1 / sum is positive, so T >= 0 has no surface.
  ErrorCatcher errors(blobs);
  EXPECT_FALSE(blobs->SetParameter("threshold", 0.5));
  EXPECT_FALSE(blobs->SetParameter("threshold", 0.0));
  EXPECT_TRUE(errors.Contains("blobs.threshold")) << errors.All();
  EXPECT_DOUBLE_EQ(blobs->GetThreshold(), -0.5);
}

//------------------------------------------------------------------------------
// Malformed parameters through the API, for every parameter of every node type: each is
// refused with an error that names the parameter, and leaves the stored value alone.
TEST(SDFParameters, MalformedValuesAreRefused)
{
  vtkNew<vtkStringArray> names;
  vtkSDFNodeFactory::GetNodeTypes(names);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int checked = 0;
  for (vtkIdType t = 0; t < names->GetNumberOfValues(); ++t)
  {
    const std::string type = names->GetValue(t);
    NodePtr n = vtkSmartPointer<vtkSDFNode>::Take(vtkSDFNodeFactory::CreateNode(type.c_str()));
    if (type == "blobs")
    {
      static_cast<vtkSDFBlobs*>(n.Get())->AddCenter(1, 2, 3);
    }
    ErrorCatcher errors(n);
    for (int i = 0; i < n->GetNumberOfParameters(); ++i)
    {
      const std::string name = n->GetParameterName(i);
      const std::string qualified = type + "." + name;
      SCOPED_TRACE(qualified);
      const int size = n->GetParameterSize(i);
      ASSERT_TRUE(size == 1 || size == 3);
      ASSERT_EQ(n->FindParameter(name.c_str()), i);
      std::vector<double> before;
      for (int c = 0; c < size; ++c)
      {
        before.push_back(n->GetParameter(name.c_str(), c));
      }
      auto unchanged = [&]()
      {
        for (int c = 0; c < size; ++c)
        {
          EXPECT_EQ(n->GetParameter(name.c_str(), c), before[static_cast<size_t>(c)]) << c;
          EXPECT_STREQ(n->GetParameterExpression(name.c_str(), c), "") << c;
        }
      };
      auto refused = [&](bool ok, const std::string& what)
      {
        EXPECT_FALSE(ok) << what;
        EXPECT_TRUE(errors.Contains(qualified)) << what << ": " << errors.All();
        errors.Clear();
        unchanged();
      };
      // Beyond the float range a value would be packed as an infinity.
      std::vector<double> bad = { nan, inf, -inf, 1e39, -1e39 };
      switch (n->GetParameterConstraint(i))
      {
        case vtkSDFNode::POSITIVE:
          bad.insert(bad.end(), { 0.0, -1.0, -1e-9 });
          break;
        case vtkSDFNode::NON_NEGATIVE:
          bad.insert(bad.end(), { -1.0, -1e-9 });
          break;
        case vtkSDFNode::UNIT_INTERVAL:
          bad.insert(bad.end(), { -0.1, 1.5 });
          break;
        case vtkSDFNode::NEGATIVE:
          bad.insert(bad.end(), { 0.0, 1.0 });
          break;
        default:
          break;
      }
      for (double v : bad)
      {
        for (int c = 0; c < size; ++c)
        {
          refused(n->SetParameterComponent(name.c_str(), c, v),
            "component " + std::to_string(c) + " = " + std::to_string(v));
        }
        if (size == 1)
        {
          refused(n->SetParameter(name.c_str(), v), "scalar " + std::to_string(v));
        }
        else
        {
          // One bad component refuses the whole vector: none of it is stored.
          const double g = before[0] + 1.0 > 0 ? before[0] + 1.0 : 1.0;
          refused(n->SetParameter(name.c_str(), g, g, v), "last component " + std::to_string(v));
          refused(n->SetParameter(name.c_str(), g, v, g), "middle component " + std::to_string(v));
        }
      }
      // Wrong component counts and indices.
      if (size == 3)
      {
        refused(n->SetParameter(name.c_str(), 1.0), "scalar for a vector");
      }
      else
      {
        refused(n->SetParameter(name.c_str(), 1.0, 1.0, 1.0), "vector for a scalar");
      }
      refused(n->SetParameterComponent(name.c_str(), size, 1.0), "component past the end");
      refused(n->SetParameterComponent(name.c_str(), -1, 1.0), "negative component");
      refused(n->SetParameterExpression(name.c_str(), size, "t"), "expression past the end");
      // Bad expressions.
      for (const char* e : { "sin(", "foo(t)", "", "t +", "2*x", "(t", "t)" })
      {
        refused(
          n->SetParameterExpression(name.c_str(), 0, e), std::string("expression '") + e + "'");
      }
      // Expressions evaluating outside the constraint (at the current time 0).
      switch (n->GetParameterConstraint(i))
      {
        case vtkSDFNode::POSITIVE:
          refused(n->SetParameterExpression(name.c_str(), 0, "-1-t"), "negative expression");
          refused(n->SetParameterExpression(name.c_str(), 0, "0*t"), "zero expression");
          break;
        case vtkSDFNode::NON_NEGATIVE:
          refused(n->SetParameterExpression(name.c_str(), 0, "t-1"), "negative expression");
          break;
        case vtkSDFNode::UNIT_INTERVAL:
          refused(n->SetParameterExpression(name.c_str(), 0, "1.5+t"), "expression above 1");
          break;
        case vtkSDFNode::NEGATIVE:
          refused(n->SetParameterExpression(name.c_str(), 0, "1+t"), "positive expression");
          break;
        default:
          break;
      }
      // A failed expression does not clear a good one set before.
      const bool negative = n->GetParameterConstraint(i) == vtkSDFNode::NEGATIVE;
      const char* good = negative ? "-0.5-0.25*cos(t)" : "0.5+0.25*cos(t)";
      ASSERT_TRUE(n->SetParameterExpression(name.c_str(), 0, good));
      EXPECT_FALSE(n->SetParameterExpression(name.c_str(), 0, "sin("));
      EXPECT_STREQ(n->GetParameterExpression(name.c_str(), 0), good);
      EXPECT_DOUBLE_EQ(n->GetParameter(name.c_str(), 0), negative ? -0.75 : 0.75);
      errors.Clear();
      ASSERT_TRUE(n->SetParameterComponent(name.c_str(), 0, before[0]));
      ++checked;
    }
    // Unknown names.
    for (const char* bogus : { "noSuchParameter", "" })
    {
      EXPECT_FALSE(n->SetParameter(bogus, 1.0)) << type;
      EXPECT_FALSE(n->SetParameter(bogus, 1.0, 2.0, 3.0)) << type;
      EXPECT_FALSE(n->SetParameterComponent(bogus, 0, 1.0)) << type;
      EXPECT_FALSE(n->SetParameterExpression(bogus, 0, "t")) << type;
      EXPECT_TRUE(errors.Contains(std::string("'") + bogus + "'")) << type << errors.All();
      errors.Clear();
    }
    EXPECT_FALSE(n->SetParameter(nullptr, 1.0));
    EXPECT_FALSE(n->SetParameterExpression("noSuchParameter", 0, nullptr));
    EXPECT_EQ(n->FindParameter("noSuchParameter"), -1);
    EXPECT_EQ(n->FindParameter(nullptr), -1);
    EXPECT_GE(errors.Count(), 2u);
  }
  EXPECT_GE(checked, 40);
}

TEST(SDFParameters, ValidValuesAreStored)
{
  auto rb = RoundedBox(dvec3(0.0), dvec3(1.0), 0.1);
  EXPECT_TRUE(rb->SetParameter("radius", 0.0)); // non-negative: zero is fine
  EXPECT_EQ(rb->GetRadius(), 0.0);
  EXPECT_TRUE(rb->SetParameter("size", 1, 2, 3));
  EXPECT_EQ(rb->GetParameter("size", 2), 3.0);
  auto blend = Make<vtkSDFBlend>();
  EXPECT_TRUE(blend->SetParameter("factor", 1.0));
  EXPECT_TRUE(blend->SetParameter("factor", 0.0));
  EXPECT_EQ(vtkSDFNode::IsValidValue(vtkSDFNode::POSITIVE, 1e-300), true);
  EXPECT_EQ(vtkSDFNode::IsValidValue(vtkSDFNode::ANY, -1e30), true);
  EXPECT_EQ(vtkSDFNode::IsValidValue(vtkSDFNode::ANY, -1e300), false); // not a float
  EXPECT_EQ(vtkSDFNode::IsValidValue(vtkSDFNode::ANY, std::nan("")), false);
  EXPECT_NE(std::string(vtkSDFNode::GetConstraintDescription(vtkSDFNode::POSITIVE)), "");
  // Setting a parameter marks the node modified.
  const vtkMTimeType m = rb->GetMTime();
  rb->SetParameter("radius", 0.2);
  EXPECT_GT(rb->GetMTime(), m);
  auto sphere = Make<vtkSDFSphere>();
  const vtkMTimeType ms = sphere->GetMTime();
  ErrorCatcher errors(sphere);
  EXPECT_FALSE(sphere->SetParameter("radius", -1.0));
  EXPECT_EQ(errors.Count(), 1u);
  EXPECT_EQ(sphere->GetMTime(), ms) << "a refused value must not modify the node";
}

//------------------------------------------------------------------------------
TEST(SDFTree, ValidateReportsMissingChildren)
{
  std::string msg;
  auto sphere = Sphere(dvec3(0.0), 1.0);
  EXPECT_TRUE(sphere->Validate(msg));
  EXPECT_TRUE(msg.empty());

  struct Expect
  {
    NodePtr Node;
    const char* Type;
  };
  std::vector<Expect> incomplete = {
    { Make<vtkSDFBoolean>(), "union" },
    { MakeOp<vtkSDFBoolean>(vtkSDFBoolean::INTERSECTION), "intersection" },
    { WithOp<vtkSDFBoolean>(vtkSDFBoolean::DIFFERENCE, { Sphere(dvec3(0.0), 1) }), "difference" },
    { With<vtkSDFBlend>({ Sphere(dvec3(0.0), 1) }), "blend" },
    { WithOp<vtkSDFSmoothBoolean>(
        vtkSDFSmoothBoolean::SMOOTH_DIFFERENCE, { Sphere(dvec3(0.0), 1) }),
      "smoothDifference" },
    { Make<vtkSDFSmoothBoolean>(), "smoothUnion" },
    { MakeOp<vtkSDFSmoothBoolean>(vtkSDFSmoothBoolean::SMOOTH_INTERSECTION), "smoothIntersection" },
    { Make<vtkSDFTwist>(), "twist" },
    { Make<vtkSDFBend>(), "bend" },
    { Make<vtkSDFTranslate>(), "translate" },
    { Make<vtkSDFRotate>(), "rotate" },
    { Make<vtkSDFScale>(), "scale" },
    { Make<vtkSDFNonUniformScale>(), "nonUniformScale" },
    { Make<vtkSDFRound>(), "round" },
    { Make<vtkSDFOnion>(), "onion" },
    // Deep in a tree: the message names the incomplete node.
    { With<vtkSDFBoolean>({ Sphere(dvec3(0.0), 1),
        With<vtkSDFTranslate>({ MakeOp<vtkSDFBoolean>(vtkSDFBoolean::DIFFERENCE) }) }),
      "difference" },
  };
  for (const Expect& e : incomplete)
  {
    msg.clear();
    EXPECT_FALSE(e.Node->Validate(msg)) << e.Type;
    EXPECT_NE(msg.find(e.Type), std::string::npos) << msg;
    EXPECT_NE(msg.find("children"), std::string::npos) << msg;
    // Inspection of an incomplete node must not crash (errors are fine).
    ErrorCatcher errors(e.Node);
    double b[6];
    e.Node->ComputeBounds(b);
    e.Node->GetLipschitz();
    e.Node->GetStructureKey();
    std::ostringstream os;
    e.Node->Print(os);
  }
  msg.clear();
  EXPECT_TRUE(SeedScene()->Validate(msg)) << msg;
  EXPECT_TRUE(EveryNodeTree()->Validate(msg)) << msg;
}

TEST(SDFTree, ChildManagement)
{
  auto tr = Make<vtkSDFTranslate>();
  auto a = Sphere(dvec3(0.0), 1);
  auto b = Box(dvec3(0.0), dvec3(1.0));
  ErrorCatcher errors(tr);
  tr->AddChild(nullptr);
  EXPECT_EQ(tr->GetNumberOfChildren(), 0);
  EXPECT_TRUE(errors.Contains("null")) << errors.All();
  tr->SetInput(a);
  EXPECT_EQ(tr->GetChild(0), a.Get());
  errors.Clear();
  tr->AddChild(b); // a unary node takes one child
  EXPECT_EQ(tr->GetNumberOfChildren(), 1);
  EXPECT_TRUE(errors.Contains("at most 1")) << errors.All();
  tr->SetChild(0, b);
  EXPECT_EQ(tr->GetChild(0), b.Get());
  EXPECT_EQ(tr->GetChild(1), nullptr);
  EXPECT_EQ(tr->GetChild(-1), nullptr);
  EXPECT_EQ(a->GetReferenceCount(), 1) << "the replaced child is released";
  EXPECT_EQ(b->GetReferenceCount(), 2);
  errors.Clear();
  tr->SetChild(5, a);
  EXPECT_GT(errors.Count(), 0u);
  const vtkMTimeType m = tr->GetMTime();
  tr->RemoveAllChildren();
  EXPECT_EQ(tr->GetNumberOfChildren(), 0);
  EXPECT_GT(tr->GetMTime(), m);
  EXPECT_EQ(b->GetReferenceCount(), 1);
  // A child's change shows in its parent's MTime.
  auto u = With<vtkSDFBoolean>({ a, b });
  const vtkMTimeType mu = u->GetMTime();
  a->SetRadius(2.0);
  EXPECT_GT(u->GetMTime(), mu);
  EXPECT_NEAR(Eval(u, dvec3(3, 0, 0)), 1.0, 1e-6);
}

//------------------------------------------------------------------------------
TEST(SDFColor, ColoursFollowTheCSG)
{
  auto a = Sphere(dvec3(-2, 0, 0), 1);
  auto b = Sphere(dvec3(2, 0, 0), 1);
  a->SetColor(1, 0, 0);
  b->SetColor(0, 0, 1);
  auto u = With<vtkSDFBoolean>({ a, b });
  u->Update(); // the glm evaluation reads the packed values Update() computes
  glm::vec4 c = u->EvaluateColor(glm::vec3(-1.5f, 0, 0));
  EXPECT_FLOAT_EQ(c.x, -0.5f);
  EXPECT_EQ(glm::vec3(c.y, c.z, c.w), glm::vec3(1, 0, 0));
  c = u->EvaluateColor(glm::vec3(1.5f, 0, 0));
  EXPECT_EQ(glm::vec3(c.y, c.z, c.w), glm::vec3(0, 0, 1));
  // A colour on the operator paints its whole subtree.
  u->SetColor(0, 1, 0);
  u->Update();
  c = u->EvaluateColor(glm::vec3(1.5f, 0, 0));
  EXPECT_EQ(glm::vec3(c.y, c.z, c.w), glm::vec3(0, 1, 0));
  EXPECT_TRUE(u->GetHasColor());
  u->UnsetColor();
  u->Update();
  c = u->EvaluateColor(glm::vec3(1.5f, 0, 0));
  EXPECT_EQ(glm::vec3(c.y, c.z, c.w), glm::vec3(0, 0, 1));
  // Through a transform, and half way in a smooth union.
  auto t = Param(With<vtkSDFTranslate>({ u }), "offset", dvec3(0, 5, 0));
  t->Update();
  c = t->EvaluateColor(glm::vec3(-2, 5, 0));
  EXPECT_FLOAT_EQ(c.x, -1.0f);
  EXPECT_EQ(glm::vec3(c.y, c.z, c.w), glm::vec3(1, 0, 0));
  auto su = Param(With<vtkSDFSmoothBoolean>({ a, b }), "radius", 1.0);
  su->Update();
  c = su->EvaluateColor(glm::vec3(0, 0, 0));
  EXPECT_NEAR(c.y, 0.5f, 1e-6);
  EXPECT_NEAR(c.w, 0.5f, 1e-6);
  EXPECT_NEAR(c.x, Eval(su, dvec3(0.0)), 1e-6);
}

//------------------------------------------------------------------------------
TEST(SDFNodes, PrintSelfNamesTypeAndParameters)
{
  NodePtr tree = EveryNodeTree();
  std::ostringstream os;
  tree->Print(os);
  const std::string s = os.str();
  for (const char* type :
    { "twist", "bend", "blobs", "smoothUnion", "cone", "rate", "sin(4*t)/10" })
  {
    EXPECT_NE(s.find(type), std::string::npos) << type;
  }
}
