#include "vtkSDFCappedCylinder.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFCappedCylinder);

using sdftrace::SetBox;

//------------------------------------------------------------------------------
vtkSDFCappedCylinder::vtkSDFCappedCylinder()
{
  this->AddParameter("center", 0, 0, 0, ANY);
  this->AddParameter("radius", 1.0, POSITIVE);
  this->AddParameter("halfHeight", 1.0, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFCappedCylinder::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfCappedCylinder(p - this->PackedVec3(0), this->PackedFloat(3), this->PackedFloat(4));
}

//------------------------------------------------------------------------------
void vtkSDFCappedCylinder::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody = "  return sdfCappedCylinder(p - " + w->UniformVec3(o + 0) + ", " + w->Uniform(o + 3) +
    ", " + w->Uniform(o + 4) + ");\n";
}

//------------------------------------------------------------------------------
bool vtkSDFCappedCylinder::ComputeBounds(double b[6])
{
  this->Update();
  const glm::vec3 c = this->PackedVec3(0);
  const glm::vec3 h(this->PackedFloat(3), this->PackedFloat(4), this->PackedFloat(3));
  SetBox(b, c - h, c + h);
  return true;
}

void vtkSDFCappedCylinder::GetCenter(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("center", i);
  }
}

//------------------------------------------------------------------------------
void vtkSDFCappedCylinder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFCappedCylinder::EvaluateBatch(
  const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFCappedCylinder::Evaluate(p[i]);
  }
}
