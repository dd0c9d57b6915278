/**
 * @file   SDFTestUtilities.h
 * @brief  Helpers shared by the Core unit tests: seeded sampling, independent closed-form
 *         distances (written in double, without the shared GLSL code, so a test compares
 *         two implementations), an ErrorEvent catcher and a catalogue of node trees.
 */
#ifndef SDFTestUtilities_h
#define SDFTestUtilities_h

#include "SDFTestNodes.h"
#include "SDFTestOutput.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkSphere.h"

#include "vtkSDFAffine.h"
#include "vtkSDFBend.h"
#include "vtkSDFBlend.h"
#include "vtkSDFBlobs.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFBox.h"
#include "vtkSDFCappedCylinder.h"
#include "vtkSDFCapsule.h"
#include "vtkSDFCone.h"
#include "vtkSDFCylinder.h"
#include "vtkSDFEllipsoid.h"
#include "vtkSDFGrid.h"
#include "vtkSDFHexPrism.h"
#include "vtkSDFImplicitFunction.h"
#include "vtkSDFNode.h"
#include "vtkSDFNodeFactory.h"
#include "vtkSDFNonUniformScale.h"
#include "vtkSDFOnion.h"
#include "vtkSDFPlane.h"
#include "vtkSDFRotate.h"
#include "vtkSDFRound.h"
#include "vtkSDFRoundedBox.h"
#include "vtkSDFScale.h"
#include "vtkSDFSmoothBoolean.h"
#include "vtkSDFSphere.h"
#include "vtkSDFTorus.h"
#include "vtkSDFTranslate.h"
#include "vtkSDFTwist.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace sdftest
{
constexpr double Pi = 3.14159265358979323846;

//------------------------------------------------------------------------------
// Evaluation through the public vtkImplicitFunction API (what VTK filters call).
inline double Eval(vtkSDFNode* n, const dvec3& p)
{
  double x[3] = { p.x, p.y, p.z };
  return n->EvaluateFunction(x);
}

inline dvec3 Gradient(vtkSDFNode* n, const dvec3& p)
{
  double x[3] = { p.x, p.y, p.z };
  double g[3];
  n->EvaluateGradient(x, g);
  return dvec3(g[0], g[1], g[2]);
}

// The node evaluates in float: rounding the sample points to float first makes |x - y|
// the distance between the points actually evaluated.
inline dvec3 ToFloat(const dvec3& p)
{
  return dvec3(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
}

//------------------------------------------------------------------------------
// Seeded sampling (fixed seeds keep every run identical).
class Sampler
{
public:
  explicit Sampler(unsigned seed)
    : Engine(seed)
  {
  }
  double Uniform(double lo, double hi)
  {
    return std::uniform_real_distribution<double>(lo, hi)(this->Engine);
  }
  dvec3 InBox(const double b[6])
  {
    return ToFloat(
      dvec3(this->Uniform(b[0], b[1]), this->Uniform(b[2], b[3]), this->Uniform(b[4], b[5])));
  }
  dvec3 InCube(double h)
  {
    return ToFloat(dvec3(this->Uniform(-h, h), this->Uniform(-h, h), this->Uniform(-h, h)));
  }
  dvec3 Direction()
  {
    for (;;)
    {
      dvec3 d(this->Uniform(-1, 1), this->Uniform(-1, 1), this->Uniform(-1, 1));
      double l = glm::length(d);
      if (l > 1e-3 && l <= 1.0)
      {
        return d / l;
      }
    }
  }
  dvec3 InBall(double r) { return this->Direction() * (r * std::cbrt(this->Uniform(0.0, 1.0))); }
  std::mt19937& GetEngine() { return this->Engine; }

private:
  std::mt19937 Engine;
};

/** The box b scaled about its centre by s (at least `minHalf` half size per axis). */
inline std::array<double, 6> ScaledBox(const double b[6], double s, double minHalf = 0.0)
{
  std::array<double, 6> o;
  for (int i = 0; i < 3; ++i)
  {
    const double c = 0.5 * (b[2 * i] + b[2 * i + 1]);
    const double h = std::max(0.5 * (b[2 * i + 1] - b[2 * i]) * s, minHalf);
    o[2 * i] = c - h;
    o[2 * i + 1] = c + h;
  }
  return o;
}

inline bool InsideBox(const double b[6], const dvec3& p)
{
  return p.x >= b[0] && p.x <= b[1] && p.y >= b[2] && p.y <= b[3] && p.z >= b[4] && p.z <= b[5];
}

//------------------------------------------------------------------------------
// Independent closed forms, in double. Each is written differently from
// Shaders/sdf/sdfPrimitives.glsl so that a shared mistake is unlikely.

inline double SphereDistance(const dvec3& p, const dvec3& c, double r)
{
  return glm::length(p - c) - r;
}

/** Box of half sizes h: outside, the distance to the clamped point; inside, the nearest face. */
inline double BoxDistance(const dvec3& p, const dvec3& c, const dvec3& h)
{
  const dvec3 q = p - c;
  const dvec3 nearest = glm::clamp(q, -h, h);
  if (nearest != q)
  {
    return glm::length(q - nearest);
  }
  double inside = std::numeric_limits<double>::max();
  for (int i = 0; i < 3; ++i)
  {
    inside = std::min(inside, h[i] - std::abs(q[i]));
  }
  return -inside;
}

/** Torus about Y: the distance to the nearest point of the core circle, minus r. */
inline double TorusDistance(const dvec3& p, const dvec3& c, double R, double r)
{
  const dvec3 q = p - c;
  const double rho = std::hypot(q.x, q.z);
  dvec3 core = rho > 0.0 ? dvec3(q.x / rho * R, 0.0, q.z / rho * R) : dvec3(R, 0.0, 0.0);
  return glm::length(q - core) - r;
}

/** Distance from p to the segment ab: the line distance (cross product) or an endpoint. */
inline double SegmentDistance(const dvec3& p, const dvec3& a, const dvec3& b)
{
  const dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  if (len2 == 0.0)
  {
    return glm::length(p - a);
  }
  const double t = glm::dot(p - a, ab) / len2;
  if (t <= 0.0)
  {
    return glm::length(p - a);
  }
  if (t >= 1.0)
  {
    return glm::length(p - b);
  }
  return glm::length(glm::cross(p - a, ab)) / std::sqrt(len2);
}

inline double CapsuleDistance(const dvec3& p, const dvec3& a, const dvec3& b, double r)
{
  return SegmentDistance(p, a, b) - r;
}

inline double Segment2Distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b)
{
  return SegmentDistance(dvec3(p, 0.0), dvec3(a, 0.0), dvec3(b, 0.0));
}

/**
 * Signed distance to a solid of revolution about Y whose meridian is the convex polygon
 * `poly` (counter-clockwise, in (rho, y), with its first edge on the axis rho = 0).
 * By symmetry the nearest surface point lies in the point's own meridian half plane:
 * outside, the distance to the polygon; inside, to its edges off the axis.
 */
inline double RevolvedPolygonDistance(const dvec3& p, const std::vector<glm::dvec2>& poly)
{
  const glm::dvec2 q(std::hypot(p.x, p.z), p.y);
  bool inside = true;
  double outside = std::numeric_limits<double>::max();
  double surface = std::numeric_limits<double>::max();
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i)
  {
    const glm::dvec2 a = poly[i];
    const glm::dvec2 b = poly[(i + 1) % n];
    const glm::dvec2 e = b - a;
    const double cross = e.x * (q.y - a.y) - e.y * (q.x - a.x);
    if (cross < 0.0)
    {
      inside = false;
    }
    const double d = Segment2Distance(q, a, b);
    outside = std::min(outside, d);
    if (!(a.x == 0.0 && b.x == 0.0))
    {
      surface = std::min(surface, d);
    }
  }
  return inside ? -surface : outside;
}

/** Capped cone: radius r1 at y = -h, r2 at y = +h, about c. */
inline double ConeDistance(const dvec3& p, const dvec3& c, double h, double r1, double r2)
{
  // Counter-clockwise: down the axis, out along the bottom, up the side, back along the top.
  return RevolvedPolygonDistance(p - c, { { 0.0, h }, { 0.0, -h }, { r1, -h }, { r2, h } });
}

inline double CappedCylinderDistance(const dvec3& p, const dvec3& c, double r, double h)
{
  return RevolvedPolygonDistance(p - c, { { 0.0, h }, { 0.0, -h }, { r, -h }, { r, h } });
}

inline double InfiniteCylinderDistance(const dvec3& p, const dvec3& c, double r)
{
  return std::hypot(p.x - c.x, p.z - c.z) - r;
}

/**
 * Hexagonal prism along Y, apothem r, corners on +-X: the signed distance to the hexagon
 * (its six edges as segments) combined with the slab |y| <= h like a capped cylinder.
 */
inline double HexPrismDistance(const dvec3& p, const dvec3& c, double r, double h)
{
  const glm::dvec2 q(p.x - c.x, p.z - c.z);
  const double corner = 2.0 * r / std::sqrt(3.0);
  double edge = 1e300;
  bool inside = true;
  for (int i = 0; i < 6; ++i)
  {
    const double a0 = i * Pi / 3.0;
    const double a1 = (i + 1) * Pi / 3.0;
    const glm::dvec2 v0 = corner * glm::dvec2(std::cos(a0), std::sin(a0));
    const glm::dvec2 v1 = corner * glm::dvec2(std::cos(a1), std::sin(a1));
    const glm::dvec2 e = v1 - v0;
    const double t = glm::clamp(glm::dot(q - v0, e) / glm::dot(e, e), 0.0, 1.0);
    edge = std::min(edge, glm::length(q - v0 - t * e));
    inside = inside && (e.x * (q.y - v0.y) - e.y * (q.x - v0.x)) >= 0.0;
  }
  const glm::dvec2 d(inside ? -edge : edge, std::abs(p.y - c.y) - h);
  return std::min(std::max(d.x, d.y), 0.0) + glm::length(glm::max(d, glm::dvec2(0.0)));
}

inline double PlaneDistance(const dvec3& p, const dvec3& n, double offset)
{
  return glm::dot(p, glm::normalize(n)) - offset;
}

/** Implicit ellipsoid |q / r| - 1: only its sign is used. */
inline double EllipsoidImplicit(const dvec3& p, const dvec3& c, const dvec3& r)
{
  return glm::length((p - c) / r) - 1.0;
}

/**
 * True (unsigned) distance to an ellipsoid surface (Eberly, "Distance from a point to an
 * ellipse, an ellipsoid, or a hyperellipsoid"): the nearest point is
 * x_i = r_i^2 q_i / (r_i^2 + t) for the unique root t > -min(r)^2 of
 * sum (r_i q_i / (r_i^2 + t))^2 = 1, found by bisection in double.
 */
inline double EllipsoidTrueDistance(const dvec3& p, const dvec3& c, const dvec3& r)
{
  // Reflect into the positive octant and nudge zero components (the root formula needs
  // q_i != 0 along the smallest axis; a 1e-12 nudge moves the distance by less).
  dvec3 q = glm::abs(p - c);
  for (int i = 0; i < 3; ++i)
  {
    q[i] = std::max(q[i], 1e-12);
  }
  const double rmin = std::min({ r.x, r.y, r.z });
  auto F = [&](double t)
  {
    double s = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      const double v = r[i] * q[i] / (r[i] * r[i] + t);
      s += v * v;
    }
    return s - 1.0;
  };
  double lo = -rmin * rmin * (1.0 - 1e-15);
  double hi = std::max(1.0, glm::length(q) * std::max({ r.x, r.y, r.z }));
  while (F(hi) > 0.0)
  {
    hi *= 2.0;
  }
  for (int it = 0; it < 200; ++it)
  {
    const double mid = 0.5 * (lo + hi);
    (F(mid) > 0.0 ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  dvec3 x;
  for (int i = 0; i < 3; ++i)
  {
    x[i] = r[i] * r[i] * q[i] / (r[i] * r[i] + t);
  }
  return glm::length(q - x);
}

/** Rodrigues rotation by `degrees` about `axis`, in double. */
inline glm::dmat3 Rotation(dvec3 axis, double degrees)
{
  axis = glm::normalize(axis);
  const double a = degrees * Pi / 180.0;
  const glm::dmat3 K(0, axis.z, -axis.y, -axis.z, 0, axis.x, axis.y, -axis.x, 0);
  return glm::dmat3(1.0) + std::sin(a) * K + (1.0 - std::cos(a)) * K * K;
}

//------------------------------------------------------------------------------
// Node builders beyond those of SDFTestNodes.h.

/** A grid of n^3 samples of the sphere's exact distance over the cube [-h, h]^3. */
inline vtkSmartPointer<vtkSDFGrid> SphereGrid(dvec3 c, double r, double h, int n)
{
  auto im = vtkSmartPointer<vtkImageData>::New();
  im->SetDimensions(n, n, n);
  im->SetOrigin(-h, -h, -h);
  const double spacing = 2.0 * h / (n - 1);
  im->SetSpacing(spacing, spacing, spacing);
  auto v = vtkSmartPointer<vtkFloatArray>::New();
  v->SetNumberOfTuples(im->GetNumberOfPoints());
  for (vtkIdType i = 0; i < im->GetNumberOfPoints(); ++i)
  {
    double x[3];
    im->GetPoint(i, x);
    v->SetValue(i, static_cast<float>(SphereDistance(dvec3(x[0], x[1], x[2]), c, r)));
  }
  im->GetPointData()->SetScalars(v);
  auto g = Make<vtkSDFGrid>();
  g->SetImage(im);
  return g;
}

/** VTK's quadric sphere |p - c|^2 - r^2 as a bound over [c - h, c + h] (gradient 2|p - c|). */
inline vtkSmartPointer<vtkSDFImplicitFunction> QuadricSphere(dvec3 c, double r, double h)
{
  auto f = vtkSmartPointer<vtkSphere>::New();
  f->SetCenter(c.x, c.y, c.z);
  f->SetRadius(r);
  auto n = Make<vtkSDFImplicitFunction>();
  n->SetFunction(f);
  const double region[6] = { c.x - h, c.x + h, c.y - h, c.y + h, c.z - h, c.z + h };
  n->SetRegion(region);
  n->SetFunctionLipschitz(2.0 * std::sqrt(3.0) * h);
  return n;
}

/** The default scene's parts (sphere, twisted rounded box, time-varying blend) by min, the
 * blend beside the twist rather than inside it as in Examples/scenes/default.json. */
inline NodePtr SeedScene()
{
  auto lifted = With<vtkSDFTranslate>({ Sphere(dvec3(0.0), 3.0) });
  lifted->SetParameter("offset", 0, 5, 0);
  auto twist = With<vtkSDFTwist>({ RoundedBox(dvec3(0.0), dvec3(3, 20, 3), 0.5) });
  twist->SetParameterExpression("rate", 0, "sin(4*t)/10");
  auto blend =
    With<vtkSDFBlend>({ RoundedBox(dvec3(0.0), dvec3(6, 3, 3), 0.5), Torus(dvec3(0.0), 5.0, 3.0) });
  blend->SetParameterExpression("factor", 0, "sin(t)*0.5+0.5");
  return With<vtkSDFBoolean>({ lifted, twist, blend });
}

//------------------------------------------------------------------------------
/**
 * A named tree for the property tests. `Time` is applied before testing, `Exact` says
 * the value is a true signed distance (|grad| = 1), and `Distance`, when set, is an
 * independent closed form of the true signed distance.
 */
struct Case
{
  std::string Name;
  std::function<NodePtr()> Build;
  double Time = 0.0;
  bool Exact = false;
  std::function<double(const dvec3&)> Distance;
};

inline std::vector<Case> Catalogue()
{
  std::vector<Case> cases;
  auto add = [&](std::string name, std::function<NodePtr()> build, bool exact,
               std::function<double(const dvec3&)> distance = nullptr, double time = 0.0) {
    cases.push_back({ std::move(name), std::move(build), time, exact, std::move(distance) });
  };
  const dvec3 c(0.3, -0.2, 0.5);

  // Primitives.
  add(
    "sphere", [=] { return Sphere(c, 1.3); }, true,
    [=](const dvec3& p) { return SphereDistance(p, c, 1.3); });
  add(
    "box", [=] { return Box(c, dvec3(1.0, 0.5, 1.5)); }, true,
    [=](const dvec3& p) { return BoxDistance(p, c, dvec3(1.0, 0.5, 1.5)); });
  add(
    "roundedBox", [=] { return RoundedBox(c, dvec3(0.8, 0.4, 1.2), 0.3); }, true,
    [=](const dvec3& p) { return BoxDistance(p, c, dvec3(0.8, 0.4, 1.2)) - 0.3; });
  add(
    "torus", [=] { return Torus(c, 1.5, 0.4); }, true,
    [=](const dvec3& p) { return TorusDistance(p, c, 1.5, 0.4); });
  add(
    "capsule", [] { return Capsule(dvec3(-1, 0.5, 0.2), dvec3(1, -0.3, 0.7), 0.45); }, true,
    [](const dvec3& p)
    { return CapsuleDistance(p, dvec3(-1, 0.5, 0.2), dvec3(1, -0.3, 0.7), 0.45); });
  add(
    "cappedCylinder", [=] { return CappedCylinder(c, 0.9, 1.4); }, true,
    [=](const dvec3& p) { return CappedCylinderDistance(p, c, 0.9, 1.4); });
  add(
    "cylinder", [=] { return Cylinder(c, 0.7); }, true,
    [=](const dvec3& p) { return InfiniteCylinderDistance(p, c, 0.7); });
  add(
    "cone", [=] { return Cone(c, 1.2, 1.0, 0.25); }, true,
    [=](const dvec3& p) { return ConeDistance(p, c, 1.2, 1.0, 0.25); });
  add(
    "coneInverted", [=] { return Cone(c, 0.8, 0.0, 1.1); }, true,
    [=](const dvec3& p) { return ConeDistance(p, c, 0.8, 0.0, 1.1); });
  add(
    "hexPrism",
    [=]
    {
      auto n = Make<vtkSDFHexPrism>();
      n->SetCenter(c.x, c.y, c.z);
      n->SetRadius(0.8);
      n->SetHalfHeight(1.1);
      return n;
    },
    true, [=](const dvec3& p) { return HexPrismDistance(p, c, 0.8, 1.1); });
  add(
    "plane", [] { return Plane(dvec3(1, 2, -2), 0.4); }, true,
    [](const dvec3& p) { return PlaneDistance(p, dvec3(1, 2, -2), 0.4); });
  add(
    "ellipsoid", [=] { return Ellipsoid(c, dvec3(2.0, 1.0, 0.5)); }, false);
  for (int n = 1; n <= 4; ++n)
  {
    add(
      "blobs" + std::to_string(n),
      [n]
      {
        std::vector<dvec3> centres = { { -0.8, 0, 0 }, { 0.9, 0.2, 0 }, { 0, 1.1, 0.3 },
          { 0.2, -0.4, -1.0 } };
        centres.resize(static_cast<size_t>(n));
        return Blobs(centres, -0.6);
      },
      false);
  }

  // Leaves whose value is a bound or data.
  add(
    "implicitFunction", [] { return QuadricSphere(dvec3(0.2, 0.1, 0), 0.9, 1.3); }, false, nullptr);
  add(
    "grid", [] { return SphereGrid(dvec3(0.1, 0, -0.2), 0.8, 1.2, 25); }, false);
  // The box cuts the sphere open: negative values on its boundary.
  add(
    "gridCutOpen", [] { return SphereGrid(dvec3(0.0), 1.0, 0.8, 17); }, false);

  // Operators.
  add(
    "union",
    []
    {
      return With<vtkSDFBoolean>(
        { Sphere(dvec3(-0.6, 0, 0), 1.0), Box(dvec3(0.8, 0.2, 0), dvec3(0.6, 0.9, 0.5)) });
    },
    false,
    [](const dvec3& p)
    {
      return std::min(SphereDistance(p, dvec3(-0.6, 0, 0), 1.0),
        BoxDistance(p, dvec3(0.8, 0.2, 0), dvec3(0.6, 0.9, 0.5)));
    });
  add(
    "intersection",
    []
    {
      return WithOp<vtkSDFBoolean>(vtkSDFBoolean::INTERSECTION,
        { Sphere(dvec3(0.0), 1.2), Box(dvec3(0.5, 0, 0), dvec3(1, 1, 0.6)) });
    },
    false);
  add(
    "difference",
    []
    {
      return WithOp<vtkSDFBoolean>(vtkSDFBoolean::DIFFERENCE,
        { Box(dvec3(0.0), dvec3(1.0)), Sphere(dvec3(0.6, 0.6, 0.6), 0.9) });
    },
    false);
  add(
    "smoothUnion",
    []
    {
      return Param(With<vtkSDFSmoothBoolean>(
                     { Sphere(dvec3(-0.7, 0, 0), 0.8), Torus(dvec3(0.6, 0, 0), 0.8, 0.3) }),
        "radius", 0.6);
    },
    false);
  add(
    "smoothIntersection",
    []
    {
      return Param(WithOp<vtkSDFSmoothBoolean>(vtkSDFSmoothBoolean::SMOOTH_INTERSECTION,
                     { Sphere(dvec3(0.0), 1.2), Box(dvec3(0.4, 0, 0), dvec3(1, 0.8, 0.7)) }),
        "radius", 0.4);
    },
    false);
  add(
    "smoothDifference",
    []
    {
      return Param(WithOp<vtkSDFSmoothBoolean>(vtkSDFSmoothBoolean::SMOOTH_DIFFERENCE,
                     { Box(dvec3(0.0), dvec3(1.0)), Sphere(dvec3(0.8, 0.8, 0), 0.8) }),
        "radius", 0.3);
    },
    false);
  add(
    "blend",
    []
    {
      return Param(With<vtkSDFBlend>({ RoundedBox(dvec3(0.0), dvec3(1.2, 0.6, 0.6), 0.1),
                     Torus(dvec3(0.0), 1.0, 0.5) }),
        "factor", 0.35);
    },
    false);
  add(
    "round",
    [=] { return Param(With<vtkSDFRound>({ Box(c, dvec3(0.5, 0.7, 0.3)) }), "radius", 0.25); },
    true, [=](const dvec3& p) { return BoxDistance(p, c, dvec3(0.5, 0.7, 0.3)) - 0.25; });
  add(
    "onion", [=] { return Param(With<vtkSDFOnion>({ Sphere(c, 1.0) }), "thickness", 0.15); }, true,
    [=](const dvec3& p) { return std::abs(SphereDistance(p, c, 1.0)) - 0.15; });

  // Transforms.
  add(
    "translate",
    []
    {
      return Param(
        With<vtkSDFTranslate>({ Torus(dvec3(0.0), 1.0, 0.3) }), "offset", dvec3(0.5, -1.0, 2.0));
    },
    true, [](const dvec3& p) { return TorusDistance(p, dvec3(0.5, -1.0, 2.0), 1.0, 0.3); });
  add(
    "rotate",
    []
    {
      auto r = With<vtkSDFRotate>({ Box(dvec3(0.4, 0, 0), dvec3(1.0, 0.3, 0.6)) });
      r->SetParameter("axis", 1, 2, 3);
      r->SetParameter("angle", 37.0);
      return r;
    },
    true,
    [](const dvec3& p)
    {
      const glm::dmat3 R = Rotation(dvec3(1, 2, 3), 37.0);
      return BoxDistance(glm::transpose(R) * p, dvec3(0.4, 0, 0), dvec3(1.0, 0.3, 0.6));
    });
  add(
    "scaleUp",
    []
    {
      return Param(
        With<vtkSDFScale>({ Box(dvec3(0.2, 0, 0), dvec3(0.5, 0.3, 0.4)) }), "factor", 2.5);
    },
    true, [](const dvec3& p) { return BoxDistance(p, dvec3(0.5, 0, 0), dvec3(1.25, 0.75, 1.0)); });
  add(
    "scaleDown",
    [] { return Param(With<vtkSDFScale>({ Torus(dvec3(0.0), 2.0, 0.5) }), "factor", 0.4); }, true,
    [](const dvec3& p) { return TorusDistance(p, dvec3(0.0), 0.8, 0.2); });
  add(
    "nonUniformScale",
    []
    {
      return Param(With<vtkSDFNonUniformScale>({ Torus(dvec3(0.0), 1.0, 0.3) }), "factors",
        dvec3(2.0, 1.0, 0.5));
    },
    false);

  add(
    "affineShear",
    []
    {
      auto a = With<vtkSDFAffine>({ Torus(dvec3(0.0), 1.0, 0.3) });
      a->SetParameter("row0", 1.5, 0.8, 0);
      a->SetParameter("row1", 0, 0.6, 0);
      a->SetParameter("offset", 0.2, -0.1, 0.3);
      return a;
    },
    false);
  add(
    "affineRigid",
    []
    {
      // A rotation by 90 degrees about Z: exact.
      auto a = With<vtkSDFAffine>({ Box(dvec3(0.3, 0, 0), dvec3(0.5, 1.0, 0.25)) });
      a->SetParameter("row0", 0, 1, 0);
      a->SetParameter("row1", -1, 0, 0);
      return a;
    },
    true,
    [](const dvec3& p)
    { return BoxDistance(dvec3(p.y, -p.x, p.z), dvec3(0.3, 0, 0), dvec3(0.5, 1.0, 0.25)); });

  // Deformations.
  add(
    "twist",
    []
    {
      return Param(
        With<vtkSDFTwist>({ RoundedBox(dvec3(0.0), dvec3(0.6, 2.0, 0.3), 0.1) }), "rate", 0.8);
    },
    false);
  add(
    "twistTilted",
    []
    {
      auto t = With<vtkSDFTwist>({ Box(dvec3(0.2, 0.1, 0), dvec3(0.4, 1.5, 0.25)) });
      t->SetParameter("rate", -1.1);
      t->SetParameter("axis", 1, 1, 0.3);
      return t;
    },
    false);
  for (double time : { 0.0, 0.4, 1.3, 2.9 })
  {
    add(
      "twistTime" + std::to_string(static_cast<int>(time * 10)),
      []
      {
        return Expr(With<vtkSDFTwist>({ RoundedBox(dvec3(0.0), dvec3(3, 20, 3), 0.5) }), "rate", 0,
          "sin(4*t)/10");
      },
      false, nullptr, time);
  }
  add(
    "bend",
    [] { return Param(With<vtkSDFBend>({ Box(dvec3(0.0), dvec3(2.0, 0.3, 0.3)) }), "rate", 0.4); },
    false);
  add(
    "bendOffset",
    []
    {
      return Param(
        With<vtkSDFBend>({ Capsule(dvec3(-1, 1, 0), dvec3(1.5, 1, 0.2), 0.3) }), "rate", -0.9);
    },
    false);

  // Nested trees.
  for (double time : { 0.0, 0.7, 2.2 })
  {
    add(
      "seed" + std::to_string(static_cast<int>(time * 10)), [] { return SeedScene(); }, false,
      nullptr, time);
  }
  add(
    "twistOfBlobsUnion",
    []
    {
      auto su = Param(With<vtkSDFSmoothBoolean>({ Blobs({ { -0.5, 0, 0 }, { 0.5, 0.3, 0 } }, -0.3),
                        Box(dvec3(0, -0.8, 0), dvec3(0.3, 0.6, 0.3)) }),
        "radius", 0.3);
      return Param(With<vtkSDFTwist>({ su }), "rate", 1.2);
    },
    false);
  add(
    "bendOfTwist",
    []
    {
      auto t = Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(1.5, 0.2, 0.4)) }), "rate", 1.5);
      t->SetParameter("axis", 1, 0, 0);
      return Param(With<vtkSDFBend>({ t }), "rate", 0.5);
    },
    false);
  add(
    "scaledTwist",
    []
    {
      auto t = Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(0.5, 1.0, 0.2)) }), "rate", 0.9);
      auto s = Param(With<vtkSDFNonUniformScale>({ t }), "factors", dvec3(0.5, 1.5, 1.0));
      return Param(With<vtkSDFScale>({ s }), "factor", 1.7);
    },
    false);
  add(
    "roundOnionBend",
    []
    {
      auto b = Param(With<vtkSDFBend>({ Box(dvec3(0.0), dvec3(1.5, 0.3, 0.3)) }), "rate", 0.6);
      auto o = Param(With<vtkSDFOnion>({ b }), "thickness", 0.05);
      return Param(With<vtkSDFRound>({ o }), "radius", 0.1);
    },
    false);
  add(
    "blendTwistTorus",
    []
    {
      auto t = Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(0.4, 1.0, 0.4)) }), "rate", 1.0);
      return Expr(
        With<vtkSDFBlend>({ t, Torus(dvec3(0.0), 1.0, 0.3) }), "factor", 0, "0.5+0.5*sin(t)");
    },
    false, nullptr, 0.9);
  // Unions and differences whose costly children are culled where their box is far.
  add(
    "twistBesideBoxes",
    []
    {
      auto t = Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(0.4, 1.5, 0.2)) }), "rate", 1.3);
      return With<vtkSDFBoolean>(
        { t, Box(dvec3(2.0, 0, 0), dvec3(0.5)), Box(dvec3(-2.5, 0.5, 0), dvec3(0.3, 0.6, 0.4)) });
    },
    false);
  add(
    "blobsBesideSpheres",
    []
    {
      auto b = Blobs({ { 0, 0, 0 }, { 0.5, 0.2, 0 }, { 0.1, 0.6, 0.2 } }, -0.2);
      return With<vtkSDFBoolean>({ Sphere(dvec3(1.8, 0, 0), 0.5), b, Sphere(dvec3(-1.5, 0, 0), 0.6),
        Param(With<vtkSDFTranslate>({ SphereGrid(dvec3(0.0), 0.5, 0.7, 9) }), "offset",
          dvec3(0, -1.8, 0)) });
    },
    false);
  add(
    "smoothUnionOfTwists",
    []
    {
      auto a = Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(0.3, 1.0, 0.3)) }), "rate", 0.9);
      auto b = Param(With<vtkSDFTranslate>({ Param(
                       With<vtkSDFBend>({ Box(dvec3(0.0), dvec3(1.0, 0.2, 0.2)) }), "rate", 0.6) }),
        "offset", dvec3(0.9, 0.5, 0));
      return Param(
        With<vtkSDFSmoothBoolean>({ Sphere(dvec3(-1.0, 0, 0), 0.4), a, b }), "radius", 0.3);
    },
    false);
  add(
    "differenceOfTwist",
    []
    {
      auto t = Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(0.3, 0.8, 0.3)) }), "rate", 1.0);
      return WithOp<vtkSDFBoolean>(
        vtkSDFBoolean::DIFFERENCE, { Box(dvec3(0.0), dvec3(1.0, 0.5, 1.0)), t });
    },
    false);
  add(
    "smoothDifferenceOfBlobs",
    []
    {
      return Param(WithOp<vtkSDFSmoothBoolean>(vtkSDFSmoothBoolean::SMOOTH_DIFFERENCE,
                     { Sphere(dvec3(0.0), 1.0), Blobs({ { 0.8, 0, 0 }, { 0.8, 0.5, 0 } }, -0.1) }),
        "radius", 0.2);
    },
    false);
  add(
    "csgMix",
    []
    {
      auto rot = With<vtkSDFRotate>({ CappedCylinder(dvec3(0.0), 0.4, 1.5) });
      rot->SetParameter("axis", 1, 0, 0);
      rot->SetParameter("angle", 90);
      auto diff = WithOp<vtkSDFSmoothBoolean>(
        vtkSDFSmoothBoolean::SMOOTH_DIFFERENCE, { RoundedBox(dvec3(0.0), dvec3(1.0), 0.1), rot });
      auto inter = WithOp<vtkSDFSmoothBoolean>(
        vtkSDFSmoothBoolean::SMOOTH_INTERSECTION, { diff, Sphere(dvec3(0.0), 1.4) });
      auto cone = Param(
        With<vtkSDFTranslate>({ Cone(dvec3(0.0), 0.5, 0.5, 0.0) }), "offset", dvec3(0, 1.6, 0));
      return With<vtkSDFBoolean>(
        { inter, cone, Ellipsoid(dvec3(1.5, 0, 0), dvec3(0.3, 0.6, 0.2)) });
    },
    false);
  return cases;
}

/** A tree that contains every node type of the factory at least once. */
inline NodePtr EveryNodeTree()
{
  auto twist = Expr(With<vtkSDFTwist>({ RoundedBox(dvec3(0.0), dvec3(0.3, 1.0, 0.3), 0.1) }),
    "rate", 0, "sin(4*t)/10");
  auto bend =
    Param(With<vtkSDFBend>({ Capsule(dvec3(-1, 0, 0), dvec3(1, 0, 0), 0.2) }), "rate", 0.3);
  auto rot = With<vtkSDFRotate>({ Torus(dvec3(0.0), 1.0, 0.2) });
  rot->SetParameter("axis", 1, 0, 0);
  rot->SetParameter("angle", 30);
  auto blend = With<vtkSDFBlend>({ rot, Ellipsoid(dvec3(0.0), dvec3(1.0, 0.5, 0.7)) });
  auto su = With<vtkSDFSmoothBoolean>({ twist, bend, blend });
  auto inter = WithOp<vtkSDFBoolean>(vtkSDFBoolean::INTERSECTION,
    { Cylinder(dvec3(0.0), 2.0), Plane(dvec3(0, 1, 0), 1.5), Box(dvec3(0.0), dvec3(3.0)) });
  auto si = WithOp<vtkSDFSmoothBoolean>(
    vtkSDFSmoothBoolean::SMOOTH_INTERSECTION, { inter, Sphere(dvec3(0.0), 2.5) });
  auto diff = WithOp<vtkSDFBoolean>(vtkSDFBoolean::DIFFERENCE, { si, su });
  auto hex = Make<vtkSDFHexPrism>();
  hex->SetRadius(0.3);
  auto cone =
    Param(With<vtkSDFTranslate>({ With<vtkSDFBoolean>({ Cone(dvec3(0.0), 0.5, 0.4, 0.1), hex }) }),
      "offset", dvec3(3, 0, 0));
  auto onion =
    Param(With<vtkSDFOnion>({ CappedCylinder(dvec3(0.0), 0.5, 0.3) }), "thickness", 0.05);
  auto round = Param(With<vtkSDFRound>({ Box(dvec3(0.0), dvec3(0.2)) }), "radius", 0.1);
  auto sd = WithOp<vtkSDFSmoothBoolean>(vtkSDFSmoothBoolean::SMOOTH_DIFFERENCE, { onion, round });
  auto scale = Param(With<vtkSDFScale>({ sd }), "factor", 1.5);
  auto nus = Param(With<vtkSDFNonUniformScale>({ Blobs({ { 0, 0, 0 }, { 0.5, 0, 0 } }, -0.2) }),
    "factors", dvec3(1, 2, 1));
  auto moved = Param(
    With<vtkSDFTranslate>({ With<vtkSDFBoolean>({ scale, nus }) }), "offset", dvec3(-3, 0, 0));
  return With<vtkSDFBoolean>({ diff, cone, moved });
}
}

#endif
