/**
 * @file   SDFTestNodes.h
 * @brief  Node builders shared by every test folder: each primitive from its parameters,
 *         any node with its children or operation, and parameters or expressions set by
 *         name (sdftest::Sphere(dvec3(0.0), 1.0), With<vtkSDFBoolean>({ a, b }), ...).
 */
#ifndef SDFTestNodes_h
#define SDFTestNodes_h

#include "vtkSmartPointer.h"

#include "vtkSDFBlobs.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFBox.h"
#include "vtkSDFCappedCylinder.h"
#include "vtkSDFCapsule.h"
#include "vtkSDFCone.h"
#include "vtkSDFCylinder.h"
#include "vtkSDFEllipsoid.h"
#include "vtkSDFNode.h"
#include "vtkSDFPlane.h"
#include "vtkSDFRoundedBox.h"
#include "vtkSDFSphere.h"
#include "vtkSDFTorus.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <random>
#include <utility>
#include <vector>

namespace sdftest
{
using dvec3 = glm::dvec3;
using NodePtr = vtkSmartPointer<vtkSDFNode>;

template <class T>
vtkSmartPointer<T> Make()
{
  return vtkSmartPointer<T>::New();
}

/**
 * A node of type T with its vector and then its scalar parameters set by name (the names
 * of the scene format, which the typed setters such as vtkSDFSphere::SetRadius use too).
 */
template <class T>
vtkSmartPointer<T> WithParameters(std::initializer_list<std::pair<const char*, dvec3>> vectors,
  std::initializer_list<std::pair<const char*, double>> scalars = {})
{
  auto n = Make<T>();
  for (const auto& v : vectors)
  {
    n->SetParameter(v.first, v.second.x, v.second.y, v.second.z);
  }
  for (const auto& v : scalars)
  {
    n->SetParameter(v.first, v.second);
  }
  return n;
}

/**
 * The twist's value from its child's value d at the twisted point, at distance r from the
 * axis, for rate k and region constant L (sdfTwistBound, solved here by bisection): d / L,
 * raised outside the child to the x with x * L(r + x) = d, L(rho) = (k rho + sqrt(k^2
 * rho^2 + 4)) / 2.
 */
inline double TwistValue(double d, double L, double r, double k)
{
  if (d <= 0.0)
  {
    return d / L;
  }
  double lo = 0.0;
  double hi = d;
  for (int i = 0; i < 60; ++i)
  {
    const double x = 0.5 * (lo + hi);
    const double s = std::abs(k) * (r + x);
    (x * 0.5 * (s + std::sqrt(s * s + 4.0)) < d ? lo : hi) = x;
  }
  return std::max(d / L, 0.5 * (lo + hi));
}

inline vtkSmartPointer<vtkSDFSphere> Sphere(dvec3 c, double r)
{
  return WithParameters<vtkSDFSphere>({ { "center", c } }, { { "radius", r } });
}

inline vtkSmartPointer<vtkSDFBox> Box(dvec3 c, dvec3 h)
{
  return WithParameters<vtkSDFBox>({ { "center", c }, { "size", h } });
}

inline vtkSmartPointer<vtkSDFRoundedBox> RoundedBox(dvec3 c, dvec3 h, double r)
{
  return WithParameters<vtkSDFRoundedBox>({ { "center", c }, { "size", h } }, { { "radius", r } });
}

inline vtkSmartPointer<vtkSDFTorus> Torus(dvec3 c, double R, double r)
{
  return WithParameters<vtkSDFTorus>(
    { { "center", c } }, { { "majorRadius", R }, { "minorRadius", r } });
}

inline vtkSmartPointer<vtkSDFCapsule> Capsule(dvec3 a, dvec3 b, double r)
{
  return WithParameters<vtkSDFCapsule>({ { "pointA", a }, { "pointB", b } }, { { "radius", r } });
}

inline vtkSmartPointer<vtkSDFCappedCylinder> CappedCylinder(dvec3 c, double r, double h)
{
  return WithParameters<vtkSDFCappedCylinder>(
    { { "center", c } }, { { "radius", r }, { "halfHeight", h } });
}

inline vtkSmartPointer<vtkSDFCylinder> Cylinder(dvec3 c, double r)
{
  return WithParameters<vtkSDFCylinder>({ { "center", c } }, { { "radius", r } });
}

inline vtkSmartPointer<vtkSDFCone> Cone(dvec3 c, double h, double r1, double r2)
{
  return WithParameters<vtkSDFCone>(
    { { "center", c } }, { { "halfHeight", h }, { "radius1", r1 }, { "radius2", r2 } });
}

inline vtkSmartPointer<vtkSDFPlane> Plane(dvec3 normal, double offset)
{
  return WithParameters<vtkSDFPlane>({ { "normal", normal } }, { { "offset", offset } });
}

inline vtkSmartPointer<vtkSDFEllipsoid> Ellipsoid(dvec3 c, dvec3 r)
{
  return WithParameters<vtkSDFEllipsoid>({ { "center", c }, { "radii", r } });
}

inline vtkSmartPointer<vtkSDFBlobs> Blobs(const std::vector<dvec3>& centres, double threshold)
{
  auto n = Make<vtkSDFBlobs>();
  n->SetThreshold(threshold);
  for (const dvec3& c : centres)
  {
    n->AddCenter(c.x, c.y, c.z);
  }
  return n;
}

/** Any node type with the given children. */
template <class T>
vtkSmartPointer<T> With(std::initializer_list<vtkSDFNode*> children)
{
  auto n = Make<T>();
  for (vtkSDFNode* c : children)
  {
    n->AddChild(c);
  }
  return n;
}

/** A fold family's node with its operation set (e.g. vtkSDFBoolean::INTERSECTION). */
template <class T>
vtkSmartPointer<T> MakeOp(int operation)
{
  auto n = Make<T>();
  n->SetOperation(operation);
  return n;
}

/** A fold family's node with its operation and children. */
template <class T>
vtkSmartPointer<T> WithOp(int operation, std::initializer_list<vtkSDFNode*> children)
{
  auto n = MakeOp<T>(operation);
  for (vtkSDFNode* c : children)
  {
    n->AddChild(c);
  }
  return n;
}

/**
 * A union of n spheres (seeded): centres uniform in [-4, 4]^3 and radii uniform in
 * [0.05, 0.3], both times `scale`; `threshold` is its DataDrivenThreshold.
 */
inline vtkSmartPointer<vtkSDFBoolean> SphereCloud(
  int n, double scale, int threshold, unsigned seed = 11)
{
  auto u = Make<vtkSDFBoolean>();
  u->SetDataDrivenThreshold(threshold);
  std::mt19937 engine(seed);
  std::uniform_real_distribution<double> centre(-4.0 * scale, 4.0 * scale);
  std::uniform_real_distribution<double> radius(0.05 * scale, 0.3 * scale);
  for (int i = 0; i < n; ++i)
  {
    const dvec3 c(centre(engine), centre(engine), centre(engine));
    u->AddChild(Sphere(c, radius(engine)));
  }
  return u;
}

template <class T>
vtkSmartPointer<T> Param(vtkSmartPointer<T> n, const char* name, double v)
{
  n->SetParameter(name, v);
  return n;
}

template <class T>
vtkSmartPointer<T> Param(vtkSmartPointer<T> n, const char* name, dvec3 v)
{
  n->SetParameter(name, v.x, v.y, v.z);
  return n;
}

template <class T>
vtkSmartPointer<T> Expr(vtkSmartPointer<T> n, const char* name, int c, const char* e)
{
  n->SetParameterExpression(name, c, e);
  return n;
}

}

#endif
