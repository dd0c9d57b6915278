/**
 * @file   SDFRenderTestUtilities.h
 * @brief  Helpers shared by the rendering tests: an offscreen window from VTK's factory,
 *         read-back of colour and depth, image comparison statistics, SDF and mesh actors
 *         with a shared property, an ErrorEvent catcher and small node trees.
 *
 * Every rendering test derives its fixture from RenderTest, which disables floating-point
 * exceptions first (Mesa's llvmpipe trips them) and holds one X connection open.
 */
#ifndef SDFRenderTestUtilities_h
#define SDFRenderTestUtilities_h

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFloatingPointExceptions.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include "vtkSDFBlend.h"
#include "vtkSDFBlobs.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFBox.h"
#include "vtkSDFMapper.h"
#include "vtkSDFNode.h"
#include "vtkSDFRoundedBox.h"
#include "vtkSDFSphere.h"
#include "vtkSDFTorus.h"
#include "vtkSDFTwist.h"

#include "SDFTestNodes.h"
#include "SDFTestOutput.h"
#include "SDFXDisplay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace sdftest
{

/** Base fixture: no floating-point traps inside Mesa; a stable X connection. */
class RenderTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    vtkFloatingPointExceptions::Disable();
    std::feclearexcept(FE_ALL_EXCEPT);
    HoldXDisplay();
  }
};

/** An offscreen window made through VTK's object factory (X, OSMesa or EGL alike). */
inline vtkSmartPointer<vtkRenderWindow> MakeWindow(int w = 200, int h = 200)
{
  auto win = vtkSmartPointer<vtkRenderWindow>::Take(vtkRenderWindow::New());
  win->SetOffScreenRendering(1);
  win->SetSize(w, h);
  // Exact pixels: no multisampling, so silhouettes are comparable pixel by pixel.
  win->SetMultiSamples(0);
  return win;
}

inline vtkSmartPointer<vtkRenderer> AddRenderer(vtkRenderWindow* win)
{
  auto ren = vtkSmartPointer<vtkRenderer>::New();
  ren->SetBackground(0.0, 0.0, 0.0);
  win->AddRenderer(ren);
  return ren;
}

/**
 * A 200 x 200 window with one renderer whose camera looks from `eye` at the origin with a
 * 30 degree view angle: the fixture of the picking tests.
 */
struct ViewScene
{
  vtkSmartPointer<vtkRenderWindow> Window = MakeWindow(200, 200);
  vtkSmartPointer<vtkRenderer> Renderer = AddRenderer(Window);

  ViewScene(const double eye[3], const double up[3])
  {
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetPosition(eye[0], eye[1], eye[2]);
    cam->SetFocalPoint(0.0, 0.0, 0.0);
    cam->SetViewUp(up[0], up[1], up[2]);
    cam->SetViewAngle(30.0);
  }
  vtkCamera* Camera() { return this->Renderer->GetActiveCamera(); }
  /** Renders once (the renderer's aspect and the mappers' state), with a fixed range. */
  void Render(double near = 1.0, double far = 20.0)
  {
    this->Camera()->SetClippingRange(near, far);
    this->Window->Render();
    this->Camera()->SetClippingRange(near, far);
  }
  /** Display coordinates of a world point. */
  void ToDisplay(double x, double y, double z, double d[2])
  {
    this->Renderer->SetWorldPoint(x, y, z, 1.0);
    this->Renderer->WorldToDisplay();
    const double* p = this->Renderer->GetDisplayPoint();
    d[0] = p[0];
    d[1] = p[1];
  }
};

/** RGB image of the whole window, rows from the bottom. */
struct RGBImage
{
  int Width = 0;
  int Height = 0;
  std::vector<unsigned char> Pixels;

  const unsigned char* At(int i, int j) const
  {
    return &this->Pixels[3 * (static_cast<size_t>(j) * this->Width + i)];
  }
  bool IsBackground(int i, int j) const
  {
    const unsigned char* p = this->At(i, j);
    return p[0] == 0 && p[1] == 0 && p[2] == 0;
  }
  size_t CountNonBackground() const
  {
    size_t n = 0;
    for (int j = 0; j < this->Height; ++j)
    {
      for (int i = 0; i < this->Width; ++i)
      {
        n += this->IsBackground(i, j) ? 0 : 1;
      }
    }
    return n;
  }
};

inline RGBImage GrabRGB(vtkRenderWindow* win)
{
  RGBImage img;
  const int* size = win->GetSize();
  img.Width = size[0];
  img.Height = size[1];
  vtkNew<vtkUnsignedCharArray> data;
  win->GetPixelData(0, 0, img.Width - 1, img.Height - 1, 0, data);
  img.Pixels.assign(data->GetPointer(0), data->GetPointer(0) + 3 * img.Width * img.Height);
  return img;
}

/** Depth buffer of the whole window, rows from the bottom. */
inline std::vector<float> GrabDepth(vtkRenderWindow* win)
{
  const int* size = win->GetSize();
  std::vector<float> z(static_cast<size_t>(size[0]) * size[1]);
  win->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, z.data());
  return z;
}

/** Writes an image under the test output folder (for a person to look at on failure). */
inline void WritePNG(const RGBImage& img, const std::string& name)
{
  vtkNew<vtkImageData> im;
  im->SetDimensions(img.Width, img.Height, 1);
  im->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::copy(
    img.Pixels.begin(), img.Pixels.end(), static_cast<unsigned char*>(im->GetScalarPointer()));
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(im);
  const std::string path = std::string(SDFTRACE_TEST_OUTPUT_DIR) + "/" + name + ".png";
  writer->SetFileName(path.c_str());
  writer->Write();
}

/** Pixels covered in one image and background in the other. */
inline size_t CoverageDifference(const RGBImage& a, const RGBImage& b)
{
  size_t n = 0;
  for (int j = 0; j < a.Height; ++j)
  {
    for (int i = 0; i < a.Width; ++i)
    {
      n += a.IsBackground(i, j) != b.IsBackground(i, j) ? 1 : 0;
    }
  }
  return n;
}

/**
 * Per-pixel comparison of two images of the same size, by the largest channel difference.
 * Interior pixels are those whose 3x3 neighbourhood is all background or all foreground
 * in both images, and varies by at most EdgeLevel in the second (reference) image: away
 * from silhouettes, occlusion edges and spot light cones, where a half-pixel shift of an
 * edge changes a pixel completely.
 */
struct ImageDiff
{
  double Mean = 0.0; // mean over all pixels
  int Max = 0;       // largest difference anywhere
  size_t Above = 0;  // pixels whose difference exceeds the `level` given to Compare
  size_t Pixels = 0;
  int InteriorMax = 0; // largest difference at interior pixels
  size_t Interior = 0; // number of interior pixels
  double FractionAbove() const { return this->Pixels ? double(this->Above) / this->Pixels : 0.0; }
};

inline ImageDiff Compare(const RGBImage& a, const RGBImage& b, int level, int edgeLevel = 32)
{
  ImageDiff d;
  if (a.Width != b.Width || a.Height != b.Height)
  {
    d.Max = d.InteriorMax = 255;
    d.Mean = 255.0;
    return d;
  }
  d.Pixels = static_cast<size_t>(a.Width) * a.Height;
  double sum = 0.0;
  for (int j = 0; j < a.Height; ++j)
  {
    for (int i = 0; i < a.Width; ++i)
    {
      const unsigned char* pa = a.At(i, j);
      const unsigned char* pb = b.At(i, j);
      int m = 0;
      for (int c = 0; c < 3; ++c)
      {
        m = std::max(m, std::abs(int(pa[c]) - int(pb[c])));
      }
      sum += m;
      d.Max = std::max(d.Max, m);
      d.Above += m > level ? 1 : 0;
      bool uniform = i > 0 && j > 0 && i + 1 < a.Width && j + 1 < a.Height;
      const bool fa = !a.IsBackground(i, j);
      const bool fb = !b.IsBackground(i, j);
      for (int dj = -1; uniform && dj <= 1; ++dj)
      {
        for (int di = -1; uniform && di <= 1; ++di)
        {
          uniform = !a.IsBackground(i + di, j + dj) == fa && !b.IsBackground(i + di, j + dj) == fb;
          const unsigned char* q = b.At(i + di, j + dj);
          for (int c = 0; c < 3; ++c)
          {
            uniform = uniform && std::abs(int(q[c]) - int(pb[c])) <= edgeLevel;
          }
        }
      }
      if (uniform && fa == fb)
      {
        ++d.Interior;
        d.InteriorMax = std::max(d.InteriorMax, m);
      }
    }
  }
  d.Mean = sum / static_cast<double>(d.Pixels);
  return d;
}

inline std::ostream& operator<<(std::ostream& os, const ImageDiff& d)
{
  return os << "mean " << d.Mean << ", max " << d.Max << ", " << d.Above << " of " << d.Pixels
            << " pixels above the level; largest difference at " << d.Interior
            << " interior pixels " << d.InteriorMax;
}

//------------------------------------------------------------------------------
// Actors.

/** An actor drawing `sdf` with a new vtkSDFMapper. */
inline vtkSmartPointer<vtkActor> SDFActor(vtkSDFNode* sdf, vtkSDFMapper** mapperOut = nullptr)
{
  vtkNew<vtkSDFMapper> mapper;
  mapper->SetSDF(sdf);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  if (mapperOut)
  {
    *mapperOut = mapper;
  }
  return actor;
}

/** A size x size window whose one renderer shows an SDF actor of sdf (added). */
struct SDFView
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSDFMapper* Mapper = nullptr; // set while Actor is made: declared before it
  vtkSmartPointer<vtkActor> Actor;

  SDFView(vtkSDFNode* sdf, int size)
    : Window(MakeWindow(size, size))
    , Renderer(AddRenderer(Window))
    , Actor(SDFActor(sdf, &Mapper))
  {
    this->Renderer->AddActor(this->Actor);
  }
};

/** A finely tessellated mesh sphere with point normals (the independent reference). */
inline vtkSmartPointer<vtkActor> MeshSphereActor(
  double cx, double cy, double cz, double r, int resolution = 256)
{
  vtkNew<vtkSphereSource> src;
  src->SetCenter(cx, cy, cz);
  src->SetRadius(r);
  src->SetThetaResolution(resolution);
  src->SetPhiResolution(resolution);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(src->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

/** A lit, slightly shiny material, so that diffuse and specular terms both matter. */
inline void ShinyMaterial(vtkProperty* p, double r, double g, double b)
{
  p->SetColor(r, g, b);
  p->SetAmbient(0.1);
  p->SetDiffuse(0.7);
  p->SetSpecular(0.4);
  p->SetSpecularPower(30.0);
}

/** Unlit flat colour (ambient only), so a pixel's colour names the surface it shows. */
inline void FlatMaterial(vtkProperty* p, double r, double g, double b)
{
  p->SetColor(r, g, b);
  p->SetAmbient(1.0);
  p->SetDiffuse(0.0);
  p->SetSpecular(0.0);
}

//------------------------------------------------------------------------------
// Small scenes (about unit size, centred at the origin).

inline vtkSmartPointer<vtkSDFNode> SphereScene(double r = 1.0)
{
  return Sphere(dvec3(0.0), r);
}

/** A cube with its middle carved out by a sphere: only the eight corners' rims remain. */
inline vtkSmartPointer<vtkSDFNode> CSGScene()
{
  return WithOp<vtkSDFBoolean>(
    vtkSDFBoolean::DIFFERENCE, { Box(dvec3(0.0), dvec3(0.8)), Sphere(dvec3(0.0), 1.0) });
}

/** A tall rounded box twisted about Y (Lipschitz constant above 1). */
inline vtkSmartPointer<vtkSDFNode> TwistScene(double rate = 1.2)
{
  auto twist = With<vtkSDFTwist>({ RoundedBox(dvec3(0.0), dvec3(0.45, 1.0, 0.45), 0.1) });
  twist->SetRate(rate);
  return twist;
}

/** A blend of a rounded box and a torus, half way (a smaller default-scene morph). */
inline vtkSmartPointer<vtkSDFNode> BlendScene()
{
  auto blend = With<vtkSDFBlend>(
    { RoundedBox(dvec3(0.0), dvec3(0.9, 0.45, 0.45), 0.1), Torus(dvec3(0.0), 0.75, 0.3) });
  blend->SetFactor(0.5);
  return blend;
}

/** Two merged blobs (a distance bound with Lipschitz constant above 1). */
inline vtkSmartPointer<vtkSDFNode> BlobsScene()
{
  return Blobs({ dvec3(-0.45, 0.0, 0.0), dvec3(0.45, 0.1, 0.0) }, -0.36);
}
}

#endif
