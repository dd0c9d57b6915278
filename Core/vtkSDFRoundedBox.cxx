#include "vtkSDFRoundedBox.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFRoundedBox);

using sdftrace::SetBox;

//------------------------------------------------------------------------------
vtkSDFRoundedBox::vtkSDFRoundedBox()
{
  this->AddParameter("center", 0, 0, 0, ANY);
  this->AddParameter("size", 1, 1, 1, POSITIVE);
  this->AddParameter("radius", 0.1, NON_NEGATIVE);
}

//------------------------------------------------------------------------------
float vtkSDFRoundedBox::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfRoundedBox(p - this->PackedVec3(0), this->PackedVec3(3), this->PackedFloat(6));
}

//------------------------------------------------------------------------------
void vtkSDFRoundedBox::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody = "  return sdfRoundedBox(p - " + w->UniformVec3(o + 0) + ", " + w->UniformVec3(o + 3) +
    ", " + w->Uniform(o + 6) + ");\n";
}

//------------------------------------------------------------------------------
bool vtkSDFRoundedBox::ComputeBounds(double b[6])
{
  this->Update();
  const glm::vec3 c = this->PackedVec3(0);
  const glm::vec3 h = this->PackedVec3(3) + glm::vec3(this->PackedFloat(6));
  SetBox(b, c - h, c + h);
  return true;
}

void vtkSDFRoundedBox::GetCenter(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("center", i);
  }
}

void vtkSDFRoundedBox::GetSize(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("size", i);
  }
}

//------------------------------------------------------------------------------
void vtkSDFRoundedBox::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFRoundedBox::EvaluateBatch(
  const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFRoundedBox::Evaluate(p[i]);
  }
}
