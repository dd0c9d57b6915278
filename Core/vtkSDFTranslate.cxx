#include "vtkSDFTranslate.h"

#include "vtkSDFUnaryDefinition.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFTranslate);

//------------------------------------------------------------------------------
vtkSDFTranslate::vtkSDFTranslate()
{
  this->AddParameter("offset", 0, 0, 0, ANY);
}

//------------------------------------------------------------------------------
glm::vec3 vtkSDFTranslate::MapPoint(const glm::vec3& p) const
{
  return p - this->PackedVec3(0);
}

std::string vtkSDFTranslate::PointGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "  vec3 q = p - " + w->UniformVec3(o) + ";\n";
}

//------------------------------------------------------------------------------
bool vtkSDFTranslate::ComputeBounds(double b[6])
{
  if (!sdftrace::ComputeChildBounds(this, b))
  {
    return false;
  }
  const glm::vec3 t = this->PackedVec3(0);
  sdftrace::SetBox(b, sdftrace::BoxMin(b) + t, sdftrace::BoxMax(b) + t);
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFTranslate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

vtkSDFUnaryPointBatchMacro(vtkSDFTranslate);
