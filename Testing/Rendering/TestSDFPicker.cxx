// vtkSDFPicker: picks on the true surface of SDF actors, not the proxy box vtkSDFMapper
// draws. Checked against closed-form ray-sphere and ray-plane intersections (positions,
// normals, distances) over grids of display points, in perspective and parallel
// projection and through a translated, rotated and non-uniformly scaled actor; through
// the hole of a torus; against meshes in front and behind; on misses (the events fired
// included); with ProxyBounds and a time-dependent SDF; and for the leaf of a union and
// of a difference.
#include "SDFRenderTestUtilities.h"

#include "vtkCellPicker.h"
#include "vtkDataObject.h"
#include "vtkHardwareSelector.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkProp3DCollection.h"
#include "vtkPropPicker.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFPicker.h"
#include "vtkSDFPlane.h"
#include "vtkSDFTranslate.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"

#include <sstream>

namespace
{
using namespace sdftest;

using SDFPicker = RenderTest;

/** The picking fixture (ViewScene) looking from (0, 0, 6), with an SDF picker. */
struct Scene : ViewScene
{
  vtkNew<vtkSDFPicker> Picker;
  static constexpr double Eye[3] = { 0.0, 0.0, 6.0 };
  static constexpr double Up[3] = { 0.0, 1.0, 0.0 };

  Scene()
    : ViewScene(Eye, Up)
  {
  }
  int Pick(double x, double y) { return this->Picker->Pick(x, y, 0.0, this->Renderer); }
  /** An SDF actor of sdf added to the renderer, rendered once. */
  vtkSmartPointer<vtkActor> Show(vtkSDFNode* sdf, vtkSDFMapper** mapper = nullptr)
  {
    auto actor = SDFActor(sdf, mapper);
    this->Renderer->AddActor(actor);
    this->Render();
    return actor;
  }
  int PickAt(double x, double y, double z)
  {
    double d[2];
    this->ToDisplay(x, y, z, d);
    return this->Pick(d[0], d[1]);
  }
};

/**
 * The ray through a display point, from its point on the near plane to its point on the
 * far plane (through the renderer's own display-to-world map, not the picker's).
 */
struct Ray
{
  double Origin[3];
  double Direction[3];
  double At(double s, int i) const { return this->Origin[i] + s * this->Direction[i]; }
};

Ray DisplayRay(vtkRenderer* ren, double x, double y)
{
  double ends[2][3];
  for (int e = 0; e < 2; ++e)
  {
    ren->SetDisplayPoint(x, y, e ? 1.0 : 0.0);
    ren->DisplayToWorld();
    const double* w = ren->GetWorldPoint();
    for (int i = 0; i < 3; ++i)
    {
      ends[e][i] = w[i] / w[3];
    }
  }
  Ray r;
  for (int i = 0; i < 3; ++i)
  {
    r.Origin[i] = ends[0][i];
    r.Direction[i] = ends[1][i] - ends[0][i];
  }
  vtkMath::Normalize(r.Direction);
  return r;
}

/**
 * Nearest intersection s > 0 of the ray with the sphere (c, radius); `clearance` is how
 * far the ray's closest approach is from the radius (small: a silhouette ray).
 */
bool RaySphere(const Ray& ray, const double c[3], double radius, double& s, double& clearance)
{
  double oc[3];
  for (int i = 0; i < 3; ++i)
  {
    oc[i] = ray.Origin[i] - c[i];
  }
  const double b = vtkMath::Dot(oc, ray.Direction);
  const double closest2 = vtkMath::Dot(oc, oc) - b * b;
  clearance = std::abs(std::sqrt(std::max(closest2, 0.0)) - radius);
  const double disc = radius * radius - closest2;
  if (disc < 0.0)
  {
    return false;
  }
  s = -b - std::sqrt(disc);
  return s > 0.0;
}

double Distance(const double a[3], const double b[3])
{
  return std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
}

/** What a grid of picks on a sphere found, against the closed form. */
struct SphereGrid
{
  int Hits = 0;
  int Misses = 0;
  int Disagreements = 0;
  double PositionError = 0.0; // against the closed-form intersection
  double RadialError = 0.0;   // | |p - c| - r |
  double NormalError = 0.0;   // | n - (p - c) / r |
  double DistanceError = 0.0; // GetDistance() against |p - ray start|
  int WrongResults = 0;       // actor, SDF, leaf, cell id
  std::string First;          // the first disagreement, in words
};

std::ostream& operator<<(std::ostream& os, const SphereGrid& g)
{
  return os << g.Hits << " hits, " << g.Misses << " misses, " << g.Disagreements
            << " disagreements (" << g.First << "); position error " << g.PositionError
            << ", radial " << g.RadialError << ", normal " << g.NormalError << ", distance "
            << g.DistanceError << ", wrong results " << g.WrongResults;
}

/** Picks on a grid of display points over the window; the sphere is the world's (c, r). */
SphereGrid PickSphereGrid(
  Scene& scene, vtkActor* actor, vtkSDFNode* sdf, const double c[3], double radius)
{
  SphereGrid g;
  const int n = 24;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = 4.0 + 192.0 * i / n, y = 4.0 + 192.0 * j / n;
      const Ray ray = DisplayRay(scene.Renderer, x, y);
      double s, clearance;
      const bool expected = RaySphere(ray, c, radius, s, clearance);
      if (clearance < 1e-3)
      {
        continue; // a silhouette ray: hit or miss both fair
      }
      const int picked = scene.Pick(x, y);
      if (picked != (expected ? 1 : 0))
      {
        if (g.Disagreements++ == 0)
        {
          std::ostringstream os;
          os << "at (" << x << ", " << y << ") expected " << expected << ", picked " << picked;
          g.First = os.str();
        }
        continue;
      }
      if (!expected)
      {
        ++g.Misses;
        g.WrongResults += scene.Picker->GetActor() || scene.Picker->GetSDFNode() ||
            scene.Picker->GetDistance() != -1.0
          ? 1
          : 0;
        continue;
      }
      ++g.Hits;
      const double* p = scene.Picker->GetPickPosition();
      const double* nrm = scene.Picker->GetPickNormal();
      double q[3];
      for (int k = 0; k < 3; ++k)
      {
        q[k] = ray.At(s, k);
      }
      g.PositionError = std::max(g.PositionError, Distance(p, q));
      g.RadialError = std::max(g.RadialError, std::abs(Distance(p, c) - radius));
      double e = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        e += std::pow(nrm[k] - (p[k] - c[k]) / radius, 2);
      }
      g.NormalError = std::max(g.NormalError, std::sqrt(e));
      g.DistanceError =
        std::max(g.DistanceError, std::abs(scene.Picker->GetDistance() - Distance(p, ray.Origin)));
      g.WrongResults += scene.Picker->GetActor() != actor || scene.Picker->GetSDFNode() != sdf ||
          scene.Picker->GetLeafNode() != sdf || scene.Picker->GetCellId() != -1
        ? 1
        : 0;
    }
  }
  return g;
}

void ExpectSphereGrid(const SphereGrid& g)
{
  EXPECT_GT(g.Hits, 50) << g;
  EXPECT_GT(g.Misses, 50) << g;
  EXPECT_EQ(g.Disagreements, 0) << g;
  EXPECT_LT(g.PositionError, 1e-4) << g;
  EXPECT_LT(g.RadialError, 1e-4) << g;
  EXPECT_LT(g.NormalError, 1e-3) << g;
  EXPECT_LT(g.DistanceError, 1e-4) << g;
  EXPECT_EQ(g.WrongResults, 0) << g;
}

//------------------------------------------------------------------------------
// (a) A sphere across a grid of display points, against the closed form.
TEST_F(SDFPicker, SphereGridPerspective)
{
  Scene scene;
  auto sphere = vtkSmartPointer<vtkSDFSphere>::New();
  sphere->SetCenter(0.2, -0.1, 0.3);
  sphere->SetRadius(1.0);
  auto actor = scene.Show(sphere);
  const double c[3] = { 0.2, -0.1, 0.3 };
  ExpectSphereGrid(PickSphereGrid(scene, actor, sphere, c, 1.0));
  // A coarse trace tolerance (the GPU's order) leaves the accuracy to the refinement.
  scene.Picker->SetRelativeTolerance(1e-2);
  ExpectSphereGrid(PickSphereGrid(scene, actor, sphere, c, 1.0));
  scene.Picker->SetRelativeTolerance(1e-6);
  // The model position is the world's for an identity matrix; the normal is a unit one.
  ASSERT_EQ(scene.PickAt(0.2, -0.1, 1.3), 1);
  const double* m = scene.Picker->GetMapperPosition();
  EXPECT_LT(Distance(m, scene.Picker->GetPickPosition()), 1e-9);
  EXPECT_NEAR(vtkMath::Norm(scene.Picker->GetPickNormal()), 1.0, 1e-9);
}

// (d) The same in parallel projection (rays along the view direction).
TEST_F(SDFPicker, SphereGridParallel)
{
  Scene scene;
  scene.Camera()->ParallelProjectionOn();
  scene.Camera()->SetParallelScale(1.6);
  auto sphere = vtkSmartPointer<vtkSDFSphere>::New();
  sphere->SetCenter(-0.1, 0.2, 0.0);
  sphere->SetRadius(1.1);
  auto actor = scene.Show(sphere);
  const double c[3] = { -0.1, 0.2, 0.0 };
  ExpectSphereGrid(PickSphereGrid(scene, actor, sphere, c, 1.1));
  // Parallel rays: the hit lies straight below the display point's world x, y.
  const Ray ray = DisplayRay(scene.Renderer, 120.0, 90.0);
  ASSERT_EQ(scene.Pick(120.0, 90.0), 1);
  EXPECT_NEAR(scene.Picker->GetPickPosition()[0], ray.Origin[0], 1e-6);
  EXPECT_NEAR(scene.Picker->GetPickPosition()[1], ray.Origin[1], 1e-6);
}

// (c) A translated, rotated and non-uniformly scaled actor: the ray is traced in model
// coordinates, the normal goes through the normal matrix.
TEST_F(SDFPicker, TransformedActor)
{
  Scene scene;
  auto sphere = vtkSmartPointer<vtkSDFSphere>::New();
  sphere->SetCenter(0.0, 0.0, 0.0);
  sphere->SetRadius(1.0);
  auto actor = SDFActor(sphere);
  actor->SetPosition(0.4, -0.3, 0.2);
  actor->SetOrientation(20.0, 35.0, -15.0);
  actor->SetScale(0.7, 0.9, 1.3);
  scene.Renderer->AddActor(actor);
  scene.Render();
  vtkMatrix4x4* m = actor->GetMatrix();
  vtkNew<vtkMatrix4x4> inverse;
  vtkMatrix4x4::Invert(m, inverse);

  int hits = 0, misses = 0, disagreements = 0, wrong = 0;
  double positionError = 0.0, mapperError = 0.0, normalError = 0.0;
  const int n = 20;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = 4.0 + 192.0 * i / n, y = 4.0 + 192.0 * j / n;
      // The closed form in model coordinates: the unit sphere.
      const Ray world = DisplayRay(scene.Renderer, x, y);
      double o[4] = { world.Origin[0], world.Origin[1], world.Origin[2], 1.0 };
      double e[4] = { world.At(1.0, 0), world.At(1.0, 1), world.At(1.0, 2), 1.0 };
      double om[4], em[4];
      inverse->MultiplyPoint(o, om);
      inverse->MultiplyPoint(e, em);
      Ray model;
      for (int k = 0; k < 3; ++k)
      {
        model.Origin[k] = om[k];
        model.Direction[k] = em[k] - om[k];
      }
      vtkMath::Normalize(model.Direction);
      const double zero[3] = { 0.0, 0.0, 0.0 };
      double s, clearance;
      const bool expected = RaySphere(model, zero, 1.0, s, clearance);
      if (clearance < 1e-3)
      {
        continue;
      }
      const int picked = scene.Pick(x, y);
      if (picked != (expected ? 1 : 0))
      {
        ++disagreements;
        continue;
      }
      if (!expected)
      {
        ++misses;
        continue;
      }
      ++hits;
      double q[4] = { model.At(s, 0), model.At(s, 1), model.At(s, 2), 1.0 };
      double p[4];
      m->MultiplyPoint(q, p);
      positionError = std::max(positionError, Distance(p, scene.Picker->GetPickPosition()));
      mapperError = std::max(mapperError, Distance(q, scene.Picker->GetMapperPosition()));
      // World normal: the inverse transpose of the matrix applied to the model normal q.
      double nw[3];
      for (int k = 0; k < 3; ++k)
      {
        nw[k] = inverse->GetElement(0, k) * q[0] + inverse->GetElement(1, k) * q[1] +
          inverse->GetElement(2, k) * q[2];
      }
      vtkMath::Normalize(nw);
      normalError = std::max(normalError, Distance(nw, scene.Picker->GetPickNormal()));
      wrong += scene.Picker->GetActor() != actor || scene.Picker->GetLeafNode() != sphere ? 1 : 0;
    }
  }
  EXPECT_GT(hits, 50);
  EXPECT_GT(misses, 50);
  EXPECT_EQ(disagreements, 0);
  EXPECT_LT(positionError, 1e-4);
  EXPECT_LT(mapperError, 1e-4);
  EXPECT_LT(normalError, 1e-3);
  EXPECT_EQ(wrong, 0);
}

//------------------------------------------------------------------------------
// (b) Through the hole of a torus (in the XZ plane, seen from +Y): what lies behind is
// hit, not the proxy box (which vtkCellPicker does not see either: TestSDFMapperCellPicker).
TEST_F(SDFPicker, ThroughTorusHole)
{
  for (const bool meshBehind : { true, false })
  {
    SCOPED_TRACE(meshBehind ? "a mesh sphere behind" : "an SDF sphere behind");
    Scene scene;
    scene.Camera()->SetPosition(0.0, 6.0, 0.0);
    scene.Camera()->SetViewUp(0.0, 0.0, -1.0);
    auto torus = vtkSmartPointer<vtkSDFTorus>::New();
    torus->SetCenter(0.0, 0.0, 0.0);
    torus->SetMajorRadius(0.75);
    torus->SetMinorRadius(0.3);
    auto torusActor = SDFActor(torus);
    scene.Renderer->AddActor(torusActor);
    auto ball = vtkSmartPointer<vtkSDFSphere>::New();
    ball->SetCenter(0.0, 0.0, 0.0);
    ball->SetRadius(0.4);
    vtkSmartPointer<vtkActor> behind;
    if (meshBehind)
    {
      behind = MeshSphereActor(0.0, -2.0, 0.0, 0.4, 128);
    }
    else
    {
      behind = SDFActor(ball);
      behind->SetPosition(0.0, -2.0, 0.0);
    }
    scene.Renderer->AddActor(behind);
    scene.Render();

    vtkNew<vtkCellPicker> cellPicker;
    cellPicker->Pick(100.0, 100.0, 0.0, scene.Renderer);
    EXPECT_NE(cellPicker->GetActor(), torusActor.Get());

    ASSERT_EQ(scene.Pick(100.0, 100.0), 1);
    const double* p = scene.Picker->GetPickPosition();
    EXPECT_EQ(scene.Picker->GetActor(), behind.Get());
    EXPECT_NEAR(p[1], -1.6, meshBehind ? 1e-3 : 1e-4);
    EXPECT_NEAR(p[0], 0.0, 1e-3);
    EXPECT_NEAR(p[2], 0.0, 1e-3);
    EXPECT_NEAR(scene.Picker->GetPickNormal()[1], 1.0, 1e-3);
    if (meshBehind)
    {
      EXPECT_EQ(scene.Picker->GetSDFNode(), nullptr);
      EXPECT_GE(scene.Picker->GetCellId(), 0);
    }
    else
    {
      EXPECT_EQ(scene.Picker->GetSDFNode(), ball.Get());
      EXPECT_EQ(scene.Picker->GetLeafNode(), ball.Get());
      const double top[3] = { 0.0, 0.4, 0.0 };
      EXPECT_LT(Distance(scene.Picker->GetMapperPosition(), top), 1e-4);
    }

    // On the ring the torus is hit, on the top of its tube.
    ASSERT_EQ(scene.PickAt(0.75, 0.3, 0.0), 1);
    EXPECT_EQ(scene.Picker->GetActor(), torusActor.Get());
    EXPECT_EQ(scene.Picker->GetLeafNode(), torus.Get());
    const double ring[3] = { 0.75, 0.3, 0.0 };
    EXPECT_LT(Distance(scene.Picker->GetPickPosition(), ring), 1e-4);
  }
}

//------------------------------------------------------------------------------
// VTK's own hardware selection (vtkHardwareSelector, and vtkPropPicker through it) renders
// the actors' shaders, where the tracer discards the proxy box's fragments that miss the
// surface: through the torus's hole the sphere behind is selected, on the ring the torus,
// and off the surface in the box's corner nothing.
TEST_F(SDFPicker, HardwareSelectionSeesTheSurface)
{
  Scene scene;
  scene.Camera()->SetPosition(0.0, 6.0, 0.0);
  scene.Camera()->SetViewUp(0.0, 0.0, -1.0);
  auto torus = vtkSmartPointer<vtkSDFTorus>::New();
  torus->SetMajorRadius(0.75);
  torus->SetMinorRadius(0.3);
  auto torusActor = SDFActor(torus);
  scene.Renderer->AddActor(torusActor);
  auto behind = MeshSphereActor(0.0, -2.0, 0.0, 0.4, 64);
  scene.Renderer->AddActor(behind);
  scene.Render();
  auto selected = [&](double x, double y) -> vtkProp*
  {
    vtkNew<vtkHardwareSelector> selector;
    selector->SetRenderer(scene.Renderer);
    const unsigned int i = static_cast<unsigned int>(x);
    const unsigned int j = static_cast<unsigned int>(y);
    selector->SetArea(i, j, i, j);
    selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
    vtkSmartPointer<vtkSelection> result = vtk::TakeSmartPointer(selector->Select());
    if (!result || result->GetNumberOfNodes() != 1)
    {
      return nullptr;
    }
    vtkSelectionNode* node = result->GetNode(0);
    return vtkProp::SafeDownCast(node->GetProperties()->Get(vtkSelectionNode::PROP()));
  };
  EXPECT_EQ(selected(100.0, 100.0), behind.Get()) << "through the hole";
  double ring[2];
  scene.ToDisplay(0.75, 0.3, 0.0, ring);
  EXPECT_EQ(selected(ring[0], ring[1]), torusActor.Get()) << "on the ring";
  double corner[2];
  scene.ToDisplay(0.98, 0.3, 0.98, corner);
  EXPECT_EQ(selected(corner[0], corner[1]), nullptr) << "in the box, off the surface";
  vtkNew<vtkPropPicker> propPicker;
  ASSERT_EQ(propPicker->Pick(100.0, 100.0, 0.0, scene.Renderer), 1);
  EXPECT_EQ(propPicker->GetViewProp(), behind.Get());
  ASSERT_EQ(propPicker->Pick(ring[0], ring[1], 0.0, scene.Renderer), 1);
  EXPECT_EQ(propPicker->GetViewProp(), torusActor.Get());
}

//------------------------------------------------------------------------------
// (e) The nearest of mesh and SDF hits wins, either way round; both are listed.
TEST_F(SDFPicker, MeshAndSDFOcclusion)
{
  {
    SCOPED_TRACE("a mesh in front of an SDF");
    Scene scene;
    auto sphere = SphereScene(1.0);
    auto sdfActor = SDFActor(sphere);
    auto mesh = MeshSphereActor(0.0, 0.0, 1.2, 0.4, 64);
    scene.Renderer->AddActor(sdfActor);
    scene.Renderer->AddActor(mesh);
    scene.Render();
    ASSERT_EQ(scene.Pick(100.0, 100.0), 1);
    EXPECT_EQ(scene.Picker->GetActor(), mesh.Get());
    EXPECT_EQ(scene.Picker->GetSDFNode(), nullptr);
    EXPECT_EQ(scene.Picker->GetLeafNode(), nullptr);
    EXPECT_GE(scene.Picker->GetCellId(), 0);
    EXPECT_NEAR(scene.Picker->GetPickPosition()[2], 1.6, 1e-3);
    EXPECT_EQ(scene.Picker->GetProp3Ds()->GetNumberOfItems(), 2);
    // Its distance from the near plane (z = 5) along the axis.
    EXPECT_NEAR(scene.Picker->GetDistance(), 5.0 - 1.6, 1e-3);
  }
  {
    SCOPED_TRACE("an SDF in front of a mesh");
    Scene scene;
    auto sphere = SphereScene(0.4);
    auto sdfActor = SDFActor(sphere);
    sdfActor->SetPosition(0.0, 0.0, 1.2);
    auto mesh = MeshSphereActor(0.0, 0.0, 0.0, 1.0, 64);
    scene.Renderer->AddActor(mesh);
    scene.Renderer->AddActor(sdfActor);
    scene.Render();
    ASSERT_EQ(scene.Pick(100.0, 100.0), 1);
    EXPECT_EQ(scene.Picker->GetActor(), sdfActor.Get());
    EXPECT_EQ(scene.Picker->GetSDFNode(), sphere.Get());
    EXPECT_EQ(scene.Picker->GetCellId(), -1);
    EXPECT_EQ(scene.Picker->GetDataSet(), nullptr);
    EXPECT_NEAR(scene.Picker->GetPickPosition()[2], 1.6, 1e-4);
    EXPECT_NEAR(scene.Picker->GetPickNormal()[2], 1.0, 1e-3);
    EXPECT_NEAR(scene.Picker->GetDistance(), 5.0 - 1.6, 1e-4);
    EXPECT_EQ(scene.Picker->GetProp3Ds()->GetNumberOfItems(), 2);
    // Picked from a list without the SDF actor, the mesh is what is hit.
    scene.Picker->PickFromListOn();
    scene.Picker->AddPickList(mesh);
    ASSERT_EQ(scene.Pick(100.0, 100.0), 1);
    EXPECT_EQ(scene.Picker->GetActor(), mesh.Get());
    EXPECT_NEAR(scene.Picker->GetPickPosition()[2], 1.0, 1e-3);
  }
}

//------------------------------------------------------------------------------
// (f) Misses return 0, also through the proxy box beside the surface; events as vtkPicker.
TEST_F(SDFPicker, Misses)
{
  Scene scene;
  auto sphere = SphereScene(1.0);
  auto actor = scene.Show(sphere);

  int starts = 0, picks = 0, ends = 0;
  vtkNew<vtkCallbackCommand> counter;
  int* counts[3] = { &starts, &picks, &ends };
  counter->SetClientData(counts);
  counter->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void*)
    {
      int** c = static_cast<int**>(client);
      ++*c[event == vtkCommand::StartPickEvent ? 0 : event == vtkCommand::PickEvent ? 1 : 2];
    });
  scene.Picker->AddObserver(vtkCommand::StartPickEvent, counter);
  scene.Picker->AddObserver(vtkCommand::PickEvent, counter);
  scene.Picker->AddObserver(vtkCommand::EndPickEvent, counter);

  ASSERT_EQ(scene.Pick(100.0, 100.0), 1);
  EXPECT_EQ(starts, 1);
  EXPECT_EQ(picks, 1);
  EXPECT_EQ(ends, 1);

  // Nothing at the window's corner.
  EXPECT_EQ(scene.Pick(3.0, 3.0), 0);
  EXPECT_EQ(scene.Picker->GetActor(), nullptr);
  EXPECT_EQ(scene.Picker->GetSDFNode(), nullptr);
  EXPECT_EQ(scene.Picker->GetLeafNode(), nullptr);
  EXPECT_EQ(scene.Picker->GetDistance(), -1.0);
  EXPECT_EQ(scene.Picker->GetProp3Ds()->GetNumberOfItems(), 0);
  EXPECT_EQ(starts, 2);
  EXPECT_EQ(picks, 1);
  EXPECT_EQ(ends, 2);

  // Through the box's corner, beside the sphere: the proxy box is not hit.
  double d[2];
  scene.ToDisplay(0.9, 0.9, 0.0, d);
  EXPECT_EQ(scene.Pick(d[0], d[1]), 0);
  EXPECT_EQ(scene.Picker->GetActor(), nullptr);

  // An actor that is not pickable, or not visible, is not picked.
  actor->PickableOff();
  EXPECT_EQ(scene.Pick(100.0, 100.0), 0);
  actor->PickableOn();
  actor->VisibilityOff();
  EXPECT_EQ(scene.Pick(100.0, 100.0), 0);
}

//------------------------------------------------------------------------------
// Unbounded SDFs: a plane alone, and beside a sphere where the plane is hit far outside
// the sphere's box.
TEST_F(SDFPicker, UnboundedPlane)
{
  for (const bool withSphere : { false, true })
  {
    SCOPED_TRACE(withSphere ? "plane and sphere" : "plane alone");
    Scene scene;
    auto plane = vtkSmartPointer<vtkSDFPlane>::New();
    plane->SetNormal(0.0, 1.0, 0.0);
    plane->SetOffset(-1.0);
    vtkSmartPointer<vtkSDFNode> sdf = plane;
    if (withSphere)
    {
      auto both = vtkSmartPointer<vtkSDFBoolean>::New();
      both->AddChild(plane);
      both->AddChild(SphereScene(0.5));
      sdf = both;
    }
    auto actor = scene.Show(sdf);
    int hits = 0, wrong = 0;
    double positionError = 0.0, normalError = 0.0;
    for (double x : { 10.0, 60.0, 140.0, 190.0 })
    {
      for (double y : { 5.0, 30.0, 60.0 })
      {
        const Ray ray = DisplayRay(scene.Renderer, x, y);
        ASSERT_LT(ray.Direction[1], 0.0);
        const double s = (-1.0 - ray.Origin[1]) / ray.Direction[1];
        double q[3];
        for (int k = 0; k < 3; ++k)
        {
          q[k] = ray.At(s, k);
        }
        if (scene.Pick(x, y) != 1)
        {
          ++wrong;
          continue;
        }
        ++hits;
        positionError = std::max(positionError, Distance(q, scene.Picker->GetPickPosition()));
        const double up[3] = { 0.0, 1.0, 0.0 };
        normalError = std::max(normalError, Distance(up, scene.Picker->GetPickNormal()));
        wrong += scene.Picker->GetLeafNode() != plane.Get() ? 1 : 0;
      }
    }
    EXPECT_EQ(hits, 12);
    EXPECT_EQ(wrong, 0);
    EXPECT_LT(positionError, 1e-4);
    EXPECT_LT(normalError, 1e-3);
    // Above the horizon nothing is hit.
    EXPECT_EQ(scene.Pick(100.0, 195.0), 0);
  }
}

//------------------------------------------------------------------------------
// The mapper's ProxyBounds cut the SDF for the picker as for the image: the cut face is
// hit where the ray enters the box inside the solid, and what is cut away is not hit.
TEST_F(SDFPicker, ProxyBoundsCut)
{
  Scene scene;
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(SphereScene(1.0), &mapper);
  mapper->SetProxyBounds(-2.0, 0.3, -2.0, 2.0, -2.0, 0.5);
  scene.Renderer->AddActor(actor);
  scene.Render();
  ASSERT_EQ(scene.Pick(100.0, 100.0), 1);
  // At the cut (the mapper pads its box by 1e-3 of the diagonal).
  EXPECT_NEAR(scene.Picker->GetPickPosition()[2], 0.5, 5e-3);
  EXPECT_EQ(scene.PickAt(0.6, 0.0, 0.8), 0);
  mapper->SetProxyBounds(0.0, -1.0, 0.0, -1.0, 0.0, -1.0);
  ASSERT_EQ(scene.PickAt(0.6, 0.0, 0.8), 1);
  EXPECT_NEAR(scene.Picker->GetPickPosition()[0], 0.6, 1e-4);
}

// The SDF is picked at the mapper's time, whatever time the tree was last rendered at.
TEST_F(SDFPicker, MapperTime)
{
  Scene scene;
  auto sphere = vtkSmartPointer<vtkSDFSphere>::New();
  sphere->SetCenter(0.0, 0.0, 0.0);
  ASSERT_TRUE(sphere->SetParameterExpression("radius", 0, "0.5 + 0.25 * t"));
  vtkSDFMapper* mapper = nullptr;
  auto actor = scene.Show(sphere, &mapper);
  ASSERT_EQ(scene.Pick(100.0, 100.0), 1);
  EXPECT_NEAR(scene.Picker->GetPickPosition()[2], 0.5, 1e-4);
  mapper->SetTime(2.0);
  ASSERT_EQ(scene.Pick(100.0, 100.0), 1);
  EXPECT_NEAR(scene.Picker->GetPickPosition()[2], 1.0, 1e-4);
}

//------------------------------------------------------------------------------
// (g) The leaf: in a union the primitive hit, through a transform above it; in a
// difference the carved face names the subtracted primitive.
TEST_F(SDFPicker, LeafOfUnionAndDifference)
{
  {
    SCOPED_TRACE("union of a box and a translated sphere");
    Scene scene;
    auto box = vtkSmartPointer<vtkSDFBox>::New();
    box->SetCenter(-0.7, 0.0, 0.0);
    box->SetSize(0.35, 0.35, 0.35);
    auto ball = vtkSmartPointer<vtkSDFSphere>::New();
    ball->SetCenter(0.0, 0.0, 0.0);
    ball->SetRadius(0.4);
    auto moved = vtkSmartPointer<vtkSDFTranslate>::New();
    moved->SetOffset(0.7, 0.0, 0.0);
    moved->SetInput(ball);
    auto both = vtkSmartPointer<vtkSDFBoolean>::New();
    both->SetOperationToUnion();
    both->AddChild(box);
    both->AddChild(moved);
    auto actor = scene.Show(both);
    const vtkMTimeType before = both->GetMTime();

    ASSERT_EQ(scene.PickAt(-0.7, 0.1, 0.35), 1);
    EXPECT_EQ(scene.Picker->GetSDFNode(), both.Get());
    EXPECT_EQ(scene.Picker->GetLeafNode(), box.Get());
    EXPECT_NEAR(scene.Picker->GetPickPosition()[2], 0.35, 1e-4);
    EXPECT_NEAR(scene.Picker->GetLeafPosition()[2], 0.35, 1e-4);

    ASSERT_EQ(scene.PickAt(0.7, 0.0, 0.4), 1);
    EXPECT_EQ(scene.Picker->GetLeafNode(), ball.Get());
    // In the sphere's own frame: the translation taken off.
    const double top[3] = { 0.0, 0.0, 0.4 };
    EXPECT_LT(Distance(scene.Picker->GetLeafPosition(), top), 1e-4);
    // The tree is the user's, unchanged (nothing to re-upload): still a sphere under a
    // translate.
    EXPECT_EQ(both->GetMTime(), before);
    EXPECT_EQ(moved->GetChild(0), ball.Get());
    EXPECT_EQ(both->GetNumberOfChildren(), 2);
  }
  {
    SCOPED_TRACE("a box with a dimple carved by a sphere");
    Scene scene;
    auto box = vtkSmartPointer<vtkSDFBox>::New();
    box->SetCenter(0.0, 0.0, 0.0);
    box->SetSize(0.8, 0.8, 0.8);
    auto ball = vtkSmartPointer<vtkSDFSphere>::New();
    ball->SetCenter(0.0, 0.0, 0.8);
    ball->SetRadius(0.5);
    auto cut = vtkSmartPointer<vtkSDFBoolean>::New();
    cut->SetOperationToDifference();
    cut->AddChild(box);
    cut->AddChild(ball);
    auto actor = scene.Show(cut);

    ASSERT_EQ(scene.PickAt(0.0, 0.0, 0.3), 1);
    EXPECT_EQ(scene.Picker->GetLeafNode(), ball.Get());
    EXPECT_NEAR(scene.Picker->GetPickPosition()[2], 0.3, 1e-4);
    // The normal of a carved face points into the sphere's hollow.
    EXPECT_NEAR(scene.Picker->GetPickNormal()[2], 1.0, 1e-3);

    ASSERT_EQ(scene.PickAt(0.65, 0.1, 0.8), 1);
    EXPECT_EQ(scene.Picker->GetLeafNode(), box.Get());
    EXPECT_NEAR(scene.Picker->GetPickPosition()[2], 0.8, 1e-4);
  }
  {
    SCOPED_TRACE("a twisted rounded box (a deformation, Lipschitz constant above 1)");
    Scene scene;
    auto twist = TwistScene();
    vtkSDFNode* rounded = twist->GetChild(0);
    auto actor = scene.Show(twist);
    int hits = 0;
    for (double x : { 85.0, 100.0, 112.0 })
    {
      for (double y : { 40.0, 70.0, 150.0 })
      {
        if (scene.Pick(x, y) != 1)
        {
          continue;
        }
        ++hits;
        EXPECT_EQ(scene.Picker->GetLeafNode(), rounded);
        // On the surface, and the leaf position is the hit mapped through the twist.
        double* m = scene.Picker->GetMapperPosition();
        EXPECT_LT(std::abs(twist->EvaluateFunction(m)), 1e-5);
        double* leaf = scene.Picker->GetLeafPosition();
        EXPECT_LT(std::abs(rounded->EvaluateFunction(leaf)), 1e-5);
        EXPECT_GT(Distance(m, leaf), 1e-3) << "the twist moves points off the axis";
      }
    }
    EXPECT_EQ(hits, 9);
  }
}

//------------------------------------------------------------------------------
// Pick3DRay (a ray in world coordinates, as VR controllers pick) takes the same path.
TEST_F(SDFPicker, Pick3DRay)
{
  Scene scene;
  auto sphere = SphereScene(1.0);
  auto actor = scene.Show(sphere);
  double origin[3] = { 0.3, 0.2, 4.0 };
  double orientation[4] = { 0.0, 0.0, 0.0, 1.0 }; // no rotation: along -z
  ASSERT_EQ(scene.Picker->Pick3DRay(origin, orientation, scene.Renderer), 1);
  EXPECT_EQ(scene.Picker->GetActor(), actor.Get());
  const double z = std::sqrt(1.0 - 0.09 - 0.04);
  EXPECT_NEAR(scene.Picker->GetPickPosition()[2], z, 1e-4);
  EXPECT_NEAR(scene.Picker->GetDistance(), 4.0 - z, 1e-4);
  origin[0] = 1.2;
  EXPECT_EQ(scene.Picker->Pick3DRay(origin, orientation, scene.Renderer), 0);
}
}
