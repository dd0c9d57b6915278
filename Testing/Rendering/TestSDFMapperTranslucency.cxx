// Translucent SDF actors through VTK's translucency passes: dual depth peeling (what
// vtkRenderer::SetUseDepthPeeling(1) uses), vtkDepthPeelingPass and the renderer's
// default without peeling, vtkOrderIndependentTranslucentPass. Flat (ambient-only)
// materials make each layer's colour exact, so the pixel on the axis of the view is a
// closed-form composite of the surface layers the ray crosses, front to back:
//   C = sum_i a_i c_i prod_{j<i} (1 - a_j) + c_opaque prod_j (1 - a_j).
// A translucent sphere is two layers (front and back) for an SDF as for a mesh, a torus
// seen edge-on four; mesh planes between the layers make the order matter. Each case is
// also rendered with a mesh in place of the SDF, which VTK's own code composes.
#include "SDFRenderTestUtilities.h"

#include "vtkDepthPeelingPass.h"
#include "vtkPlaneSource.h"
#include "vtkRenderStepsPass.h"
#include "vtkSDFTorus.h"
#include "vtkSuperquadricSource.h"
#include "vtkTranslucentPass.h"

#include <array>
#include <functional>

namespace
{
using namespace sdftest;

using SDFMapperTranslucency = RenderTest;
using Color = std::array<double, 3>;

/** A surface layer along the view axis: colour and opacity. */
struct Layer
{
  Color C;
  double A;
};

/** Over-compositing of `layers` (front to back) on an opaque colour, in 0-255 levels. */
Color Composite(const std::vector<Layer>& layers, const Color& opaque)
{
  Color out = { 0.0, 0.0, 0.0 };
  double through = 1.0;
  for (const Layer& l : layers)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[c] += through * l.A * l.C[c];
    }
    through *= 1.0 - l.A;
  }
  for (int c = 0; c < 3; ++c)
  {
    out[c] = 255.0 * (out[c] + through * opaque[c]);
  }
  return out;
}

/** Translucency through a renderer setting (depth peeling or not) or a pass. */
enum class Mode
{
  DualPeeling,
  ClassicPeeling,
  OrderIndependent
};

class Scene
{
public:
  explicit Scene(Mode mode)
  {
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetPosition(0.0, 0.0, 6.0);
    cam->SetFocalPoint(0.0, 0.0, 0.0);
    cam->SetViewUp(0.0, 1.0, 0.0);
    cam->ParallelProjectionOn();
    cam->SetParallelScale(1.5);
    this->Renderer->SetUseDepthPeeling(mode == Mode::DualPeeling);
    this->Renderer->SetMaximumNumberOfPeels(8);
    this->Renderer->SetOcclusionRatio(0.0);
    if (mode == Mode::ClassicPeeling)
    {
      vtkNew<vtkTranslucentPass> translucent;
      vtkNew<vtkDepthPeelingPass> peeling;
      peeling->SetTranslucentPass(translucent);
      peeling->SetMaximumNumberOfPeels(8);
      peeling->SetOcclusionRatio(0.0);
      vtkNew<vtkRenderStepsPass> steps;
      steps->SetTranslucentPass(peeling);
      this->Renderer->SetPass(steps);
    }
  }

  /** Adds an actor with a flat colour and an opacity. */
  vtkActor* Add(vtkSmartPointer<vtkActor> actor, const Color& c, double opacity)
  {
    FlatMaterial(actor->GetProperty(), c[0], c[1], c[2]);
    actor->GetProperty()->SetOpacity(opacity);
    this->Renderer->AddActor(actor);
    return actor;
  }

  /** A square of half-size h facing the camera at depth z (by default, over the view). */
  vtkActor* AddPlane(double z, const Color& c, double opacity, double h = 3.0)
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-h, -h, z);
    plane->SetPoint1(h, -h, z);
    plane->SetPoint2(-h, h, z);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return this->Add(actor, c, opacity);
  }

  /** Renders and returns the mean colour of the 5 x 5 pixels around the centre. */
  Color Render()
  {
    this->Renderer->GetActiveCamera()->SetClippingRange(1.0, 12.0);
    ErrorCatcher errors(this->Renderer);
    this->Window->Render();
    this->Errors = errors.Count();
    this->Image = GrabRGB(this->Window);
    Color mean = { 0.0, 0.0, 0.0 };
    for (int j = 98; j <= 102; ++j)
    {
      for (int i = 98; i <= 102; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          mean[c] += this->Image.At(i, j)[c] / 25.0;
        }
      }
    }
    return mean;
  }

  vtkSmartPointer<vtkRenderWindow> Window = MakeWindow(200, 200);
  vtkSmartPointer<vtkRenderer> Renderer = AddRenderer(Window);
  RGBImage Image;
  size_t Errors = 0;
};

double Distance(const Color& a, const Color& b)
{
  double m = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    m = std::max(m, std::abs(a[c] - b[c]));
  }
  return m;
}

std::string Str(const Color& c)
{
  return "(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
    ")";
}

/** An SDF sphere, or a mesh sphere of the same size as the reference. */
vtkSmartPointer<vtkActor> Sphere(bool sdf, double r = 1.0)
{
  return sdf ? SDFActor(SphereScene(r)) : MeshSphereActor(0.0, 0.0, 0.0, r, 128);
}

/** A torus about Y (in the XZ plane): seen from +Z the axis of the view crosses it 4 times. */
vtkSmartPointer<vtkActor> Torus(bool sdf)
{
  if (sdf)
  {
    auto torus = vtkSmartPointer<vtkSDFTorus>::New();
    torus->SetCenter(0.0, 0.0, 0.0);
    torus->SetMajorRadius(0.75);
    torus->SetMinorRadius(0.3);
    return SDFActor(torus);
  }
  // vtkSuperquadricSource's torus about Y: tube radius Size / (1 + 1 / Thickness), ring
  // radius the tube's / Thickness.
  vtkNew<vtkSuperquadricSource> src;
  src->ToroidalOn();
  src->SetThetaRoundness(1.0);
  src->SetPhiRoundness(1.0);
  src->SetThickness(0.4);
  src->SetSize(1.05);
  src->SetThetaResolution(256);
  src->SetPhiResolution(128);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(src->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

/**
 * Half-size of the opaque squares behind the translucent layers. VTK 9.2's dual depth
 * peeling stops at the first peel that blends no back layer, and where opaque geometry
 * lies behind a pixel the first peel's back depth is the opaque depth, where no
 * translucent layer lies: with opaque geometry behind every translucent pixel it composes
 * the nearest layer only, for meshes as for SDFs. Translucent pixels without opaque
 * geometry behind keep the peeling going.
 */
const double Small = 0.25;

const Color Red = { 1.0, 0.0, 0.0 };
const Color Green = { 0.0, 1.0, 0.0 };
const Color Blue = { 0.0, 0.0, 1.0 };
const Color Grey = { 0.5, 0.5, 0.5 };
const Color White = { 1.0, 1.0, 1.0 };

const char* Name(Mode mode)
{
  return mode == Mode::DualPeeling
    ? "dual depth peeling"
    : (mode == Mode::ClassicPeeling ? "vtkDepthPeelingPass" : "order-independent pass");
}

/**
 * Renders `build`'s scene with an SDF and with the mesh reference, and checks both
 * against the closed form (within `tolerance` levels: the peels are 8-bit buffers).
 */
void Check(Mode mode, const std::function<void(Scene&, bool)>& build, const Color& expected,
  const std::string& name, double tolerance = 4.0)
{
  for (const bool sdf : { true, false })
  {
    SCOPED_TRACE(std::string(sdf ? "SDF, " : "mesh reference, ") + Name(mode));
    Scene scene(mode);
    build(scene, sdf);
    const Color got = scene.Render();
    if (sdf)
    {
      WritePNG(scene.Image, "SDFMapperTranslucency_" + name);
    }
    std::cout << name << ", " << (sdf ? "SDF" : "mesh") << ", " << Name(mode) << ": centre "
              << Str(got) << ", closed form " << Str(expected) << "\n";
    EXPECT_EQ(scene.Errors, 0u);
    EXPECT_LT(Distance(got, expected), tolerance)
      << "centre " << Str(got) << ", expected " << Str(expected);
  }
}
}

//------------------------------------------------------------------------------
// A translucent sphere in front of an opaque mesh: its front and its back both show.
TEST_F(SDFMapperTranslucency, SphereInFrontOfOpaqueMesh)
{
  const double a = 0.5;
  const Color expected = Composite({ { Red, a }, { Red, a } }, Blue);
  for (Mode mode : { Mode::DualPeeling, Mode::ClassicPeeling, Mode::OrderIndependent })
  {
    Check(
      mode,
      [&](Scene& s, bool sdf)
      {
        s.Add(Sphere(sdf), Red, a);
        s.AddPlane(-2.0, Blue, 1.0, Small);
      },
      expected, "SphereInFront");
  }
}

//------------------------------------------------------------------------------
// Opaque geometry behind every translucent pixel: VTK 9.2's dual depth peeling composes
// less than the closed form there (see Small), for meshes as for SDFs; whatever it
// composes, the SDF sphere gives what the mesh sphere gives.
TEST_F(SDFMapperTranslucency, SphereOverOpaqueLikeMesh)
{
  Color got[2];
  for (const bool sdf : { true, false })
  {
    Scene s(Mode::DualPeeling);
    s.Add(Sphere(sdf), Red, 0.5);
    s.AddPlane(-2.0, Blue, 1.0);
    got[sdf ? 0 : 1] = s.Render();
    EXPECT_EQ(s.Errors, 0u);
  }
  std::cout << "over a full opaque plane: SDF " << Str(got[0]) << ", mesh " << Str(got[1]) << "\n";
  EXPECT_LT(Distance(got[0], got[1]), 3.0);
}

//------------------------------------------------------------------------------
// A translucent mesh in front of an opaque SDF sphere.
TEST_F(SDFMapperTranslucency, MeshInFrontOfOpaqueSDF)
{
  const double a = 0.4;
  const Color expected = Composite({ { Green, a } }, Red);
  for (Mode mode : { Mode::DualPeeling, Mode::OrderIndependent })
  {
    Check(
      mode,
      [&](Scene& s, bool sdf)
      {
        s.Add(Sphere(sdf), Red, 1.0);
        s.AddPlane(2.0, Green, a);
        s.AddPlane(-2.0, Blue, 1.0);
      },
      expected, "MeshInFront");
  }
}

//------------------------------------------------------------------------------
// Layers interleaved: a translucent plane in front of the sphere, one through its centre
// (between its front and its back) and an opaque one behind. Order-dependent, so depth
// peeling only.
TEST_F(SDFMapperTranslucency, InterleavedWithMeshPlanes)
{
  const double a = 0.5;
  const Color expected = Composite({ { Green, a }, { Red, a }, { Blue, a }, { Red, a } }, White);
  for (Mode mode : { Mode::DualPeeling, Mode::ClassicPeeling })
  {
    Check(
      mode,
      [&](Scene& s, bool sdf)
      {
        s.Add(Sphere(sdf), Red, a);
        s.AddPlane(2.0, Green, a);
        s.AddPlane(0.0, Blue, a);
        s.AddPlane(-2.0, White, 1.0, Small);
      },
      expected, "Interleaved");
  }
}

//------------------------------------------------------------------------------
// Four layers of one SDF along the ray (a torus edge-on), with a translucent plane in its
// hole: the second peel of dual depth peeling takes the inner two.
TEST_F(SDFMapperTranslucency, TorusFourLayers)
{
  const double a = 0.4;
  const Color expected =
    Composite({ { Red, a }, { Red, a }, { Green, a }, { Red, a }, { Red, a } }, Grey);
  for (Mode mode : { Mode::DualPeeling, Mode::ClassicPeeling })
  {
    Check(
      mode,
      [&](Scene& s, bool sdf)
      {
        s.Add(Torus(sdf), Red, a);
        s.AddPlane(0.0, Green, a);
        s.AddPlane(-2.0, Grey, 1.0, Small);
      },
      expected, "Torus");
  }
  // The order-independent pass blends the layers' opacity-weighted mean colour, whatever
  // their order: with one colour, the composite is the closed form's.
  Check(
    Mode::OrderIndependent,
    [&](Scene& s, bool sdf)
    {
      s.Add(Torus(sdf), Red, a);
      s.AddPlane(-2.0, Grey, 1.0, Small);
    },
    Composite({ { Red, a }, { Red, a }, { Red, a }, { Red, a } }, Grey), "TorusOIT");
}

//------------------------------------------------------------------------------
// An opaque SDF is unchanged by depth peeling (drawn in the opaque pass), and a
// translucent one covers the pixels its opaque self covers.
TEST_F(SDFMapperTranslucency, CoverageMatchesOpaque)
{
  auto render = [](double opacity)
  {
    Scene s(Mode::DualPeeling);
    s.Add(Sphere(true, 0.8), White, opacity);
    s.Render();
    return s.Image;
  };
  const RGBImage opaque = render(1.0);
  const RGBImage translucent = render(0.5);
  size_t differ = 0;
  for (int j = 0; j < opaque.Height; ++j)
  {
    for (int i = 0; i < opaque.Width; ++i)
    {
      differ += opaque.IsBackground(i, j) != translucent.IsBackground(i, j) ? 1 : 0;
    }
  }
  EXPECT_GT(opaque.CountNonBackground(), 1000u);
  EXPECT_LT(differ, 20u);
}
