#include "vtkSDFSmoothDifference.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFSmoothDifference);

//------------------------------------------------------------------------------
vtkSDFSmoothDifference::vtkSDFSmoothDifference()
{
  this->AddParameter("radius", 0.5, POSITIVE);
}

//------------------------------------------------------------------------------
double vtkSDFSmoothDifference::GetLipschitz()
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
float vtkSDFSmoothDifference::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  float d = this->Children[0]->Evaluate(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = sdfSmoothDifference(d, this->Children[i]->Evaluate(p), this->PackedFloat(0));
  }
  return d;
}

//------------------------------------------------------------------------------
glm::vec4 vtkSDFSmoothDifference::EvaluateChildrenColor(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  vec4 d = this->Children[0]->EvaluateColor(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = sdfSmoothDifferenceC(d, this->Children[i]->EvaluateColor(p), this->PackedFloat(0));
  }
  return d;
}

//------------------------------------------------------------------------------
void vtkSDFSmoothDifference::WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
  std::string& floatBody, std::string& colorBody)
{
  (void)w;
  (void)o;
  floatBody = "  float d = " + children[0] + "(p);\n";
  colorBody = "  vec4 d = " + children[0] + "c(p);\n";
  for (size_t i = 1; i < children.size(); ++i)
  {
    floatBody += "  d = sdfSmoothDifference(d, " + children[i] + "(p), " + w->Uniform(o) + ");\n";
    colorBody += "  d = sdfSmoothDifferenceC(d, " + children[i] + "c(p), " + w->Uniform(o) + ");\n";
  }
  floatBody += "  return d;\n";
  colorBody += "  return d;\n";
}

//------------------------------------------------------------------------------
bool vtkSDFSmoothDifference::ComputeBounds(double b[6])
{
  this->Update();
  return !this->Children.empty() && this->Children[0]->ComputeBounds(b);
}

//------------------------------------------------------------------------------
void vtkSDFSmoothDifference::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
