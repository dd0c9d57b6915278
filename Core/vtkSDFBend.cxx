#include "vtkSDFBend.h"

#include "vtkSDFUnaryDefinition.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFBend);

// Packed layout: rate 0, region min 1-3, region max 4-6, Lipschitz constant of the map 7
// and its inverse 8.
namespace
{
constexpr int LoAt = 1;
constexpr int HiAt = 4;
constexpr int LipschitzAt = 7;
constexpr int InverseAt = 8;
}

vtkSDFBend::vtkSDFBend()
{
  this->AddParameter("rate", 0.0, ANY);
}

void vtkSDFBend::ComputeDerivedValues(std::vector<float>& packed)
{
  const float k = packed[0];
  double cb[6] = { -100, 100, -100, 100, -100, 100 };
  if (this->Children.empty() || !this->Children[0]->ComputeBounds(cb))
  {
    vtkErrorMacro(<< "bend needs a bounded child; using a 200-unit region");
  }
  // The map keeps the distance from the Z axis, so the bent child stays within the
  // cylinder through the child's farthest corner.
  float rho = 0.0f;
  for (int i = 0; i < 8; ++i)
  {
    glm::vec3 q = sdftrace::BoxCorner(cb, i);
    rho = std::max(rho, std::sqrt(q.x * q.x + q.y * q.y));
  }
  const float pad = 1e-3f * std::max(rho, static_cast<float>(cb[5] - cb[4])) + 1e-5f;
  rho += pad;
  packed.push_back(-rho);
  packed.push_back(-rho);
  packed.push_back(static_cast<float>(cb[4]) - pad);
  packed.push_back(rho);
  packed.push_back(rho);
  packed.push_back(static_cast<float>(cb[5]) + pad);
  // Over the square region the largest distance from the axis is at its corners.
  const float rmax = rho * std::sqrt(2.0f);
  // Divided by the map's constant, the child's value keeps the child's constant.
  const float mapLipschitz = 1.0f + std::abs(k) * rmax;
  packed.push_back(mapLipschitz);
  packed.push_back(1.0f / mapLipschitz);
}

//------------------------------------------------------------------------------
vtkSDFUnaryRegionMapMacro(vtkSDFBend, LoAt, HiAt, LipschitzAt, InverseAt);

namespace
{
// Whether every angle of the bend, |k| times the X of a point clamped to the region, is
// within LaneSinCos()'s range.
bool PolynomialAngles(float k, const glm::vec3& lo, const glm::vec3& hi)
{
  return std::abs(k) * std::max(std::abs(lo.x), std::abs(hi.x)) <= sdftrace::LaneSinCosLimit;
}
}

glm::vec3 vtkSDFBend::MapPoint(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  const glm::vec3 lo = this->PackedVec3(LoAt);
  const glm::vec3 hi = this->PackedVec3(HiAt);
  const float k = this->PackedFloat(0);
  const glm::vec3 pc = clamp(p, lo, hi);
  // The sine and cosine of EvaluateLanes(), so that both give the same bits.
  return PolynomialAngles(k, lo, hi) ? sdftrace::LaneBendZ(pc, k) : sdfBendZ(pc, k);
}

std::string vtkSDFBend::PointGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "  vec3 q = sdfBendZ(clamp(p, " + w->UniformVec3(o + LoAt) + ", " +
    w->UniformVec3(o + HiAt) + "), " + w->Uniform(o) + ");\n";
}

void vtkSDFBend::MapPoints(const vtkSDFPointBatch& p, vtkSDFPointBatch& q, int n) const
{
  using namespace sdftrace::glsl;
  const glm::vec3 lo = this->PackedVec3(LoAt);
  const glm::vec3 hi = this->PackedVec3(HiAt);
  const float k = this->PackedFloat(0);
  if (!PolynomialAngles(k, lo, hi))
  {
    for (int i = 0; i < n; ++i)
    {
      q.Set(i, this->vtkSDFBend::MapPoint(p.Get(i)));
    }
    return;
  }
  sdftrace::ForLanes(
    [&]()
    {
      for (int i = 0; i < n; ++i)
      {
        q.Set(i, sdftrace::LaneBendZ(clamp(p.Get(i), lo, hi), k));
      }
    });
}

vtkSDFUnaryDistanceBatchMacro(vtkSDFBend);
