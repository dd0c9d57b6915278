#include "vtkSDFSceneFields.h"

#include "vtkSDFJSON.h" // Core's JSON helpers (not installed)

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace vtkSDFSceneFields
{
namespace
{
using sdftrace::json::FormatNumber;
using sdftrace::json::NumberJson;
const double Huge = std::numeric_limits<double>::max();

const char* const ShadowModes[] = { "off", "soft", "map", "both" };
}

const Range AnyNumber = { -Huge, Huge, false, false, "a finite number" };
const Range PositiveNumber = { 0.0, Huge, true, false, "a positive number" };
const Range NonNegativeNumber = { 0.0, Huge, false, false, "a non-negative number" };
const Range UnitNumber = { 0.0, 1.0, false, false, "a number in [0, 1]" };
const Range AngleNumber = { 0.0, 180.0, true, true, "an angle in (0, 180) degrees" };
const Range ConeNumber = { 0.0, 180.0, true, false, "an angle in (0, 180] degrees" };
const Range PowerNumber = { 0.0, 128.0, false, false, "a number in [0, 128]" };

bool Range::Contains(double v) const
{
  return std::isfinite(v) && (this->OpenMin ? v > this->Min : v >= this->Min) &&
    (this->OpenMax ? v < this->Max : v <= this->Max);
}

//------------------------------------------------------------------------------
Value Numbers(const double* v, int n)
{
  Value out;
  for (int i = 0; i < n && i < 6; ++i)
  {
    out.Numbers[i] = v[i];
  }
  return out;
}

Value Numbers(const int* v, int n)
{
  Value out;
  for (int i = 0; i < n && i < 6; ++i)
  {
    out.Numbers[i] = v[i];
  }
  return out;
}

Value Number(double v)
{
  return Numbers(&v, 1);
}

Value Flag(bool b)
{
  Value out;
  out.Flag = b;
  return out;
}

Value Index(int i)
{
  Value out;
  out.Index = i;
  return out;
}

Value Text(const std::string& s)
{
  Value out;
  out.Text = s;
  return out;
}

//------------------------------------------------------------------------------
namespace
{
// A field of the given kind, with nothing else set.
Spec KindSpec(const char* name, Kind type)
{
  Spec s;
  s.Name = name;
  s.Type = type;
  return s;
}
}

Spec NumberSpec(const char* name, const Range& range)
{
  Spec s;
  s.Name = name;
  s.Bounds = range;
  return s;
}

Spec VectorSpec(const char* name, int count, const Range& range)
{
  Spec s = NumberSpec(name, range);
  s.Type = Kind::Vector;
  s.Count = count;
  return s;
}

Spec IntegerSpec(const char* name, int minimum)
{
  Spec s = KindSpec(name, Kind::Integer);
  s.Minimum = minimum;
  return s;
}

Spec IntegerVectorSpec(const char* name, int count, int minimum, const char* words)
{
  Spec s = IntegerSpec(name, minimum);
  s.Type = Kind::IntegerVector;
  s.Count = count;
  s.Words = words;
  return s;
}

Spec BooleanSpec(const char* name)
{
  return KindSpec(name, Kind::Boolean);
}

Spec DirectionSpec(const char* name)
{
  Spec s = VectorSpec(name, 3, AnyNumber);
  s.Type = Kind::Direction;
  return s;
}

Spec ChoiceSpec(const char* name, const char* what, std::vector<const char*> names, int offset)
{
  Spec s = KindSpec(name, Kind::Choice);
  s.What = what;
  s.Names = std::move(names);
  s.Offset = offset;
  return s;
}

Spec ShadowModeSpec(const char* name)
{
  return KindSpec(name, Kind::ShadowMode);
}

Spec FileNameSpec(const char* name)
{
  return KindSpec(name, Kind::FileName);
}

Spec ExternalSpec(const char* name)
{
  return KindSpec(name, Kind::External);
}

//------------------------------------------------------------------------------
Json ToJson(const Spec& spec, const Value& value)
{
  switch (spec.Type)
  {
    case Kind::Number:
    case Kind::Integer:
      return NumberJson(value.Numbers[0]);
    case Kind::Boolean:
      return Json(value.Flag);
    case Kind::Choice:
    {
      const int i = value.Index - spec.Offset;
      return Json(i >= 0 && i < static_cast<int>(spec.Names.size()) ? spec.Names[i] : "unknown");
    }
    case Kind::ShadowMode:
      // Soft shadows alone stay a boolean; with shadow maps, the mode's name.
      return value.Index < 2 ? Json(value.Index == 1) : Json(ShadowModes[value.Index & 3]);
    case Kind::FileName:
      return Json(value.Text);
    case Kind::External:
      return Json();
    default:
    {
      Json a = Json::array();
      for (int i = 0; i < spec.Count; ++i)
      {
        a.push_back(NumberJson(value.Numbers[i]));
      }
      return a;
    }
  }
}

std::string ChoiceList(const std::vector<const char*>& names)
{
  std::string list;
  for (size_t i = 0; i < names.size(); ++i)
  {
    list += std::string(i ? (i + 1 == names.size() ? " or " : ", ") : "") + names[i];
  }
  return list;
}

std::string Member(const std::string& path, const std::string& key)
{
  std::string out = path + "/";
  for (char c : key)
  {
    out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  }
  return out;
}

std::string Item(const std::string& path, size_t i)
{
  return path + "/" + std::to_string(i);
}

std::string TypeName(const Json& j)
{
  return sdftrace::json::TypeName(j);
}

//------------------------------------------------------------------------------
bool SectionReader::Fail(const std::string& path, const std::string& message)
{
  if (this->Error.empty())
  {
    this->Error = path + ": " + message;
  }
  return false;
}

bool SectionReader::Object(const Json& j, const std::string& path,
  const std::vector<const char*>& allowed, const std::string& what)
{
  if (!j.is_object())
  {
    return this->Fail(path, "expected " + what + " object, got " + TypeName(j));
  }
  for (auto it = j.begin(); it != j.end(); ++it)
  {
    bool known = false;
    std::string list;
    for (const char* name : allowed)
    {
      known = known || it.key() == name;
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    if (!known)
    {
      return this->Fail(Member(path, it.key()),
        "unknown key '" + it.key() + "' for " + what + " (expected " + list + ")");
    }
  }
  return true;
}

bool SectionReader::Array(const Json& j, const std::string& path, const std::string& what)
{
  return j.is_array() || this->Fail(path, "expected an array of " + what + ", got " + TypeName(j));
}

bool SectionReader::ReadNumber(const Spec& spec, const Json& j, const std::string& path, Value& v)
{
  const bool integer = spec.Type == Kind::Integer;
  const std::string words =
    integer ? "an integer >= " + std::to_string(spec.Minimum) : std::string(spec.Bounds.Words);
  if (!j.is_number())
  {
    return this->Fail(path, "expected " + words + ", got " + TypeName(j));
  }
  const double x = j.get<double>();
  const bool valid = integer
    ? x == std::floor(x) && x >= spec.Minimum && x <= std::numeric_limits<int>::max()
    : spec.Bounds.Contains(x);
  if (!valid)
  {
    return this->Fail(path, "must be " + words + ", got " + FormatNumber(x));
  }
  v.Numbers[0] = x;
  return true;
}

bool SectionReader::ReadArray(const Spec& spec, const Json& j, const std::string& path, Value& v)
{
  if (!j.is_array() || j.size() != static_cast<size_t>(spec.Count))
  {
    return this->Fail(path,
      "expected an array of " + std::to_string(spec.Count) + " " + spec.Words + ", got " +
        (j.is_array() ? std::to_string(j.size()) + " items" : TypeName(j)));
  }
  Spec item = spec;
  item.Type = spec.Type == Kind::IntegerVector ? Kind::Integer : Kind::Number;
  Value one;
  for (int i = 0; i < spec.Count; ++i)
  {
    if (!this->ReadNumber(item, j[i], Item(path, i), one))
    {
      return false;
    }
    v.Numbers[i] = one.Numbers[0];
  }
  return spec.Type != Kind::Direction ||
    (v.Numbers[0] != 0.0 || v.Numbers[1] != 0.0 || v.Numbers[2] != 0.0) ||
    this->Fail(path, "must not be the zero vector");
}

bool SectionReader::ReadName(const Spec& spec, const Json& j, const std::string& path, Value& v)
{
  if (spec.Type == Kind::ShadowMode)
  {
    if (j.is_boolean())
    {
      v.Index = j.get<bool>() ? 1 : 0;
      return true;
    }
    for (int m = 0; j.is_string() && m < 4; ++m)
    {
      if (j.get<std::string>() == ShadowModes[m])
      {
        v.Index = m;
        return true;
      }
    }
    return this->Fail(path,
      "expected true, false, \"off\", \"soft\", \"map\" or \"both\", got " +
        (j.is_string() ? "\"" + j.get<std::string>().substr(0, 40) + "\"" : TypeName(j)));
  }
  const std::string list = ChoiceList(spec.Names);
  if (!j.is_string())
  {
    return this->Fail(
      path, std::string("expected ") + spec.What + " string (" + list + "), got " + TypeName(j));
  }
  const std::string s = j.get<std::string>();
  for (size_t i = 0; i < spec.Names.size(); ++i)
  {
    if (s == spec.Names[i])
    {
      v.Index = static_cast<int>(i) + spec.Offset;
      return true;
    }
  }
  return this->Fail(
    path, std::string("unknown ") + spec.What + " '" + s + "' (expected " + list + ")");
}

bool SectionReader::Read(const Spec& spec, const Json& j, const std::string& path, Value& v)
{
  switch (spec.Type)
  {
    case Kind::Number:
    case Kind::Integer:
      return this->ReadNumber(spec, j, path, v);
    case Kind::Vector:
    case Kind::IntegerVector:
    case Kind::Direction:
      return this->ReadArray(spec, j, path, v);
    case Kind::Choice:
    case Kind::ShadowMode:
      return this->ReadName(spec, j, path, v);
    case Kind::Boolean:
      if (!j.is_boolean())
      {
        return this->Fail(path, "expected true or false, got " + TypeName(j));
      }
      v.Flag = j.get<bool>();
      return true;
    case Kind::FileName:
      if (!j.is_string() || j.get<std::string>().empty())
      {
        return this->Fail(path, "expected a file name, got " + TypeName(j));
      }
      v.Text = j.get<std::string>();
      return true;
    default:
      return true;
  }
}
}
