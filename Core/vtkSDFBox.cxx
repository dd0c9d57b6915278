#include "vtkSDFBox.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFBox);

using sdftrace::SetBox;

//------------------------------------------------------------------------------
vtkSDFBox::vtkSDFBox()
{
  this->AddParameter("center", 0, 0, 0, ANY);
  this->AddParameter("size", 1, 1, 1, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFBox::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfBox(p - this->PackedVec3(0), this->PackedVec3(3));
}

//------------------------------------------------------------------------------
void vtkSDFBox::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody =
    "  return sdfBox(p - " + w->UniformVec3(o + 0) + ", " + w->UniformVec3(o + 3) + ");\n";
}

//------------------------------------------------------------------------------
bool vtkSDFBox::ComputeBounds(double b[6])
{
  this->Update();
  const glm::vec3 c = this->PackedVec3(0);
  const glm::vec3 h = this->PackedVec3(3);
  SetBox(b, c - h, c + h);
  return true;
}

void vtkSDFBox::GetCenter(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("center", i);
  }
}

void vtkSDFBox::GetSize(double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = this->GetParameter("size", i);
  }
}

//------------------------------------------------------------------------------
void vtkSDFBox::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFBox::EvaluateBatch(const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFBox::Evaluate(p[i]);
  }
}
