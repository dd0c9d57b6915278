// Soft shadows and ambient occlusion traced through the SDF change nothing where they
// must change nothing: a convex object cannot shadow or occlude itself, so with both on,
// every pixel facing the light (n . l > 0.3) is as bright as without them, for exact
// distances (sphere, rounded box) and for fields that are not distances (one blob, an
// ellipsoid's bound, a sphere through a non-uniform scale), whose small values must not
// read as nearby occluders.
#include "SDFRenderTestUtilities.h"

#include "vtkLight.h"
#include "vtkSDFBlobs.h"
#include "vtkSDFEllipsoid.h"
#include "vtkSDFNonUniformScale.h"

#include <cmath>

namespace
{
using namespace sdftest;

constexpr int Size = 200;

/** A picture of `sdf` lit by one directional scene light, shading switched on or off. */
struct Shot
{
  RGBImage Image;
  std::vector<float> Depth;
};

Shot Render(
  vtkSDFNode* sdf, bool shadows, bool occlusion, const double eye[3], const double light[3])
{
  auto win = MakeWindow(Size, Size);
  auto ren = AddRenderer(win);
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(sdf, &mapper);
  mapper->SetShadows(shadows);
  mapper->SetAmbientOcclusion(occlusion);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(1.0, 1.0, 1.0);
  p->SetAmbient(0.0);
  p->SetDiffuse(1.0);
  p->SetSpecular(0.0);
  ren->AddActor(actor);
  ren->SetAutomaticLightCreation(false);
  vtkNew<vtkLight> l;
  l->SetLightTypeToSceneLight();
  l->SetPositional(false);
  l->SetPosition(light[0], light[1], light[2]);
  l->SetFocalPoint(0.0, 0.0, 0.0);
  ren->AddLight(l);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(eye[0], eye[1], eye[2]);
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  ren->ResetCamera();
  win->Render();
  return { GrabRGB(win), GrabDepth(win) };
}

/** Whether pixel (i, j) and its 8 neighbours all show the surface. */
bool Interior(const Shot& s, int i, int j)
{
  for (int dj = -1; dj <= 1; ++dj)
  {
    for (int di = -1; di <= 1; ++di)
    {
      const int x = i + di, y = j + dj;
      if (x < 0 || y < 0 || x >= Size || y >= Size || s.Depth[y * Size + x] >= 1.0f)
      {
        return false;
      }
    }
  }
  return true;
}

struct Unchanged
{
  size_t Checked = 0;
  size_t Darker = 0;
  int Largest = 0;
};

/** Pixels bright without shading (n . l > 0.3) that shadows or occlusion darken. */
Unchanged CompareLitSide(const Shot& on, const Shot& off)
{
  Unchanged u;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const int plain = off.Image.At(i, j)[0];
      if (!Interior(off, i, j) || plain < 0.3 * 255)
      {
        continue;
      }
      ++u.Checked;
      const int diff = plain - on.Image.At(i, j)[0];
      u.Largest = std::max(u.Largest, diff);
      u.Darker += diff > 3;
    }
  }
  return u;
}

vtkSmartPointer<vtkSDFNode> RoundedBox()
{
  auto rb = vtkSmartPointer<vtkSDFRoundedBox>::New();
  rb->SetCenter(0, 0, 0);
  rb->SetSize(0.9, 0.6, 0.7);
  rb->SetRadius(0.2);
  return rb;
}

vtkSmartPointer<vtkSDFNode> OneBlob()
{
  auto blobs = vtkSmartPointer<vtkSDFBlobs>::New();
  blobs->SetThreshold(-0.36);
  blobs->AddCenter(0.0, 0.0, 0.0);
  return blobs;
}

vtkSmartPointer<vtkSDFNode> Ellipsoid()
{
  auto e = vtkSmartPointer<vtkSDFEllipsoid>::New();
  e->SetCenter(0, 0, 0);
  e->SetRadii(0.9, 0.5, 0.6);
  return e;
}

vtkSmartPointer<vtkSDFNode> ScaledSphere()
{
  auto s = vtkSmartPointer<vtkSDFNonUniformScale>::New();
  s->SetFactors(1.6, 0.8, 1.0);
  s->AddChild(SphereScene(0.5));
  return s;
}

using SDFMapperShading = RenderTest;

void ExpectUnshadowed(vtkSDFNode* sdf, const char* name)
{
  const double eye[3] = { 1.0, 0.8, 3.0 };
  const double light[3] = { 1.0, 2.0, 1.5 };
  const Shot off = Render(sdf, false, false, eye, light);
  const Shot on = Render(sdf, true, true, eye, light);
  WritePNG(on.Image, std::string("SDFMapperShading_") + name);
  const Unchanged u = CompareLitSide(on, off);
  EXPECT_GT(u.Checked, 2000u) << name;
  EXPECT_EQ(u.Darker, 0u) << name << ": " << u.Darker << " of " << u.Checked
                          << " lit pixels darker than 3 levels, largest " << u.Largest;
}
}

TEST_F(SDFMapperShading, ConvexExactSurfacesDoNotShadowThemselves)
{
  ExpectUnshadowed(SphereScene(0.8), "Sphere");
  ExpectUnshadowed(RoundedBox(), "RoundedBox");
}

TEST_F(SDFMapperShading, ConvexBoundsDoNotShadowThemselves)
{
  ExpectUnshadowed(OneBlob(), "Blob");
  ExpectUnshadowed(Ellipsoid(), "Ellipsoid");
  ExpectUnshadowed(ScaledSphere(), "ScaledSphere");
}
