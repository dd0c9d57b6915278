#include "vtkSDFNonUniformScale.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFNonUniformScale);

//------------------------------------------------------------------------------
vtkSDFNonUniformScale::vtkSDFNonUniformScale()
{
  this->AddParameter("factors", 1, 1, 1, POSITIVE);
}

//------------------------------------------------------------------------------
void vtkSDFNonUniformScale::ComputeDerivedValues(std::vector<float>& packed)
{
  packed.push_back(std::min(packed[0], std::min(packed[1], packed[2])));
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
float vtkSDFNonUniformScale::MapDistance(float d, const glm::vec3&) const
{
  using namespace sdftrace::glsl;
  return d * this->PackedFloat(3);
}

std::string vtkSDFNonUniformScale::DistanceGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "d * " + w->Uniform(o + 3);
}

//------------------------------------------------------------------------------
bool vtkSDFNonUniformScale::ComputeBounds(double b[6])
{
  this->Update();
  if (this->Children.empty() || !this->Children[0]->ComputeBounds(b))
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
