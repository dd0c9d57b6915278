// sdftraceRenderCommand.cxx -- the `render` sub-command of the sdftrace tool: a scene
// rendered offscreen to PNG, and optionally its depth to a .vti image: the window depth
// buffer, the eye-space depth computed from it, and the camera that rendered it as field
// data (the format: docs/scene-format.md, "Depth images").
//
// Renders through VTK's own window factory, so a VTK built with OSMesa or EGL runs it
// without an X server. Without a scene it renders the embedded default (the seed's
// scene). `sdftrace render --help` lists the options.
#include "sdftraceCommands.h"
#include "sdftraceIO.h"
#include "sdftraceOptionParser.h"
#include "sdftraceScene.h"

#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFMapper.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneImporter.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using namespace sdftrace_cli;

struct RenderOptions
{
  std::string Scene;
  std::string Out = "sdftrace.png";
  std::string Depth;
  int Size[2] = { 0, 0 };
  std::vector<double> Camera;
  bool HaveBounds = false;
  double Bounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  bool Parallel = false;
  bool HaveTime = false;
  double Time = 0.0;
  int Coloring = -1;
  bool HaveColorRange = false;
  double ColorRange[2] = { 0.0, 0.0 };
  int Shadows = -1; // off, on (soft), soft, map, both; -1: the scene's
  bool HaveAO = false;
  bool AO = false;
  int Steps = 0;
};

// A camera VTK cannot orient: the eye on the focal point, or the view-up along the view.
bool CheckCamera(const OptionParser& p, const std::vector<double>& c, int& status)
{
  if (c.empty())
  {
    return true;
  }
  const double d[3] = { c[3] - c[0], c[4] - c[1], c[5] - c[2] };
  if (d[0] == 0.0 && d[1] == 0.0 && d[2] == 0.0)
  {
    status = p.Fail("--camera: the position must differ from the focal point");
    return false;
  }
  if (c.size() == 9)
  {
    const double u[3] = { c[6], c[7], c[8] };
    double cross[3];
    vtkMath::Cross(d, u, cross);
    if (!(vtkMath::Norm(cross) > 1e-9 * vtkMath::Norm(d) * vtkMath::Norm(u)))
    {
      status = p.Fail("--camera: the view-up must not be zero or parallel to the view direction");
      return false;
    }
  }
  return true;
}

// false when the command is over (help printed, or a usage error): status says how.
bool ParseRenderOptions(int argc, char** argv, RenderOptions& o, int& status)
{
  OptionParser p("render",
    "Renders a scene offscreen to a PNG image (and its window depth to a .vti image), through "
    "VTK's own window factory. Options given override the scene file's.");
  p.Positional("SCENE.json", &o.Scene, "the scene (default: the embedded default scene)");
  p.Integers("--size", "W H", 2, o.Size, "window size in pixels (default: the scene's)")
    .Range(1, 16384);
  p.Numbers("--camera", "PX PY PZ FX FY FZ [UX UY UZ]", { 6, 9 }, &o.Camera,
    "camera position, focal point and optionally view-up");
  p.Numbers("--bounds", "X0 X1 Y0 Y1 Z0 Z1", 6, o.Bounds,
     "the box to trace (default: the SDF's bounds; for an unbounded SDF, the view)")
    .Seen(&o.HaveBounds);
  p.Flag("--parallel", &o.Parallel, "parallel projection, framing what the perspective view shows");
  p.Number("--time", "T", &o.Time, "scene time (animated parameters)").Seen(&o.HaveTime);
  p.Choice("--coloring", { "solid", "nodes", "steps" }, &o.Coloring,
    "surface colours, per-node colours or a heat map of the tracing steps");
  p.Numbers("--color-range", "MIN MAX", 2, o.ColorRange,
     "the steps mapped to the ends of the colour map (default: the scene's scalarRange when "
     "the scene colours by steps itself, else 0 to the step cap)")
    .Seen(&o.HaveColorRange);
  p.Choice("--shadows", { "off", "on", "soft", "map", "both" }, &o.Shadows,
    "soft shadows traced through the SDF (on = soft), VTK shadow maps across the SDF and "
    "the props (map), or both");
  p.Switch("--ao", &o.AO, "ambient occlusion").Seen(&o.HaveAO);
  p.Integer("--steps", "N", &o.Steps, "sphere-tracing step cap").Range(1, 100000);
  p.String("--out", "image.png", &o.Out, "the PNG image (default: sdftrace.png)").NonEmpty();
  p.String("--depth", "depth.vti", &o.Depth,
     "also a .vti image of the window depth (\"Depth\", in [0, 1]), the eye-space depth "
     "(\"EyeDepth\", NaN where nothing was hit) and the camera as field data")
    .NonEmpty();
  if (!p.Parse(argc, argv, status) || (o.HaveBounds && !p.CheckBox("--bounds", o.Bounds, status)))
  {
    return false;
  }
  if (o.HaveColorRange && !(o.ColorRange[0] < o.ColorRange[1]))
  {
    status = p.Fail("--color-range: MIN must be below MAX");
    return false;
  }
  std::string ext = std::filesystem::path(o.Depth).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!o.Depth.empty() && ext != ".vti")
  {
    // Float arrays and the camera beside them: only a VTK image file holds them all.
    status = p.Fail("--depth writes a .vti image, not '" + o.Depth + "'");
    return false;
  }
  return CheckCamera(p, o.Camera, status);
}

// The options given override what the importer set from the scene.
void ApplyRenderOptions(vtkSDFSceneImporter* importer, vtkRenderer* ren, const RenderOptions& o)
{
  vtkSDFMapper* mapper = importer->GetSDFMapper();
  if (o.Coloring >= 0)
  {
    if (o.Coloring != mapper->GetColoringMode())
    {
      // The scene's range is meant for its own mode: the new mode takes the mapper's default.
      mapper->SetColorRange(0.0, 0.0);
    }
    mapper->SetColoringMode(o.Coloring);
  }
  if (o.HaveColorRange)
  {
    mapper->SetColorRange(o.ColorRange);
  }
  if (o.HaveBounds)
  {
    mapper->SetProxyBounds(o.Bounds);
  }
  if (o.Shadows >= 0)
  {
    mapper->SetShadows(o.Shadows == 1 || o.Shadows == 2 || o.Shadows == 4);
    const bool maps = o.Shadows >= 3;
    if (maps && !vtkSDFSceneImporter::UsesShadowMaps(ren))
    {
      vtkSDFSceneImporter::UseShadowMaps(ren, importer->GetShadowMapResolution());
    }
    else if (!maps && vtkSDFSceneImporter::UsesShadowMaps(ren))
    {
      ren->SetPass(nullptr);
    }
  }
  if (o.HaveAO)
  {
    mapper->SetAmbientOcclusion(o.AO);
  }
  if (o.Steps > 0)
  {
    mapper->SetMaximumSteps(o.Steps);
  }
}

// The importer has set the scene's camera, its parallel scale included.
void ApplyCamera(vtkCamera* cam, vtkSDFSceneImporter* importer, const RenderOptions& o)
{
  const bool sceneParallel = cam->GetParallelProjection() != 0;
  const std::vector<double>& c = o.Camera;
  if (!c.empty())
  {
    cam->SetPosition(c[0], c[1], c[2]);
    cam->SetFocalPoint(c[3], c[4], c[5]);
    if (c.size() == 9)
    {
      cam->SetViewUp(c[6], c[7], c[8]);
    }
  }
  if (o.Parallel)
  {
    cam->ParallelProjectionOn();
    if (!sceneParallel && !importer->GetCameraParallelScaleGiven())
    {
      // Frame the same region the perspective view showed at the focal distance.
      cam->SetParallelScale(cam->GetDistance() * std::tan(cam->GetViewAngle() * M_PI / 360.0));
    }
  }
}

void AddFieldArray(vtkFieldData* fd, const char* name, const double* values, int n)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(n);
  a->InsertNextTuple(values);
  fd->AddArray(a);
}

void AddFieldArray(vtkFieldData* fd, const char* name, const int* values, int n)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(n);
  a->InsertNextTypedTuple(values);
  fd->AddArray(a);
}

// The camera that rendered the image, named as the scene file's camera keys.
void AddCamera(vtkFieldData* fd, vtkCamera* cam, const int size[2])
{
  AddFieldArray(fd, "CameraPosition", cam->GetPosition(), 3);
  AddFieldArray(fd, "CameraFocalPoint", cam->GetFocalPoint(), 3);
  AddFieldArray(fd, "CameraViewUp", cam->GetViewUp(), 3);
  const double angle = cam->GetViewAngle();
  AddFieldArray(fd, "CameraViewAngle", &angle, 1);
  const int parallel = cam->GetParallelProjection();
  AddFieldArray(fd, "CameraParallelProjection", &parallel, 1);
  const double scale = cam->GetParallelScale();
  AddFieldArray(fd, "CameraParallelScale", &scale, 1);
  AddFieldArray(fd, "CameraClippingRange", cam->GetClippingRange(), 2);
  AddFieldArray(fd, "WindowSize", size, 2);
}

// Eye-space depth (-z in view coordinates: the distance from the eye along the view
// direction) of each window depth, inverted through the camera's own projection matrix,
// so perspective and parallel views, and the clipping range of the render, need no cases.
// NaN where the depth is 1: nothing was drawn there.
vtkSmartPointer<vtkFloatArray> EyeDepth(vtkFloatArray* depth, vtkCamera* cam, const int size[2])
{
  vtkMatrix4x4* p =
    cam->GetProjectionTransformMatrix(static_cast<double>(size[0]) / size[1], -1.0, 1.0);
  const double p22 = p->GetElement(2, 2), p23 = p->GetElement(2, 3);
  const double p32 = p->GetElement(3, 2), p33 = p->GetElement(3, 3);
  auto eye = vtkSmartPointer<vtkFloatArray>::New();
  eye->SetName("EyeDepth");
  eye->SetNumberOfTuples(depth->GetNumberOfTuples());
  for (vtkIdType i = 0; i < depth->GetNumberOfTuples(); ++i)
  {
    const double d = depth->GetValue(i);
    if (d >= 1.0)
    {
      eye->SetValue(i, std::numeric_limits<float>::quiet_NaN());
      continue;
    }
    // Window depth in [0, 1] to NDC z in [-1, 1]; then solve
    // zNDC = (p22 z + p23) / (p32 z + p33) for the view-space z on the axis of the pixel.
    const double zNDC = 2.0 * d - 1.0;
    const double z = (p23 - zNDC * p33) / (zNDC * p32 - p22);
    eye->SetValue(i, static_cast<float>(-z));
  }
  return eye;
}

bool WriteDepth(vtkRenderWindow* win, vtkCamera* cam, const int size[2], const std::string& path,
  ErrorCounter& errors)
{
  vtkNew<vtkFloatArray> z;
  win->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, z);
  z->SetName("Depth");
  vtkNew<vtkImageData> image;
  image->SetDimensions(size[0], size[1], 1);
  image->GetPointData()->SetScalars(z);
  image->GetPointData()->AddArray(EyeDepth(z, cam, size));
  AddCamera(image->GetFieldData(), cam, size);
  return WriteImageData(image, path, errors);
}
}

//------------------------------------------------------------------------------
// `render` once its options are read.
static int RunRender(RenderOptions& o)
{
  vtkSmartPointer<vtkSDFScene> scene = LoadSceneOrDefault(o.Scene, o.HaveTime, o.Time);
  if (!scene)
  {
    return 1;
  }

  ErrorCounter errors;
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->AddRenderer(ren);
  vtkSmartPointer<vtkSDFSceneImporter> importer = ImportScene(scene, win);
  if (!importer)
  {
    return 1;
  }
  errors.Watch(importer->GetSDFMapper());
  ApplyRenderOptions(importer, ren, o);
  // Nothing edits the scene here: its constants can be compiled into the shader.
  importer->GetSDFMapper()->InlineConstantsOn();
  if (o.Size[0] != 0)
  {
    win->SetSize(o.Size[0], o.Size[1]);
  }
  const int size[2] = { win->GetSize()[0], win->GetSize()[1] };
  ApplyCamera(ren->GetActiveCamera(), importer, o);
  ren->ResetCameraClippingRange();
  win->Render();
  if (errors.Count)
  {
    return 1;
  }

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  if (!WriteAtomically(png.Get(), o.Out, errors))
  {
    return 1;
  }
  std::cout << "sdftrace: wrote " << o.Out << " (" << size[0] << "x" << size[1] << ")\n";
  if (!o.Depth.empty())
  {
    if (!WriteDepth(win, ren->GetActiveCamera(), size, o.Depth, errors))
    {
      return 1;
    }
    std::cout << "sdftrace: wrote " << o.Depth << " (window depth, eye depth and camera)\n";
  }
  return 0;
}

//------------------------------------------------------------------------------
int RenderCommand(int argc, char** argv)
{
  return RunWithOptions(argc, argv, ParseRenderOptions, RunRender);
}
