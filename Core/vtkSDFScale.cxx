#include "vtkSDFScale.h"

#include "vtkSDFUnaryDefinition.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFScale);

//------------------------------------------------------------------------------
vtkSDFScale::vtkSDFScale()
{
  this->AddParameter("factor", 1.0, POSITIVE);
}

//------------------------------------------------------------------------------
glm::vec3 vtkSDFScale::MapPoint(const glm::vec3& p) const
{
  return p / this->PackedFloat(0);
}

std::string vtkSDFScale::PointGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "  vec3 q = p / " + w->Uniform(o) + ";\n";
}

//------------------------------------------------------------------------------
float vtkSDFScale::MapDistance(float d, const glm::vec3&) const
{
  using namespace sdftrace::glsl;
  return d * this->PackedFloat(0);
}

std::string vtkSDFScale::DistanceGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "d * " + w->Uniform(o);
}

//------------------------------------------------------------------------------
bool vtkSDFScale::ComputeBounds(double b[6])
{
  if (!sdftrace::ComputeChildBounds(this, b))
  {
    return false;
  }
  const float s = this->PackedFloat(0);
  sdftrace::SetBox(b, sdftrace::BoxMin(b) * s, sdftrace::BoxMax(b) * s);
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFScale::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

vtkSDFUnaryPointBatchMacro(vtkSDFScale);

vtkSDFUnaryDistanceBatchMacro(vtkSDFScale);
