// Soft shadows and ambient occlusion traced through the SDF change nothing where they
// must change nothing: a convex object cannot shadow or occlude itself, so with both on,
// every pixel facing the light (n . l > 0.3) is as bright as without them, for exact
// distances (sphere, rounded box) and for fields that are not distances (one blob, an
// ellipsoid's bound, a sphere through a non-uniform scale), whose small values must not
// read as nearby occluders.
//
// And where they do shade a smooth surface, the shading is smooth: the twisted column of
// Examples/scenes/twist.json shades itself under a grazing light, and the shadow factor
// (the image with shadows over the image without) must not form one-pixel ridges, the
// striations of a shadow ray whose samples alias with its closest approach (its steps are
// capped at a fifth of the distance travelled for that).
#include "SDFRenderTestUtilities.h"

#include "vtkLight.h"
#include "vtkSDFBlobs.h"
#include "vtkSDFEllipsoid.h"
#include "vtkSDFNonUniformScale.h"
#include "vtkSDFSmoothBoolean.h"
#include "vtkSDFTranslate.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <initializer_list>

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

Shot Render(vtkSDFNode* sdf, bool shadows, bool occlusion, const double eye[3],
  const double light[3], bool headlight = false)
{
  SDFView view(sdf, Size);
  vtkRenderWindow* win = view.Window;
  vtkRenderer* ren = view.Renderer;
  view.Mapper->SetShadows(shadows);
  view.Mapper->SetAmbientOcclusion(occlusion);
  vtkProperty* p = view.Actor->GetProperty();
  p->SetColor(1.0, 1.0, 1.0);
  p->SetAmbient(0.0);
  p->SetDiffuse(1.0);
  p->SetSpecular(0.0);
  ren->SetAutomaticLightCreation(false);
  vtkNew<vtkLight> l;
  if (headlight)
  {
    l->SetLightTypeToHeadlight();
  }
  else
  {
    l->SetLightTypeToSceneLight();
  }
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

/**
 * Interior pixels at least `brightest` of full brightness without shading (0.3: those
 * with n . l > 0.3) that shadows or occlusion darken by more than `levels`.
 */
Unchanged CompareLitSide(const Shot& on, const Shot& off, double brightest = 0.3, int levels = 3)
{
  Unchanged u;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const int plain = off.Image.At(i, j)[0];
      if (!Interior(off, i, j) || plain < brightest * 255)
      {
        continue;
      }
      ++u.Checked;
      const int diff = plain - on.Image.At(i, j)[0];
      u.Largest = std::max(u.Largest, diff);
      u.Darker += diff > levels;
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

vtkSmartPointer<vtkSDFNode> Blobs(double threshold, std::initializer_list<glm::dvec3> centres)
{
  auto blobs = vtkSmartPointer<vtkSDFBlobs>::New();
  blobs->SetThreshold(threshold);
  for (const glm::dvec3& c : centres)
  {
    blobs->AddCenter(c.x, c.y, c.z);
  }
  return blobs;
}

vtkSmartPointer<vtkSDFNode> OneBlob()
{
  return Blobs(-0.36, { { 0.0, 0.0, 0.0 } });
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

/**
 * Interior pixels where the shadow factor is a local extremum along a row or a column by
 * more than `step` against both neighbours, over the interior pixels checked.
 */
double RidgeFraction(const Shot& on, const Shot& off, double step, size_t* checkedOut)
{
  auto factor = [&](int i, int j)
  {
    const double plain = off.Image.At(i, j)[0];
    return plain < 40.0 ? -1.0 : on.Image.At(i, j)[0] / plain;
  };
  auto ridge = [step](double a, double l, double r)
  { return (a - l > step && a - r > step) || (l - a > step && r - a > step); };
  size_t checked = 0, ridges = 0;
  for (int j = 1; j < Size - 1; ++j)
  {
    for (int i = 1; i < Size - 1; ++i)
    {
      const double c = factor(i, j);
      const double l = factor(i - 1, j), r = factor(i + 1, j);
      const double d = factor(i, j - 1), u = factor(i, j + 1);
      if (!Interior(off, i, j) || c < 0 || l < 0 || r < 0 || d < 0 || u < 0)
      {
        continue;
      }
      ++checked;
      ridges += ridge(c, l, r) || ridge(c, d, u);
    }
  }
  *checkedOut = checked;
  return checked ? double(ridges) / checked : 1.0;
}

/** The blob cluster of Examples/scenes/blobs.json at time 0. */
vtkSmartPointer<vtkSDFNode> BlobCluster()
{
  return Blobs(-1.0, { { -0.6, 0.0, 0.0 }, { 0.6, 0.0, 0.0 }, { 0.0, 1.0, 0.0 } });
}

/** The twisted column of Examples/scenes/twist.json (time 1.2), with the ball on top. */
vtkSmartPointer<vtkSDFNode> TwistedColumn()
{
  auto box = vtkSmartPointer<vtkSDFBox>::New();
  box->SetCenter(0, 0, 0);
  box->SetSize(0.5, 3.0, 1.5);
  auto twist = vtkSmartPointer<vtkSDFTwist>::New();
  twist->SetRate(0.6 * std::sin(1.2));
  twist->AddChild(box);
  auto ball = vtkSmartPointer<vtkSDFTranslate>::New();
  ball->SetOffset(0, 3.5, 0);
  ball->AddChild(SphereScene(0.8));
  auto u = vtkSmartPointer<vtkSDFSmoothBoolean>::New();
  u->SetRadius(0.3);
  u->AddChild(twist);
  u->AddChild(ball);
  return u;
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

TEST_F(SDFMapperShading, SelfShadowOfATwistedColumnHasNoStriations)
{
  auto column = TwistedColumn();
  const double eye[3] = { 7.0, 4.0, 9.0 };
  const double light[3] = { 6.0, 8.0, 4.0 };
  const Shot off = Render(column, false, false, eye, light);
  const Shot on = Render(column, true, false, eye, light);
  WritePNG(on.Image, "SDFMapperShading_Twist");
  size_t checked = 0;
  const double ridges = RidgeFraction(on, off, 0.04, &checked);
  EXPECT_GT(checked, 3000u);
  // llvmpipe: 0.62 % (a few pixels along the penumbra; 0.36 % while the twist divided its
  // value by its region's constant: its larger values now lengthen the shadow ray's
  // steps); 1.36 % when the shadow ray's steps are not capped relative to its length.
  EXPECT_LT(ridges, 8e-3) << "striations: " << 100.0 * ridges << " % of " << checked
                          << " interior pixels are one-pixel ridges of the shadow factor";
}

// A headlight shadows nothing the eye sees (vtkShadowMapPass skips it too). Traced, it
// would ring the silhouettes of a field whose value is a bound below the distance.
TEST_F(SDFMapperShading, HeadlightCastsNoShadow)
{
  auto blobs = BlobCluster();
  const double eye[3] = { 0.0, 2.0, 9.0 };
  const double light[3] = { 0.0, 0.0, 1.0 };
  const Shot off = Render(blobs, false, false, eye, light, true);
  const Shot on = Render(blobs, true, false, eye, light, true);
  const Unchanged u = CompareLitSide(on, off, 0.0, 2);
  EXPECT_GT(u.Checked, 3000u);
  EXPECT_EQ(u.Darker, 0u) << u.Darker << " of " << u.Checked << " pixels darkened by a headlight";
}
