#include "vtkSDFTorus.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFTorus);

using sdftrace::SetBox;

//------------------------------------------------------------------------------
vtkSDFTorus::vtkSDFTorus()
{
  this->AddParameter("center", 0, 0, 0, ANY);
  this->AddParameter("majorRadius", 1.0, POSITIVE);
  this->AddParameter("minorRadius", 0.25, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFTorus::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfTorus(p - this->PackedVec3(0), this->PackedFloat(3), this->PackedFloat(4));
}

//------------------------------------------------------------------------------
void vtkSDFTorus::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody = "  return sdfTorus(p - " + w->UniformVec3(o + 0) + ", " + w->Uniform(o + 3) + ", " +
    w->Uniform(o + 4) + ");\n";
}

//------------------------------------------------------------------------------
bool vtkSDFTorus::ComputeBounds(double b[6])
{
  this->Update();
  const glm::vec3 c = this->PackedVec3(0);
  const float R = this->PackedFloat(3) + this->PackedFloat(4);
  const float r = this->PackedFloat(4);
  SetBox(b, c - glm::vec3(R, r, R), c + glm::vec3(R, r, R));
  return true;
}

void vtkSDFTorus::GetCenter(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("center", i);
  }
}

//------------------------------------------------------------------------------
void vtkSDFTorus::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFTorus::EvaluateBatch(const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFTorus::Evaluate(p[i]);
  }
}
