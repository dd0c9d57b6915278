// CPU/GPU agreement: vtkSDFMapper's depth buffer against a CPU sphere trace of the same
// scene through the same camera (SDFCPUTracer.h), pixel by pixel.
//
// A pixel agrees when both miss, or both hit at eye distances within
// DepthTolerance * (diagonal of the actor's bounds). With llvmpipe the two traces agree
// to about 2e-5 (largest error over all scenes, about 5e-6 of the diagonal), from float
// rounding and the 24-bit depth buffer; the tolerance, 2.5e-4 of the diagonal, leaves
// room for a GPU's faster, less exact sin/cos/sqrt while catching a surface moved by a
// tenth of a pixel. The 0.5 % of pixels allowed to differ are for silhouettes, where a
// grazing ray's hit or miss is decided by rounding (llvmpipe: none differ).
//
// Each scene is also traced by the independent reference of SDFCPUTracer (plain sphere
// tracing to 1e-3 of a pixel footprint, then bisection): at >= 99.5 % of the pixel
// centres both hit or both miss, and where both hit the rendered point lies within 0.05
// pixel footprints of the reference's along the surface normal. This checks where
// silhouettes are: a tracer that counts a near miss as a hit grows them by up to half a
// pixel, and a blob field divided by a global bound by much more.
#include "SDFCPUTracer.h"
#include "SDFRenderTestUtilities.h"

#include "vtkMatrix4x4.h"

#include <array>

#include <functional>
#include <sstream>

namespace
{
using namespace sdftest;

constexpr double MinimumAgreement = 0.995;
constexpr double DepthTolerance = 2.5e-4;
constexpr double SurfaceTolerance = 0.05; // pixel footprints

struct Agreement
{
  size_t Pixels = 0;
  size_t Agree = 0;
  size_t HitsGPU = 0;
  size_t HitsCPU = 0;
  size_t HitMismatch = 0;
  size_t DepthMismatch = 0;
  double MaxDepthError = 0.0; // over pixels both hit
  double Fraction() const { return this->Pixels ? double(this->Agree) / this->Pixels : 0.0; }
};

std::ostream& operator<<(std::ostream& os, const Agreement& a)
{
  return os << a.Agree << " of " << a.Pixels << " pixels agree (" << 100.0 * a.Fraction()
            << " %); hits GPU " << a.HitsGPU << ", CPU " << a.HitsCPU << "; hit/miss differ at "
            << a.HitMismatch << ", depth differs at " << a.DepthMismatch
            << "; largest eye-distance error where both hit " << a.MaxDepthError;
}

Agreement CompareDepth(
  vtkRenderer* ren, const std::vector<float>& gpu, const CPUTraceImage& cpu, double tolerance)
{
  Agreement a;
  a.Pixels = gpu.size();
  for (int j = 0; j < cpu.Height; ++j)
  {
    for (int i = 0; i < cpu.Width; ++i)
    {
      const size_t idx = static_cast<size_t>(j) * cpu.Width + i;
      const bool g = gpu[idx] < 1.0f;
      const bool c = cpu.Depth[idx] < 1.0f;
      a.HitsGPU += g;
      a.HitsCPU += c;
      if (g != c)
      {
        ++a.HitMismatch;
        continue;
      }
      if (!g)
      {
        ++a.Agree;
        continue;
      }
      const double err = std::abs(SDFCPUTracer::EyeDistance(ren, i, j, gpu[idx]) -
        SDFCPUTracer::EyeDistance(ren, i, j, cpu.Depth[idx]));
      a.MaxDepthError = std::max(a.MaxDepthError, err);
      if (err <= tolerance)
      {
        ++a.Agree;
      }
      else
      {
        ++a.DepthMismatch;
      }
    }
  }
  return a;
}

/** Pixel-centre agreement with the reference tracer; offsets in pixel footprints. */
struct ReferenceAgreement
{
  size_t Pixels = 0;
  size_t Agree = 0;
  size_t HitsGPU = 0;
  size_t HitsReference = 0;
  double MaxOffset = 0.0; // along the normal, where both hit
  double Fraction() const { return this->Pixels ? double(this->Agree) / this->Pixels : 0.0; }
};

std::ostream& operator<<(std::ostream& os, const ReferenceAgreement& a)
{
  return os << a.Agree << " of " << a.Pixels << " pixel centres agree with the reference ("
            << 100.0 * a.Fraction() << " %); hits GPU " << a.HitsGPU << ", reference "
            << a.HitsReference << "; largest offset along the normal " << a.MaxOffset
            << " pixel footprints";
}

/** World position of window depth `depth` at pixel (i, j) of `ren`'s viewport. */
std::array<double, 3> Unproject(vtkRenderer* ren, int i, int j, double depth)
{
  int w, h, x0, y0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  vtkNew<vtkMatrix4x4> clipToWorld;
  vtkMatrix4x4::Invert(ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
                         ren->GetTiledAspectRatio(), -1, 1),
    clipToWorld);
  double ndc[4] = { 2.0 * (i + 0.5) / w - 1.0, 2.0 * (j + 0.5) / h - 1.0, 2.0 * depth - 1.0, 1.0 };
  double wc[4];
  clipToWorld->MultiplyPoint(ndc, wc);
  return { wc[0] / wc[3], wc[1] / wc[3], wc[2] / wc[3] };
}

ReferenceAgreement CompareWithReference(vtkRenderer* ren, vtkSDFNode* sdf, vtkMatrix4x4* model,
  const std::vector<float>& gpu, const CPUTraceImage& ref)
{
  vtkNew<vtkMatrix4x4> worldToModel;
  vtkMatrix4x4::Invert(model, worldToModel);
  auto valueWC = [&](const std::array<double, 3>& x)
  {
    double wc[4] = { x[0], x[1], x[2], 1.0 };
    double mc[4];
    worldToModel->MultiplyPoint(wc, mc);
    return static_cast<double>(sdf->Evaluate(glm::vec3(mc[0], mc[1], mc[2])));
  };
  vtkCamera* cam = ren->GetActiveCamera();
  const double pixel = 2.0 / ref.Height *
    (cam->GetParallelProjection() ? cam->GetParallelScale()
                                  : std::tan(vtkMath::RadiansFromDegrees(cam->GetViewAngle()) / 2));
  ReferenceAgreement a;
  a.Pixels = gpu.size();
  for (int j = 0; j < ref.Height; ++j)
  {
    for (int i = 0; i < ref.Width; ++i)
    {
      const size_t idx = static_cast<size_t>(j) * ref.Width + i;
      const bool g = gpu[idx] < 1.0f;
      const bool r = ref.Depth[idx] < 1.0f;
      a.HitsGPU += g;
      a.HitsReference += r;
      if (g != r)
      {
        continue;
      }
      if (!g)
      {
        ++a.Agree;
        continue;
      }
      // The offset of the rendered point from the reference's along the surface normal
      // there (central differences of the field in world coordinates).
      const std::array<double, 3> p = Unproject(ren, i, j, gpu[idx]);
      const std::array<double, 3>& q = ref.HitWC[idx];
      const double dist = SDFCPUTracer::EyeDistance(ren, i, j, ref.Depth[idx]);
      const double footprint = cam->GetParallelProjection() ? pixel : pixel * dist;
      const double hgrad = 1e-2 * footprint;
      double n[3], len = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        std::array<double, 3> hi = q, lo = q;
        hi[k] += hgrad;
        lo[k] -= hgrad;
        n[k] = valueWC(hi) - valueWC(lo);
        len += n[k] * n[k];
      }
      len = std::sqrt(len);
      double offset = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        offset += (p[k] - q[k]) * (len > 0.0 ? n[k] / len : 0.0);
      }
      offset = std::abs(offset) / footprint;
      a.MaxOffset = std::max(a.MaxOffset, offset);
      if (offset <= SurfaceTolerance)
      {
        ++a.Agree;
      }
    }
  }
  return a;
}

using SDFMapperDepth = RenderTest;

/**
 * Renders `scene` (GPU) and traces `reference` (CPU, mirroring the shader and as the
 * reference) through the camera that `setup` leaves (after ResetCamera); returns both
 * agreements. `actorSetup` may move the actor.
 */
struct Agreements
{
  Agreement Mirror;
  ReferenceAgreement Reference;
};

Agreements RenderAndTrace(vtkSDFNode* scene, vtkSDFNode* reference, bool parallel,
  const std::function<void(vtkRenderer*, vtkCamera*)>& setup,
  const std::function<void(vtkActor*)>& actorSetup, const std::string& name)
{
  auto win = MakeWindow(200, 200);
  auto ren = AddRenderer(win);
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(scene, &mapper);
  if (actorSetup)
  {
    actorSetup(actor);
  }
  ren->AddActor(actor);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetParallelProjection(parallel);
  ren->ResetCamera();
  cam->Azimuth(30.0);
  cam->Elevation(20.0);
  cam->OrthogonalizeViewUp();
  if (setup)
  {
    setup(ren, cam);
  }
  ren->ResetCameraClippingRange();
  win->Render();
  WritePNG(GrabRGB(win), "SDFMapperDepth_" + name);
  const std::vector<float> gpu = GrabDepth(win);

  CPUTraceOptions opts;
  opts.MaximumSteps = mapper->GetMaximumSteps();
  opts.PixelTolerance = mapper->GetPixelTolerance();
  const CPUTraceImage cpu = SDFCPUTracer::Trace(reference, ren, actor->GetMatrix(), opts);
  if (scene == reference)
  {
    EXPECT_DOUBLE_EQ(mapper->GetLastLipschitz(), reference->GetLipschitz());
  }
  CPUTraceOptions refOpts;
  refOpts.Reference = true;
  refOpts.PixelTolerance = 1e-3;
  refOpts.MaximumSteps = 200000;
  const CPUTraceImage ref = SDFCPUTracer::Trace(reference, ren, actor->GetMatrix(), refOpts);

  double b[6];
  actor->GetBounds(b);
  const double diag = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  return { CompareDepth(ren, gpu, cpu, DepthTolerance * diag),
    CompareWithReference(ren, reference, actor->GetMatrix(), gpu, ref) };
}

void ExpectAgreement(const Agreements& both)
{
  const Agreement& a = both.Mirror;
  // An empty picture on both sides would agree trivially.
  EXPECT_GT(a.HitsCPU, a.Pixels / 50) << a;
  EXPECT_GE(a.Fraction(), MinimumAgreement) << a;
  const ReferenceAgreement& r = both.Reference;
  EXPECT_GT(r.HitsReference, r.Pixels / 50) << r;
  EXPECT_GE(r.Fraction(), MinimumAgreement) << r;
}

std::ostream& operator<<(std::ostream& os, const Agreements& a)
{
  return os << a.Mirror << "\n  " << a.Reference;
}

/** Renders and traces `scene` through the default camera; expects agreement. */
void CheckScene(vtkSDFNode* scene, bool parallel, const std::string& name,
  const std::function<void(vtkActor*)>& actorSetup = nullptr)
{
  const Agreements a = RenderAndTrace(scene, scene, parallel, nullptr, actorSetup, name);
  ExpectAgreement(a);
  std::cout << name << ": " << a << "\n";
}

TEST_F(SDFMapperDepth, SpherePerspective)
{
  CheckScene(SphereScene(), false, "SpherePerspective");
}

TEST_F(SDFMapperDepth, SphereParallel)
{
  CheckScene(SphereScene(), true, "SphereParallel");
}

TEST_F(SDFMapperDepth, CSGPerspective)
{
  CheckScene(CSGScene(), false, "CSGPerspective");
}

TEST_F(SDFMapperDepth, CSGParallel)
{
  CheckScene(CSGScene(), true, "CSGParallel");
}

TEST_F(SDFMapperDepth, TwistPerspective)
{
  CheckScene(TwistScene(), false, "TwistPerspective");
}

TEST_F(SDFMapperDepth, TwistParallel)
{
  CheckScene(TwistScene(), true, "TwistParallel");
}

TEST_F(SDFMapperDepth, BlendPerspective)
{
  CheckScene(BlendScene(), false, "BlendPerspective");
}

TEST_F(SDFMapperDepth, BlendParallel)
{
  CheckScene(BlendScene(), true, "BlendParallel");
}

// 200 spheres as a data-driven run (a BVH over a data texture, vtkSDFFoldNode).
TEST_F(SDFMapperDepth, WideSpheresPerspective)
{
  auto cloud = SphereCloud(200, 0.25, 16);
  ASSERT_EQ(cloud->GetNumberOfDataDrivenChildren(), 200);
  CheckScene(cloud, false, "WideSpheresPerspective");
}

TEST_F(SDFMapperDepth, BlobsPerspective)
{
  CheckScene(BlobsScene(), false, "BlobsPerspective");
}

TEST_F(SDFMapperDepth, BlobsParallel)
{
  CheckScene(BlobsScene(), true, "BlobsParallel");
}

// Small blobs (threshold -0.01: alone, each a sphere of radius 0.1) whose field value is
// far below the distance: rendered at their true size, as the reference's zero crossing.
vtkSmartPointer<vtkSDFNode> SmallBlobsScene()
{
  auto blobs = vtkSmartPointer<vtkSDFBlobs>::New();
  blobs->SetThreshold(-0.01);
  const double centres[6][3] = { { -0.8, 0.0, 0.0 }, { -0.35, 0.3, 0.1 }, { 0.0, -0.2, -0.3 },
    { 0.4, 0.4, 0.2 }, { 0.75, -0.1, 0.0 }, { 0.82, 0.02, 0.05 } };
  for (const auto& c : centres)
  {
    blobs->AddCenter(c[0], c[1], c[2]);
  }
  return blobs;
}

TEST_F(SDFMapperDepth, SmallBlobsPerspective)
{
  CheckScene(SmallBlobsScene(), false, "SmallBlobsPerspective");
}

TEST_F(SDFMapperDepth, SmallBlobsParallel)
{
  CheckScene(SmallBlobsScene(), true, "SmallBlobsParallel");
}

// The actor's matrix (translation, rotation, non-uniform scale) must reach the tracer.
void MoveActor(vtkActor* a)
{
  a->SetPosition(0.3, -0.2, 0.1);
  a->RotateY(35.0);
  a->RotateX(-20.0);
  a->SetScale(1.4, 0.8, 1.1);
}

TEST_F(SDFMapperDepth, TransformedActorPerspective)
{
  CheckScene(TwistScene(), false, "TransformedPerspective", MoveActor);
}

TEST_F(SDFMapperDepth, TransformedActorParallel)
{
  CheckScene(TwistScene(), true, "TransformedParallel", MoveActor);
}

// The camera inside the proxy box (but outside the surface): the ray must start at the
// near plane, not at the box's (culled) front faces.
TEST_F(SDFMapperDepth, CameraInsideBounds)
{
  auto scene = TwistScene();
  double b[6];
  scene->ComputeBounds(b);
  const double eye[3] = { 0.7, 0.5, 0.7 };
  ASSERT_TRUE(eye[0] < b[1] && eye[1] < b[3] && eye[2] < b[5]) << "the eye must be in the box";
  double p[3] = { eye[0], eye[1], eye[2] };
  ASSERT_GT(scene->EvaluateFunction(p), 0.1) << "the eye must be outside the surface";
  auto inside = [&](vtkRenderer*, vtkCamera* cam)
  {
    cam->SetPosition(eye[0], eye[1], eye[2]);
    cam->SetFocalPoint(0.0, 0.0, 0.0);
    cam->SetViewUp(0.0, 1.0, 0.0);
    cam->SetViewAngle(70.0);
  };
  const Agreements a = RenderAndTrace(scene, scene, false, inside, nullptr, "CameraInside");
  ExpectAgreement(a);
  std::cout << a << "\n";
}

// Negative controls: the comparison detects a slightly different surface (a 0.3 % larger
// sphere: every depth is off by 0.003, about three tolerances) and a different twist rate.
TEST_F(SDFMapperDepth, DetectsDifferentScene)
{
  auto rendered = SphereScene(1.0);
  auto other = SphereScene(1.003);
  const Agreements a = RenderAndTrace(rendered, other, false, nullptr, nullptr, "ControlSphere");
  EXPECT_LT(a.Mirror.Fraction(), MinimumAgreement) << a;

  auto twisted = TwistScene(1.2);
  auto lessTwisted = TwistScene(1.0);
  const Agreements b =
    RenderAndTrace(twisted, lessTwisted, false, nullptr, nullptr, "ControlTwist");
  EXPECT_LT(b.Mirror.Fraction(), MinimumAgreement) << b;
  EXPECT_LT(b.Reference.Fraction(), MinimumAgreement) << b;

  // A silhouette half a pixel too large (a near miss counted as a hit) fails the
  // reference's test: the sphere rendered against a reference sphere smaller by half a
  // pixel footprint (about 0.0067 at this distance) disagrees along its outline.
  auto smaller = SphereScene(1.0 - 0.0067);
  const Agreements c = RenderAndTrace(rendered, smaller, true, nullptr, nullptr, "ControlGrown");
  EXPECT_LT(c.Reference.Fraction(), MinimumAgreement) << c;
}
}
