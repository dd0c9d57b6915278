#include "vtkSDFEllipsoid.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFEllipsoid);

using sdftrace::SetBox;

//------------------------------------------------------------------------------
vtkSDFEllipsoid::vtkSDFEllipsoid()
{
  this->AddParameter("center", 0, 0, 0, ANY);
  this->AddParameter("radii", 1, 0.5, 0.25, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFEllipsoid::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfEllipsoid(p - this->PackedVec3(0), this->PackedVec3(3));
}

//------------------------------------------------------------------------------
void vtkSDFEllipsoid::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody =
    "  return sdfEllipsoid(p - " + w->UniformVec3(o + 0) + ", " + w->UniformVec3(o + 3) + ");\n";
}

//------------------------------------------------------------------------------
bool vtkSDFEllipsoid::ComputeBounds(double b[6])
{
  this->Update();
  const glm::vec3 c = this->PackedVec3(0);
  const glm::vec3 r = this->PackedVec3(3);
  SetBox(b, c - r, c + r);
  return true;
}

void vtkSDFEllipsoid::GetCenter(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("center", i);
  }
}

void vtkSDFEllipsoid::GetRadii(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("radii", i);
  }
}

//------------------------------------------------------------------------------
void vtkSDFEllipsoid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFEllipsoid::EvaluateBatch(const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFEllipsoid::Evaluate(p[i]);
  }
}
