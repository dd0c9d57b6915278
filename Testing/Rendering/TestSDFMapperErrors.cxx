// Bad state: a vtkSDFMapper with nothing it can trace reports a VTK error (caught by an
// ErrorEvent observer on the mapper), draws nothing and lets the other actors render;
// an unbounded SDF is not an error.
#include "SDFRenderTestUtilities.h"

#include "vtkSDFPlane.h"

#include <functional>

namespace
{
using namespace sdftest;

using SDFMapperErrors = RenderTest;

struct Frame
{
  RGBImage Image;
  size_t Errors = 0;
  std::string Messages;
};

/**
 * Renders, twice (the second frame takes the cached-shader path), a window holding the
 * mapper under test at x = 0, a valid SDF sphere at x = -1.6 and a mesh sphere at
 * x = +1.6.
 */
Frame RenderWithBadMapper(const std::function<void(vtkSDFMapper*)>& configure)
{
  auto win = MakeWindow(240, 120);
  auto ren = AddRenderer(win);
  vtkNew<vtkSDFMapper> bad;
  configure(bad);
  vtkNew<vtkActor> badActor;
  badActor->SetMapper(bad);
  FlatMaterial(badActor->GetProperty(), 1.0, 0.0, 0.0);
  ren->AddActor(badActor);
  auto good = SDFActor(SphereScene(0.6));
  good->SetPosition(-1.6, 0.0, 0.0);
  FlatMaterial(good->GetProperty(), 0.0, 1.0, 0.0);
  ren->AddActor(good);
  auto mesh = MeshSphereActor(1.6, 0.0, 0.0, 0.6, 64);
  FlatMaterial(mesh->GetProperty(), 0.0, 0.0, 1.0);
  ren->AddActor(mesh);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0.0, 0.0, 8.0);
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetClippingRange(1.0, 20.0);

  Frame f;
  ErrorCatcher errors(bad);
  win->Render();
  win->Render();
  f.Image = GrabRGB(win);
  f.Errors = errors.Count();
  f.Messages = errors.All();
  return f;
}

/** The colour at the projection of world point (x, 0, 0) for the camera above. */
const unsigned char* ColourAt(const Frame& f, double x)
{
  // 30 degree view angle at distance 8: the window's height spans 2 * 8 * tan(15 deg).
  const double halfHeight = 8.0 * std::tan(15.0 * 3.14159265358979 / 180.0);
  const int i = static_cast<int>(f.Image.Width / 2 + x / halfHeight * f.Image.Height / 2);
  return f.Image.At(i, f.Image.Height / 2);
}

void ExpectOthersRendered(const Frame& f)
{
  const unsigned char* sdf = ColourAt(f, -1.6);
  const unsigned char* mesh = ColourAt(f, 1.6);
  EXPECT_EQ(int(sdf[1]), 255) << "the valid SDF actor is missing";
  EXPECT_EQ(int(mesh[2]), 255) << "the mesh actor is missing";
}

TEST_F(SDFMapperErrors, NoSDF)
{
  const Frame f = RenderWithBadMapper([](vtkSDFMapper*) {});
  EXPECT_GE(f.Errors, 1u);
  EXPECT_NE(f.Messages.find("No SDF"), std::string::npos) << f.Messages;
  EXPECT_TRUE(f.Image.IsBackground(f.Image.Width / 2, f.Image.Height / 2));
  ExpectOthersRendered(f);
}

// An unbounded SDF needs no ProxyBounds: the plane z = 0 is traced to the far plane, fills
// the view without an error, and the spheres' front halves stand in front of it.
TEST_F(SDFMapperErrors, UnboundedSDFWithoutProxyBounds)
{
  const Frame f =
    RenderWithBadMapper([](vtkSDFMapper* m) { m->SetSDF(Plane(dvec3(0.0, 0.0, 1.0), 0.0)); });
  EXPECT_EQ(f.Errors, 0u) << f.Messages;
  EXPECT_EQ(int(ColourAt(f, 0.0)[0]), 255) << "the plane is missing";
  EXPECT_EQ(int(f.Image.At(2, 2)[0]), 255) << "the plane does not reach the corner";
  ExpectOthersRendered(f);
}

// The same plane with ProxyBounds renders, without errors: the square it cuts from them.
TEST_F(SDFMapperErrors, UnboundedSDFWithProxyBounds)
{
  const Frame f = RenderWithBadMapper(
    [](vtkSDFMapper* m)
    {
      m->SetSDF(Plane(dvec3(0.0, 0.0, 1.0), 0.0));
      m->SetProxyBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
    });
  EXPECT_EQ(f.Errors, 0u) << f.Messages;
  const unsigned char* centre = ColourAt(f, 0.0);
  EXPECT_EQ(int(centre[0]), 255) << "the plane inside ProxyBounds is missing";
  EXPECT_TRUE(f.Image.IsBackground(f.Image.Width / 2, f.Image.Height - 5));
  ExpectOthersRendered(f);
}

TEST_F(SDFMapperErrors, InvalidTree)
{
  const Frame f =
    RenderWithBadMapper([](vtkSDFMapper* m) { m->SetSDF(vtkSmartPointer<vtkSDFBoolean>::New()); });
  EXPECT_GE(f.Errors, 1u);
  EXPECT_NE(f.Messages.find("Invalid SDF"), std::string::npos) << f.Messages;
  EXPECT_TRUE(f.Image.IsBackground(f.Image.Width / 2, f.Image.Height / 2));
  ExpectOthersRendered(f);
}

// A mapper that recovers: the tree becomes valid between frames.
TEST_F(SDFMapperErrors, RecoversWhenTheTreeBecomesValid)
{
  auto win = MakeWindow(120, 120);
  auto ren = AddRenderer(win);
  auto tree = vtkSmartPointer<vtkSDFBoolean>::New();
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(tree, &mapper);
  FlatMaterial(actor->GetProperty(), 1.0, 1.0, 0.0);
  ren->AddActor(actor);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0.0, 0.0, 5.0);
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetClippingRange(1.0, 10.0);
  {
    ErrorCatcher errors(mapper);
    win->Render();
    EXPECT_GE(errors.Count(), 1u);
  }
  EXPECT_TRUE(GrabRGB(win).IsBackground(60, 60));
  tree->AddChild(SphereScene(1.0));
  ErrorCatcher errors(mapper);
  win->Render();
  EXPECT_EQ(errors.Count(), 0u) << errors.All();
  const RGBImage img = GrabRGB(win);
  EXPECT_EQ(int(img.At(60, 60)[0]), 255);
  EXPECT_EQ(int(img.At(60, 60)[1]), 255);
}
}
