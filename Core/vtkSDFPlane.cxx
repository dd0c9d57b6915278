#include "vtkSDFPlane.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFPlane);

using sdftrace::SetBox;

//------------------------------------------------------------------------------
vtkSDFPlane::vtkSDFPlane()
{
  this->AddParameter("normal", 0, 1, 0, ANY);
  this->AddParameter("offset", 0.0, ANY);
}

//------------------------------------------------------------------------------
void vtkSDFPlane::ComputeDerivedValues(std::vector<float>& packed)
{
  glm::vec3 n(packed[0], packed[1], packed[2]);
  float len = glm::length(n);
  if (!(len > 0.0f))
  {
    vtkErrorMacro(<< "plane.normal must not be zero");
    n = glm::vec3(0.0f, 1.0f, 0.0f);
    len = 1.0f;
  }
  n /= len;
  packed.push_back(n.x);
  packed.push_back(n.y);
  packed.push_back(n.z);
}

//------------------------------------------------------------------------------
float vtkSDFPlane::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfPlane(p, this->PackedVec3(4), this->PackedFloat(3));
}

//------------------------------------------------------------------------------
void vtkSDFPlane::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody = "  return sdfPlane(p, " + w->UniformVec3(o + 4) + ", " + w->Uniform(o + 3) + ");\n";
}

//------------------------------------------------------------------------------
bool vtkSDFPlane::ComputeBounds(double b[6])
{
  this->Update();
  (void)b;
  return false;
}

void vtkSDFPlane::GetNormal(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("normal", i);
  }
}

//------------------------------------------------------------------------------
void vtkSDFPlane::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFPlane::EvaluateBatch(const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFPlane::Evaluate(p[i]);
  }
}
