#include "vtkSDFSphere.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFSphere);

using sdftrace::SetBox;

//------------------------------------------------------------------------------
vtkSDFSphere::vtkSDFSphere()
{
  this->AddParameter("center", 0, 0, 0, ANY);
  this->AddParameter("radius", 1.0, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFSphere::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfSphere(p - this->PackedVec3(0), this->PackedFloat(3));
}

//------------------------------------------------------------------------------
void vtkSDFSphere::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody = "  return sdfSphere(p - " + w->UniformVec3(o + 0) + ", " + w->Uniform(o + 3) + ");\n";
}

//------------------------------------------------------------------------------
bool vtkSDFSphere::ComputeBounds(double b[6])
{
  this->Update();
  const float r = this->PackedFloat(3);
  const glm::vec3 c = this->PackedVec3(0);
  SetBox(b, c - glm::vec3(r), c + glm::vec3(r));
  return true;
}

void vtkSDFSphere::GetCenter(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("center", i);
  }
}

//------------------------------------------------------------------------------
void vtkSDFSphere::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFSphere::EvaluateBatch(const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFSphere::Evaluate(p[i]);
  }
}
