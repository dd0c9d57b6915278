#include "vtkSDFUnion.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFUnion);

//------------------------------------------------------------------------------
vtkSDFUnion::vtkSDFUnion() = default;

//------------------------------------------------------------------------------
double vtkSDFUnion::GetLipschitz()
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
float vtkSDFUnion::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  float d = this->Children[0]->Evaluate(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = sdfUnion(d, this->Children[i]->Evaluate(p));
  }
  return d;
}

//------------------------------------------------------------------------------
glm::vec4 vtkSDFUnion::EvaluateChildrenColor(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  vec4 d = this->Children[0]->EvaluateColor(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = sdfUnionC(d, this->Children[i]->EvaluateColor(p));
  }
  return d;
}

//------------------------------------------------------------------------------
void vtkSDFUnion::WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
  std::string& floatBody, std::string& colorBody)
{
  (void)w;
  (void)o;
  floatBody = "  float d = " + children[0] + "(p);\n";
  colorBody = "  vec4 d = " + children[0] + "c(p);\n";
  for (size_t i = 1; i < children.size(); ++i)
  {
    floatBody += "  d = sdfUnion(d, " + children[i] + "(p));\n";
    colorBody += "  d = sdfUnionC(d, " + children[i] + "c(p));\n";
  }
  floatBody += "  return d;\n";
  colorBody += "  return d;\n";
}

//------------------------------------------------------------------------------
bool vtkSDFUnion::ComputeBounds(double b[6])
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
void vtkSDFUnion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
