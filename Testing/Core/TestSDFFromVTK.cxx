// VTK's implicit functions converted to SDF nodes: same sign and zero set as VTK's own
// value everywhere, and the exact distance where VTK's value is not one.
#include "vtkSDFAffine.h"
#include "vtkSDFFromImplicitFunction.h"
#include "vtkSDFNode.h"

#include "vtkBox.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCylinder.h"
#include "vtkImplicitBoolean.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkSmartPointer.h"
#include "vtkSphere.h"
#include "vtkSuperquadric.h"
#include "vtkTransform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
vtkSmartPointer<vtkSDFNode> Convert(vtkImplicitFunction* f)
{
  vtkNew<vtkSDFFromImplicitFunction> conv;
  vtkSmartPointer<vtkSDFNode> n;
  n.TakeReference(conv->Convert(f));
  EXPECT_TRUE(n) << conv->GetLastError();
  return n;
}

// Sign agreement at random points, skipping a thin shell around the surface where
// float rounding may flip either sign.
void ExpectSameSign(vtkImplicitFunction* f, vtkSDFNode* n, double range)
{
  vtkNew<vtkMinimalStandardRandomSequence> rng;
  rng->SetSeed(7);
  int checked = 0;
  for (int i = 0; i < 4000; ++i)
  {
    double p[3];
    for (double& c : p)
    {
      c = rng->GetNextRangeValue(-range, range);
    }
    const double a = f->FunctionValue(p);
    const double b = n->FunctionValue(p);
    if (std::abs(b) < 1e-3)
    {
      continue;
    }
    ++checked;
    ASSERT_EQ(a < 0, b < 0) << "at " << p[0] << " " << p[1] << " " << p[2] << ": VTK " << a
                            << ", SDF " << b;
  }
  EXPECT_GT(checked, 3000);
}
}

TEST(FromVTK, SphereBecomesExactDistance)
{
  vtkNew<vtkSphere> s;
  s->SetCenter(1, 2, 3);
  s->SetRadius(1.5);
  auto n = Convert(s);
  ExpectSameSign(s, n, 5);
  double p[3] = { 1 + 4.0, 2, 3 };
  EXPECT_NEAR(n->FunctionValue(p), 2.5, 1e-5); // VTK's value there is 16 - 2.25
  EXPECT_DOUBLE_EQ(n->GetLipschitz(), 1.0);
}

TEST(FromVTK, BoxPlaneCylinder)
{
  vtkNew<vtkBox> b;
  b->SetBounds(-1, 2, -0.5, 0.5, 0, 3);
  auto nb = Convert(b);
  ExpectSameSign(b, nb, 4);
  double out[3] = { 4, 0, 1 };
  EXPECT_NEAR(nb->FunctionValue(out), 2.0, 1e-5);

  vtkNew<vtkPlane> pl;
  pl->SetNormal(0, 0, 2); // not unit length: VTK's value is twice the distance
  pl->SetOrigin(0, 0, 1);
  auto np = Convert(pl);
  ExpectSameSign(pl, np, 4);
  double above[3] = { 3, -2, 4 };
  EXPECT_NEAR(np->FunctionValue(above), 3.0, 1e-5);

  vtkNew<vtkCylinder> c;
  c->SetCenter(1, 0, 0);
  c->SetAxis(1, 1, 0);
  c->SetRadius(0.5);
  auto nc = Convert(c);
  ExpectSameSign(c, nc, 4);
  // A point 2 away from the axis, perpendicular to it through the centre.
  const double s = std::sqrt(0.5);
  double q[3] = { 1 + 2 * s, -2 * s, 0 };
  EXPECT_NEAR(nc->FunctionValue(q), 1.5, 1e-4);
}

TEST(FromVTK, BooleanTreesAndTransforms)
{
  vtkNew<vtkSphere> a;
  a->SetRadius(1);
  vtkNew<vtkBox> b;
  b->SetBounds(0, 2, -0.5, 0.5, -0.5, 0.5);
  vtkNew<vtkSphere> c;
  c->SetCenter(0, 1, 0);
  c->SetRadius(0.4);
  for (int op : { vtkImplicitBoolean::VTK_UNION, vtkImplicitBoolean::VTK_INTERSECTION,
         vtkImplicitBoolean::VTK_DIFFERENCE })
  {
    vtkNew<vtkImplicitBoolean> tree;
    tree->SetOperationType(op);
    tree->AddFunction(a);
    tree->AddFunction(b);
    tree->AddFunction(c);
    auto n = Convert(tree);
    ExpectSameSign(tree, n, 2.5);
  }

  // A scaled, rotated and moved sphere: VTK applies the transform to the point.
  vtkNew<vtkTransform> t;
  t->Translate(0.5, 0, 0);
  t->RotateZ(30);
  t->Scale(2, 1, 1);
  vtkNew<vtkSphere> s;
  s->SetRadius(1);
  s->SetTransform(t);
  auto n = Convert(s);
  ASSERT_TRUE(vtkSDFAffine::SafeDownCast(n));
  ExpectSameSign(s, n, 3);
  // The largest singular value of the map divides the value, which stays 1-Lipschitz.
  EXPECT_NEAR(n->GetLocalLipschitz(), 2.0, 1e-5);
  EXPECT_DOUBLE_EQ(n->GetLipschitz(), 1.0);

  vtkNew<vtkImplicitBoolean> magnitudes;
  magnitudes->SetOperationTypeToUnionOfMagnitudes();
  magnitudes->AddFunction(a);
  vtkNew<vtkSDFFromImplicitFunction> conv;
  vtkSDFNode* none = conv->Convert(magnitudes);
  EXPECT_EQ(none, nullptr);
  EXPECT_NE(std::string(conv->GetLastError()).find("magnitudes"), std::string::npos);
}

#include "vtkSDFImplicitFunction.h"

// A quadric that is not a distance, divided by its Lipschitz constant over
// a region, is a distance bound (never more than the true distance) with its zero set.
TEST(ImplicitFunction, QuadricBecomesDistanceBound)
{
  vtkNew<vtkSphere> s; // |x|^2 - 1, gradient 2|x| <= 2 * sqrt(3) * 2 in [-2, 2]^3
  s->SetRadius(1);
  vtkNew<vtkSDFImplicitFunction> n;
  n->SetFunction(s);
  const double region[6] = { -2, 2, -2, 2, -2, 2 };
  n->SetRegion(region);
  n->SetFunctionLipschitz(4 * std::sqrt(3.0));
  vtkNew<vtkMinimalStandardRandomSequence> rng;
  rng->SetSeed(3);
  for (int i = 0; i < 5000; ++i)
  {
    double p[3];
    for (double& c : p)
    {
      c = rng->GetNextRangeValue(-6, 6);
    }
    const double truth = vtkMath::Norm(p) - 1.0;
    const double v = n->FunctionValue(p);
    ASSERT_EQ(v < 0, truth < 0);
    ASSERT_LE(std::abs(v), std::abs(truth) + 1e-5);
  }
  double far[3] = { 5, 0, 0 };
  EXPECT_NEAR(n->FunctionValue(far), 3.0, 1e-5); // outside the region: the box distance
}

namespace
{
// Largest slope |f(p) - f(q)| / |p - q| over random close pairs in [-h, h]^3 (no use of
// the function's own gradient, which vtkSuperquadric does not give).
double SampledMaxGradient(vtkImplicitFunction* f, double h)
{
  vtkNew<vtkMinimalStandardRandomSequence> rng;
  rng->SetSeed(11);
  double m = 0.0;
  // Random points, and the first 8 at the corners, where these functions are steepest.
  for (int i = 0; i < 200000; ++i)
  {
    double p[3];
    double q[3];
    for (int a = 0; a < 3; ++a)
    {
      p[a] = i < 8 ? ((i >> a) & 1 ? h : -h) : rng->GetNextRangeValue(-h, h);
      q[a] = std::min(h, std::max(-h, p[a] + rng->GetNextRangeValue(-1e-4, 1e-4)));
    }
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
    m = d > 0.0 ? std::max(m, std::abs(f->FunctionValue(p) - f->FunctionValue(q)) / d) : m;
  }
  return m;
}

struct WarningCounter
{
  explicit WarningCounter(vtkObject* o)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long, void* self, void* text)
      {
        auto* me = static_cast<WarningCounter*>(self);
        ++me->Count;
        me->Last = static_cast<const char*>(text);
      });
    o->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  vtkNew<vtkCallbackCommand> Callback;
  int Count = 0;
  std::string Last;
};
}

// Without a given constant the adapter estimates one: at least the steepest gradient over
// the region (found by dense random sampling) and at most the margin above it; the value
// is then a distance bound (1-Lipschitz over random pairs) with the function's zero set.
TEST(ImplicitFunction, LipschitzConstantIsEstimated)
{
  vtkNew<vtkSphere> quadric; // |x|^2 - 1: |grad| = 2|x|, at most 4 sqrt(3) in [-2, 2]^3
  quadric->SetRadius(1);
  vtkNew<vtkSuperquadric> superquadric; // a rounded cube, steep towards the corners
  superquadric->SetPhiRoundness(0.3);
  superquadric->SetThetaRoundness(0.3);
  for (vtkImplicitFunction* f :
    { static_cast<vtkImplicitFunction*>(quadric), static_cast<vtkImplicitFunction*>(superquadric) })
  {
    vtkNew<vtkSDFImplicitFunction> n;
    n->SetFunction(f);
    const double region[6] = { -2, 2, -2, 2, -2, 2 };
    n->SetRegion(region);
    const double steepest = SampledMaxGradient(f, 2.0);
    const double L = n->GetLocalLipschitz();
    EXPECT_GE(L, steepest) << f->GetClassName();
    // Not needlessly larger (random pairs see a little less than the corners give).
    EXPECT_LE(L, 1.5 * vtkSDFImplicitFunction::LipschitzMargin() * steepest) << f->GetClassName();
    vtkNew<vtkMinimalStandardRandomSequence> rng;
    rng->SetSeed(5);
    for (int i = 0; i < 20000; ++i)
    {
      double p[3];
      double q[3];
      for (int a = 0; a < 3; ++a)
      {
        p[a] = rng->GetNextRangeValue(-2.5, 2.5);
        q[a] = p[a] + rng->GetNextRangeValue(-0.05, 0.05);
      }
      const double d = std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
      ASSERT_LE(std::abs(n->FunctionValue(p) - n->FunctionValue(q)), d * (1.0 + 1e-4) + 1e-6)
        << f->GetClassName();
      ASSERT_EQ(n->FunctionValue(p) < 0, f->FunctionValue(p) < 0) << f->GetClassName();
    }
  }
  vtkNew<vtkSDFImplicitFunction> none;
  EXPECT_DOUBLE_EQ(none->GetLocalLipschitz(), 1.0); // nothing to measure
}

// A given constant below the function's slope is kept, with a warning naming the slope;
// one above it draws none.
TEST(ImplicitFunction, TooSmallConstantWarns)
{
  vtkNew<vtkSphere> quadric;
  quadric->SetRadius(1);
  vtkNew<vtkSDFImplicitFunction> n;
  WarningCounter warnings(n);
  n->SetFunction(quadric);
  const double region[6] = { -2, 2, -2, 2, -2, 2 };
  n->SetRegion(region);
  n->SetFunctionLipschitz(2.0);
  EXPECT_DOUBLE_EQ(n->GetLocalLipschitz(), 2.0);
  EXPECT_EQ(warnings.Count, 1);
  EXPECT_NE(warnings.Last.find("more than the given Lipschitz constant 2"), std::string::npos)
    << warnings.Last;
  EXPECT_NEAR(n->GetMeasuredSlope(), 4.0 * std::sqrt(3.0), 1e-3);
  n->SetFunctionLipschitz(8.0);
  EXPECT_DOUBLE_EQ(n->GetLocalLipschitz(), 8.0);
  EXPECT_EQ(warnings.Count, 1);
}
