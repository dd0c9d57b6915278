#include "vtkSDFFoldNode.h"

#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkSDFFoldNode::vtkSDFFoldNode() = default;
vtkSDFFoldNode::~vtkSDFFoldNode() = default;

//------------------------------------------------------------------------------
double vtkSDFFoldNode::GetLipschitz()
{
  double l = 1.0;
  for (vtkSDFNode* c : this->Children)
  {
    l = std::max(l, c->GetLipschitz());
  }
  return l;
}

//------------------------------------------------------------------------------
float vtkSDFFoldNode::ClampToRegion(float d, const glm::vec3& p) const
{
  return sdftrace::glsl::sdfClampToRegion(
    d, p, this->PackedVec3(this->RegionAt), this->PackedVec3(this->RegionAt + 3), 1.0f);
}

//------------------------------------------------------------------------------
const vtkSDFFoldNode::Operator& vtkSDFFoldNode::GetOperator() const
{
  int count = 0;
  const Operator* operators = this->GetOperators(count);
  return operators[this->Operation >= 0 && this->Operation < count ? this->Operation : 0];
}

void vtkSDFFoldNode::SetOperation(int operation)
{
  int count = 0;
  this->GetOperators(count);
  if (operation < 0 || operation >= count)
  {
    vtkErrorMacro(<< this->GetNodeType() << ": no operation " << operation << " (0 to " << count - 1
                  << ")");
    return;
  }
  if (operation != this->Operation)
  {
    this->Operation = operation;
    this->Modified();
  }
}

int vtkSDFFoldNode::GetNumberOfOperations()
{
  int count = 0;
  this->GetOperators(count);
  return count;
}

const char* vtkSDFFoldNode::GetNodeType()
{
  return this->GetOperator().Type;
}

const char* vtkSDFFoldNode::GetOperatorName()
{
  return this->GetOperator().Function;
}

int vtkSDFFoldNode::GetMinimumNumberOfChildren()
{
  return this->GetOperator().MinimumChildren;
}

int vtkSDFFoldNode::GetMaximumNumberOfChildren()
{
  return this->GetOperator().MaximumChildren;
}

//------------------------------------------------------------------------------
void vtkSDFFoldNode::EvaluateBatch(const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  this->Children[0]->EvaluateBatch(p, d, n);
  float other[MaximumBatchSize];
  for (size_t c = 1; c < this->Children.size(); ++c)
  {
    this->Children[c]->EvaluateBatch(p, other, n);
    this->CombineBatch(d, other, n);
  }
  if (this->RegionAt >= 0)
  {
    const glm::vec3 lo = this->PackedVec3(this->RegionAt);
    const glm::vec3 hi = this->PackedVec3(this->RegionAt + 3);
    for (int i = 0; i < n; ++i)
    {
      d[i] = sdftrace::glsl::sdfClampToRegion(d[i], p[i], lo, hi, 1.0f);
    }
  }
}

//------------------------------------------------------------------------------
glm::vec4 vtkSDFFoldNode::EvaluateChildrenColor(const glm::vec3& p) const
{
  glm::vec4 d = this->Children[0]->EvaluateColor(p);
  for (size_t i = 1; i < this->Children.size(); ++i)
  {
    d = this->CombineColor(d, this->Children[i]->EvaluateColor(p));
  }
  if (this->RegionAt >= 0)
  {
    d.x = sdftrace::glsl::sdfClampToRegion(
      d.x, p, this->PackedVec3(this->RegionAt), this->PackedVec3(this->RegionAt + 3), 1.0f);
  }
  return d;
}

//------------------------------------------------------------------------------
void vtkSDFFoldNode::WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
  std::string& floatBody, std::string& colorBody)
{
  const std::string op = this->GetOperator().Function;
  const std::string extra = this->HasOperatorParameter() ? ", " + w->Uniform(o) : "";
  floatBody = "  float d = " + children[0] + "(p);\n";
  colorBody = "  vec4 d = " + children[0] + "c(p);\n";
  for (size_t i = 1; i < children.size(); ++i)
  {
    floatBody += "  d = " + op + "(d, " + children[i] + "(p)" + extra + ");\n";
    colorBody += "  d = " + op + "C(d, " + children[i] + "c(p)" + extra + ");\n";
  }
  if (this->RegionAt >= 0)
  {
    const std::string region =
      w->UniformVec3(o + this->RegionAt) + ", " + w->UniformVec3(o + this->RegionAt + 3);
    floatBody += "  d = sdfClampToRegion(d, p, " + region + ", 1.0f);\n";
    colorBody += "  d.x = sdfClampToRegion(d.x, p, " + region + ", 1.0f);\n";
  }
  floatBody += "  return d;\n";
  colorBody += "  return d;\n";
}

//------------------------------------------------------------------------------
void vtkSDFFoldNode::ComputeDerivedValues(std::vector<float>& packed)
{
  this->RegionAt = -1;
  if (this->GetOperator().BoundsRule == INTERSECTION_BOUNDS)
  {
    // The max of the children only underestimates the distance to the intersection's
    // box (by up to sqrt(3) where different children are nearest along different axes);
    // its max with that distance keeps the zero set, which lies in the box, and keeps the
    // value at least the distance to the box outside it, which round, onion and smooth
    // union (and rotate, through them) rely on.
    double b[6];
    const bool bounded = this->ComputeChildBounds(b);
    this->RegionAt = static_cast<int>(packed.size());
    sdftrace::PushRegion(packed, bounded, b);
  }
}

//------------------------------------------------------------------------------
bool vtkSDFFoldNode::ComputeChildBounds(double b[6])
{
  if (this->Children.empty())
  {
    return false;
  }
  if (this->GetOperator().BoundsRule == FIRST_CHILD_BOUNDS)
  {
    return this->Children[0]->ComputeBounds(b);
  }
  const bool intersect = this->GetOperator().BoundsRule == INTERSECTION_BOUNDS;
  bool any = false;
  for (vtkSDFNode* c : this->Children)
  {
    double cb[6];
    if (!c->ComputeBounds(cb))
    {
      // An unbounded child does not limit an intersection; a union's bounded part
      // (ComputeFiniteBounds) is that of its bounded children.
      if (intersect || vtkSDFNode::IsComputingFiniteBounds())
      {
        continue;
      }
      return false;
    }
    if (!any)
    {
      std::copy(cb, cb + 6, b);
      any = true;
    }
    else if (intersect)
    {
      sdftrace::IntersectBox(b, cb);
    }
    else
    {
      sdftrace::MergeBox(b, cb);
    }
  }
  return any;
}

//------------------------------------------------------------------------------
bool vtkSDFFoldNode::ComputeBounds(double b[6])
{
  this->Update();
  if (!this->ComputeChildBounds(b))
  {
    return false;
  }
  sdftrace::PadBox(b, this->GetBoundsPadding());
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFFoldNode::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Operator: " << this->GetOperatorName() << "\n";
}
