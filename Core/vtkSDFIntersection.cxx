#include "vtkSDFIntersection.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFIntersection);

// Packed layout: region min 0-2, max 3-5 (see ComputeDerivedValues).
namespace
{
constexpr int RegionAt = 0;
bool IntersectChildBounds(const std::vector<vtkSDFNode*>& children, double b[6]);
}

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
  return sdfClampToRegion(d, p, this->PackedVec3(RegionAt), this->PackedVec3(RegionAt + 3), 1.0f);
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
  d.x = sdfClampToRegion(d.x, p, this->PackedVec3(RegionAt), this->PackedVec3(RegionAt + 3), 1.0f);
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
  const std::string region = w->UniformVec3(o + RegionAt) + ", " + w->UniformVec3(o + RegionAt + 3);
  floatBody += "  return sdfClampToRegion(d, p, " + region + ", 1.0f);\n";
  colorBody += "  d.x = sdfClampToRegion(d.x, p, " + region + ", 1.0f);\n  return d;\n";
}

//------------------------------------------------------------------------------
bool vtkSDFIntersection::ComputeBounds(double b[6])
{
  this->Update();
  return IntersectChildBounds(this->Children, b);
}

//------------------------------------------------------------------------------
void vtkSDFIntersection::ComputeDerivedValues(std::vector<float>& packed)
{
  // The max of the children only underestimates the distance to the intersection's box
  // (by up to sqrt(3) where different children are nearest along different axes); its
  // max with that distance keeps the zero set, which lies in the box, and keeps the value
  // at least the distance to the box outside it, which round, onion and smooth union
  // (and rotate, through them) rely on.
  double b[6];
  const bool bounded = IntersectChildBounds(this->Children, b);
  sdftrace::PushRegion(packed, bounded, b);
}

namespace
{
bool IntersectChildBounds(const std::vector<vtkSDFNode*>& children, double b[6])
{
  bool any = false;
  for (vtkSDFNode* c : children)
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
}

//------------------------------------------------------------------------------
void vtkSDFIntersection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
