#include "vtkSDFCylinder.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFCylinder);

using sdftrace::SetBox;

//------------------------------------------------------------------------------
vtkSDFCylinder::vtkSDFCylinder()
{
  this->AddParameter("center", 0, 0, 0, ANY);
  this->AddParameter("radius", 1.0, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFCylinder::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfInfiniteCylinder(p - this->PackedVec3(0), this->PackedFloat(3));
}

//------------------------------------------------------------------------------
void vtkSDFCylinder::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody =
    "  return sdfInfiniteCylinder(p - " + w->UniformVec3(o + 0) + ", " + w->Uniform(o + 3) + ");\n";
}

//------------------------------------------------------------------------------
bool vtkSDFCylinder::ComputeBounds(double b[6])
{
  this->Update();
  (void)b;
  return false;
}

void vtkSDFCylinder::GetCenter(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("center", i);
  }
}

//------------------------------------------------------------------------------
void vtkSDFCylinder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFCylinder::EvaluateBatch(const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFCylinder::Evaluate(p[i]);
  }
}
