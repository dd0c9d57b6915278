// Colouring by a second SDF, time-dependent parameters, and a scene that arrives as JSON
// through the mapper's input: each checked against the geometry it must show.
#include "SDFRenderTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkContourFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkLookupTable.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuadric.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFImplicitFunction.h"
#include "vtkSDFPlane.h"
#include "vtkSDFSceneIO.h"
#include "vtkSDFSphere.h"
#include "vtkSampleFunction.h"
#include "vtkSphere.h"
#include "vtkStringArray.h"
#include "vtkSuperquadric.h"

#include <cmath>
#include <utility>
#include <vector>

namespace
{
using namespace sdftest;
using SDFMapperColoring = RenderTest;

constexpr int Size = 160;
constexpr double Scale = 1.6; // parallel scale: the view spans [-1.6, 1.6]

// A parallel view down -z onto the origin: pixel (i, j) looks along the line through
// x = (i + 0.5 - Size/2) * 2 Scale / Size, likewise y.
void ParallelView(vtkRenderer* ren)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0, 0, 10);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->ParallelProjectionOn();
  cam->SetParallelScale(Scale);
  ren->ResetCameraClippingRange(-3, 3, -3, 3, -3, 3);
}

double PixelCoordinate(int i)
{
  return (i + 0.5 - 0.5 * Size) * 2.0 * Scale / Size;
}

// The pixels whose centres lie inside the unit disc, its outline left out.
std::vector<std::pair<int, int>> InteriorPixels()
{
  std::vector<std::pair<int, int>> pixels;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const double x = PixelCoordinate(i);
      const double y = PixelCoordinate(j);
      if (x * x + y * y <= 0.95)
      {
        pixels.emplace_back(i, j);
      }
    }
  }
  return pixels;
}

size_t Covered(const RGBImage& img)
{
  return img.CountNonBackground();
}

/** sdf traced in a flat colour through ParallelView(). */
RGBImage TraceFlat(vtkSDFNode* sdf)
{
  auto win = MakeWindow(Size, Size);
  auto ren = AddRenderer(win);
  auto actor = SDFActor(sdf);
  FlatMaterial(actor->GetProperty(), 1, 1, 0);
  ren->AddActor(actor);
  ParallelView(ren);
  win->Render();
  return GrabRGB(win);
}

// A pixel is covered where its centre's ray crosses the surface: a silhouette of radius r
// covers the disc of radius r (pixel centres inside it, up to the pixel grid).
double SilhouetteArea(double r)
{
  return M_PI * r * r;
}
}

// DISTANCE mode: a unit sphere coloured by the distance to the plane y = 0 through a grey
// ramp over [-1, 1]: the grey level of a pixel is (y + 1) / 2 of the point it shows.
TEST_F(SDFMapperColoring, DistanceToASecondSDF)
{
  auto win = MakeWindow(Size, Size);
  auto ren = AddRenderer(win);
  vtkNew<vtkSDFSphere> sphere;
  vtkNew<vtkSDFPlane> plane; // dot(p, (0, 1, 0)) - 0 = y
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(sphere, &mapper);
  FlatMaterial(actor->GetProperty(), 1, 1, 1);
  vtkNew<vtkLookupTable> grey;
  grey->SetNumberOfTableValues(256);
  grey->SetRange(-1, 1);
  for (int k = 0; k < 256; ++k)
  {
    grey->SetTableValue(k, k / 255.0, k / 255.0, k / 255.0, 1.0);
  }
  mapper->SetLookupTable(grey);
  mapper->SetColorSDF(plane);
  mapper->SetColoringModeToDistance();
  mapper->SetColorRange(-1, 1);
  ren->AddActor(actor);
  ParallelView(ren);
  win->Render();
  const RGBImage img = GrabRGB(win);
  const auto interior = InteriorPixels();
  for (const auto& ij : interior)
  {
    const double expected = 255.0 * (PixelCoordinate(ij.second) + 1.0) / 2.0;
    ASSERT_NEAR(img.At(ij.first, ij.second)[0], expected, 6.0)
      << "pixel " << ij.first << ", " << ij.second;
  }
  EXPECT_GT(interior.size(), 5000u);

  // The same sphere in solid colour is uniformly white: the colour did come from the field.
  mapper->SetColoringModeToSolid();
  win->Render();
  const RGBImage solid = GrabRGB(win);
  EXPECT_EQ(solid.At(Size / 2, Size / 4)[0], 255);
}

// STEPS mode with the mapper's own lookup table (none set, as `sdftrace render --coloring
// steps` leaves it), switched on after a solid frame: the colours are the default
// table's (an explicitly built vtkLookupTable gives the same picture), all at full value
// (hues from red to blue), never the contents of a table that was not built.
TEST_F(SDFMapperColoring, StepsThroughTheDefaultLookupTable)
{
  auto render = [](bool ownTable)
  {
    auto win = MakeWindow(Size, Size);
    auto ren = AddRenderer(win);
    vtkSDFMapper* mapper = nullptr;
    auto actor = SDFActor(SphereScene(1.0), &mapper);
    FlatMaterial(actor->GetProperty(), 1, 1, 1);
    if (ownTable)
    {
      vtkNew<vtkLookupTable> lut;
      lut->Build();
      mapper->SetLookupTable(lut);
    }
    ren->AddActor(actor);
    ParallelView(ren);
    win->Render();
    mapper->SetColoringModeToSteps();
    mapper->SetColorRange(0.0, 16.0);
    win->Render();
    return GrabRGB(win);
  };
  const RGBImage fromDefault = render(false);
  const RGBImage fromBuilt = render(true);
  const auto interior = InteriorPixels();
  for (const auto& ij : interior)
  {
    const unsigned char* c = fromDefault.At(ij.first, ij.second);
    ASSERT_GE(int(std::max({ c[0], c[1], c[2] })), 240)
      << "pixel " << ij.first << ", " << ij.second
      << " is not a colour of the default table: " << int(c[0]) << " " << int(c[1]) << " "
      << int(c[2]);
  }
  EXPECT_GT(interior.size(), 5000u);
  const ImageDiff d = Compare(fromDefault, fromBuilt, 2);
  EXPECT_EQ(d.Above, 0u) << d;
}

// A radius given as an expression of time: the silhouette's area follows r(t)^2.
TEST_F(SDFMapperColoring, TimeDependentParameters)
{
  auto win = MakeWindow(Size, Size);
  auto ren = AddRenderer(win);
  vtkNew<vtkSDFSphere> sphere;
  ASSERT_TRUE(sphere->SetParameterExpression("radius", 0, "0.6 + 0.4*t"));
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(sphere, &mapper);
  FlatMaterial(actor->GetProperty(), 1, 0, 0);
  ren->AddActor(actor);
  ParallelView(ren);
  const double pixelArea = std::pow(2.0 * Scale / Size, 2);
  for (double t : { 0.0, 1.0, 2.0 })
  {
    mapper->SetTime(t);
    win->Render();
    const double r = 0.6 + 0.4 * t;
    const double area = Covered(GrabRGB(win)) * pixelArea;
    EXPECT_NEAR(area, SilhouetteArea(r), 0.015 * SilhouetteArea(r)) << "t = " << t;
  }
}

// The scene as data: a polydata whose field data holds the tree as JSON ("SDF") and the
// time ("SDFTime"), as vtkSDFSceneSource produces, renders like SetSDF with SetTime, and
// edits of that JSON show.
TEST_F(SDFMapperColoring, SceneFromInputFieldData)
{
  vtkNew<vtkSDFSphere> sphere;
  ASSERT_TRUE(sphere->SetParameterExpression("radius", 0, "0.5 + 0.25*t"));
  vtkNew<vtkPolyData> carrier;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(-1, -1, -1);
  pts->InsertNextPoint(1, 1, 1);
  carrier->SetPoints(pts);
  vtkNew<vtkStringArray> json;
  json->SetName(vtkSDFFieldData::GetSDFArrayName());
  json->InsertNextValue(vtkSDFSceneIO::WriteNode(sphere));
  carrier->GetFieldData()->AddArray(json);
  vtkNew<vtkDoubleArray> time;
  time->SetName(vtkSDFFieldData::GetTimeArrayName());
  time->InsertNextValue(2.0);
  carrier->GetFieldData()->AddArray(time);

  auto win = MakeWindow(Size, Size);
  auto ren = AddRenderer(win);
  vtkNew<vtkSDFMapper> mapper;
  mapper->SetInputData(carrier);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  FlatMaterial(actor->GetProperty(), 0, 1, 0);
  ren->AddActor(actor);
  ParallelView(ren);
  win->Render();
  const RGBImage fromInput = GrabRGB(win);

  sphere->SetTime(2.0);
  vtkNew<vtkSDFMapper> direct;
  direct->SetSDF(sphere);
  direct->SetTime(2.0);
  actor->SetMapper(direct);
  win->Render();
  const RGBImage fromNode = GrabRGB(win);

  const double r = 1.0;
  const double area = Covered(fromInput) * std::pow(2.0 * Scale / Size, 2);
  EXPECT_NEAR(area, SilhouetteArea(r), 0.015 * SilhouetteArea(r));
  const ImageDiff d = Compare(fromInput, fromNode, 2);
  EXPECT_EQ(d.Above, 0u) << d;

  // Edits: JSON of one structure with other radii (what a ParaView property edit sends)
  // is a new tree each time, and the picture follows its values.
  actor->SetMapper(mapper);
  vtkNew<vtkSDFSphere> edited;
  for (double r2 : { 0.8, 0.55 })
  {
    edited->SetRadius(r2);
    json->SetValue(0, vtkSDFSceneIO::WriteNode(edited));
    carrier->Modified();
    win->Render();
    const double editedArea = Covered(GrabRGB(win)) * std::pow(2.0 * Scale / Size, 2);
    EXPECT_NEAR(editedArea, SilhouetteArea(r2), 0.015 * SilhouetteArea(r2)) << "radius " << r2;
  }
}

// Any vtkImplicitFunction through vtkSDFImplicitFunction: the GPU traces its bound from
// the sampled grid; the silhouette matches the function's zero set.
TEST_F(SDFMapperColoring, ImplicitFunctionAdapterTraces)
{
  vtkNew<vtkSphere> quadric; // |x|^2 - 1: not a distance
  quadric->SetRadius(1.0);
  vtkNew<vtkSDFImplicitFunction> adapter;
  adapter->SetFunction(quadric);
  const double region[6] = { -1.4, 1.4, -1.4, 1.4, -1.4, 1.4 };
  adapter->SetRegion(region);
  adapter->SetFunctionLipschitz(2.0 * 1.4 * std::sqrt(3.0)); // |grad| = 2|x| in the box
  const double area = Covered(TraceFlat(adapter)) * std::pow(2.0 * Scale / Size, 2);
  // Trilinear interpolation of the 64^3 samples moves the zero set by a fraction of a
  // grid step (0.044 here); allow 3% of the area.
  EXPECT_NEAR(area, SilhouetteArea(1.0), 0.03 * SilhouetteArea(1.0));
}

namespace
{
/** The silhouette of f's zero set in [-1.4, 1.4]^3: traced through the adapter with its
 * defaults (an estimated constant, a 64^3 grid for the GPU, 256 steps), and of the
 * marching-cubes mesh of f (160^3 samples). */
struct Silhouettes
{
  RGBImage Traced;
  RGBImage Mesh;
  double Lipschitz = 0.0;
};

Silhouettes TraceAndMesh(vtkImplicitFunction* f)
{
  const double region[6] = { -1.4, 1.4, -1.4, 1.4, -1.4, 1.4 };
  Silhouettes out;
  vtkNew<vtkSDFImplicitFunction> adapter;
  adapter->SetFunction(f);
  adapter->SetRegion(region);
  out.Traced = TraceFlat(adapter);
  out.Lipschitz = adapter->GetLocalLipschitz();
  auto win = MakeWindow(Size, Size);
  auto ren = AddRenderer(win);
  ParallelView(ren);

  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(f);
  sample->SetModelBounds(region);
  sample->SetSampleDimensions(160, 160, 160);
  sample->ComputeNormalsOff();
  vtkNew<vtkContourFilter> contour;
  contour->SetInputConnection(sample->GetOutputPort());
  contour->SetValue(0, 0.0);
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->SetInputConnection(contour->GetOutputPort());
  meshMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> mesh;
  mesh->SetMapper(meshMapper);
  FlatMaterial(mesh->GetProperty(), 1, 1, 0);
  ren->AddActor(mesh);
  win->Render();
  out.Mesh = GrabRGB(win);
  return out;
}

}

// Implicit functions that are far from distances, with the constant the adapter estimates:
// each renders at its true size, the silhouette of its marching-cubes mesh (no more pixels
// differ than a one-pixel band along the outline would hold).
TEST_F(SDFMapperColoring, ImplicitFunctionsRenderAtTheirTrueSize)
{
  vtkNew<vtkSuperquadric> superquadric; // a rounded cube, gradient up to ~10^3 at the corners
  superquadric->SetScale(1.0, 1.0, 1.0);
  superquadric->SetSize(1.0);
  superquadric->SetPhiRoundness(0.3);
  superquadric->SetThetaRoundness(0.3);
  vtkNew<vtkQuadric> ellipsoid; // x^2 + 2.5 y^2 + 1.5 z^2 + 0.4 xy - 1
  ellipsoid->SetCoefficients(1.0, 2.5, 1.5, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0);
  for (vtkImplicitFunction* f : { static_cast<vtkImplicitFunction*>(superquadric),
         static_cast<vtkImplicitFunction*>(ellipsoid) })
  {
    const Silhouettes s = TraceAndMesh(f);
    const size_t covered = Covered(s.Mesh);
    ASSERT_GT(covered, 2000u) << f->GetClassName();
    // The outline's pixels: a perimeter of about 4 sqrt(covered) for these convex shapes.
    const double band = 4.0 * std::sqrt(static_cast<double>(covered));
    EXPECT_LT(CoverageDifference(s.Traced, s.Mesh), 0.5 * band)
      << f->GetClassName() << ": traced " << Covered(s.Traced) << ", mesh " << covered
      << " pixels, estimated Lipschitz constant " << s.Lipschitz;
  }
}
