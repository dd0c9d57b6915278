/**
 * @file   vtkSDFLanes.h
 * @brief  Runs the nodes' loops over batch lanes with the widest vector unit (not installed).
 *
 * sdftrace::ForLanes(body) calls body(), a lambda holding a loop over the lanes of a
 * vtkSDFPointBatch, from one of two copies of a wrapper that inlines it (flatten): one
 * compiled for AVX2 and FMA, taken when the processor has both, and one for the build's
 * own target (x86-64: SSE2). The compiler vectorises the loop in each copy, 8 or 4 lanes
 * per instruction. Core is compiled with -ffp-contract=off, so the AVX2 copy computes the
 * same bits as the scalar Evaluate(): FMA is never contracted from a multiply and an add.
 * Setting the environment variable SDFTRACE_LANES=base before the first evaluation
 * keeps the build's own target (benchmarks compare the two).
 *
 * sdftrace::LaneSinCos() is a sine and cosine that vectorises (std::sin and std::cos
 * are calls, which stop the vectoriser): a Cody-Waite reduction by pi/2 and the minimax
 * polynomials of Cephes' sinf/cosf on [-pi/4, pi/4]. For |a| <= LaneSinCosLimit its
 * absolute error against the exact values is at most 2e-7 (TestSDFLanes measures it on
 * a dense sample). vtkSDFTwist and vtkSDFBend use it in Evaluate() and in their batch
 * loops alike, and std::sin/std::cos in both where their region allows a larger angle.
 * LaneTwistY() and LaneBendZ() are sdfTwistY and sdfBendZ (Shaders/sdf/sdfDeform.glsl)
 * with that sine and cosine.
 */
#ifndef vtkSDFLanes_h
#define vtkSDFLanes_h

#include <glm/vec3.hpp>

#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace sdftrace
{
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
/** True when the AVX2 copies run (the processor has AVX2 and FMA, SDFTRACE_LANES unset). */
inline bool HasWideLanes()
{
  static const bool wide = []()
  {
    const char* lanes = std::getenv("SDFTRACE_LANES");
    if (lanes && std::strcmp(lanes, "base") == 0)
    {
      return false;
    }
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return wide;
}

template <typename Body>
__attribute__((target("avx2,fma"), flatten)) void RunWideLanes(const Body& body)
{
  body();
}

template <typename Body>
__attribute__((flatten)) void RunBaseLanes(const Body& body)
{
  body();
}

/** Runs body() compiled for AVX2 + FMA where the processor has them, else for the base. */
template <typename Body>
inline void ForLanes(const Body& body)
{
  if (HasWideLanes())
  {
    RunWideLanes(body);
  }
  else
  {
    RunBaseLanes(body);
  }
}
#else
inline bool HasWideLanes()
{
  return false;
}

template <typename Body>
inline void ForLanes(const Body& body)
{
  body();
}
#endif

/** The largest |angle| for which LaneSinCos() keeps its stated error. */
constexpr float LaneSinCosLimit = 8192.0f;

/** s = sin(a), c = cos(a) within 2e-7 for |a| <= LaneSinCosLimit; branch free. */
inline void LaneSinCos(float a, float& s, float& c)
{
  // j = round(a * 2 / pi) by the 1.5 * 2^23 shift (exact for |a * 2 / pi| < 2^22), then
  // r = a - j * pi / 2 in three parts whose products with j are exact.
  const float shift = 12582912.0f;
  const float j = (a * 0.636619772f + shift) - shift;
  const float r = ((a - j * 1.5703125f) - j * 4.837512969970703125e-4f) - j * 7.54978995489e-8f;
  const float r2 = r * r;
  const float sr =
    r + r * r2 * (-1.6666654611e-1f + r2 * (8.3321608736e-3f + r2 * -1.9515295891e-4f));
  const float cr = 1.0f - 0.5f * r2 +
    r2 * r2 * (4.166664568298827e-2f + r2 * (-1.388731625493765e-3f + r2 * 2.443315711809948e-5f));
  const std::int32_t q = static_cast<std::int32_t>(j);
  // Quadrant q: sin(a) = (sr, cr, -sr, -cr)[q & 3], cos(a) = (cr, -sr, -cr, sr)[q & 3].
  const bool swap = (q & 1) != 0;
  const float s0 = swap ? cr : sr;
  const float c0 = swap ? sr : cr;
  s = (q & 2) != 0 ? -s0 : s0;
  c = ((q + 1) & 2) != 0 ? -c0 : c0;
}

/** sdfTwistY(p, k) with LaneSinCos(). */
inline glm::vec3 LaneTwistY(const glm::vec3& p, float k)
{
  float s;
  float c;
  LaneSinCos(-k * p.y, s, c);
  return glm::vec3(c * p.x + s * p.z, p.y, c * p.z - s * p.x);
}

/** sdfBendZ(p, k) with LaneSinCos(). */
inline glm::vec3 LaneBendZ(const glm::vec3& p, float k)
{
  float s;
  float c;
  LaneSinCos(-k * p.x, s, c);
  return glm::vec3(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
}
}

#endif
