#include "vtkSDFNode.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkFunctionParser.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFText.h"
#include "vtkSmartPointer.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

// One declared parameter: up to three components, each a number or an expression in t.
struct vtkSDFNode::Parameter
{
  std::string Name;
  int Size = 1;
  int Constraint = vtkSDFNode::ANY;
  double Values[3] = { 0.0, 0.0, 0.0 };
  std::string Expressions[3];
  vtkSmartPointer<vtkFunctionParser> Parsers[3];
  // ErrorEvents of each component's parser: an evaluation error (1/0, sqrt(-1), ...)
  // makes GetScalarResult() return a finite placeholder (VTK_PARSER_ERROR_RESULT), so
  // the count is what tells it from a value.
  int ParserErrors[3] = { 0, 0, 0 };
};

namespace
{
// Keeps vtkFunctionParser's errors out of the output window (the node reports one error
// of its own that names the parameter) and counts them.
void SilenceParser(vtkObject*, unsigned long, void* clientData, void*)
{
  if (clientData)
  {
    ++*static_cast<int*>(clientData);
  }
}

const char* ConstraintText(int c)
{
  switch (c)
  {
    case vtkSDFNode::POSITIVE:
      return "a positive number";
    case vtkSDFNode::NON_NEGATIVE:
      return "a non-negative number";
    case vtkSDFNode::UNIT_INTERVAL:
      return "a number in [0, 1]";
    case vtkSDFNode::NEGATIVE:
      return "a negative number";
    case vtkSDFNode::DIRECTION:
      return "a finite component of a non-zero direction";
    default:
      return "a finite number";
  }
}
}

//------------------------------------------------------------------------------
vtkSDFNode::vtkSDFNode() = default;

//------------------------------------------------------------------------------
vtkSDFNode::~vtkSDFNode()
{
  this->RemoveAllChildren();
}

//------------------------------------------------------------------------------
glm::vec3 vtkSDFNode::GetColorVector() const
{
  return glm::vec3(this->Color[0], this->Color[1], this->Color[2]);
}

//------------------------------------------------------------------------------
int vtkSDFNode::GetNumberOfChildren()
{
  return static_cast<int>(this->Children.size());
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFNode::GetChild(int i)
{
  if (i < 0 || i >= this->GetNumberOfChildren())
  {
    return nullptr;
  }
  return this->Children[static_cast<size_t>(i)];
}

//------------------------------------------------------------------------------
bool vtkSDFNode::Contains(vtkSDFNode* node)
{
  // An explicit stack: a tree may be deeper than the call stack allows.
  std::vector<vtkSDFNode*> pending{ this };
  while (!pending.empty())
  {
    vtkSDFNode* n = pending.back();
    pending.pop_back();
    if (n == node)
    {
      return true;
    }
    pending.insert(pending.end(), n->Children.begin(), n->Children.end());
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkSDFNode::AcceptChild(vtkSDFNode* child)
{
  if (!child)
  {
    vtkErrorMacro(<< this->GetNodeType() << ": cannot add a null child");
    return false;
  }
  // A node below itself would make evaluation, emission and serialisation endless.
  if (child->Contains(this))
  {
    vtkErrorMacro(<< this->GetNodeType() << ": cannot add a " << child->GetNodeType()
                  << " that contains this node as its child (the tree would have a cycle)");
    return false;
  }
  return true;
}

void vtkSDFNode::ChildModified(vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<vtkSDFNode*>(clientData)->Modified();
}

void vtkSDFNode::WatchChild(vtkSDFNode* child, size_t i)
{
  if (!this->ChildObserver)
  {
    this->ChildObserver = vtkSmartPointer<vtkCallbackCommand>::New();
    this->ChildObserver->SetCallback(&vtkSDFNode::ChildModified);
    this->ChildObserver->SetClientData(this);
  }
  child->Register(this);
  this->Children[i] = child;
  this->ChildTags[i] = child->AddObserver(vtkCommand::ModifiedEvent, this->ChildObserver);
}

void vtkSDFNode::ForgetChild(size_t i)
{
  this->Children[i]->RemoveObserver(this->ChildTags[i]);
  this->Children[i]->UnRegister(this);
}

//------------------------------------------------------------------------------
void vtkSDFNode::AddChild(vtkSDFNode* child)
{
  if (!this->AcceptChild(child))
  {
    return;
  }
  int maxChildren = this->GetMaximumNumberOfChildren();
  if (maxChildren >= 0 && this->GetNumberOfChildren() >= maxChildren)
  {
    vtkErrorMacro(<< this->GetNodeType() << " takes at most " << maxChildren << " children");
    return;
  }
  this->Children.push_back(nullptr);
  this->ChildTags.push_back(0);
  this->WatchChild(child, this->Children.size() - 1);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkSDFNode::SetChild(int i, vtkSDFNode* child)
{
  if (i == this->GetNumberOfChildren())
  {
    this->AddChild(child);
    return;
  }
  if (i < 0 || i > this->GetNumberOfChildren())
  {
    vtkErrorMacro(<< this->GetNodeType() << ": invalid child index " << i);
    return;
  }
  if (!this->AcceptChild(child))
  {
    return;
  }
  // Register the new child before releasing the old one: they may be the same node.
  vtkSDFNode* old = this->Children[static_cast<size_t>(i)];
  old->Register(this);
  this->ForgetChild(static_cast<size_t>(i));
  this->WatchChild(child, static_cast<size_t>(i));
  old->UnRegister(this);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkSDFNode::RemoveAllChildren()
{
  for (size_t i = 0; i < this->Children.size(); ++i)
  {
    this->ForgetChild(i);
  }
  if (!this->Children.empty())
  {
    this->Children.clear();
    this->ChildTags.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkSDFNode::AddParameter(const char* name, int size, const double* defaults, int constraint)
{
  auto p = std::make_unique<Parameter>();
  p->Name = name;
  p->Size = size;
  p->Constraint = constraint;
  for (int c = 0; c < size; ++c)
  {
    p->Values[c] = defaults[c];
  }
  this->Parameters.push_back(std::move(p));
  return static_cast<int>(this->Parameters.size()) - 1;
}

int vtkSDFNode::AddParameter(const char* name, double value, int constraint)
{
  return this->AddParameter(name, 1, &value, constraint);
}

int vtkSDFNode::AddParameter(const char* name, double v0, double v1, double v2, int constraint)
{
  const double v[3] = { v0, v1, v2 };
  return this->AddParameter(name, 3, v, constraint);
}

//------------------------------------------------------------------------------
int vtkSDFNode::GetNumberOfParameters()
{
  return static_cast<int>(this->Parameters.size());
}

const char* vtkSDFNode::GetParameterName(int i)
{
  return (i >= 0 && i < this->GetNumberOfParameters())
    ? this->Parameters[static_cast<size_t>(i)]->Name.c_str()
    : nullptr;
}

int vtkSDFNode::GetParameterSize(int i)
{
  return (i >= 0 && i < this->GetNumberOfParameters())
    ? this->Parameters[static_cast<size_t>(i)]->Size
    : 0;
}

int vtkSDFNode::FindParameter(const char* name)
{
  for (size_t i = 0; name && i < this->Parameters.size(); ++i)
  {
    if (this->Parameters[i]->Name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
bool vtkSDFNode::CheckValue(int i, double v)
{
  const Parameter& p = *this->Parameters[static_cast<size_t>(i)];
  bool ok = IsValidValue(p.Constraint, v);
  if (!ok)
  {
    vtkErrorMacro(<< this->GetNodeType() << "." << p.Name << " must be "
                  << ConstraintText(p.Constraint) << ", got " << v);
  }
  return ok;
}

//------------------------------------------------------------------------------
bool vtkSDFNode::SetParameterComponent(const char* name, int component, double v)
{
  int i = this->FindParameter(name);
  if (i < 0)
  {
    vtkErrorMacro(<< this->GetNodeType() << " has no parameter '" << (name ? name : "") << "'");
    return false;
  }
  Parameter& p = *this->Parameters[static_cast<size_t>(i)];
  if (component < 0 || component >= p.Size)
  {
    vtkErrorMacro(<< this->GetNodeType() << "." << p.Name << " has " << p.Size
                  << " components, not " << component + 1);
    return false;
  }
  if (!this->CheckValue(i, v))
  {
    return false;
  }
  p.Values[component] = v;
  p.Expressions[component].clear();
  p.Parsers[component] = nullptr;
  this->Modified();
  return true;
}

bool vtkSDFNode::SetParameter(const char* name, double v)
{
  int i = this->FindParameter(name);
  if (i >= 0 && this->Parameters[static_cast<size_t>(i)]->Size != 1)
  {
    vtkErrorMacro(<< this->GetNodeType() << "." << name << " needs "
                  << this->Parameters[static_cast<size_t>(i)]->Size << " components");
    return false;
  }
  return this->SetParameterComponent(name, 0, v);
}

bool vtkSDFNode::SetParameter(const char* name, double v0, double v1, double v2)
{
  int i = this->FindParameter(name);
  if (i >= 0 && this->Parameters[static_cast<size_t>(i)]->Size != 3)
  {
    vtkErrorMacro(<< this->GetNodeType() << "." << name << " is a scalar");
    return false;
  }
  // Check every component before storing any, so a refused vector leaves the old one.
  if (i >= 0 && !(this->CheckValue(i, v0) && this->CheckValue(i, v1) && this->CheckValue(i, v2)))
  {
    return false;
  }
  return this->SetParameterComponent(name, 0, v0) && this->SetParameterComponent(name, 1, v1) &&
    this->SetParameterComponent(name, 2, v2);
}

//------------------------------------------------------------------------------
bool vtkSDFNode::SetParameterExpression(const char* name, int component, const char* expression)
{
  int i = this->FindParameter(name);
  if (i < 0 || !expression)
  {
    vtkErrorMacro(<< this->GetNodeType() << " has no parameter '" << (name ? name : "") << "'");
    return false;
  }
  Parameter& p = *this->Parameters[static_cast<size_t>(i)];
  if (component < 0 || component >= p.Size)
  {
    vtkErrorMacro(<< this->GetNodeType() << "." << p.Name << " has no component " << component);
    return false;
  }
  const size_t length = std::strlen(expression);
  if (length > static_cast<size_t>(sdftrace::MaximumExpressionLength))
  {
    vtkErrorMacro(<< this->GetNodeType() << "." << p.Name << ": '" << sdftrace::Excerpt(expression)
                  << "' has " << length << " characters, more than the "
                  << sdftrace::MaximumExpressionLength << " an expression may have");
    return false;
  }
  auto parser = vtkSmartPointer<vtkFunctionParser>::New();
  vtkNew<vtkCallbackCommand> silence;
  silence->SetCallback(SilenceParser);
  silence->SetClientData(&p.ParserErrors[component]);
  parser->AddObserver(vtkCommand::ErrorEvent, silence);
  parser->SetFunction(expression);
  parser->SetScalarVariableValue("t", this->Time);
  if (!parser->IsScalarResult())
  {
    vtkErrorMacro(<< this->GetNodeType() << "." << p.Name << ": '" << sdftrace::Excerpt(expression)
                  << "' is not a scalar expression in t");
    return false;
  }
  double v = parser->GetScalarResult();
  if (!this->CheckValue(i, v))
  {
    return false;
  }
  p.Expressions[component] = expression;
  p.Parsers[component] = parser;
  p.Values[component] = v;
  this->Modified();
  return true;
}

const char* vtkSDFNode::GetParameterExpression(const char* name, int component)
{
  int i = this->FindParameter(name);
  if (i < 0 || component < 0 || component >= this->Parameters[static_cast<size_t>(i)]->Size)
  {
    return "";
  }
  return this->Parameters[static_cast<size_t>(i)]->Expressions[component].c_str();
}

double vtkSDFNode::GetParameter(const char* name, int component)
{
  int i = this->FindParameter(name);
  if (i < 0 || component < 0 || component >= this->Parameters[static_cast<size_t>(i)]->Size)
  {
    vtkErrorMacro(<< this->GetNodeType() << " has no parameter '" << (name ? name : "")
                  << "' component " << component);
    return 0.0;
  }
  return this->Parameters[static_cast<size_t>(i)]->Values[component];
}

void vtkSDFNode::GetParameterVector(const char* name, double v[3])
{
  for (int c = 0; c < 3; ++c)
  {
    v[c] = this->GetParameter(name, c);
  }
}

int vtkSDFNode::GetParameterConstraint(int i)
{
  return (i >= 0 && i < this->GetNumberOfParameters())
    ? this->Parameters[static_cast<size_t>(i)]->Constraint
    : ANY;
}

bool vtkSDFNode::IsValidValue(int constraint, double v)
{
  // Values are packed as floats: beyond the float range they would become infinities.
  if (!std::isfinite(v) || std::abs(v) > static_cast<double>(std::numeric_limits<float>::max()))
  {
    return false;
  }
  switch (constraint)
  {
    case POSITIVE:
      return v > 0.0;
    case NON_NEGATIVE:
      return v >= 0.0;
    case UNIT_INTERVAL:
      return v >= 0.0 && v <= 1.0;
    case NEGATIVE:
      return v < 0.0;
    default:
      return true;
  }
}

const char* vtkSDFNode::GetConstraintDescription(int constraint)
{
  return ConstraintText(constraint);
}

double vtkSDFNode::Value(int i, int c) const
{
  return this->Parameters[static_cast<size_t>(i)]->Values[c];
}

//------------------------------------------------------------------------------
void vtkSDFNode::SetColor(double r, double g, double b)
{
  this->Color[0] = r;
  this->Color[1] = g;
  this->Color[2] = b;
  this->HasColor = true;
  this->Modified();
}

void vtkSDFNode::UnsetColor()
{
  this->HasColor = false;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkSDFNode::SetTime(double t)
{
  for (vtkSDFNode* c : this->Children)
  {
    c->SetTime(t);
  }
  if (this->Time != t)
  {
    this->Time = t;
    this->EvaluateExpressions();
  }
}

void vtkSDFNode::EvaluateExpressions()
{
  bool changed = false;
  for (auto& p : this->Parameters)
  {
    for (int c = 0; c < p->Size; ++c)
    {
      if (p->Parsers[c])
      {
        p->ParserErrors[c] = 0;
        p->Parsers[c]->SetScalarVariableValue("t", this->Time);
        double v = p->Parsers[c]->GetScalarResult();
        // An expression that leaves its domain at some time keeps the last valid value
        // rather than handing NaN or a negative radius to the tracer.
        if (p->ParserErrors[c] > 0)
        {
          vtkErrorMacro(<< this->GetNodeType() << "." << p->Name << ": '"
                        << sdftrace::Excerpt(p->Expressions[c]) << "' cannot be evaluated at t = "
                        << this->Time << "; keeping " << p->Values[c]);
        }
        else if (std::isfinite(v) && v != p->Values[c])
        {
          int index = static_cast<int>(&p - &this->Parameters[0]);
          if (this->CheckValue(index, v))
          {
            p->Values[c] = v;
            changed = true;
          }
        }
      }
    }
  }
  if (changed)
  {
    this->Modified();
  }
}

bool vtkSDFNode::IsParameterTimeDependent(int i) const
{
  const Parameter& p = *this->Parameters[static_cast<size_t>(i)];
  for (int c = 0; c < p.Size; ++c)
  {
    if (!p.Expressions[c].empty())
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkSDFNode::IsTimeDependent()
{
  for (size_t i = 0; i < this->Parameters.size(); ++i)
  {
    if (this->IsParameterTimeDependent(static_cast<int>(i)))
    {
      return true;
    }
  }
  for (vtkSDFNode* c : this->Children)
  {
    if (c->IsTimeDependent())
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
std::string vtkSDFNode::GetStructureKey()
{
  std::ostringstream key;
  key << this->GetNodeType() << "(";
  this->Update();
  key << this->Packed.size();
  // A node with children emits a different colour function when it has its own colour
  // (EmitGLSL), so that is structure too.
  if (this->HasColor && !this->Children.empty())
  {
    key << "c";
  }
  for (size_t i = 0; i < this->Children.size(); ++i)
  {
    key << "," << (this->IsChildEmitted(i) ? "" : "@") << this->Children[i]->GetStructureKey();
  }
  key << ")";
  return key.str();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSDFNode::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (vtkSDFNode* c : this->Children)
  {
    t = std::max(t, c->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
void vtkSDFNode::PackParameter(const Parameter& p, std::vector<float>& packed)
{
  glm::vec3 v(0.0f);
  for (int c = 0; c < p.Size; ++c)
  {
    v[c] = static_cast<float>(p.Values[c]);
  }
  if (p.Constraint == DIRECTION && p.Size == 3)
  {
    const float length = glm::length(v);
    if (!(length > 0.0f))
    {
      vtkErrorMacro(<< this->GetNodeType() << "." << p.Name << " must not be zero; using 0, 1, 0");
      v = glm::vec3(0.0f, 1.0f, 0.0f);
    }
    else
    {
      v /= length;
    }
  }
  for (int c = 0; c < p.Size; ++c)
  {
    packed.push_back(v[c]);
  }
}

//------------------------------------------------------------------------------
bool vtkSDFNode::IsUpToDate()
{
  if (this->Packed.empty())
  {
    return false;
  }
  // Children forward their Modified() here, so the own MTime covers every node below;
  // only data outside the tree needs the recursive GetMTime().
  const vtkMTimeType changed =
    this->ExternalInSubtree ? this->GetMTime() : this->vtkObject::GetMTime();
  return this->PackedTime > changed;
}

void vtkSDFNode::Update()
{
  if (this->IsUpToDate())
  {
    return;
  }
  // Threads evaluating one tree (vtkSampleFunction's SMP loop) may all find it stale.
  std::lock_guard<std::recursive_mutex> lock(this->UpdateMutex);
  if (this->IsUpToDate())
  {
    return;
  }
  bool external = this->HasExternalData();
  // Saturated, so that a huge tree cannot overflow it.
  long long cost = this->GetOwnEvaluationCost();
  for (vtkSDFNode* c : this->Children)
  {
    c->Update();
    external = external || c->ExternalInSubtree;
    cost = std::min<long long>(cost + c->EvaluationCost, 1 << 30);
  }
  this->EvaluationCost = static_cast<int>(cost);
  std::vector<float> packed;
  for (auto& p : this->Parameters)
  {
    this->PackParameter(*p, packed);
  }
  this->ComputeDerivedValues(packed);
  // Every node packs its colour last, so per-node colours are uniforms too.
  glm::vec3 color = this->GetColorVector();
  packed.push_back(color.x);
  packed.push_back(color.y);
  packed.push_back(color.z);
  this->Packed.swap(packed);
  this->ExternalInSubtree = external;
  this->PackedTime.Modified();
}

//------------------------------------------------------------------------------
bool vtkSDFNode::Validate(std::string& msg)
{
  int n = this->GetNumberOfChildren();
  int lo = this->GetMinimumNumberOfChildren();
  int hi = this->GetMaximumNumberOfChildren();
  if (n < lo || (hi >= 0 && n > hi))
  {
    std::ostringstream s;
    s << this->GetNodeType() << " needs ";
    if (lo == hi)
    {
      s << lo;
    }
    else if (hi < 0)
    {
      s << "at least " << lo;
    }
    else
    {
      s << lo << " to " << hi;
    }
    s << " children, has " << n;
    msg = s.str();
    return false;
  }
  for (vtkSDFNode* c : this->Children)
  {
    if (!c->Validate(msg))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFNode::AppendPackedTimeDependence(std::vector<char>& out)
{
  this->Update();
  const size_t start = out.size();
  for (auto& p : this->Parameters)
  {
    for (int c = 0; c < p->Size; ++c)
    {
      out.push_back(p->Expressions[c].empty() ? 0 : 1);
    }
  }
  // Derived values (matrices, regions, Lipschitz constants) follow from the parameters
  // and the children; the colour (last three) from neither.
  const size_t derivedEnd = start + this->Packed.size() - 3;
  const char derived = this->IsTimeDependent() ? 1 : 0;
  out.resize(derivedEnd, derived);
  out.resize(start + this->Packed.size(), 0);
  for (size_t i = 0; i < this->Children.size(); ++i)
  {
    if (this->IsChildEmitted(i))
    {
      this->Children[i]->AppendPackedTimeDependence(out);
    }
  }
}

//------------------------------------------------------------------------------
void vtkSDFNode::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NodeType: " << this->GetNodeType() << "\n";
  os << indent << "Time: " << this->Time << "\n";
  for (auto& p : this->Parameters)
  {
    os << indent << p->Name << ":";
    for (int c = 0; c < p->Size; ++c)
    {
      os << " " << p->Values[c];
      if (!p->Expressions[c].empty())
      {
        os << " (" << p->Expressions[c] << ")";
      }
    }
    os << "\n";
  }
  if (this->HasColor)
  {
    os << indent << "Color: " << this->Color[0] << " " << this->Color[1] << " " << this->Color[2]
       << "\n";
  }
  os << indent << "Children: " << this->Children.size() << "\n";
  for (vtkSDFNode* c : this->Children)
  {
    c->PrintSelf(os, indent.GetNextIndent());
  }
}
