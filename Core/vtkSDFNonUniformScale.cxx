#include "vtkSDFNonUniformScale.h"

#include "vtkSDFUnaryDefinition.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFNonUniformScale);

//------------------------------------------------------------------------------
vtkSDFNonUniformScale::vtkSDFNonUniformScale()
{
  this->AddParameter("factors", 1, 1, 1, POSITIVE);
}

//------------------------------------------------------------------------------
// Packed layout: factors 0-2, min factor 3, region (the scaled child's box) min 4-6,
// max 7-9.
void vtkSDFNonUniformScale::ComputeDerivedValues(std::vector<float>& packed)
{
  packed.push_back(std::min(packed[0], std::min(packed[1], packed[2])));
  // min(s) F(p / s) underestimates the distance by up to min(s) / max(s) along the
  // longest axis; its max with the distance to the scaled box (same zero set) keeps the
  // value at least the distance to the box outside it, as round, onion and smooth union
  // assume when they pad the box.
  double b[6];
  const bool bounded = !this->Children.empty() && this->Children[0]->ComputeBounds(b);
  if (bounded)
  {
    const glm::vec3 s(packed[0], packed[1], packed[2]);
    sdftrace::SetBox(b, sdftrace::BoxMin(b) * s, sdftrace::BoxMax(b) * s);
  }
  sdftrace::PushRegion(packed, bounded, b);
}

//------------------------------------------------------------------------------
glm::vec3 vtkSDFNonUniformScale::MapPoint(const glm::vec3& p) const
{
  return p / this->PackedVec3(0);
}

std::string vtkSDFNonUniformScale::PointGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "  vec3 q = p / " + w->UniformVec3(o) + ";\n";
}

//------------------------------------------------------------------------------
float vtkSDFNonUniformScale::MapDistance(float d, const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfClampToRegion(
    d * this->PackedFloat(3), p, this->PackedVec3(4), this->PackedVec3(7), 1.0f);
}

std::string vtkSDFNonUniformScale::DistanceGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "sdfClampToRegion(d * " + w->Uniform(o + 3) + ", p, " + w->UniformVec3(o + 4) + ", " +
    w->UniformVec3(o + 7) + ", 1.0f)";
}

//------------------------------------------------------------------------------
bool vtkSDFNonUniformScale::ComputeBounds(double b[6])
{
  if (!sdftrace::ComputeChildBounds(this, b))
  {
    return false;
  }
  const glm::vec3 s = this->PackedVec3(0);
  sdftrace::SetBox(b, sdftrace::BoxMin(b) * s, sdftrace::BoxMax(b) * s);
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFNonUniformScale::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

vtkSDFUnaryPointBatchMacro(vtkSDFNonUniformScale);

vtkSDFUnaryDistanceBatchMacro(vtkSDFNonUniformScale);
