// sdfTraceDec.glsl -- SDFTrace sphere-tracing declarations for the polydata fragment shader.
//
// Fills: the Normal Dec tag of vtkPolyDataFS.glsl; the scene functions emitted by
// vtkSDFGLSLWriter go where the Scene Dec tag below stands.
// Inputs: uniforms set by vtkSDFMapper each frame (matrices, proxy box, Lipschitz,
// pixel footprint, shading switches, lookup table); the emitted functions sdfMap (the
// scene) and sdfColorField (the second SDF for distance colouring).
// Outputs: functions used by sdfTraceImpl.glsl, sdfShadeImpl.glsl and the layer selection
// vtkSDFRenderPasses inserts for VTK's translucency passes.

//SDF::Scene::Dec

uniform mat4 sdfVCMC;          // view to model coordinates
uniform mat4 sdfMCVC;          // model to view coordinates
uniform mat4 sdfVCDC;          // view to display (clip) coordinates
uniform vec3 sdfBoxMin;        // proxy box, model coordinates
uniform vec3 sdfBoxMax;
uniform float sdfInvLipschitz; // 1 / Lipschitz constant of the scene
uniform int sdfMaxSteps;
uniform float sdfPixelConst;   // epsilon (VC) = sdfPixelConst + t * sdfPixelSlope
uniform float sdfPixelSlope;
uniform float sdfNear;         // near clipping distance (VC)
uniform float sdfFar;          // far clipping distance (VC)
uniform float sdfSceneScale;   // the scene's size: diagonal of its (bounded part's) box
uniform int sdfShadows;
uniform int sdfShadowSteps;    // step cap of a shadow ray
uniform float sdfShadowSoftness;
uniform int sdfAmbientOcclusion;
uniform float sdfAOScale;
uniform int sdfColorMode;      // 0 solid, 1 per-node colours, 2 step count, 3 distance field
uniform vec3 sdfLUT[64];
uniform vec2 sdfColorRange;
uniform int sdfLayerFromBack;  // translucency layer: counted from the front (0) or back (1)
uniform int sdfLayerIndex;     // translucency layer: its rank in that order
uniform int sdfSampleCount;    // samples per pixel of the framebuffer drawn into (0: one)
uniform vec2 sdfSampleOffsets[16]; // their positions from the pixel centre, in pixels
uniform mat4 sdfDCVC;          // display (clip) to view coordinates
uniform vec4 sdfViewport;      // the renderer's viewport: x, y, width, height (pixels)
uniform float sdfPixelTolerance; // the hit tolerance in pixel footprints

float sdfEval(vec3 p)
{
  return sdfMap(p) * sdfInvLipschitz;
}

// Entry and exit parameters of the ray o + t d in the proxy box (slab test).
vec2 sdfBoxInterval(vec3 o, vec3 d)
{
  vec3 safe = vec3(abs(d.x) < 1e-12 ? 1e-12 : d.x, abs(d.y) < 1e-12 ? 1e-12 : d.y,
    abs(d.z) < 1e-12 ? 1e-12 : d.z);
  vec3 t0 = (sdfBoxMin - o) / safe;
  vec3 t1 = (sdfBoxMax - o) / safe;
  vec3 lo = min(t0, t1);
  vec3 hi = max(t0, t1);
  return vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
}

// Gradient by the tetrahedron technique: 4 evaluations instead of 6.
vec3 sdfNormalMC(vec3 p, float h)
{
  const vec2 k = vec2(1.0, -1.0);
  return normalize(vec3(k.x, k.y, k.y) * sdfMap(p + vec3(k.x, k.y, k.y) * h) +
    vec3(k.y, k.y, k.x) * sdfMap(p + vec3(k.y, k.y, k.x) * h) +
    vec3(k.y, k.x, k.y) * sdfMap(p + vec3(k.y, k.x, k.y) * h) +
    vec3(k.x, k.x, k.x) * sdfMap(p + vec3(k.x, k.x, k.x) * h));
}

// Soft shadow toward a light, in model coordinates: the smallest ratio of clearance to
// distance along the shadow ray. The clearance is that of the closest approach between
// two samples (where their spheres meet), not of the samples themselves, so the estimate
// does not band with the sample positions (Quilez's improved soft shadows), and steps are
// capped at a fifth of the distance travelled, so that a grazing ray samples its closest
// approach densely enough not to alias into striations between neighbouring pixels.
float sdfSoftShadow(vec3 o, vec3 d, float tmin, float tmax)
{
  float res = 1.0;
  float t = tmin;
  float ph = 1e20;
  for (int i = 0; i < sdfShadowSteps; ++i)
  {
    float h = sdfEval(o + t * d);
    float y = h * h / (2.0 * ph);
    float c = sqrt(max(h * h - y * y, 0.0));
    res = min(res, sdfShadowSoftness * c / max(t - y, 1e-6));
    ph = h;
    if (res < 0.001 || t > tmax)
    {
      break;
    }
    t += clamp(h, tmin, 0.2 * t + tmin);
  }
  res = clamp(res, 0.0, 1.0);
  return res * res * (3.0 - 2.0 * res);
}

// Ambient occlusion from five distance samples along the normal. The samples are measured
// from the value at the hit and divided by the value's slope along the normal there, so
// a field that is not a distance (blobs, a bound) is read as the distance it implies and
// an open surface is not darkened by a Lipschitz constant or by the hit's small offset.
float sdfOcclusion(vec3 p, vec3 n)
{
  float eps = 0.02 * sdfAOScale;
  float f0 = sdfMap(p);
  float slope = (sdfMap(p + eps * n) - f0) / eps;
  if (!(slope > 1e-6))
  {
    return 1.0;
  }
  float occ = 0.0;
  float weight = 1.0;
  for (int i = 1; i <= 5; ++i)
  {
    float h = sdfAOScale * float(i) / 5.0;
    // Samples farther than h from the surface occlude nothing.
    occ += max(h - (sdfMap(p + h * n) - f0) / slope, 0.0) * weight;
    weight *= 0.6;
  }
  return clamp(1.0 - 2.0 * occ / sdfAOScale, 0.0, 1.0);
}

vec3 sdfLookup(float value)
{
  float s = clamp((value - sdfColorRange.x) / max(sdfColorRange.y - sdfColorRange.x, 1e-30),
    0.0, 1.0) * 63.0;
  int i = int(floor(s));
  int j = min(i + 1, 63);
  return mix(sdfLUT[i], sdfLUT[j], s - float(i));
}

// Shadow factor for a light whose direction from the hit point is toLightVC (view
// coordinates) at distance distVC (a large value for directional lights).
float sdfShadowVC(vec3 hitMC, vec3 normalMC, float epsMC, vec3 toLightVC, float distVC)
{
  if (sdfShadows == 0)
  {
    return 1.0;
  }
  // A light at the eye or along the view axis (a headlight) shadows next to nothing the
  // eye sees, as vtkShadowMapPass has it; tracing toward it would only darken silhouettes
  // wherever the value is a bound smaller than the distance.
  vec3 toLight = normalize(toLightVC);
  vec3 hitVC = (sdfMCVC * vec4(hitMC, 1.0)).xyz;
  vec3 toEyeVC = sdfVCDC[2][3] == 0.0 ? vec3(0.0, 0.0, 1.0) : normalize(-hitVC);
  if (toLight.z > 0.9999 || dot(toLight, toEyeVC) > 0.9999)
  {
    return 1.0;
  }
  vec3 dir4 = (sdfVCMC * vec4(toLightVC, 0.0)).xyz;
  float scale = length(dir4);
  vec3 dir = dir4 / scale;
  vec3 o = hitMC + normalMC * (4.0 * epsMC);
  vec2 box = sdfBoxInterval(o, dir);
  float tmax = min(box.y, distVC * scale);
  if (tmax <= 0.0)
  {
    return 1.0;
  }
  return sdfSoftShadow(o, dir, max(2.0 * epsMC, 1e-4 * sdfSceneScale), tmax);
}

// Hit tolerance (model coordinates) at ray parameter t: a fraction of the pixel footprint.
float sdfEpsAt(float t, float mcPerVC)
{
  return (sdfPixelConst + t / mcPerVC * sdfPixelSlope) * mcPerVC;
}

// Sphere tracing of the ray sdfO + t sdfDir (model coordinates) from sdfT to sdfTEnd: the
// loop of sdfTraceImpl.glsl, a function so that multisample coverage traces more rays with
// the same rule. True on a hit, with sdfT where the loop stopped, the steps taken, the
// tolerance there and the bracket of the crossing (see below); sdfClosest is the smallest
// value over tolerance seen on the way (the closest approach, in tolerances).
bool sdfMarch(vec3 sdfO, vec3 sdfDir, inout float sdfT, float sdfTEnd, float sdfMCPerVC,
  out float sdfTOut, out float sdfFOut, out float sdfTIn, out float sdfFIn, out int sdfSteps,
  out float sdfEpsMC, out float sdfClosest)
{
  sdfSteps = 0;
  bool sdfHit = false;
  sdfEpsMC = 0.0;
  sdfClosest = 1e30;
  // A hit is where the value changes sign along the ray: sdfTOut (value sdfFOut > 0)
  // and sdfTIn (value sdfFIn <= 0) bracket the crossing once sdfTIn >= 0. A ray that
  // only passes within the tolerance of the surface (a silhouette it does not cross)
  // goes on, so silhouettes lie where the surface is, not half a pixel outside it.
  sdfTOut = sdfT;
  sdfFOut = 1.0;
  sdfTIn = -1.0;
  sdfFIn = 0.0;
  // Over-relaxed steps (enhanced sphere tracing, Keinert et al. 2014), the factor from
  // the slope of the last two values (Balint and Valasek 2018): where the value falls by
  // beta per unit along the ray, a step of 2 / (1 + beta) times the value is the longest
  // whose end sphere still meets the start's over a plane; 0.85 of that, between 1 and 2.
  // A step is kept only if the spheres at its two ends overlap; otherwise it is undone
  // (sdfRelaxed) and the plain step taken from where it started.
  bool sdfRelaxed = false;
  bool sdfHavePrev = false;
  // A uniform bound keeps the compiler from unrolling the loop.
  for (int sdfI = 0; sdfI < sdfMaxSteps; ++sdfI)
  {
    float sdfD = sdfEval(sdfO + sdfT * sdfDir);
    // The tolerance follows the pixel footprint at this distance.
    sdfEpsMC = sdfEpsAt(sdfT, sdfMCPerVC);
    sdfSteps = sdfI + 1;
    if (sdfRelaxed && abs(sdfD) + sdfFOut < sdfT - sdfTOut)
    {
      sdfRelaxed = false;
      sdfT = sdfTOut + sdfFOut;
      continue;
    }
    sdfClosest = min(sdfClosest, sdfD / sdfEpsMC);
    if (sdfD <= 0.0)
    {
      // Inside at the first point: the near plane or the box cuts the solid.
      sdfTIn = sdfI == 0 ? -1.0 : sdfT;
      sdfFIn = sdfD;
      sdfHit = true;
      break;
    }
    // A surface that touches the ray without a sign change (a zero-thickness shell).
    if (sdfD < 1e-3 * sdfEpsMC)
    {
      sdfHit = true;
      break;
    }
    float sdfOmega = 1.0;
    if (sdfHavePrev && sdfT > sdfTOut)
    {
      float sdfBeta = max((sdfFOut - sdfD) / (sdfT - sdfTOut), -0.9);
      sdfOmega = clamp(1.7 / (1.0 + sdfBeta), 1.0, 2.0);
    }
    sdfTOut = sdfT;
    sdfFOut = sdfD;
    sdfHavePrev = true;
    float sdfNext = sdfT + sdfOmega * sdfD;
    sdfRelaxed = sdfOmega > 1.0;
    if (sdfD < sdfEpsMC)
    {
      // The next slope would span the probes: the step after them is plain.
      sdfRelaxed = false;
      sdfHavePrev = false;
      // Near the surface: probe one tolerance ahead, and where the value falls, at the
      // secant's crossing when that lies within two more tolerances (a grazing ray along
      // a face). A sign change within those few tolerances is the hit; a ray brushing a
      // silhouette finds none and goes on by a sphere step from the last point probed,
      // or from the secant point when the two spheres certify the gap between.
      float sdfTB = sdfT + sdfEpsMC;
      float sdfB = sdfEval(sdfO + sdfTB * sdfDir);
      if (sdfB <= 0.0)
      {
        sdfTIn = sdfTB;
        sdfFIn = sdfB;
        sdfHit = true;
        break;
      }
      if (sdfD + sdfB < sdfEpsMC)
      {
        // The two spheres leave a gap, where a chord shorter than the tolerance may lie
        // (a ray clipping an edge): look at its middle and, where still open, quarters.
        float sdfH = 0.25 * sdfEpsMC;
        float sdfFM = sdfEval(sdfO + (sdfT + 2.0 * sdfH) * sdfDir);
        bool sdfLeft = sdfD + sdfFM < 2.0 * sdfH;
        float sdfF1 = sdfLeft ? sdfEval(sdfO + (sdfT + sdfH) * sdfDir) : 1.0;
        float sdfF3 = sdfF1 > 0.0 && sdfFM > 0.0 && sdfFM + sdfB < 2.0 * sdfH
          ? sdfEval(sdfO + (sdfT + 3.0 * sdfH) * sdfDir)
          : 1.0;
        if (sdfF1 <= 0.0 || sdfFM <= 0.0 || sdfF3 <= 0.0)
        {
          float sdfK = sdfF1 <= 0.0 ? 1.0 : (sdfFM <= 0.0 ? 2.0 : 3.0);
          sdfTIn = sdfT + sdfK * sdfH;
          sdfFIn = sdfK == 1.0 ? sdfF1 : (sdfK == 2.0 ? sdfFM : sdfF3);
          sdfTOut = sdfK == 3.0 ? sdfT + 2.0 * sdfH : (sdfK == 2.0 && sdfLeft ? sdfT + sdfH : sdfT);
          sdfFOut = sdfK == 3.0 ? sdfFM : (sdfK == 2.0 && sdfLeft ? sdfF1 : sdfD);
          sdfHit = true;
          break;
        }
      }
      sdfNext = sdfTB + sdfB;
      float sdfFall = (sdfD - sdfB) / sdfEpsMC;
      float sdfTC = sdfT + sdfD / max(sdfFall, 1e-30);
      if (sdfFall > 0.0 && sdfTC <= sdfTB + 2.0 * sdfEpsMC)
      {
        float sdfC = sdfEval(sdfO + sdfTC * sdfDir);
        if (sdfC <= 0.0)
        {
          sdfTOut = sdfTB;
          sdfFOut = sdfB;
          sdfTIn = sdfTC;
          sdfFIn = sdfC;
          sdfHit = true;
          break;
        }
        if (sdfB + sdfC >= sdfTC - sdfTB)
        {
          sdfNext = max(sdfNext, sdfTC + sdfC);
        }
      }
    }
    // A relaxed step past the exit is not checked: take the plain one there.
    sdfRelaxed = sdfRelaxed && sdfNext <= sdfTEnd;
    sdfT = sdfNext > sdfTEnd ? sdfT + sdfD : sdfNext;
    if (sdfT > sdfTEnd)
    {
      break;
    }
  }
  return sdfHit;
}

// The camera ray through this fragment's pixel centre moved by offset (pixels), in model
// coordinates: origin o, unit direction d and model units per view unit; returns its
// direction in view coordinates.
vec3 sdfSampleRay(vec2 offset, bool parallel, out vec3 o, out vec3 d, out float mcPerVC)
{
  vec2 ndc = 2.0 * (gl_FragCoord.xy + offset - sdfViewport.xy) / sdfViewport.zw - 1.0;
  vec4 p = sdfDCVC * vec4(ndc, -1.0, 1.0);
  p /= p.w;
  vec3 oVC = parallel ? vec3(p.xy, 0.0) : vec3(0.0);
  vec3 dVC = parallel ? vec3(0.0, 0.0, -1.0) : normalize(p.xyz);
  o = (sdfVCMC * vec4(oVC, 1.0)).xyz;
  vec3 d4 = (sdfVCMC * vec4(dVC, 0.0)).xyz;
  mcPerVC = length(d4);
  d = d4 / mcPerVC;
  return dVC;
}

// Window depth of a model-coordinate point, as gl_FragDepth holds it.
float sdfWindowDepth(vec3 pMC)
{
  vec4 dc = sdfVCDC * (sdfMCVC * vec4(pMC, 1.0));
  return clamp(0.5 * (dc.z / dc.w) + 0.5, 0.0, 1.0);
}

// The next zero crossing of the ray o + t d after the one at t0, or -1 before tEnd. Steps
// are the distance bound |f| (which never passes the surface) and at least one tolerance,
// so the crossing left behind is not found again and a ray that only brushes the surface
// goes on; a change of sign brackets the next crossing, which regula falsi refines.
// Each step spends one of budget.
float sdfNextCrossing(vec3 o, vec3 d, float t0, float tEnd, float mcPerVC, inout int budget)
{
  float tA = t0 + sdfEpsAt(t0, mcPerVC);
  float fA = sdfEval(o + tA * d);
  // The side of the surface the ray is on after the crossing (inside after an entry).
  float side = fA < 0.0 ? -1.0 : 1.0;
  for (; budget > 0 && tA <= tEnd; --budget)
  {
    float tB = tA + max(side * fA, sdfEpsAt(tA, mcPerVC));
    float fB = sdfEval(o + tB * d);
    if (side * fB < 0.0)
    {
      for (int i = 0; i < 6; ++i)
      {
        float tM = tA + (tB - tA) * fA / (fA - fB);
        float fM = sdfEval(o + tM * d);
        if (side * fM > 0.0)
        {
          tA = tM;
          fA = fM;
        }
        else
        {
          tB = tM;
          fB = fM;
        }
      }
      float t = tA + (tB - tA) * fA / (fA - fB);
      return t <= tEnd ? t : -1.0;
    }
    tA = tB;
    fA = fB;
  }
  return -1.0;
}

// The surface layer one draw gives a translucency pass: (t, window depth) of the
// sdfLayerIndex-th zero crossing (from the front, or from the back with sdfLayerFromBack)
// among those whose depth lies in [lo, hi], or t = -1 when there is none. t0 is the
// first crossing (the tracer's hit). A mesh gives depth peeling one fragment per layer;
// the tracer gives one per draw, so the mapper draws once per layer a pass needs.
vec2 sdfSelectLayer(vec3 o, vec3 d, float t0, float tEnd, float mcPerVC, float lo, float hi)
{
  int budget = sdfMaxSteps;
  int seen = 0;
  vec2 last = vec2(-1.0);
  vec2 beforeLast = vec2(-1.0);
  for (float t = t0; t >= 0.0; t = sdfNextCrossing(o, d, t, tEnd, mcPerVC, budget))
  {
    float z = sdfWindowDepth(o + t * d);
    if (z > hi)
    {
      break;
    }
    if (z >= lo)
    {
      if (sdfLayerFromBack == 0 && seen == sdfLayerIndex)
      {
        return vec2(t, z);
      }
      ++seen;
      beforeLast = last;
      last = vec2(t, z);
    }
  }
  if (sdfLayerFromBack == 0)
  {
    return vec2(-1.0);
  }
  return sdfLayerIndex == 0 ? last : beforeLast;
}

// sdfSelectLayer within a peel's depth range [lo, hi], widened by snap; a layer within
// snap of lo or hi gets that depth, since the stage that stored it may have traced it in
// a program whose last bits differ. None (t = -1) when the range is empty (lo > hi).
vec2 sdfSelectPeelLayer(
  vec3 o, vec3 d, float t0, float tEnd, float mcPerVC, float lo, float hi, float snap)
{
  if (lo > hi)
  {
    return vec2(-1.0);
  }
  vec2 layer = sdfSelectLayer(o, d, t0, tEnd, mcPerVC, lo - snap, hi + snap);
  if (layer.x >= 0.0)
  {
    layer.y = abs(layer.y - lo) < snap ? lo : (abs(layer.y - hi) < snap ? hi : layer.y);
  }
  return layer;
}
