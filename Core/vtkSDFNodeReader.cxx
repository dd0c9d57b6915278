#include "vtkSDFNodeReader.h"

#include "vtkFunctionParser.h"
#include "vtkNew.h"
#include "vtkSDFNode.h"
#include "vtkSDFNodeFactory.h"
#include "vtkSDFNodeJSONKind.h"
#include "vtkSDFSceneIO.h"
#include "vtkSDFText.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sdftrace
{
using json::Item;
using json::Json;
using json::Member;
using json::TypeName;

namespace
{
// What a value violating `constraint` must be. Values are packed as floats, so a finite
// double beyond the float range is refused too; say so rather than "a finite number".
std::string Requirement(int constraint, double v)
{
  if (std::isfinite(v) && std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max()))
  {
    return "must fit a float (magnitude at most 3.4e38)";
  }
  return std::string("must be ") + vtkSDFNode::GetConstraintDescription(constraint);
}

std::vector<std::string> NodeTypes()
{
  vtkNew<vtkStringArray> types;
  vtkSDFNodeFactory::GetNodeTypes(types);
  std::vector<std::string> out;
  for (vtkIdType i = 0; i < types->GetNumberOfValues(); ++i)
  {
    out.push_back(types->GetValue(i));
  }
  return out;
}

std::string Count(int n)
{
  return std::to_string(n) + (n == 1 ? " child" : " children");
}

std::vector<std::string> ParameterNames(vtkSDFNode* node)
{
  std::vector<std::string> names;
  for (int i = 0; i < node->GetNumberOfParameters(); ++i)
  {
    names.emplace_back(node->GetParameterName(i));
  }
  return names;
}
}

NodeReader::NodeReader(double time, vtkFieldData* arrays)
  : Time(time)
  , Arrays(arrays)
{
}

bool NodeReader::Fail(const std::string& path, const std::string& message)
{
  if (this->Error.empty())
  {
    this->Error = json::Where(path) + ": " + message;
  }
  return false;
}

vtkSmartPointer<vtkSDFNode> NodeReader::ReadNode(const Json& j, const std::string& path, int depth)
{
  if (depth >= vtkSDFSceneIO::GetMaximumDepth())
  {
    this->Fail(path,
      "nodes nested deeper than " + std::to_string(vtkSDFSceneIO::GetMaximumDepth()) + " levels");
    return nullptr;
  }
  if (!j.is_object())
  {
    this->Fail(path, "expected a node object, got " + TypeName(j));
    return nullptr;
  }
  auto typeIt = j.find("type");
  if (typeIt == j.end())
  {
    this->Fail(path, "missing node \"type\"");
    return nullptr;
  }
  if (!typeIt->is_string())
  {
    this->Fail(Member(path, "type"), "expected a node type string, got " + TypeName(*typeIt));
    return nullptr;
  }
  const std::string type = typeIt->get<std::string>();
  const NodeJSONKind* kind = nullptr;
  vtkSmartPointer<vtkSDFNode> node;
  node.TakeReference(CreateNodeForJSON(type, kind));
  if (!node)
  {
    this->Fail(
      path, "unknown node type '" + Excerpt(type) + "'" + json::Suggest(type, NodeTypes()));
    return nullptr;
  }
  this->Catcher.Observe(node);
  node->SetTime(this->Time);
  const bool unary =
    node->GetMinimumNumberOfChildren() == 1 && node->GetMaximumNumberOfChildren() == 1;
  if (!this->ReadKeys(node, *kind, j, path, unary) ||
    (kind->Finish && !kind->Finish(*this, node, j, path)) ||
    !this->ReadChildren(node, j, path, depth, unary) || !this->CheckNode(node, *kind, path))
  {
    return nullptr;
  }
  return node;
}

// The parameters, the colour and the kind's own keys; children are read afterwards.
bool NodeReader::ReadKeys(
  vtkSDFNode* node, const NodeJSONKind& kind, const Json& j, const std::string& path, bool unary)
{
  // The parameters a fresh node declares (a kind may add more while reading its keys).
  const std::vector<std::string> names = ParameterNames(node);
  for (auto it = j.begin(); it != j.end(); ++it)
  {
    const std::string& key = it.key();
    const std::string where = Member(path, key);
    if (key == "type")
    {
      continue;
    }
    const NodeJSONKind::KeyResult own =
      kind.ReadKey ? kind.ReadKey(*this, node, key, it.value(), where) : NodeJSONKind::DECLINED;
    if (own != NodeJSONKind::DECLINED)
    {
      if (own == NodeJSONKind::FAILED)
      {
        return false;
      }
      continue;
    }
    if (key == "child" || key == "children")
    {
      continue;
    }
    if (key == "color")
    {
      if (!this->ReadColor(node, it.value(), where))
      {
        return false;
      }
    }
    else if (std::find(names.begin(), names.end(), key) != names.end())
    {
      if (!this->ReadParameter(node, key, it.value(), where))
      {
        return false;
      }
    }
    else
    {
      std::vector<std::string> known = names;
      known.emplace_back("color");
      known.insert(known.end(), kind.Keys.begin(), kind.Keys.end());
      known.emplace_back(unary ? "child" : "children");
      return this->Fail(where,
        "unknown parameter '" + Excerpt(key) + "' for " + node->GetNodeType() +
          json::Suggest(key, known));
    }
  }
  return true;
}

bool NodeReader::ReadChildren(
  vtkSDFNode* node, const Json& j, const std::string& path, int depth, bool unary)
{
  const std::string type = node->GetNodeType();
  auto child = j.find("child");
  auto children = j.find("children");
  if (node->GetMaximumNumberOfChildren() == 0)
  {
    if (child != j.end() || children != j.end())
    {
      return this->Fail(
        Member(path, child != j.end() ? "child" : "children"), type + " takes no children");
    }
    return true;
  }
  if (!unary)
  {
    if (child != j.end())
    {
      return this->Fail(Member(path, "child"), type + " takes a \"children\" array");
    }
    return this->ReadChildArray(node, j, path, depth);
  }
  if (children != j.end())
  {
    return this->Fail(
      Member(path, "children"), type + " takes one \"child\" object, not \"children\"");
  }
  if (child == j.end())
  {
    return this->Fail(Member(path, "child"), type + " needs exactly 1 child");
  }
  vtkSmartPointer<vtkSDFNode> c = this->ReadNode(*child, Member(path, "child"), depth + 1);
  if (!c)
  {
    return false;
  }
  node->AddChild(c);
  return true;
}

bool NodeReader::ReadChildArray(vtkSDFNode* node, const Json& j, const std::string& path, int depth)
{
  const std::string type = node->GetNodeType();
  const int lo = node->GetMinimumNumberOfChildren();
  const int hi = node->GetMaximumNumberOfChildren();
  auto children = j.find("children");
  const std::string where = Member(path, "children");
  std::string needs = type + " needs " +
    (lo == hi    ? "exactly " + Count(lo)
        : hi < 0 ? "at least " + Count(lo)
                 : std::to_string(lo) + " to " + Count(hi));
  if (children == j.end())
  {
    return this->Fail(where, needs);
  }
  if (!children->is_array())
  {
    return this->Fail(where, "expected an array of nodes, got " + TypeName(*children));
  }
  const int n = static_cast<int>(children->size());
  if (n < lo || (hi >= 0 && n > hi))
  {
    return this->Fail(where, needs + ", got " + std::to_string(n));
  }
  for (size_t i = 0; i < children->size(); ++i)
  {
    vtkSmartPointer<vtkSDFNode> c = this->ReadNode((*children)[i], Item(where, i), depth + 1);
    if (!c)
    {
      return false;
    }
    node->AddChild(c);
  }
  return true;
}

// The checks of a node read whole: its child's box where the kind needs one, the derived
// values, and the completeness of the subtree.
bool NodeReader::CheckNode(vtkSDFNode* node, const NodeJSONKind& kind, const std::string& path)
{
  // Checked here as well as caught below: VTK's errors are not raised when warnings are off.
  double box[6];
  if (kind.NeedsBoundedChild && !node->GetChild(0)->ComputeBounds(box))
  {
    return this->Fail(Member(path, "child"),
      std::string(node->GetNodeType()) + " needs a bounded child; " +
        node->GetChild(0)->GetNodeType() + " is unbounded");
  }
  // Derived values are computed now, so faults found there (an unbounded child of a
  // twist, say) are reported here rather than later in the output window.
  node->Update();
  std::string message = this->Catcher.Take();
  if (!message.empty())
  {
    return this->Fail(path, message);
  }
  std::string invalid;
  if (!node->Validate(invalid))
  {
    return this->Fail(path, invalid);
  }
  return true;
}

// Why a node refused a value the checks above let through (its own error message).
std::string NodeReader::Rejected()
{
  std::string m = this->Catcher.Take();
  return m.empty() ? std::string("the node rejected the value") : m;
}

bool NodeReader::ReadColor(vtkSDFNode* node, const Json& j, const std::string& path)
{
  double c[3];
  if (!j.is_array() || j.size() != 3)
  {
    return this->Fail(path,
      "expected an array of 3 numbers in [0, 1], got " +
        (j.is_array() ? std::to_string(j.size()) + " items" : TypeName(j)));
  }
  for (size_t i = 0; i < 3; ++i)
  {
    if (!j[i].is_number())
    {
      return this->Fail(Item(path, i), "expected a number in [0, 1], got " + TypeName(j[i]));
    }
    c[i] = j[i].get<double>();
    if (!vtkSDFNode::IsValidValue(vtkSDFNode::UNIT_INTERVAL, c[i]))
    {
      return this->Fail(
        Item(path, i), "must be a number in [0, 1], got " + json::FormatNumber(c[i]));
    }
  }
  node->SetColor(c[0], c[1], c[2]);
  return true;
}

bool NodeReader::ReadParameter(
  vtkSDFNode* node, const std::string& name, const Json& j, const std::string& path)
{
  const int index = node->FindParameter(name.c_str());
  const int size = node->GetParameterSize(index);
  const int constraint = node->GetParameterConstraint(index);
  if (size == 1)
  {
    return this->ReadComponent(node, name, 0, constraint, j, path);
  }
  if (!j.is_array() || j.size() != static_cast<size_t>(size))
  {
    return this->Fail(path,
      "expected an array of " + std::to_string(size) + " numbers or expression strings, got " +
        (j.is_array() ? std::to_string(j.size()) + " items" : TypeName(j)));
  }
  for (int c = 0; c < size; ++c)
  {
    if (!this->ReadComponent(
          node, name, c, constraint, j[static_cast<size_t>(c)], Item(path, static_cast<size_t>(c))))
    {
      return false;
    }
  }
  // Directions are normalized by the nodes; a zero vector has no direction.
  if ((name == "axis" || name == "normal") && size == 3 &&
    node->GetParameter(name.c_str(), 0) == 0.0 && node->GetParameter(name.c_str(), 1) == 0.0 &&
    node->GetParameter(name.c_str(), 2) == 0.0)
  {
    return this->Fail(path, "must not be the zero vector");
  }
  return true;
}

bool NodeReader::ReadComponent(vtkSDFNode* node, const std::string& name, int component,
  int constraint, const Json& j, const std::string& path)
{
  if (j.is_number())
  {
    const double v = j.get<double>();
    if (!vtkSDFNode::IsValidValue(constraint, v))
    {
      return this->Fail(path, Requirement(constraint, v) + ", got " + json::FormatNumber(v));
    }
    if (!node->SetParameterComponent(name.c_str(), component, v))
    {
      return this->Fail(path, this->Rejected());
    }
    return true;
  }
  if (!j.is_string())
  {
    return this->Fail(path, "expected a number or an expression string, got " + TypeName(j));
  }
  const std::string expression = j.get<std::string>();
  double v = 0.0;
  std::string reason;
  if (!this->EvaluateExpression(expression, v, reason))
  {
    return this->Fail(path, "invalid expression '" + Excerpt(expression) + "': " + reason);
  }
  if (!vtkSDFNode::IsValidValue(constraint, v))
  {
    return this->Fail(path,
      "expression '" + Excerpt(expression) + "' gives " + json::FormatNumber(v) +
        " at t = " + json::FormatNumber(this->Time) + "; it " + Requirement(constraint, v));
  }
  if (!node->SetParameterExpression(name.c_str(), component, expression.c_str()))
  {
    return this->Fail(path, this->Rejected());
  }
  return true;
}

// Parses an expression in t and evaluates it at the reader's time.
bool NodeReader::EvaluateExpression(
  const std::string& expression, double& value, std::string& reason)
{
  const size_t longest = static_cast<size_t>(MaximumExpressionLength);
  if (expression.size() > longest)
  {
    reason = std::to_string(expression.size()) + " characters, more than the " +
      std::to_string(longest) + " an expression may have";
    return false;
  }
  vtkNew<vtkFunctionParser> parser;
  this->Catcher.Observe(parser);
  parser->SetFunction(expression.c_str());
  parser->SetScalarVariableValue("t", this->Time);
  if (!parser->IsScalarResult())
  {
    reason = this->Catcher.Take();
    if (reason.empty())
    {
      reason = "not a scalar expression in t";
    }
    return false;
  }
  value = parser->GetScalarResult();
  reason = this->Catcher.Take();
  return reason.empty();
}

vtkSmartPointer<vtkSDFNode> ReadNodeTree(
  const Json& j, const std::string& path, double time, vtkFieldData* arrays, std::string& error)
{
  error.clear();
  try
  {
    NodeReader reader(time, arrays);
    vtkSmartPointer<vtkSDFNode> node = reader.ReadNode(j, path, 0);
    if (!node)
    {
      error = reader.GetError();
    }
    return node;
  }
  catch (const std::exception& e)
  {
    // Not expected (types are checked before every access); never let it escape.
    error = json::Where(path) + ": " + json::ExceptionMessage(e);
    return nullptr;
  }
}
}
