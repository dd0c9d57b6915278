#include "vtkSDFSmoothUnion.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFSmoothUnion);

//------------------------------------------------------------------------------
vtkSDFSmoothUnion::vtkSDFSmoothUnion()
{
  this->AddParameter("radius", 0.5, POSITIVE);
}

//------------------------------------------------------------------------------
double vtkSDFSmoothUnion::GetLipschitz()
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
float vtkSDFSmoothUnion::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  float d = this->Children[0]->Evaluate(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = sdfSmoothUnion(d, this->Children[i]->Evaluate(p), this->PackedFloat(0));
  }
  return d;
}

//------------------------------------------------------------------------------
glm::vec4 vtkSDFSmoothUnion::EvaluateChildrenColor(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  vec4 d = this->Children[0]->EvaluateColor(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = sdfSmoothUnionC(d, this->Children[i]->EvaluateColor(p), this->PackedFloat(0));
  }
  return d;
}

//------------------------------------------------------------------------------
void vtkSDFSmoothUnion::WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
  std::string& floatBody, std::string& colorBody)
{
  (void)w;
  (void)o;
  floatBody = "  float d = " + children[0] + "(p);\n";
  colorBody = "  vec4 d = " + children[0] + "c(p);\n";
  for (size_t i = 1; i < children.size(); ++i)
  {
    floatBody += "  d = sdfSmoothUnion(d, " + children[i] + "(p), " + w->Uniform(o) + ");\n";
    colorBody += "  d = sdfSmoothUnionC(d, " + children[i] + "c(p), " + w->Uniform(o) + ");\n";
  }
  floatBody += "  return d;\n";
  colorBody += "  return d;\n";
}

//------------------------------------------------------------------------------
bool vtkSDFSmoothUnion::ComputeBounds(double b[6])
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
  // The smooth minimum lies at most radius/4 below min(a, b), and the children are
  // folded in one by one: with n children the surface may bulge out by (n - 1) radius/4.
  const double folds = std::max(static_cast<double>(this->Children.size()) - 1.0, 1.0);
  sdftrace::PadBox(b, 0.25 * folds * this->PackedFloat(0));
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFSmoothUnion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
