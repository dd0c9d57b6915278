#include "vtkSDFTwist.h"

#include "vtkSDFUnaryDefinition.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFTwist);

// Packed layout: rate 0, axis 1-3, frame (axis -> +Y) 4-12, region min 13-15,
// region max 16-18, Lipschitz constant of the map 19 and its inverse 20.
namespace
{
constexpr int FrameAt = 4;
constexpr int LoAt = 13;
constexpr int HiAt = 16;
constexpr int LipschitzAt = 19;
constexpr int InverseAt = 20;
}

vtkSDFTwist::vtkSDFTwist()
{
  this->AddParameter("rate", 0.0, ANY);
  this->AddParameter("axis", 0, 1, 0, ANY);
}

void vtkSDFTwist::ComputeDerivedValues(std::vector<float>& packed)
{
  const float k = packed[0];
  glm::vec3 axis(packed[1], packed[2], packed[3]);
  if (!(glm::length(axis) > 0.0f))
  {
    vtkErrorMacro(<< "twist.axis must not be zero");
    axis = glm::vec3(0.0f, 1.0f, 0.0f);
  }
  const glm::mat3 frame = sdftrace::FrameToY(axis);
  sdftrace::PushMat3(packed, frame);
  this->AxisIsY = frame == glm::mat3(1.0f);

  double cb[6] = { -100, 100, -100, 100, -100, 100 };
  if (this->Children.empty() || !this->Children[0]->ComputeBounds(cb))
  {
    vtkErrorMacro(<< "twist needs a bounded child; using a 200-unit region");
  }
  // The twisted child stays within the cylinder (in the frame) through the child's
  // farthest corner from the axis, over the child's extent along the axis.
  float rho = 0.0f;
  float y0 = std::numeric_limits<float>::max();
  float y1 = -y0;
  for (int i = 0; i < 8; ++i)
  {
    glm::vec3 q = frame * sdftrace::BoxCorner(cb, i);
    rho = std::max(rho, std::sqrt(q.x * q.x + q.z * q.z));
    y0 = std::min(y0, q.y);
    y1 = std::max(y1, q.y);
  }
  // A margin keeps the surface strictly inside the clamping region.
  const float pad = 1e-3f * std::max(rho, y1 - y0) + 1e-5f;
  rho += pad;
  double frameBox[6] = { -rho, rho, y0 - pad, y1 + pad, -rho, rho };
  double region[6];
  sdftrace::TransformBox(frameBox, glm::transpose(frame), glm::vec3(0.0f), region);
  float rmax = 0.0f;
  for (int i = 0; i < 8; ++i)
  {
    glm::vec3 q = frame * sdftrace::BoxCorner(region, i);
    rmax = std::max(rmax, std::sqrt(q.x * q.x + q.z * q.z));
  }
  const float s = std::abs(k) * rmax;
  const float mapLipschitz = 0.5f * (s + std::sqrt(s * s + 4.0f));
  for (int i = 0; i < 3; ++i)
  {
    packed.push_back(static_cast<float>(region[2 * i]));
  }
  for (int i = 0; i < 3; ++i)
  {
    packed.push_back(static_cast<float>(region[2 * i + 1]));
  }
  // Through the map the child's value has L times the child's constant (1 but for a
  // grid); divided by L it has the child's again, and stays a distance bound.
  packed.push_back(mapLipschitz);
  packed.push_back(1.0f / mapLipschitz);
}

//------------------------------------------------------------------------------
vtkSDFUnaryRegionBoundsMacro(vtkSDFTwist, LoAt, HiAt, LipschitzAt);

float vtkSDFTwist::AxisRadius(const glm::vec3& p) const
{
  if (this->AxisIsY)
  {
    return std::sqrt(p.x * p.x + p.z * p.z);
  }
  const glm::vec3 f = sdftrace::ReadMat3(this->Packed, FrameAt) * p;
  return std::sqrt(f.x * f.x + f.z * f.z);
}

float vtkSDFTwist::MapDistance(float d, const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  const float bound = sdfClampToRegion(
    d * this->PackedFloat(InverseAt), p, this->PackedVec3(LoAt), this->PackedVec3(HiAt), 1.0f);
  return sdfTwistBound(bound, d, this->AxisRadius(p), std::abs(this->PackedFloat(0)));
}

std::string vtkSDFTwist::DistanceGLSL(vtkSDFGLSLWriter* w, int o)
{
  std::string radius = "length(vec2(p.x, p.z))";
  if (!this->AxisIsY || this->IsParameterTimeDependent(1))
  {
    const std::string f = "(" + w->UniformMat3(o + FrameAt) + " * p)";
    radius = "length(vec2(" + f + ".x, " + f + ".z))";
  }
  return "sdfTwistBound(sdfClampToRegion(d * " + w->Uniform(o + InverseAt) + ", p, " +
    w->UniformVec3(o + LoAt) + ", " + w->UniformVec3(o + HiAt) + ", 1.0f), d, " + radius +
    ", abs(" + w->Uniform(o) + "))";
}

namespace
{
// Whether every angle of the twist, |k| times a coordinate of a point clamped to the
// region, is within LaneSinCos()'s range: its farthest corner bounds them.
bool PolynomialAngles(float k, const glm::vec3& lo, const glm::vec3& hi, bool axisIsY)
{
  const float reach = axisIsY ? std::max(std::abs(lo.y), std::abs(hi.y))
                              : glm::length(glm::max(glm::abs(lo), glm::abs(hi)));
  return std::abs(k) * reach <= sdftrace::LaneSinCosLimit;
}
}

glm::vec3 vtkSDFTwist::MapPoint(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  const glm::vec3 lo = this->PackedVec3(LoAt);
  const glm::vec3 hi = this->PackedVec3(HiAt);
  const float k = this->PackedFloat(0);
  const glm::vec3 pc = clamp(p, lo, hi);
  // The sine and cosine of EvaluateLanes(), so that both give the same bits.
  const bool polynomial = PolynomialAngles(k, lo, hi, this->AxisIsY);
  if (this->AxisIsY)
  {
    return polynomial ? sdftrace::LaneTwistY(pc, k) : sdfTwistY(pc, k);
  }
  const glm::mat3 frame = sdftrace::ReadMat3(this->Packed, FrameAt);
  const glm::vec3 r = frame * pc;
  return transpose(frame) * (polynomial ? sdftrace::LaneTwistY(r, k) : sdfTwistY(r, k));
}

std::string vtkSDFTwist::PointGLSL(vtkSDFGLSLWriter* w, int o)
{
  const std::string clamped =
    "clamp(p, " + w->UniformVec3(o + LoAt) + ", " + w->UniformVec3(o + HiAt) + ")";
  // A fixed +Y axis (the usual twist) needs no frame: two matrix products less per
  // evaluation. An animated axis keeps them, so that its shader stays the same.
  if (this->AxisIsY && !this->IsParameterTimeDependent(1))
  {
    return "  vec3 q = sdfTwistY(" + clamped + ", " + w->Uniform(o) + ");\n";
  }
  const std::string frame = w->UniformMat3(o + FrameAt);
  return "  vec3 q = transpose(" + frame + ") * sdfTwistY(" + frame + " * " + clamped + ", " +
    w->Uniform(o) + ");\n";
}

//------------------------------------------------------------------------------
void vtkSDFTwist::MapPoints(const vtkSDFPointBatch& p, vtkSDFPointBatch& q, int n) const
{
  using namespace sdftrace::glsl;
  const glm::vec3 lo = this->PackedVec3(LoAt);
  const glm::vec3 hi = this->PackedVec3(HiAt);
  const float k = this->PackedFloat(0);
  if (!PolynomialAngles(k, lo, hi, this->AxisIsY))
  {
    for (int i = 0; i < n; ++i)
    {
      q.Set(i, this->vtkSDFTwist::MapPoint(p.Get(i)));
    }
    return;
  }
  if (this->AxisIsY)
  {
    sdftrace::ForLanes(
      [&]()
      {
        for (int i = 0; i < n; ++i)
        {
          q.Set(i, sdftrace::LaneTwistY(clamp(p.Get(i), lo, hi), k));
        }
      });
    return;
  }
  const glm::mat3 frame = sdftrace::ReadMat3(this->Packed, FrameAt);
  const glm::mat3 back = transpose(frame);
  sdftrace::ForLanes(
    [&]()
    {
      for (int i = 0; i < n; ++i)
      {
        q.Set(i, back * sdftrace::LaneTwistY(frame * clamp(p.Get(i), lo, hi), k));
      }
    });
}

//------------------------------------------------------------------------------
vtkSDFUnaryDistanceBatchMacro(vtkSDFTwist);
