// Image checks of vtkSDFMapper against independent references: a finely tessellated mesh
// sphere drawn by vtkPolyDataMapper with the same camera, lights and vtkProperty (so the
// two differ only where the tessellation and the traced surface differ), and closed-form
// ray/sphere/plane intersections for depth sharing with polydata.
//
// Mesh comparison tolerance (MeshAgrees): away from edges (silhouettes, occlusion
// boundaries, spot cones) no pixel may differ by more than 8 of 255 levels in any
// channel; over the whole image at most 1.5 % of the pixels may differ by more than 24
// levels, and the mean difference must stay below 1.5 levels. With llvmpipe the interior
// differs by 3 levels at most (the traced normal, a tetrahedron gradient, against the
// mesh's interpolated vertex normals); the large differences form a one-pixel ring
// around each outline, about 0.8 % of the pixels: the tracer counts a ray passing within
// PixelTolerance (half) of a pixel footprint of the surface as a hit, so traced outlines
// are up to half a pixel wider than the mesh's.
#include "SDFRenderTestUtilities.h"

#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkMatrix4x4.h"
#include "vtkPlaneSource.h"
#include "vtkRendererCollection.h"

#include <array>
#include <functional>

namespace
{
using namespace sdftest;

constexpr int InteriorLevel = 8;
constexpr int MeshLevel = 24;
constexpr double MeshFraction = 0.015;
constexpr double MeshMean = 1.5;

::testing::AssertionResult MeshAgrees(const ImageDiff& d)
{
  if (d.InteriorMax <= InteriorLevel && d.FractionAbove() <= MeshFraction && d.Mean <= MeshMean)
  {
    return ::testing::AssertionSuccess() << d;
  }
  return ::testing::AssertionFailure() << d;
}

using SDFMapperImage = RenderTest;

/** A sphere of radius r at c: a traced SDF (sdf = true) or a mesh. */
vtkSmartPointer<vtkActor> Sphere(bool sdf, double cx, double cy, double cz, double r)
{
  if (!sdf)
  {
    return MeshSphereActor(cx, cy, cz, r);
  }
  auto s = vtkSmartPointer<vtkSDFSphere>::New();
  s->SetCenter(cx, cy, cz);
  s->SetRadius(r);
  return SDFActor(s);
}

void SetCamera(vtkCamera* cam, std::array<double, 3> eye, double viewAngle = 30.0,
  std::array<double, 2> range = { 0.5, 20.0 })
{
  cam->SetPosition(eye.data());
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetViewAngle(viewAngle);
  cam->OrthogonalizeViewUp();
  // Fixed, not reset from bounds: the two renders must use identical matrices.
  cam->SetClippingRange(range[0], range[1]);
}

/** Renders the scene that `build` makes in a new w x h window. */
RGBImage Render(const std::function<void(vtkRenderWindow*)>& build, const std::string& name,
  int w = 200, int h = 200)
{
  auto win = MakeWindow(w, h);
  build(win);
  win->Render();
  RGBImage img = GrabRGB(win);
  WritePNG(img, "SDFMapperImage_" + name);
  return img;
}

/**
 * Renders `build(win, sdf)` with SDF and with mesh spheres, checks the two agree and
 * returns the mesh image.
 */
RGBImage ExpectSameAsMesh(const std::function<void(vtkRenderWindow*, bool)>& build,
  const std::string& name, int w = 200, int h = 200, size_t minimumCoverage = 2000)
{
  const RGBImage traced =
    Render([&](vtkRenderWindow* win) { build(win, true); }, name + "_sdf", w, h);
  const RGBImage mesh =
    Render([&](vtkRenderWindow* win) { build(win, false); }, name + "_mesh", w, h);
  // Both must show something, or an empty pair would agree.
  EXPECT_GT(mesh.CountNonBackground(), minimumCoverage);
  EXPECT_GT(traced.CountNonBackground(), minimumCoverage);
  const ImageDiff d = Compare(traced, mesh, MeshLevel);
  // Edges must not dominate, or the interior check would be vacuous.
  EXPECT_GT(d.Interior, d.Pixels * 8 / 10) << name << ": " << d;
  EXPECT_TRUE(MeshAgrees(d)) << name;
  std::cout << name << ": " << d << "\n";
  return mesh;
}

//------------------------------------------------------------------------------
// 2. The traced sphere looks like a mesh sphere: same silhouette, same shading.
TEST_F(SDFMapperImage, SphereMatchesMeshSphere)
{
  ExpectSameAsMesh(
    [](vtkRenderWindow* win, bool sdf)
    {
      auto ren = AddRenderer(win);
      auto a = Sphere(sdf, 0.0, 0.0, 0.0, 1.0);
      ShinyMaterial(a->GetProperty(), 0.9, 0.6, 0.3);
      ren->AddActor(a);
      SetCamera(ren->GetActiveCamera(), { 1.0, 1.5, 4.0 });
    },
    "Sphere");
}

// The mesh comparison is sensitive: a sphere 2 % larger (its outline 1.8 pixels out), or
// another specular power, fails it.
TEST_F(SDFMapperImage, MeshComparisonDetectsDifferences)
{
  auto build = [](double r, double power)
  {
    return [=](vtkRenderWindow* win)
    {
      auto ren = AddRenderer(win);
      auto a = Sphere(true, 0.0, 0.0, 0.0, r);
      ShinyMaterial(a->GetProperty(), 0.9, 0.6, 0.3);
      a->GetProperty()->SetSpecularPower(power);
      ren->AddActor(a);
      SetCamera(ren->GetActiveCamera(), { 1.0, 1.5, 4.0 });
    };
  };
  const RGBImage ref = Render(build(1.0, 30.0), "ControlRef");
  const ImageDiff larger = Compare(ref, Render(build(1.02, 30.0), "ControlLarger"), MeshLevel);
  EXPECT_FALSE(MeshAgrees(larger));
  const ImageDiff shinier = Compare(ref, Render(build(1.0, 5.0), "ControlShinier"), MeshLevel);
  EXPECT_FALSE(MeshAgrees(shinier));
  std::cout << "larger: " << larger << "\nshinier: " << shinier << "\n";
}

//------------------------------------------------------------------------------
// 3. Depth sharing with polydata: a plane through the sphere's centre, in both orders.

/** Ray through the centre of pixel (i, j) of `ren`, in world coordinates. */
void PixelRay(vtkRenderer* ren, double i, double j, double o[3], double d[3])
{
  int w, h, x0, y0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  vtkNew<vtkMatrix4x4> inv;
  vtkMatrix4x4::Invert(ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
                         ren->GetTiledAspectRatio(), -1, 1),
    inv);
  double p0[4] = { 2.0 * (i + 0.5) / w - 1.0, 2.0 * (j + 0.5) / h - 1.0, -1.0, 1.0 };
  double p1[4] = { p0[0], p0[1], 1.0, 1.0 };
  double a[4], b[4];
  inv->MultiplyPoint(p0, a);
  inv->MultiplyPoint(p1, b);
  double len = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    o[k] = a[k] / a[3];
    d[k] = b[k] / b[3] - o[k];
    len += d[k] * d[k];
  }
  len = std::sqrt(len);
  for (int k = 0; k < 3; ++k)
  {
    d[k] /= len;
  }
}

enum class Expected
{
  Background,
  Sphere,
  Plane
};

/** What the ray shows: unit sphere at the origin, square |x|, |z| <= 2 in y = 0. */
Expected Classify(const double o[3], const double d[3])
{
  const double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
  const double c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - 1.0;
  const double disc = b * b - c;
  const double ts = disc >= 0.0 ? -b - std::sqrt(disc) : 1e300;
  double tp = 1e300;
  if (std::abs(d[1]) > 1e-12)
  {
    const double t = -o[1] / d[1];
    const double x = o[0] + t * d[0];
    const double z = o[2] + t * d[2];
    if (t > 0.0 && std::abs(x) <= 2.0 && std::abs(z) <= 2.0)
    {
      tp = t;
    }
  }
  if (ts < tp)
  {
    return Expected::Sphere;
  }
  return tp < 1e300 ? Expected::Plane : Expected::Background;
}

TEST_F(SDFMapperImage, DepthSharingWithPolyData)
{
  auto build = [](bool sdfFirst)
  {
    return [=](vtkRenderWindow* win)
    {
      auto ren = AddRenderer(win);
      auto sphere = Sphere(true, 0.0, 0.0, 0.0, 1.0);
      FlatMaterial(sphere->GetProperty(), 1.0, 0.0, 0.0);
      vtkNew<vtkPlaneSource> plane;
      plane->SetOrigin(-2.0, 0.0, -2.0);
      plane->SetPoint1(2.0, 0.0, -2.0);
      plane->SetPoint2(-2.0, 0.0, 2.0);
      vtkNew<vtkPolyDataMapper> pm;
      pm->SetInputConnection(plane->GetOutputPort());
      vtkNew<vtkActor> pa;
      pa->SetMapper(pm);
      FlatMaterial(pa->GetProperty(), 0.0, 1.0, 0.0);
      if (sdfFirst)
      {
        ren->AddActor(sphere);
        ren->AddActor(pa);
      }
      else
      {
        ren->AddActor(pa);
        ren->AddActor(sphere);
      }
      SetCamera(ren->GetActiveCamera(), { 1.0, 1.8, 4.5 });
    };
  };
  const RGBImage a = Render(build(true), "DepthSharingSDFFirst");
  const RGBImage b = Render(build(false), "DepthSharingPlaneFirst");
  const ImageDiff order = Compare(a, b, 2);
  EXPECT_EQ(order.Above, 0u) << "the drawing order changes the image: " << order;

  // The intersection where geometry puts it. Pixels within a pixel of a boundary (the
  // sphere's outline, the circle where it meets the plane, the plane's edges) are
  // skipped: the analytic class must be the same at the centre and four offsets.
  auto win = MakeWindow(200, 200);
  build(true)(win);
  win->Render();
  vtkRenderer* ren = win->GetRenderers()->GetFirstRenderer();
  size_t checked[3] = { 0, 0, 0 };
  size_t wrong = 0;
  std::string firstWrong;
  for (int j = 0; j < a.Height; ++j)
  {
    for (int i = 0; i < a.Width; ++i)
    {
      double o[3], d[3];
      PixelRay(ren, i, j, o, d);
      const Expected e = Classify(o, d);
      bool robust = true;
      const double offsets[4][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } };
      for (const auto& off : offsets)
      {
        PixelRay(ren, i + off[0], j + off[1], o, d);
        robust = robust && Classify(o, d) == e;
      }
      if (!robust)
      {
        continue;
      }
      ++checked[static_cast<int>(e)];
      const unsigned char* p = a.At(i, j);
      const unsigned char expected[3][3] = { { 0, 0, 0 }, { 255, 0, 0 }, { 0, 255, 0 } };
      const unsigned char* x = expected[static_cast<int>(e)];
      bool ok = true;
      for (int k = 0; k < 3; ++k)
      {
        ok = ok && std::abs(int(p[k]) - int(x[k])) <= 2;
      }
      if (!ok)
      {
        if (!wrong)
        {
          firstWrong = "pixel (" + std::to_string(i) + ", " + std::to_string(j) + ") shows (" +
            std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
            "), expected class " + std::to_string(static_cast<int>(e));
        }
        ++wrong;
      }
    }
  }
  // Enough of each kind, including sphere pixels behind the plane (plane colour) which
  // only the depth test can decide.
  EXPECT_GT(checked[static_cast<int>(Expected::Sphere)], 3000u);
  EXPECT_GT(checked[static_cast<int>(Expected::Plane)], 5000u);
  EXPECT_GT(checked[static_cast<int>(Expected::Background)], 5000u);
  EXPECT_EQ(wrong, 0u) << firstWrong;
  std::cout << "checked background " << checked[0] << ", sphere " << checked[1] << ", plane "
            << checked[2] << " pixels; " << wrong << " wrong\n";
}

//------------------------------------------------------------------------------
// 4. Lights: the traced and the mesh sphere change the same way with the light set.

enum class LightSet
{
  Headlight,
  LightKit,
  Spot
};

void AddLights(vtkRenderer* ren, LightSet set)
{
  if (set == LightSet::LightKit)
  {
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(ren);
  }
  else if (set == LightSet::Spot)
  {
    vtkNew<vtkLight> spot;
    spot->SetLightTypeToSceneLight();
    spot->SetPositional(true);
    spot->SetPosition(2.0, 2.5, 2.0);
    spot->SetFocalPoint(0.3, 0.0, 0.0);
    spot->SetConeAngle(18.0);
    spot->SetExponent(2.0);
    spot->SetColor(1.0, 0.95, 0.8);
    ren->AddLight(spot);
  }
  // Headlight: none added, the renderer makes one.
}

void BuildLit(vtkRenderWindow* win, bool sdf, LightSet set)
{
  auto ren = AddRenderer(win);
  auto a = Sphere(sdf, 0.0, 0.0, 0.0, 1.0);
  ShinyMaterial(a->GetProperty(), 0.8, 0.8, 0.9);
  ren->AddActor(a);
  SetCamera(ren->GetActiveCamera(), { 0.5, 1.0, 4.0 });
  AddLights(ren, set);
}

TEST_F(SDFMapperImage, LightsActAsOnMesh)
{
  const char* names[3] = { "Headlight", "LightKit", "Spot" };
  std::vector<RGBImage> meshes;
  for (int s = 0; s < 3; ++s)
  {
    const auto set = static_cast<LightSet>(s);
    meshes.push_back(
      ExpectSameAsMesh([=](vtkRenderWindow* win, bool sdf) { BuildLit(win, sdf, set); }, names[s]));
  }
  // The light sets really differ, so the agreement above is not that of one lighting.
  for (int s = 0; s < 3; ++s)
  {
    for (int t = s + 1; t < 3; ++t)
    {
      const ImageDiff d = Compare(meshes[s], meshes[t], MeshLevel);
      EXPECT_GT(d.Mean, 5.0) << names[s] << " vs " << names[t] << ": " << d;
      std::cout << names[s] << " vs " << names[t] << ": " << d << "\n";
    }
  }
}

//------------------------------------------------------------------------------
// 5. Camera inside the proxy box, parallel projection, several actors, two viewports.

TEST_F(SDFMapperImage, CameraInsideBounds)
{
  ExpectSameAsMesh(
    [](vtkRenderWindow* win, bool sdf)
    {
      auto ren = AddRenderer(win);
      auto a = Sphere(sdf, 0.0, 0.0, 0.0, 1.0);
      ShinyMaterial(a->GetProperty(), 0.3, 0.7, 0.9);
      ren->AddActor(a);
      // |eye| = 1.19: outside the sphere, inside its box [-1, 1]^3.
      SetCamera(ren->GetActiveCamera(), { 0.75, 0.6, 0.7 }, 100.0, { 0.01, 5.0 });
    },
    "CameraInside", 200, 200, 20000);
}

TEST_F(SDFMapperImage, ParallelProjection)
{
  const double scale = 1.5;
  auto build = [=](vtkRenderWindow* win, bool sdf)
  {
    auto ren = AddRenderer(win);
    auto a = Sphere(sdf, 0.0, 0.0, 0.0, 1.0);
    ShinyMaterial(a->GetProperty(), 0.9, 0.9, 0.3);
    ren->AddActor(a);
    vtkCamera* cam = ren->GetActiveCamera();
    SetCamera(cam, { 1.0, 1.5, 4.0 });
    cam->ParallelProjectionOn();
    cam->SetParallelScale(scale);
  };
  ExpectSameAsMesh(build, "Parallel");
  // In parallel projection the outline is a circle of radius r / scale * h / 2 pixels,
  // wherever the camera is.
  const RGBImage img = Render([&](vtkRenderWindow* win) { build(win, true); }, "ParallelArea");
  const double radius = 1.0 / scale * 100.0;
  const double area = 3.14159265358979 * radius * radius;
  EXPECT_NEAR(static_cast<double>(img.CountNonBackground()), area, 2.0 * 3.1416 * radius)
    << "expected the disc's area within one pixel of its outline";
}

TEST_F(SDFMapperImage, SeveralSDFActors)
{
  ExpectSameAsMesh(
    [](vtkRenderWindow* win, bool sdf)
    {
      auto ren = AddRenderer(win);
      // Overlapping in depth, so the traced actors occlude each other.
      const double spheres[3][4] = { { -0.6, 0.0, 0.0, 0.7 }, { 0.5, 0.1, -0.6, 0.8 },
        { 0.1, 0.5, 0.7, 0.45 } };
      const double colours[3][3] = { { 0.9, 0.3, 0.2 }, { 0.2, 0.8, 0.3 }, { 0.3, 0.4, 0.9 } };
      for (int k = 0; k < 3; ++k)
      {
        auto a = Sphere(sdf, spheres[k][0], spheres[k][1], spheres[k][2], spheres[k][3]);
        ShinyMaterial(a->GetProperty(), colours[k][0], colours[k][1], colours[k][2]);
        ren->AddActor(a);
      }
      SetCamera(ren->GetActiveCamera(), { 1.0, 1.2, 5.0 });
    },
    "SeveralActors");
}

TEST_F(SDFMapperImage, TwoViewports)
{
  ExpectSameAsMesh(
    [](vtkRenderWindow* win, bool sdf)
    {
      // Left: perspective; right: parallel, another camera and colour.
      auto left = AddRenderer(win);
      left->SetViewport(0.0, 0.0, 0.5, 1.0);
      auto a = Sphere(sdf, 0.0, 0.0, 0.0, 1.0);
      ShinyMaterial(a->GetProperty(), 0.9, 0.5, 0.2);
      left->AddActor(a);
      SetCamera(left->GetActiveCamera(), { 1.0, 1.0, 4.0 });
      auto right = AddRenderer(win);
      right->SetViewport(0.5, 0.0, 1.0, 1.0);
      auto b = Sphere(sdf, 0.2, 0.0, 0.0, 0.8);
      ShinyMaterial(b->GetProperty(), 0.3, 0.6, 0.9);
      right->AddActor(b);
      vtkCamera* cam = right->GetActiveCamera();
      SetCamera(cam, { -2.0, 0.5, 3.0 });
      cam->ParallelProjectionOn();
      cam->SetParallelScale(1.2);
    },
    "TwoViewports", 300, 150);
}
}
