#include "vtkSDFFoldNode.h"

#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <numeric>

vtkSDFFoldNode::vtkSDFFoldNode() = default;
vtkSDFFoldNode::~vtkSDFFoldNode() = default;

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
// Out of line: inlined into the families' fold loops it made them slower (measured).
bool vtkSDFFoldNode::MayChange(const glm::vec3& p, int box, float d) const
{
  float reach = this->CullingSign > 0.0f ? d : -d;
  if (this->CullingSlack)
  {
    reach += this->OperatorParameter();
  }
  return sdftrace::glsl::sdfBoxNearer(p, this->PackedVec3(box), this->PackedVec3(box + 3), reach);
}

//------------------------------------------------------------------------------
void vtkSDFFoldNode::EvaluateBatch(const glm::vec3* __restrict p, float* __restrict d, int n) const
{
  // The points whose value a culled child may change are gathered, evaluated as one
  // smaller batch and combined back: the same decisions, so the same bits, as Evaluate().
  this->Children[static_cast<size_t>(this->Order[0])]->EvaluateBatch(p, d, n);
  float other[MaximumBatchSize];
  glm::vec3 near[MaximumBatchSize];
  unsigned char index[MaximumBatchSize];
  for (size_t j = 1; j < this->Children.size(); ++j)
  {
    const size_t c = static_cast<size_t>(this->Order[j]);
    int m = n;
    if (this->BoxAt[c] >= 0)
    {
      // The tests first, in a loop without stores that depend on them.
      bool pass[MaximumBatchSize];
      for (int i = 0; i < n; ++i)
      {
        pass[i] = this->MayChange(p[i], this->BoxAt[c], d[i]);
      }
      m = 0;
      for (int i = 0; i < n; ++i)
      {
        index[m] = static_cast<unsigned char>(i);
        near[m] = p[i];
        m += pass[i] ? 1 : 0;
      }
    }
    if (m == n)
    {
      this->Children[c]->EvaluateBatch(p, other, n);
      this->CombineBatch(d, other, n);
    }
    else if (m > 0)
    {
      this->Children[c]->EvaluateBatch(near, other, m);
      this->CombineScattered(d, other, index, m);
    }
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
  floatBody = "  float d = " + children[static_cast<size_t>(this->Order[0])] + "(p);\n";
  colorBody = "  vec4 d = " + children[0] + "c(p);\n";
  for (size_t j = 1; j < children.size(); ++j)
  {
    const size_t i = static_cast<size_t>(this->Order[j]);
    const std::string call = "d = " + op + "(d, " + children[i] + "(p)" + extra + ");\n";
    if (w->GetCullChildren() && this->BoxAt[i] >= 0)
    {
      const int box = o + this->BoxAt[i];
      floatBody += "  if (sdfBoxNearer(p, " + w->UniformVec3(box) + ", " + w->UniformVec3(box + 3) +
        ", " + this->CullingReach(w, o) + "))\n  {\n    " + call + "  }\n";
    }
    else
    {
      floatBody += "  " + call;
    }
    colorBody += "  d = " + op + "C(d, " + children[j] + "c(p)" + extra + ");\n";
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
std::string vtkSDFFoldNode::CullingReach(vtkSDFGLSLWriter* w, int o)
{
  // The same arithmetic as MayChange().
  const std::string d = this->CullingSign > 0.0f ? "d" : "-d";
  return this->CullingSlack ? d + " + " + w->Uniform(o) : d;
}

//------------------------------------------------------------------------------
void vtkSDFFoldNode::ComputeCulling(std::vector<float>& packed)
{
  const size_t n = this->Children.size();
  this->Order.resize(n);
  std::iota(this->Order.begin(), this->Order.end(), 0);
  this->BoxAt.assign(n, -1);
  const int rule = this->GetOperator().CullingRule;
  this->CullingSign = rule == SUBTRAHEND_CULLING ? -1.0f : 1.0f;
  this->CullingSlack = this->HasOperatorParameter();
  if (rule == NO_CULLING || n < 2)
  {
    return;
  }
  std::vector<bool> tested(n, false);
  for (size_t i = 1; i < n; ++i)
  {
    tested[i] = (rule != SUBTRAHEND_CULLING || i == 1) &&
      this->Children[i]->GetEvaluationCost() >= vtkSDFNode::GetCullingCost();
  }
  if (rule == UNORDERED_CULLING)
  {
    tested[0] = this->Children[0]->GetEvaluationCost() >= vtkSDFNode::GetCullingCost();
    std::stable_partition(this->Order.begin(), this->Order.end(),
      [&](int i) { return !tested[static_cast<size_t>(i)]; });
    // The first child evaluated sets the value that the others are tested against.
    tested[static_cast<size_t>(this->Order[0])] = false;
  }
  for (size_t i = 0; i < n; ++i)
  {
    if (tested[i])
    {
      double b[6];
      const bool bounded = this->Children[i]->ComputeBounds(b);
      this->BoxAt[i] = static_cast<int>(packed.size());
      sdftrace::PushCullingBox(packed, bounded, b);
    }
  }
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
  this->ComputeCulling(packed);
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
