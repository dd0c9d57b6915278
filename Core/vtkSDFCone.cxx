#include "vtkSDFCone.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFCone);

using sdftrace::SetBox;

//------------------------------------------------------------------------------
vtkSDFCone::vtkSDFCone()
{
  this->AddParameter("center", 0, 0, 0, ANY);
  this->AddParameter("halfHeight", 1.0, POSITIVE);
  this->AddParameter("radius1", 1.0, NON_NEGATIVE);
  this->AddParameter("radius2", 0.0, NON_NEGATIVE);
}

//------------------------------------------------------------------------------
float vtkSDFCone::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfCappedCone(
    p - this->PackedVec3(0), this->PackedFloat(3), this->PackedFloat(4), this->PackedFloat(5));
}

//------------------------------------------------------------------------------
void vtkSDFCone::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody = "  return sdfCappedCone(p - " + w->UniformVec3(o + 0) + ", " + w->Uniform(o + 3) +
    ", " + w->Uniform(o + 4) + ", " + w->Uniform(o + 5) + ");\n";
}

//------------------------------------------------------------------------------
bool vtkSDFCone::ComputeBounds(double b[6])
{
  this->Update();
  const glm::vec3 c = this->PackedVec3(0);
  const float r = std::max(this->PackedFloat(4), this->PackedFloat(5));
  const glm::vec3 h(r, this->PackedFloat(3), r);
  SetBox(b, c - h, c + h);
  return true;
}

void vtkSDFCone::GetCenter(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("center", i);
  }
}

//------------------------------------------------------------------------------
void vtkSDFCone::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFCone::EvaluateBatch(const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFCone::Evaluate(p[i]);
  }
}
