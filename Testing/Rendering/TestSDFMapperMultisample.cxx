// vtkSDFMapper's multisample coverage: in a multisampled window an SDF silhouette covers
// the samples whose rays hit, as the rasterizer covers a mesh's.
//
// References, each independent of the tracer: VTK's own multisampling of a mesh with the
// same edges (a box against vtkCubeSource: the rasterizer's coverage of the same straight
// edges at the same sample positions), and the closed-form area of a disc over each pixel
// (an SDF sphere in a parallel view). Flat colours (ambient only) make a pixel's value its
// coverage. Negative control: the same frames without coverage must fail the comparisons.
#include "SDFRenderTestUtilities.h"

#include "vtkCubeSource.h"
#include "vtkSDFBox.h"

#include <cmath>

namespace
{
using namespace sdftest;
using SDFMapperMultisample = RenderTest;

constexpr int Size = 120;
constexpr int Samples = 8;

/** A window with multisampling, a black background and a parallel camera on the origin. */
struct Frame
{
  vtkSmartPointer<vtkRenderWindow> Window = MakeWindow(Size, Size);
  vtkSmartPointer<vtkRenderer> Renderer = AddRenderer(Window);

  Frame()
  {
    this->Window->SetMultiSamples(Samples);
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetPosition(0.0, 0.0, 5.0);
    cam->SetFocalPoint(0.0, 0.0, 0.0);
    cam->SetViewUp(0.0, 1.0, 0.0);
    cam->ParallelProjectionOn();
    cam->SetParallelScale(1.2);
    cam->SetClippingRange(1.0, 10.0);
  }

  RGBImage Render(vtkActor* actor)
  {
    FlatMaterial(actor->GetProperty(), 1.0, 1.0, 1.0);
    this->Renderer->AddActor(actor);
    this->Window->Render();
    return GrabRGB(this->Window);
  }
};

/** A box of half sizes h, turned about the view axis so that its edges cross pixels. */
vtkSmartPointer<vtkActor> SDFBoxActor(double h, bool coverage)
{
  auto box = vtkSmartPointer<vtkSDFBox>::New();
  box->SetCenter(0, 0, 0);
  box->SetSize(h, h, h);
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(box, &mapper);
  mapper->SetMultisampleCoverage(coverage);
  actor->RotateZ(17.0);
  return actor;
}

vtkSmartPointer<vtkActor> MeshBoxActor(double h)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(2.0 * h);
  cube->SetYLength(2.0 * h);
  cube->SetZLength(2.0 * h);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->RotateZ(17.0);
  return actor;
}

/** Pixels neither black nor white: partly covered. */
int CountPartial(const RGBImage& img)
{
  int n = 0;
  for (int j = 0; j < img.Height; ++j)
  {
    for (int i = 0; i < img.Width; ++i)
    {
      const int v = img.At(i, j)[0];
      n += v > 8 && v < 247 ? 1 : 0;
    }
  }
  return n;
}

/** Pixels whose grey values differ by more than one sample's share (plus rounding). */
int CountDisagreeing(const RGBImage& a, const RGBImage& b)
{
  const int level = 255 / Samples + 3;
  int n = 0;
  for (int j = 0; j < a.Height; ++j)
  {
    for (int i = 0; i < a.Width; ++i)
    {
      n += std::abs(a.At(i, j)[0] - b.At(i, j)[0]) > level ? 1 : 0;
    }
  }
  return n;
}

/** Area of the disc of radius r (pixels, centred on the window) over pixel (i, j). */
double DiscCoverage(int i, int j, double r)
{
  constexpr int n = 32;
  int inside = 0;
  for (int b = 0; b < n; ++b)
  {
    for (int a = 0; a < n; ++a)
    {
      const double x = i + (a + 0.5) / n - 0.5 * Size;
      const double y = j + (b + 0.5) / n - 0.5 * Size;
      inside += x * x + y * y < r * r ? 1 : 0;
    }
  }
  return static_cast<double>(inside) / (n * n);
}

struct CoverageError
{
  int EdgePixels = 0;
  double MeanError = 0.0;
  double TotalCoverage = 0.0;
};

/** The image's coverage against the disc's, over the pixels the disc's edge crosses. */
CoverageError CompareWithDisc(const RGBImage& img, double r)
{
  CoverageError e;
  for (int j = 0; j < img.Height; ++j)
  {
    for (int i = 0; i < img.Width; ++i)
    {
      const double measured = img.At(i, j)[0] / 255.0;
      e.TotalCoverage += measured;
      const double expected = DiscCoverage(i, j, r);
      if (expected > 0.0 && expected < 1.0)
      {
        ++e.EdgePixels;
        e.MeanError += std::abs(measured - expected);
      }
    }
  }
  e.MeanError /= std::max(e.EdgePixels, 1);
  return e;
}
}

TEST_F(SDFMapperMultisample, BoxEdgesAreCoveredAsTheMeshBoxIs)
{
  Frame meshFrame;
  const RGBImage mesh = meshFrame.Render(MeshBoxActor(0.7));
  Frame sdfFrame;
  const RGBImage sdf = sdfFrame.Render(SDFBoxActor(0.7, true));
  Frame plainFrame;
  const RGBImage plain = plainFrame.Render(SDFBoxActor(0.7, false));
  WritePNG(sdf, "SDFMapperMultisampleBox");
  WritePNG(mesh, "SDFMapperMultisampleMeshBox");

  // The mesh's edges are antialiased (else the reference proves nothing).
  const int edges = CountPartial(mesh);
  ASSERT_GT(edges, 100) << "the window gave no multisampling";
  // Same edges, same samples: at most a pixel in a hundred of the edge pixels differs by
  // more than one sample (a sample that lies on the edge itself).
  EXPECT_GE(CountPartial(sdf), edges * 9 / 10);
  EXPECT_LE(CountDisagreeing(sdf, mesh), edges / 100) << "edge pixels " << edges;
  // Negative control: with one ray per pixel only the proxy box's own rasterized edges
  // are smooth, and the pixels whose centre misses stay empty.
  EXPECT_GT(CountDisagreeing(plain, mesh), edges / 4);
}

TEST_F(SDFMapperMultisample, DiscEdgeCoverageIsTheDiscArea)
{
  const double r = 0.8;
  const double rPixels = r / 1.2 * 0.5 * Size; // parallel scale 1.2 is half the height
  Frame frame;
  auto actor = SDFActor(SphereScene(r));
  const RGBImage img = frame.Render(actor);
  WritePNG(img, "SDFMapperMultisampleDisc");
  const CoverageError e = CompareWithDisc(img, rPixels);
  const double area = vtkMath::Pi() * rPixels * rPixels;
  // Eight samples measure each edge pixel's area to within a sample or so; the whole
  // disc's area within a fraction of one edge pixel's share.
  // A finely tessellated mesh sphere under VTK's multisampling measures the same areas
  // with the same samples.
  Frame meshFrame;
  const CoverageError m = CompareWithDisc(meshFrame.Render(MeshSphereActor(0, 0, 0, r)), rPixels);
  EXPECT_LT(e.MeanError, m.MeanError + 0.01) << "over " << e.EdgePixels << " edge pixels";
  EXPECT_NEAR(e.TotalCoverage, area, 0.002 * area);

  // Negative control: without coverage, edge pixels are all or nothing.
  vtkSDFMapper::SafeDownCast(actor->GetMapper())->SetMultisampleCoverage(false);
  frame.Window->Render();
  const CoverageError hard = CompareWithDisc(GrabRGB(frame.Window), rPixels);
  EXPECT_GT(hard.MeanError, 2.0 * e.MeanError) << e.MeanError;
}

TEST_F(SDFMapperMultisample, InteriorIsUnchanged)
{
  // Away from silhouettes a pixel is the centre's, as without multisampling.
  Frame msaa;
  const RGBImage a = msaa.Render(SDFBoxActor(0.7, true));
  auto win = MakeWindow(Size, Size);
  auto ren = AddRenderer(win);
  ren->SetActiveCamera(msaa.Renderer->GetActiveCamera());
  auto actor = SDFBoxActor(0.7, true);
  FlatMaterial(actor->GetProperty(), 1.0, 1.0, 1.0);
  ren->AddActor(actor);
  win->Render();
  const RGBImage b = GrabRGB(win);
  const ImageDiff d = Compare(a, b, 2);
  EXPECT_EQ(d.InteriorMax, 0) << d;
}
