#include "vtkSDFFoldNode.h"

#include "vtkSDFChildBVH.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFLanes.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFPrimitive.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <limits>
#include <map>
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
void vtkSDFFoldNode::EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const
{
  if (this->Run)
  {
    for (int i = 0; i < n; ++i)
    {
      d[i] = this->EvaluateWithRun(p.Get(i));
    }
    return;
  }
  // The lanes whose value a culled child may change are gathered, evaluated as one
  // smaller batch and combined back: the same decisions, so the same bits, as Evaluate().
  this->Children[static_cast<size_t>(this->Order[0])]->EvaluateLanes(p, d, n);
  float other[MaximumBatchSize];
  vtkSDFPointBatch near;
  unsigned char index[MaximumBatchSize];
  for (size_t j = 1; j < this->Children.size(); ++j)
  {
    const size_t c = static_cast<size_t>(this->Order[j]);
    const int m = this->BoxAt[c] >= 0 ? this->GatherNear(p, d, n, this->BoxAt[c], near, index) : n;
    if (m == n)
    {
      this->Children[c]->EvaluateLanes(p, other, n);
      this->CombineBatch(d, other, n);
    }
    else if (m > 0)
    {
      this->Children[c]->EvaluateLanes(near, other, m);
      this->CombineScattered(d, other, index, m);
    }
  }
  if (this->RegionAt >= 0)
  {
    const glm::vec3 lo = this->PackedVec3(this->RegionAt);
    const glm::vec3 hi = this->PackedVec3(this->RegionAt + 3);
    sdftrace::ForLanes(
      [&]()
      {
        float* __restrict out = d;
        for (int i = 0; i < n; ++i)
        {
          out[i] = sdftrace::glsl::sdfClampToRegion(out[i], p.Get(i), lo, hi, 1.0f);
        }
      });
  }
}

//------------------------------------------------------------------------------
int vtkSDFFoldNode::GatherNear(const vtkSDFPointBatch& p, const float* d, int n, int box,
  vtkSDFPointBatch& near, unsigned char* index) const
{
  // MayChange() for every lane in a vectorised loop, then the passing lanes compacted.
  // The reach is d or -d, plus k with slack: d * sign + add gives the same values (adding
  // a zero changes no comparison).
  const glm::vec3 centre = this->PackedVec3(box);
  const glm::vec3 half = this->PackedVec3(box + 3);
  const float sign = this->CullingSign > 0.0f ? 1.0f : -1.0f;
  const float add = this->CullingSlack ? this->OperatorParameter() : 0.0f;
  // The tests as floats (1 or 0): a bool stored as an integer stops the vectoriser.
  float pass[MaximumBatchSize];
  sdftrace::ForLanes(
    [&p, d, &pass, n, centre, half, sign, add]()
    {
      for (int i = 0; i < n; ++i)
      {
        pass[i] =
          sdftrace::glsl::sdfBoxNearer(p.Get(i), centre, half, d[i] * sign + add) ? 1.0f : 0.0f;
      }
    });
  // Spatially coherent batches (the filters' blocks) mostly pass all or none: no copies.
  int count = 0;
  for (int i = 0; i < n; ++i)
  {
    count += pass[i] != 0.0f ? 1 : 0;
  }
  if (count == 0 || count == n)
  {
    return count;
  }
  int m = 0;
  for (int i = 0; i < n; ++i)
  {
    index[m] = static_cast<unsigned char>(i);
    near.X[m] = p.X[i];
    near.Y[m] = p.Y[i];
    near.Z[m] = p.Z[i];
    m += pass[i] != 0.0f ? 1 : 0;
  }
  return m;
}

//------------------------------------------------------------------------------
glm::vec4 vtkSDFFoldNode::EvaluateChildrenColor(const glm::vec3& p) const
{
  if (this->Run)
  {
    return this->EvaluateRunColor(p);
  }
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
  if (this->Run)
  {
    this->WriteRunGLSL(w, o, children, floatBody, colorBody);
    return;
  }
  const std::string op = this->GetOperator().Function;
  const std::string extra = this->HasOperatorParameter() ? ", " + w->Uniform(o) : "";
  floatBody = "  float d = " + children[static_cast<size_t>(this->Order[0])] + "(p);\n";
  colorBody = "  vec4 d = " + children[0] + "c(p);\n";
  for (size_t j = 1; j < children.size(); ++j)
  {
    const size_t i = static_cast<size_t>(this->Order[j]);
    floatBody += this->WriteFoldStep(w, o, i, children[i] + "(p)" + extra);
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
std::string vtkSDFFoldNode::WriteFoldStep(
  vtkSDFGLSLWriter* w, int o, size_t i, const std::string& arguments)
{
  const std::string call =
    "d = " + std::string(this->GetOperator().Function) + "(d, " + arguments + ");\n";
  if (w->GetCullChildren() && this->BoxAt[i] >= 0)
  {
    const int box = o + this->BoxAt[i];
    return "  if (sdfBoxNearer(p, " + w->UniformVec3(box) + ", " + w->UniformVec3(box + 3) + ", " +
      this->CullingReach(w, o) + "))\n  {\n    " + call + "  }\n";
  }
  return "  " + call;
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
  this->FindRun();
  this->Order.clear();
  for (size_t i = 0; i < n; ++i)
  {
    if (!this->InRun[i])
    {
      this->Order.push_back(static_cast<int>(i));
    }
  }
  this->BoxAt.assign(n, -1);
  this->RunAt = 0;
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
    tested[i] = (rule != SUBTRAHEND_CULLING || i == 1) && !this->InRun[i] &&
      this->Children[i]->GetEvaluationCost() >= vtkSDFNode::GetCullingCost();
  }
  if (rule == UNORDERED_CULLING)
  {
    tested[0] =
      !this->InRun[0] && this->Children[0]->GetEvaluationCost() >= vtkSDFNode::GetCullingCost();
    std::stable_partition(this->Order.begin(), this->Order.end(),
      [&](int i) { return !tested[static_cast<size_t>(i)]; });
    // The first child evaluated (or the run) sets the value the others are tested against.
    if (!this->Run)
    {
      tested[static_cast<size_t>(this->Order[0])] = false;
    }
    this->RunAt = static_cast<size_t>(std::count_if(this->Order.begin(), this->Order.end(),
      [&](int i) { return !tested[static_cast<size_t>(i)]; }));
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
void vtkSDFFoldNode::FindRun()
{
  const size_t n = this->Children.size();
  this->Run.reset();
  this->RunChildren.clear();
  this->InRun.assign(n, 0);
  if (this->GetOperator().CullingRule != UNORDERED_CULLING || this->DataDrivenThreshold == 0 ||
    n < static_cast<size_t>(this->DataDrivenThreshold))
  {
    return;
  }
  // Centred, bounded primitives grouped by kind (and packed size, the texels' layout).
  std::map<std::string, std::vector<int>> groups;
  for (size_t i = 0; i < n; ++i)
  {
    auto* primitive = vtkSDFPrimitive::SafeDownCast(this->Children[i]);
    double b[6];
    if (primitive && primitive->IsCentered() && primitive->ComputeBounds(b))
    {
      const std::string kind = std::string(primitive->GetNodeType()) + "/" +
        std::to_string(primitive->GetPackedValues().size());
      groups[kind].push_back(static_cast<int>(i));
    }
  }
  const std::vector<int>* largest = nullptr;
  for (const auto& group : groups)
  {
    if (!largest || group.second.size() > largest->size())
    {
      largest = &group.second;
    }
  }
  if (!largest || largest->size() < static_cast<size_t>(this->DataDrivenThreshold))
  {
    return;
  }
  this->RunChildren = *largest;
  std::vector<double> boxes(6 * this->RunChildren.size());
  for (size_t e = 0; e < this->RunChildren.size(); ++e)
  {
    this->InRun[static_cast<size_t>(this->RunChildren[e])] = 1;
    this->RunChild(static_cast<int>(e))->ComputeBounds(boxes.data() + 6 * e);
  }
  this->Run.reset(new sdftrace::ChildBVH);
  this->Run->Build(boxes);
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFFoldNode::RunChild(int e) const
{
  return this->Children[static_cast<size_t>(this->RunChildren[static_cast<size_t>(e)])];
}

int vtkSDFFoldNode::GetRunStride() const
{
  return static_cast<int>((this->RunChild(0)->GetPackedValues().size() + 3) / 4);
}

int vtkSDFFoldNode::GetNumberOfDataDrivenChildren()
{
  this->Update();
  return static_cast<int>(this->RunChildren.size());
}

bool vtkSDFFoldNode::IsChildEmitted(size_t i) const
{
  return i >= this->InRun.size() || !this->InRun[i];
}

//------------------------------------------------------------------------------
float vtkSDFFoldNode::EvaluateWithRun(const glm::vec3& p) const
{
  // The children evaluated outright, the run, then the children behind a box test.
  float d = std::numeric_limits<float>::infinity();
  size_t j = 0;
  for (; j < this->RunAt; ++j)
  {
    d =
      sdftrace::glsl::sdfUnion(d, this->Children[static_cast<size_t>(this->Order[j])]->Evaluate(p));
  }
  d = this->Run->Min(p, d, [&](int e) { return this->RunChild(e)->Evaluate(p); });
  for (; j < this->Order.size(); ++j)
  {
    const size_t i = static_cast<size_t>(this->Order[j]);
    if (this->BoxAt[i] < 0 || this->MayChange(p, this->BoxAt[i], d))
    {
      d = sdftrace::glsl::sdfUnion(d, this->Children[i]->Evaluate(p));
    }
  }
  return d;
}

glm::vec4 vtkSDFFoldNode::EvaluateRunColor(const glm::vec3& p) const
{
  // The other children's colours fold as without a run; the run gives its nearest's.
  glm::vec4 d(std::numeric_limits<float>::infinity(), 0.0f, 0.0f, 0.0f);
  for (size_t i = 0; i < this->Children.size(); ++i)
  {
    if (!this->InRun[i])
    {
      d = this->CombineColor(d, this->Children[i]->EvaluateColor(p));
    }
  }
  float best = d.x;
  const int e = this->Run->Nearest(p, best, [&](int k) { return this->RunChild(k)->Evaluate(p); });
  return e < 0 ? d : glm::vec4(best, this->RunChild(e)->GetColorVector());
}

//------------------------------------------------------------------------------
void vtkSDFFoldNode::AppendGLSLData(std::vector<float>& texels)
{
  this->Update();
  if (this->Run)
  {
    this->Run->Pack(texels, this->GetRunStride(),
      [&](int e) -> const std::vector<float>& { return this->RunChild(e)->GetPackedValues(); });
  }
}

//------------------------------------------------------------------------------
void vtkSDFFoldNode::WriteRunGLSL(vtkSDFGLSLWriter* w, int o,
  const std::vector<std::string>& children, std::string& floatBody, std::string& colorBody)
{
  const int k = w->AddData(this);
  const std::string run = "sdfRun" + std::to_string(k);
  w->AddFunction(this->Run->WriteGLSL(
    run, vtkSDFGLSLWriter::GetDataName(k), this->GetRunStride(), this->WriteRunElement()));
  // 3e38 stands for the C++ side's infinity: the min with any child's value is that value.
  floatBody = "  float d = 3.0e38f;\n";
  for (size_t j = 0; j <= this->Order.size(); ++j)
  {
    if (j == this->RunAt)
    {
      floatBody += "  d = " + run + "(p, d);\n";
    }
    if (j < this->Order.size())
    {
      const size_t i = static_cast<size_t>(this->Order[j]);
      floatBody += this->WriteFoldStep(w, o, i, children[i] + "(p)");
    }
  }
  colorBody = "  vec4 d = vec4(3.0e38f, 0.0f, 0.0f, 0.0f);\n";
  const std::string op = this->GetOperator().Function;
  for (size_t i = 0; i < children.size(); ++i)
  {
    if (!this->InRun[i])
    {
      colorBody += "  d = " + op + "C(d, " + children[i] + "c(p));\n";
    }
  }
  colorBody += "  d = " + run + "c(p, d);\n  return d;\n";
  floatBody += "  return d;\n";
}

std::string vtkSDFFoldNode::WriteRunElement()
{
  // Packed value j of the element is component j % 4 of its texel t<j / 4>; the colour
  // is packed last.
  auto value = [](int j) { return "t" + std::to_string(j / 4) + "." + "xyzw"[j % 4]; };
  const int size = static_cast<int>(this->RunChild(0)->GetPackedValues().size());
  auto* primitive = vtkSDFPrimitive::SafeDownCast(this->RunChild(0));
  return "  color = vec3(" + value(size - 3) + ", " + value(size - 2) + ", " + value(size - 1) +
    ");\n  return " + primitive->WriteCall(value) + ";\n";
}

//------------------------------------------------------------------------------
void vtkSDFFoldNode::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Operator: " << this->GetOperatorName() << "\n";
  os << indent << "DataDrivenThreshold: " << this->DataDrivenThreshold << "\n";
  os << indent << "DataDrivenChildren: " << this->RunChildren.size() << "\n";
}
