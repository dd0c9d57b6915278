/**
 * @file   SDFCPUTracer.h
 * @brief  CPU sphere tracer of an SDF node tree through a VTK camera, mirroring
 *         vtkSDFMapper's fragment shader (Shaders/trace/sdfTraceImpl.glsl).
 *
 * The same rays (one through each pixel centre of a renderer's viewport), the same box
 * and near-plane clipping, the same stepping (step = d / L with L = GetLipschitz(), a
 * tolerance of PixelTolerance pixel footprints, the probe and secant near the surface,
 * a hit only at a sign change, refined by regula falsi, a step cap), but the nodes' C++
 * evaluation (vtkSDFNode::Evaluate) and VTK's own camera matrices
 * (vtkCamera::GetCompositeProjectionTransformMatrix), so a test comparing the result
 * with the mapper's depth buffer checks the shader's ray setup, its emitted GLSL and its
 * depth output against independent code. With Reference set it traces by plain sphere
 * tracing to a tolerance of PixelTolerance instead (give a tiny one): the reference for
 * where silhouettes and hits truly lie.
 *
 * Input: an SDF, a renderer (or a camera and an image size), the actor's
 * matrix. Output: per pixel the window depth of the hit (1 on a miss) and the step count.
 * Used by: TestSDFMapperDepth.cxx (and the benchmarks, as a CPU reference).
 */
#ifndef SDFCPUTracer_h
#define SDFCPUTracer_h

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkProp3D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFNode.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace sdftest
{

/** Tracing settings; the defaults are vtkSDFMapper's. */
struct CPUTraceOptions
{
  int MaximumSteps = 256;
  double PixelTolerance = 0.5;
  /**
   * Trace as an independent reference (plain sphere tracing to PixelTolerance, then
   * bisection) instead of mirroring the shader's loop.
   */
  bool Reference = false;
};

/** One traced viewport, rows from the bottom like vtkRenderWindow::GetZbufferData. */
struct CPUTraceImage
{
  int Width = 0;
  int Height = 0;
  std::vector<float> Depth; // window depth in [0, 1]; exactly 1 on a miss
  std::vector<int> Steps;   // steps taken by the main loop (0 when the box is missed)
  std::vector<std::array<double, 3>> HitWC; // world position of each hit

  bool Hit(int i, int j) const
  {
    return this->Depth[static_cast<size_t>(j) * this->Width + i] < 1.0f;
  }
};

class SDFCPUTracer
{
public:
  /**
   * Traces the viewport of `ren` (its active camera, its size in the window) for an SDF
   * drawn by an actor with model matrix `actorMatrix` (nullptr: identity). The proxy box
   * is the SDF's bounds padded as vtkSDFMapper pads them.
   */
  static CPUTraceImage Trace(vtkSDFNode* sdf, vtkRenderer* ren, vtkMatrix4x4* actorMatrix,
    const CPUTraceOptions& options = CPUTraceOptions())
  {
    int w, h, x0, y0;
    ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
    return Trace(sdf, ren->GetActiveCamera(), w, h, actorMatrix, options);
  }

  /** The same for a camera and an image size, without a renderer (e.g. a benchmark). */
  static CPUTraceImage Trace(vtkSDFNode* sdf, vtkCamera* cam, int w, int h,
    vtkMatrix4x4* actorMatrix, const CPUTraceOptions& options = CPUTraceOptions())
  {
    CPUTraceImage out;
    out.Width = w;
    out.Height = h;
    out.Depth.assign(static_cast<size_t>(w) * h, 1.0f);
    out.Steps.assign(static_cast<size_t>(w) * h, 0);
    out.HitWC.assign(static_cast<size_t>(w) * h, { 0.0, 0.0, 0.0 });

    sdf->Update();
    const double L = sdf->GetLipschitz();
    double box[6];
    if (!sdf->ComputeBounds(box))
    {
      return out;
    }
    // The mapper pads its proxy box by 1e-3 of the diagonal (plus 1e-6).
    const double diag = std::sqrt((box[1] - box[0]) * (box[1] - box[0]) +
      (box[3] - box[2]) * (box[3] - box[2]) + (box[5] - box[4]) * (box[5] - box[4]));
    const double pad = 1e-3 * diag + 1e-6;
    for (int i = 0; i < 3; ++i)
    {
      box[2 * i] -= pad;
      box[2 * i + 1] += pad;
    }

    const double aspect = static_cast<double>(w) / h;
    vtkNew<vtkMatrix4x4> composite; // world -> clip
    composite->DeepCopy(cam->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
    vtkNew<vtkMatrix4x4> clipToWorld;
    vtkMatrix4x4::Invert(composite, clipToWorld);
    vtkNew<vtkMatrix4x4> view; // world -> view
    view->DeepCopy(cam->GetViewTransformMatrix());
    vtkNew<vtkMatrix4x4> model; // model -> world
    if (actorMatrix)
    {
      model->DeepCopy(actorMatrix);
    }
    vtkNew<vtkMatrix4x4> mcvc;
    vtkMatrix4x4::Multiply4x4(view, model, mcvc);
    vtkNew<vtkMatrix4x4> vcmc;
    vtkMatrix4x4::Invert(mcvc, vcmc);

    const bool parallel = cam->GetParallelProjection() != 0;
    const double nearVCDist = cam->GetClippingRange()[0];
    double pixelConst = 0.0;
    double pixelSlope = 0.0;
    if (parallel)
    {
      pixelConst = 2.0 * cam->GetParallelScale() / h;
    }
    else
    {
      const double extent = cam->GetUseHorizontalViewAngle() ? w : h;
      pixelSlope = 2.0 * std::tan(vtkMath::RadiansFromDegrees(cam->GetViewAngle()) / 2.0) / extent;
    }
    pixelConst *= options.PixelTolerance;
    pixelSlope *= options.PixelTolerance;

    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        // The pixel centre on the near plane, in world and then view coordinates.
        double nearWC[4];
        PixelPoint(clipToWorld, w, h, i, j, -1.0, nearWC);
        double nearVC[4];
        view->MultiplyPoint(nearWC, nearVC);
        double oVC[4] = { 0.0, 0.0, 0.0, 1.0 };
        double dVC[4] = { 0.0, 0.0, -1.0, 0.0 };
        if (parallel)
        {
          oVC[0] = nearVC[0];
          oVC[1] = nearVC[1];
        }
        else
        {
          const double l =
            std::sqrt(nearVC[0] * nearVC[0] + nearVC[1] * nearVC[1] + nearVC[2] * nearVC[2]);
          for (int k = 0; k < 3; ++k)
          {
            dVC[k] = nearVC[k] / l;
          }
        }
        double oMC[4], dMC[4];
        vcmc->MultiplyPoint(oVC, oMC);
        vcmc->MultiplyPoint(dVC, dMC);
        const double mcPerVC = std::sqrt(dMC[0] * dMC[0] + dMC[1] * dMC[1] + dMC[2] * dMC[2]);
        for (int k = 0; k < 3; ++k)
        {
          dMC[k] /= mcPerVC;
        }

        // Slab test against the proxy box.
        double tEnter = -1e300;
        double tExit = 1e300;
        for (int k = 0; k < 3; ++k)
        {
          const double dk = std::abs(dMC[k]) < 1e-12 ? 1e-12 : dMC[k];
          double t0 = (box[2 * k] - oMC[k]) / dk;
          double t1 = (box[2 * k + 1] - oMC[k]) / dk;
          if (t0 > t1)
          {
            std::swap(t0, t1);
          }
          tEnter = std::max(tEnter, t0);
          tExit = std::min(tExit, t1);
        }
        double t = std::max(tEnter, nearVCDist / std::max(-dVC[2], 1e-6) * mcPerVC);
        const double tStart = t;
        if (t > tExit)
        {
          continue;
        }
        auto eval = [&](double s)
        {
          const glm::vec3 p(static_cast<float>(oMC[0] + s * dMC[0]),
            static_cast<float>(oMC[1] + s * dMC[1]), static_cast<float>(oMC[2] + s * dMC[2]));
          return static_cast<double>(sdf->Evaluate(p)) / L;
        };
        const auto epsAt = [&](double s)
        { return (pixelConst + s / mcPerVC * pixelSlope) * mcPerVC; };
        const RayResult ray = options.Reference
          ? TraceReference(eval, t, tExit, epsAt, options.MaximumSteps)
          : TraceMirror(eval, t, tExit, epsAt, options.MaximumSteps);
        const size_t idx = static_cast<size_t>(j) * w + i;
        out.Steps[idx] = ray.Steps;
        if (!ray.Hit)
        {
          continue;
        }
        t = ray.T;
        t = std::max(t, tStart);
        double hitMC[4] = { oMC[0] + t * dMC[0], oMC[1] + t * dMC[1], oMC[2] + t * dMC[2], 1.0 };
        double hitWC[4];
        model->MultiplyPoint(hitMC, hitWC);
        double clip[4];
        composite->MultiplyPoint(hitWC, clip);
        const double depth = 0.5 * (clip[2] / clip[3]) + 0.5;
        out.Depth[idx] = static_cast<float>(std::min(std::max(depth, 0.0), 1.0));
        out.HitWC[idx] = { hitWC[0], hitWC[1], hitWC[2] };
      }
    }
    return out;
  }

  /** One ray's outcome: hit, parameter of the hit, main-loop steps. */
  struct RayResult
  {
    bool Hit = false;
    double T = 0.0;
    int Steps = 0;
  };

  /**
   * The shader's loop (Shaders/trace/sdfTraceDec.glsl, sdfMarch): sphere steps over-relaxed
   * by 1.7 / (1 + beta) (between 1 and 2), beta the fall of the value per unit along the
   * ray between the last two points, undone when the spheres at a step's ends leave a
   * gap; plain at the first point and after the probes; within the
   * tolerance a probe one tolerance ahead (and its middle and quarters where the spheres
   * leave a gap) and a secant point at most two more ahead look for a sign change; a bracketed
   * crossing is refined by regula falsi (Illinois).
   */
  template <typename Eval, typename Eps>
  static RayResult TraceMirror(
    const Eval& eval, double t, double tExit, const Eps& epsAt, int maximumSteps)
  {
    RayResult r;
    double tOut = t, fOut = 1.0, tIn = -1.0, fIn = 0.0;
    bool relaxed = false;
    bool havePrev = false;
    for (int s = 0; s < maximumSteps; ++s)
    {
      const double d = eval(t);
      const double eps = epsAt(t);
      r.Steps = s + 1;
      if (relaxed && std::abs(d) + fOut < t - tOut)
      {
        relaxed = false;
        t = tOut + fOut;
        continue;
      }
      if (d <= 0.0)
      {
        tIn = s == 0 ? -1.0 : t;
        fIn = d;
        r.Hit = true;
        break;
      }
      if (d < 1e-3 * eps)
      {
        r.Hit = true;
        break;
      }
      double omega = 1.0;
      if (havePrev && t > tOut)
      {
        const double beta = std::max((fOut - d) / (t - tOut), -0.9);
        omega = std::min(std::max(1.7 / (1.0 + beta), 1.0), 2.0);
      }
      tOut = t;
      fOut = d;
      havePrev = true;
      double next = t + omega * d;
      relaxed = omega > 1.0;
      if (d < eps)
      {
        relaxed = false;
        havePrev = false;
        const double tb = t + eps;
        const double b = eval(tb);
        if (b <= 0.0)
        {
          tIn = tb;
          fIn = b;
          r.Hit = true;
          break;
        }
        if (d + b < eps)
        {
          const double h = 0.25 * eps;
          const double fm = eval(t + 2.0 * h);
          const bool left = d + fm < 2.0 * h;
          const double f1 = left ? eval(t + h) : 1.0;
          const double f3 = f1 > 0.0 && fm > 0.0 && fm + b < 2.0 * h ? eval(t + 3.0 * h) : 1.0;
          if (f1 <= 0.0 || fm <= 0.0 || f3 <= 0.0)
          {
            const int k = f1 <= 0.0 ? 1 : (fm <= 0.0 ? 2 : 3);
            tIn = t + k * h;
            fIn = k == 1 ? f1 : (k == 2 ? fm : f3);
            tOut = k == 3 ? t + 2.0 * h : (k == 2 && left ? t + h : t);
            fOut = k == 3 ? fm : (k == 2 && left ? f1 : d);
            r.Hit = true;
            break;
          }
        }
        next = tb + b;
        const double fall = (d - b) / eps;
        const double tc = t + d / std::max(fall, 1e-30);
        if (fall > 0.0 && tc <= tb + 2.0 * eps)
        {
          const double c = eval(tc);
          if (c <= 0.0)
          {
            tOut = tb;
            fOut = b;
            tIn = tc;
            fIn = c;
            r.Hit = true;
            break;
          }
          if (b + c >= tc - tb)
          {
            next = std::max(next, tc + c);
          }
        }
      }
      relaxed = relaxed && next <= tExit;
      t = next > tExit ? t + d : next;
      if (t > tExit)
      {
        break;
      }
    }
    if (r.Hit && tIn >= 0.0)
    {
      const double eps = epsAt(t);
      int side = 0;
      for (int k = 0; k < 8 && tIn - tOut > 1e-4 * eps; ++k)
      {
        const double tm = tOut + (tIn - tOut) * fOut / (fOut - fIn);
        const double fm = eval(tm);
        if (fm > 0.0)
        {
          tOut = tm;
          fOut = fm;
          fIn *= side == 1 ? 0.5 : 1.0;
          side = 1;
        }
        else
        {
          tIn = tm;
          fIn = fm;
          fOut *= side == -1 ? 0.5 : 1.0;
          side = -1;
        }
      }
      t = tOut + (tIn - tOut) * fOut / (fOut - fIn);
    }
    r.T = t;
    return r;
  }

  /**
   * An independent reference: plain sphere tracing to a tolerance of `epsAt` (give a
   * tiny PixelTolerance), then bisection to the sign change if there is one nearby.
   */
  template <typename Eval, typename Eps>
  static RayResult TraceReference(
    const Eval& eval, double t, double tExit, const Eps& epsAt, int maximumSteps)
  {
    RayResult r;
    for (int s = 0; s < maximumSteps && t <= tExit; ++s)
    {
      const double d = eval(t);
      r.Steps = s + 1;
      if (d < epsAt(t))
      {
        r.Hit = true;
        break;
      }
      t += d;
    }
    if (r.Hit && eval(t) > 0.0)
    {
      // Bisection between t and the first point a few tolerances on that is inside.
      const double eps = epsAt(t);
      double a = t, b = -1.0;
      for (int k = 1; k <= 8 && b < 0.0; ++k)
      {
        if (eval(t + k * eps) <= 0.0)
        {
          b = t + k * eps;
        }
      }
      for (int k = 0; b > 0.0 && k < 40; ++k)
      {
        const double m = 0.5 * (a + b);
        (eval(m) > 0.0 ? a : b) = m;
      }
      t = b > 0.0 ? 0.5 * (a + b) : t;
    }
    r.T = t;
    return r;
  }

  /**
   * Eye distance (along the view direction) of the point at window depth `depth` on the
   * ray through pixel (i, j) of the viewport of `ren`: undoes the projection, so depth
   * differences can be compared in scene units.
   */
  static double EyeDistance(vtkRenderer* ren, int i, int j, double depth)
  {
    int w, h;
    vtkNew<vtkMatrix4x4> clipToWorld;
    ClipToWorld(ren, w, h, clipToWorld);
    double wc[4];
    PixelPoint(clipToWorld, w, h, i, j, 2.0 * depth - 1.0, wc);
    double vc[4];
    ren->GetActiveCamera()->GetViewTransformMatrix()->MultiplyPoint(wc, vc);
    return -vc[2];
  }

  /** The viewport size of `ren` (w x h) and its clip-to-world matrix. */
  static void ClipToWorld(vtkRenderer* ren, int& w, int& h, vtkMatrix4x4* clipToWorld)
  {
    int x0, y0;
    ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
    vtkMatrix4x4::Invert(ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
                           ren->GetTiledAspectRatio(), -1, 1),
      clipToWorld);
  }

  /**
   * The world point (homogeneous, w = 1) of the centre of pixel (i, j) of a w x h viewport
   * at normalized depth ndcZ (-1 near plane, 1 far plane).
   */
  static void PixelPoint(
    vtkMatrix4x4* clipToWorld, int w, int h, int i, int j, double ndcZ, double world[4])
  {
    const double ndc[4] = { 2.0 * (i + 0.5) / w - 1.0, 2.0 * (j + 0.5) / h - 1.0, ndcZ, 1.0 };
    clipToWorld->MultiplyPoint(ndc, world);
    for (int k = 0; k < 3; ++k)
    {
      world[k] /= world[3];
    }
    world[3] = 1.0;
  }
};
}

#endif
