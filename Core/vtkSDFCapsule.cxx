#include "vtkSDFCapsule.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFCapsule);

using sdftrace::SetBox;

//------------------------------------------------------------------------------
vtkSDFCapsule::vtkSDFCapsule()
{
  this->AddParameter("pointA", 0, -1, 0, ANY);
  this->AddParameter("pointB", 0, 1, 0, ANY);
  this->AddParameter("radius", 0.5, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFCapsule::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfCapsule(p, this->PackedVec3(0), this->PackedVec3(3), this->PackedFloat(6));
}

//------------------------------------------------------------------------------
void vtkSDFCapsule::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody = "  return sdfCapsule(p, " + w->UniformVec3(o + 0) + ", " + w->UniformVec3(o + 3) +
    ", " + w->Uniform(o + 6) + ");\n";
}

//------------------------------------------------------------------------------
bool vtkSDFCapsule::ComputeBounds(double b[6])
{
  this->Update();
  const glm::vec3 a = this->PackedVec3(0);
  const glm::vec3 c = this->PackedVec3(3);
  const glm::vec3 r(this->PackedFloat(6));
  SetBox(b, glm::min(a, c) - r, glm::max(a, c) + r);
  return true;
}

void vtkSDFCapsule::GetPointA(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("pointA", i);
  }
}

void vtkSDFCapsule::GetPointB(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("pointB", i);
  }
}

//------------------------------------------------------------------------------
void vtkSDFCapsule::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFCapsule::EvaluateBatch(const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFCapsule::Evaluate(p[i]);
  }
}
