#include "vtkSDFIntersection.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFIntersection);

//------------------------------------------------------------------------------
vtkSDFIntersection::vtkSDFIntersection() = default;

//------------------------------------------------------------------------------
double vtkSDFIntersection::GetLipschitz()
{
  // The operator's gradient is a convex combination of (or equal to one of) the
  // children's, so the largest child constant holds.
  double l = 1.0;
  for (vtkSDFNode* c : this->Children)
  {
    l = std::max(l, c->GetLipschitz());
  }
  return l;
}

//------------------------------------------------------------------------------
float vtkSDFIntersection::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  float d = this->Children[0]->Evaluate(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = sdfIntersection(d, this->Children[i]->Evaluate(p));
  }
  return d;
}

//------------------------------------------------------------------------------
glm::vec4 vtkSDFIntersection::EvaluateChildrenColor(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  vec4 d = this->Children[0]->EvaluateColor(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = sdfIntersectionC(d, this->Children[i]->EvaluateColor(p));
  }
  return d;
}

//------------------------------------------------------------------------------
void vtkSDFIntersection::WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
  std::string& floatBody, std::string& colorBody)
{
  (void)w;
  (void)o;
  floatBody = "  float d = " + children[0] + "(p);\n";
  colorBody = "  vec4 d = " + children[0] + "c(p);\n";
  for (size_t i = 1; i < children.size(); ++i)
  {
    floatBody += "  d = sdfIntersection(d, " + children[i] + "(p));\n";
    colorBody += "  d = sdfIntersectionC(d, " + children[i] + "c(p));\n";
  }
  floatBody += "  return d;\n";
  colorBody += "  return d;\n";
}

//------------------------------------------------------------------------------
bool vtkSDFIntersection::ComputeBounds(double b[6])
{
  this->Update();
  bool any = false;
  for (vtkSDFNode* c : this->Children)
  {
    double cb[6];
    if (!c->ComputeBounds(cb))
    {
      continue;
    }
    if (!any)
    {
      std::copy(cb, cb + 6, b);
      any = true;
    }
    else
    {
      sdftrace::IntersectBox(b, cb);
    }
  }
  return any;
}

//------------------------------------------------------------------------------
void vtkSDFIntersection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
