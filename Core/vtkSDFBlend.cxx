#include "vtkSDFBlend.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFBlend);

//------------------------------------------------------------------------------
vtkSDFBlend::vtkSDFBlend()
{
  this->AddParameter("factor", 0.5, UNIT_INTERVAL);
}

//------------------------------------------------------------------------------
double vtkSDFBlend::GetLipschitz()
{
  this->Update();
  if (this->Children.size() < 2)
  {
    // Incomplete tree (Validate() reports it): do not read past the children.
    return 1.0;
  }
  const double t = this->PackedFloat(0);
  return std::abs(1.0 - t) * this->Children[0]->GetLipschitz() +
    std::abs(t) * this->Children[1]->GetLipschitz();
}

//------------------------------------------------------------------------------
float vtkSDFBlend::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  float d = this->Children[0]->Evaluate(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = sdfBlend(d, this->Children[i]->Evaluate(p), this->PackedFloat(0));
  }
  return d;
}

//------------------------------------------------------------------------------
glm::vec4 vtkSDFBlend::EvaluateChildrenColor(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  vec4 d = this->Children[0]->EvaluateColor(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = sdfBlendC(d, this->Children[i]->EvaluateColor(p), this->PackedFloat(0));
  }
  return d;
}

//------------------------------------------------------------------------------
void vtkSDFBlend::WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
  std::string& floatBody, std::string& colorBody)
{
  (void)w;
  (void)o;
  floatBody = "  float d = " + children[0] + "(p);\n";
  colorBody = "  vec4 d = " + children[0] + "c(p);\n";
  for (size_t i = 1; i < children.size(); ++i)
  {
    floatBody += "  d = sdfBlend(d, " + children[i] + "(p), " + w->Uniform(o) + ");\n";
    colorBody += "  d = sdfBlendC(d, " + children[i] + "c(p), " + w->Uniform(o) + ");\n";
  }
  floatBody += "  return d;\n";
  colorBody += "  return d;\n";
}

//------------------------------------------------------------------------------
bool vtkSDFBlend::ComputeBounds(double b[6])
{
  this->Update();
  bool first = true;
  for (vtkSDFNode* c : this->Children)
  {
    double cb[6];
    if (!c->ComputeBounds(cb))
    {
      return false;
    }
    if (first)
    {
      std::copy(cb, cb + 6, b);
      first = false;
    }
    else
    {
      sdftrace::MergeBox(b, cb);
    }
  }
  if (first)
  {
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFBlend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
