#include "vtkSDFSceneIO.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkFunctionParser.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSDFBlobs.h"
#include "vtkSDFGrid.h"
#include "vtkSDFNode.h"
#include "vtkSDFNodeFactory.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkWeakPointer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkSDFSceneIO);

namespace
{
// Ordered, so that files keep "type" first and parameters in declaration order.
using Json = nlohmann::ordered_json;

// JSON pointer (RFC 6901) of member `key` of the value at `path`.
std::string Member(const std::string& path, const std::string& key)
{
  std::string out = path + "/";
  for (char c : key)
  {
    if (c == '~')
    {
      out += "~0";
    }
    else if (c == '/')
    {
      out += "~1";
    }
    else
    {
      out += c;
    }
  }
  return out;
}

std::string Item(const std::string& path, size_t i)
{
  return path + "/" + std::to_string(i);
}

// The empty pointer is the whole document; say so rather than print nothing.
std::string Where(const std::string& path)
{
  return path.empty() ? std::string("(root)") : path;
}

std::string FormatNumber(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string TypeName(const Json& j)
{
  return j.is_boolean() ? "a boolean"
    : j.is_null()       ? "null"
    : j.is_object()     ? "an object"
    : j.is_array()      ? "an array"
    : j.is_string()     ? "a string"
                        : "a number";
}

// nlohmann's what() starts with "[json.exception.parse_error.101] ".
std::string StripException(const char* what)
{
  std::string s = what;
  if (!s.empty() && s[0] == '[')
  {
    size_t end = s.find("] ");
    if (end != std::string::npos)
    {
      s.erase(0, end + 2);
    }
  }
  return s;
}

// A VTK error event's text is "ERROR: In file, line n\nClass (0x...): message\n\n"; keep
// only the message, on one line.
std::string CleanMessage(const char* text)
{
  std::string s = text ? text : "";
  size_t start = s.find("): ");
  if (start != std::string::npos)
  {
    s.erase(0, start + 3);
  }
  std::string out;
  for (char c : s)
  {
    char d = (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
    if (d == ' ' && (out.empty() || out.back() == ' '))
    {
      continue;
    }
    out += d;
  }
  while (!out.empty() && out.back() == ' ')
  {
    out.pop_back();
  }
  return out;
}

// Collects the errors and warnings that watched objects raise, so that bad input is
// reported through the reader's error string and never reaches the output window.
class ErrorCatcher
{
public:
  ErrorCatcher()
  {
    this->Command->SetCallback(&ErrorCatcher::Catch);
    this->Command->SetClientData(this);
  }
  ~ErrorCatcher()
  {
    // The command points at this object: detach it from every object still alive.
    for (Watch& w : this->Watched)
    {
      if (w.Object)
      {
        w.Object->RemoveObserver(w.ErrorTag);
        w.Object->RemoveObserver(w.WarningTag);
      }
    }
  }
  ErrorCatcher(const ErrorCatcher&) = delete;
  ErrorCatcher& operator=(const ErrorCatcher&) = delete;

  void Observe(vtkObject* o)
  {
    // Weak, because a failed read deletes its partial tree before the catcher goes.
    this->Watched.push_back({ o, o->AddObserver(vtkCommand::ErrorEvent, this->Command),
      o->AddObserver(vtkCommand::WarningEvent, this->Command) });
  }

  /** The first message caught since the last Take(), or an empty string. */
  std::string Take()
  {
    std::string m;
    m.swap(this->Message);
    return m;
  }

private:
  static void Catch(vtkObject*, unsigned long, void* client, void* callData)
  {
    auto* self = static_cast<ErrorCatcher*>(client);
    if (self->Message.empty())
    {
      self->Message = CleanMessage(static_cast<const char*>(callData));
    }
  }

  struct Watch
  {
    vtkWeakPointer<vtkObject> Object;
    unsigned long ErrorTag;
    unsigned long WarningTag;
  };
  vtkNew<vtkCallbackCommand> Command;
  std::vector<Watch> Watched;
  std::string Message;
};

// Levenshtein distance, for "did you mean" hints on misspelt names.
size_t EditDistance(const std::string& a, const std::string& b)
{
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j)
  {
    row[j] = j;
  }
  for (size_t i = 1; i <= a.size(); ++i)
  {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
    {
      size_t up = row[j];
      row[j] = std::min({ row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1) });
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string Suggest(const std::string& word, const std::vector<std::string>& candidates)
{
  std::string best;
  size_t bestDistance = 3;
  for (const std::string& c : candidates)
  {
    size_t d = EditDistance(word, c);
    if (d < bestDistance)
    {
      best = c;
      bestDistance = d;
    }
  }
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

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

// Blobs' centres are parameters center0, center1, ...; in JSON they form "centers".
bool IsCenterName(const std::string& name)
{
  return name.size() > 6 && name.compare(0, 6, "center") == 0 &&
    std::all_of(name.begin() + 6, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Integral values are written without a fraction ("3", not "3.0").
Json NumberJson(double v)
{
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9007199254740992.0)
  {
    return Json(static_cast<std::int64_t>(v));
  }
  return Json(v);
}

Json ParameterJson(vtkSDFNode* node, const char* name, int size)
{
  Json items = Json::array();
  for (int c = 0; c < size; ++c)
  {
    const char* expression = node->GetParameterExpression(name, c);
    if (expression && *expression)
    {
      items.push_back(expression);
    }
    else
    {
      items.push_back(NumberJson(node->GetParameter(name, c)));
    }
  }
  return size == 1 ? items[0] : items;
}

Json NodeJson(vtkSDFNode* node)
{
  Json j = Json::object();
  j["type"] = node->GetNodeType();
  auto* grid = vtkSDFGrid::SafeDownCast(node);
  if (grid && grid->GetFieldName() && *grid->GetFieldName())
  {
    j["field"] = grid->GetFieldName();
  }
  auto* blobs = vtkSDFBlobs::SafeDownCast(node);
  for (int i = 0; i < node->GetNumberOfParameters(); ++i)
  {
    const char* name = node->GetParameterName(i);
    if (blobs && IsCenterName(name))
    {
      continue;
    }
    j[name] = ParameterJson(node, name, node->GetParameterSize(i));
  }
  if (blobs)
  {
    Json centers = Json::array();
    for (int i = 0; i < blobs->GetNumberOfCenters(); ++i)
    {
      centers.push_back(ParameterJson(node, ("center" + std::to_string(i)).c_str(), 3));
    }
    j["centers"] = centers;
  }
  if (node->GetHasColor())
  {
    const double* c = node->GetColor();
    j["color"] = Json::array({ NumberJson(c[0]), NumberJson(c[1]), NumberJson(c[2]) });
  }
  const int minChildren = node->GetMinimumNumberOfChildren();
  const int maxChildren = node->GetMaximumNumberOfChildren();
  if (minChildren == 1 && maxChildren == 1)
  {
    if (node->GetChild(0))
    {
      j["child"] = NodeJson(node->GetChild(0));
    }
  }
  else if (maxChildren != 0 || node->GetNumberOfChildren() > 0)
  {
    Json children = Json::array();
    for (int i = 0; i < node->GetNumberOfChildren(); ++i)
    {
      children.push_back(NodeJson(node->GetChild(i)));
    }
    j["children"] = children;
  }
  return j;
}

std::string Scalar(const Json& j)
{
  // Replace rather than throw on invalid UTF-8 from strings set through the C++ API.
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// Two-space indent; arrays of scalars stay on one line ("center": [0, 5, 0]).
void Print(const Json& j, int indent, std::string& out)
{
  const bool isObject = j.is_object();
  if (!isObject && !j.is_array())
  {
    out += Scalar(j);
    return;
  }
  if (j.empty())
  {
    out += isObject ? "{}" : "[]";
    return;
  }
  const bool flat =
    !isObject && std::none_of(j.begin(), j.end(), [](const Json& e) { return e.is_structured(); });
  if (flat)
  {
    out += "[";
    for (size_t i = 0; i < j.size(); ++i)
    {
      out += (i ? ", " : "") + Scalar(j[i]);
    }
    out += "]";
    return;
  }
  out += isObject ? "{\n" : "[\n";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it)
  {
    out += first ? "" : ",\n";
    first = false;
    out.append(static_cast<size_t>(indent + 2), ' ');
    if (isObject)
    {
      out += Scalar(Json(it.key())) + ": ";
    }
    Print(it.value(), indent + 2, out);
  }
  out += "\n";
  out.append(static_cast<size_t>(indent), ' ');
  out += isObject ? "}" : "]";
}

// Deepest bracket nesting of JSON text, outside strings.
int NestingDepth(const std::string& text)
{
  int depth = 0;
  int deepest = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (inString)
    {
      if (c == '\\')
      {
        ++i;
      }
      else if (c == '"')
      {
        inString = false;
      }
    }
    else if (c == '"')
    {
      inString = true;
    }
    else if (c == '[' || c == '{')
    {
      deepest = std::max(deepest, ++depth);
    }
    else if (c == ']' || c == '}')
    {
      --depth;
    }
  }
  return deepest;
}

std::string PrettyPrint(const Json& j)
{
  std::string out;
  Print(j, 0, out);
  return out + "\n";
}

// Builds a node tree from parsed JSON; the first fault is kept in Error.
class Reader
{
public:
  Reader(double time, vtkFieldData* arrays)
    : Time(time)
    , Arrays(arrays)
  {
  }

  std::string Error;

  vtkSmartPointer<vtkSDFNode> ReadNode(const Json& j, const std::string& path, int depth)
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
    if (type == "grid")
    {
      return this->ReadGrid(j, path);
    }
    vtkSmartPointer<vtkSDFNode> node;
    node.TakeReference(vtkSDFNodeFactory::CreateNode(type.c_str()));
    if (!node)
    {
      this->Fail(path, "unknown node type '" + type + "'" + Suggest(type, NodeTypes()));
      return nullptr;
    }
    this->Catcher.Observe(node);
    node->SetTime(this->Time);

    // The parameters a fresh node declares; blobs' centres are added from "centers".
    std::vector<std::string> names;
    for (int i = 0; i < node->GetNumberOfParameters(); ++i)
    {
      names.emplace_back(node->GetParameterName(i));
    }
    auto* blobs = vtkSDFBlobs::SafeDownCast(node);
    const bool unary =
      node->GetMinimumNumberOfChildren() == 1 && node->GetMaximumNumberOfChildren() == 1;

    for (auto it = j.begin(); it != j.end(); ++it)
    {
      const std::string& key = it.key();
      const std::string where = Member(path, key);
      if (key == "type" || key == "child" || key == "children")
      {
        continue;
      }
      if (key == "color")
      {
        if (!this->ReadColor(node, it.value(), where))
        {
          return nullptr;
        }
      }
      else if (blobs && key == "centers")
      {
        if (!this->ReadCenters(blobs, it.value(), where))
        {
          return nullptr;
        }
      }
      else if (std::find(names.begin(), names.end(), key) != names.end())
      {
        if (!this->ReadParameter(node, key, it.value(), where))
        {
          return nullptr;
        }
      }
      else
      {
        std::vector<std::string> known = names;
        known.emplace_back("color");
        if (blobs)
        {
          known.emplace_back("centers");
        }
        known.emplace_back(unary ? "child" : "children");
        this->Fail(where, "unknown parameter '" + key + "' for " + type + Suggest(key, known));
        return nullptr;
      }
    }
    if (blobs)
    {
      if (blobs->GetNumberOfCenters() == 0)
      {
        this->Fail(Member(path, "centers"), "blobs needs at least one centre");
        return nullptr;
      }
    }
    if (!this->ReadChildren(node, j, path, depth, unary))
    {
      return nullptr;
    }
    // Twist and bend bound their Lipschitz constant over the child's box. Checked here
    // as well as caught below: VTK's errors are not raised when warnings are off.
    double box[6];
    if ((type == "twist" || type == "bend") && !node->GetChild(0)->ComputeBounds(box))
    {
      this->Fail(Member(path, "child"),
        type + " needs a bounded child; " + node->GetChild(0)->GetNodeType() + " is unbounded");
      return nullptr;
    }
    // Derived values are computed now, so faults found there (an unbounded child of a
    // twist, say) are reported here rather than later in the output window.
    node->Update();
    std::string message = this->Catcher.Take();
    if (!message.empty())
    {
      this->Fail(path, message);
      return nullptr;
    }
    std::string invalid;
    if (!node->Validate(invalid))
    {
      this->Fail(path, invalid);
      return nullptr;
    }
    return node;
  }

private:
  double Time;
  vtkFieldData* Arrays;
  ErrorCatcher Catcher;

  // A grid's values live in field arrays beside the JSON, which "field" names.
  vtkSmartPointer<vtkSDFNode> ReadGrid(const Json& j, const std::string& path)
  {
    for (auto it = j.begin(); it != j.end(); ++it)
    {
      if (it.key() != "type" && it.key() != "field")
      {
        this->Fail(Member(path, it.key()), "unknown parameter '" + it.key() + "' for grid");
        return nullptr;
      }
    }
    auto field = j.find("field");
    if (field == j.end() || !field->is_string() || field->get<std::string>().empty())
    {
      this->Fail(Member(path, "field"), "grid needs a \"field\" string naming its arrays");
      return nullptr;
    }
    if (!this->Arrays)
    {
      this->Fail(path, "a grid node can only be read with the field data that holds its values");
      return nullptr;
    }
    vtkNew<vtkSDFGrid> grid;
    this->Catcher.Observe(grid);
    grid->SetTime(this->Time);
    grid->SetFieldName(field->get<std::string>().c_str());
    std::string error;
    if (!grid->ReadFieldArrays(this->Arrays, error))
    {
      this->Fail(Member(path, "field"), error);
      return nullptr;
    }
    grid->Update();
    std::string message = this->Catcher.Take();
    std::string invalid;
    if (!message.empty() || !grid->Validate(invalid))
    {
      this->Fail(path, message.empty() ? invalid : message);
      return nullptr;
    }
    return vtkSmartPointer<vtkSDFNode>(grid.GetPointer());
  }

  // Why a node refused a value the checks above let through (its own error message).
  std::string Rejected()
  {
    std::string m = this->Catcher.Take();
    return m.empty() ? std::string("the node rejected the value") : m;
  }

  bool Fail(const std::string& path, const std::string& message)
  {
    if (this->Error.empty())
    {
      this->Error = Where(path) + ": " + message;
    }
    return false;
  }

  static std::vector<std::string> NodeTypes()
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

  static std::string Count(int n) { return std::to_string(n) + (n == 1 ? " child" : " children"); }

  bool ReadChildren(vtkSDFNode* node, const Json& j, const std::string& path, int depth, bool unary)
  {
    const std::string type = node->GetNodeType();
    const int lo = node->GetMinimumNumberOfChildren();
    const int hi = node->GetMaximumNumberOfChildren();
    auto child = j.find("child");
    auto children = j.find("children");
    if (hi == 0)
    {
      if (child != j.end() || children != j.end())
      {
        return this->Fail(
          Member(path, child != j.end() ? "child" : "children"), type + " takes no children");
      }
      return true;
    }
    if (unary)
    {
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
    const std::string where = Member(path, "children");
    if (child != j.end())
    {
      return this->Fail(Member(path, "child"), type + " takes a \"children\" array");
    }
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

  bool ReadColor(vtkSDFNode* node, const Json& j, const std::string& path)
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
        return this->Fail(Item(path, i), "must be a number in [0, 1], got " + FormatNumber(c[i]));
      }
    }
    node->SetColor(c[0], c[1], c[2]);
    return true;
  }

  bool ReadCenters(vtkSDFBlobs* blobs, const Json& j, const std::string& path)
  {
    if (!j.is_array())
    {
      return this->Fail(path, "expected an array of centres [x, y, z], got " + TypeName(j));
    }
    if (j.empty())
    {
      return this->Fail(path, "blobs needs at least one centre");
    }
    for (size_t i = 0; i < j.size(); ++i)
    {
      const int index = blobs->AddCenter(0.0, 0.0, 0.0);
      if (!this->ReadParameter(blobs, "center" + std::to_string(index), j[i], Item(path, i)))
      {
        return false;
      }
    }
    return true;
  }

  bool ReadParameter(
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
      if (!this->ReadComponent(node, name, c, constraint, j[static_cast<size_t>(c)],
            Item(path, static_cast<size_t>(c))))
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

  bool ReadComponent(vtkSDFNode* node, const std::string& name, int component, int constraint,
    const Json& j, const std::string& path)
  {
    if (j.is_number())
    {
      const double v = j.get<double>();
      if (!vtkSDFNode::IsValidValue(constraint, v))
      {
        return this->Fail(path, Requirement(constraint, v) + ", got " + FormatNumber(v));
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
      return this->Fail(path, "invalid expression '" + expression + "': " + reason);
    }
    if (!vtkSDFNode::IsValidValue(constraint, v))
    {
      return this->Fail(path,
        "expression '" + expression + "' gives " + FormatNumber(v) +
          " at t = " + FormatNumber(this->Time) + "; it " + Requirement(constraint, v));
    }
    if (!node->SetParameterExpression(name.c_str(), component, expression.c_str()))
    {
      return this->Fail(path, this->Rejected());
    }
    return true;
  }

  // Parses an expression in t and evaluates it at the reader's time.
  bool EvaluateExpression(const std::string& expression, double& value, std::string& reason)
  {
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
};
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFSceneIO::ReadNode(const std::string& json, std::string& error)
{
  return vtkSDFSceneIO::ReadNode(json, error, std::string(), 0.0);
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFSceneIO::ReadNode(
  const std::string& json, std::string& error, const std::string& path, double time)
{
  return vtkSDFSceneIO::ReadNode(json, error, path, time, nullptr);
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFSceneIO::ReadNode(const std::string& json, std::string& error,
  const std::string& path, double time, vtkFieldData* arrays)
{
  error.clear();
  Json j;
  try
  {
    j = Json::parse(json);
  }
  catch (const Json::parse_error& e)
  {
    error = "invalid JSON at byte " + std::to_string(e.byte) + ": " + StripException(e.what());
    return nullptr;
  }
  catch (const Json::exception& e)
  {
    error = "invalid JSON: " + StripException(e.what());
    return nullptr;
  }
  try
  {
    Reader reader(time, arrays);
    vtkSmartPointer<vtkSDFNode> node = reader.ReadNode(j, path, 0);
    if (!node)
    {
      error = reader.Error;
      return nullptr;
    }
    node->Register(nullptr);
    return node;
  }
  catch (const std::exception& e)
  {
    // Not expected (types are checked before every access); never let it escape.
    error = Where(path) + ": " + StripException(e.what());
    return nullptr;
  }
}

//------------------------------------------------------------------------------
std::string vtkSDFSceneIO::WriteNode(vtkSDFNode* node)
{
  return node ? PrettyPrint(NodeJson(node)) : std::string("null\n");
}

//------------------------------------------------------------------------------
std::string vtkSDFSceneIO::FormatJSON(const std::string& json)
{
  if (NestingDepth(json) > 4 * vtkSDFSceneIO::GetMaximumDepth())
  {
    return json; // printing recurses; leave pathological input alone
  }
  try
  {
    return PrettyPrint(Json::parse(json));
  }
  catch (const std::exception&)
  {
    return json;
  }
}

//------------------------------------------------------------------------------
void vtkSDFSceneIO::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumDepth: " << vtkSDFSceneIO::GetMaximumDepth() << "\n";
}
