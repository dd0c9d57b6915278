/**
 * @file   vtkSDFSceneFields.h
 * @brief  Field tables of the scene file's world sections (private to SDFTrace::Rendering).
 *
 * A section ("camera", "material", one light, ...) is a table of fields. A field names
 * its JSON key, its kind (number, vector, boolean, choice, ...) with its range, and how
 * its value is set on and read from the section's target (a vtkCamera, a vtkLight, a
 * vtkProperty, the SDF mapper): one row drives reading, checking and applying the key
 * (vtkSDFSceneImporter) and writing it back (vtkSDFSceneExporter). A section may add a
 * check across its fields (a camera's focal point must differ from its position).
 *
 * Input: the JSON value of a section and its JSON pointer. Output: the target set, or
 * the first fault as "<JSON pointer>: <message>" in SectionReader::Error.
 * Example: vtkSDFSceneSections.cxx (the tables), vtkSDFSceneImporter.cxx (their use)
 */
#ifndef vtkSDFSceneFields_h
#define vtkSDFSceneFields_h

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace vtkSDFSceneFields
{
using Json = nlohmann::ordered_json;

/** A number range and the words that describe it in messages. */
struct Range
{
  double Min;
  double Max;
  bool OpenMin;
  bool OpenMax;
  const char* Words;

  bool Contains(double v) const;
};

extern const Range AnyNumber;
extern const Range PositiveNumber;
extern const Range NonNegativeNumber;
extern const Range UnitNumber;
extern const Range AngleNumber;
extern const Range ConeNumber;
extern const Range PowerNumber;

enum class Kind
{
  Number,        // one number in Bounds
  Integer,       // an integer >= Minimum
  Boolean,       // true or false
  Vector,        // Count numbers in Bounds
  IntegerVector, // Count integers >= Minimum
  Direction,     // 3 numbers, not all zero
  Choice,        // one of Names, as Index (plus Offset)
  ShadowMode,    // true, false, "off", "soft", "map" or "both", as Index 0..3
  FileName,      // a non-empty string
  External       // an allowed key read elsewhere (a node, the prop type)
};

/** What a field holds once read. */
struct Value
{
  double Numbers[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  bool Flag = false;
  int Index = 0;
  std::string Text;
  bool Given = false; // read from the JSON, not the target's default
};

Value Numbers(const double* v, int n);
Value Numbers(const int* v, int n);
Value Number(double v);
Value Flag(bool b);
Value Index(int i);
Value Text(const std::string& s);

/** A field's JSON key, kind and range. */
struct Spec
{
  const char* Name = "";
  Kind Type = Kind::Number;
  Range Bounds = AnyNumber;
  int Count = 1;
  int Minimum = 0;
  const char* Words = "numbers";  // what an array holds, for messages
  std::vector<const char*> Names; // Choice
  int Offset = 0;                 // Choice: Index of Names[0]
  const char* What = "";          // Choice: "light type"
};

Spec NumberSpec(const char* name, const Range& range);
Spec VectorSpec(const char* name, int count, const Range& range);
Spec IntegerSpec(const char* name, int minimum);
Spec IntegerVectorSpec(const char* name, int count, int minimum, const char* words);
Spec BooleanSpec(const char* name);
Spec DirectionSpec(const char* name);
Spec ChoiceSpec(const char* name, const char* what, std::vector<const char*> names, int offset);
Spec ShadowModeSpec(const char* name);
Spec FileNameSpec(const char* name);
Spec ExternalSpec(const char* name);

/** The value of a field as JSON (integral numbers without a fraction). */
Json ToJson(const Spec& spec, const Value& value);

/** "a, b or c" */
std::string ChoiceList(const std::vector<const char*>& names);

/** The JSON pointer of key inside path (RFC 6901 escapes). */
std::string Member(const std::string& path, const std::string& key);
/** The JSON pointer of item i inside path. */
std::string Item(const std::string& path, size_t i);
/** "a number", "an array", ... for messages. */
std::string TypeName(const Json& j);

using Values = std::map<std::string, Value>;

/** One row of a section's table: the key, and how it reaches the target T. */
template <class T>
struct Field
{
  Spec Key;
  std::function<void(T&, const Value&)> Set; // empty for External keys
  std::function<Value(T&)> Get;              // the default when reading, the value when writing
  std::function<bool(T&)> Written;           // empty: always written
};

/**
 * A cross-field check on the values read (defaults filled in): true, or false with the
 * key and the message of the fault.
 */
using Check = std::function<bool(const Values&, std::string& key, std::string& message)>;

/** A section: its fields, its name in messages ("a camera") and its check. */
template <class T>
struct Section
{
  const char* What;
  std::vector<Field<T>> Fields;
  Check Across;
};

/** Reads sections; keeps the first fault in Error. */
class SectionReader
{
public:
  std::string Error;

  bool Fail(const std::string& path, const std::string& message);

  /** An object whose keys all are in `allowed`; `what` names it in the error. */
  bool Object(const Json& j, const std::string& path, const std::vector<const char*>& allowed,
    const std::string& what);

  /** An array of items, "expected an array of <what>" otherwise. */
  bool Array(const Json& j, const std::string& path, const std::string& what);

  /** One value of the given spec, checked. */
  bool Read(const Spec& spec, const Json& j, const std::string& path, Value& v);
  /** A Number or an Integer. */
  bool ReadNumber(const Spec& spec, const Json& j, const std::string& path, Value& v);
  /** A Vector, an IntegerVector or a Direction. */
  bool ReadArray(const Spec& spec, const Json& j, const std::string& path, Value& v);
  /** A Choice or a ShadowMode. */
  bool ReadName(const Spec& spec, const Json& j, const std::string& path, Value& v);

  /**
   * Reads section s from j into target: every key known and of its kind, then the check
   * across fields, then the keys given are set on the target. `values` receives every
   * field's value (given or the target's default).
   */
  template <class T>
  bool ReadSection(
    const Section<T>& s, const Json& j, const std::string& path, T& target, Values& values)
  {
    std::vector<const char*> allowed;
    for (const Field<T>& f : s.Fields)
    {
      allowed.push_back(f.Key.Name);
    }
    if (!this->Object(j, path, allowed, s.What))
    {
      return false;
    }
    values.clear();
    for (const Field<T>& f : s.Fields)
    {
      Value& v = values[f.Key.Name];
      if (f.Get)
      {
        v = f.Get(target);
      }
      v.Given = false;
      if (j.contains(f.Key.Name) && f.Key.Type != Kind::External &&
        !this->Read(f.Key, j[f.Key.Name], Member(path, f.Key.Name), v))
      {
        return false;
      }
      v.Given = j.contains(f.Key.Name);
    }
    std::string key, message;
    if (s.Across && !s.Across(values, key, message))
    {
      return this->Fail(Member(path, key), message);
    }
    for (const Field<T>& f : s.Fields)
    {
      if (f.Set && values[f.Key.Name].Given)
      {
        f.Set(target, values[f.Key.Name]);
      }
    }
    return true;
  }
};

/** Writes the fields of section s from target, in table order. */
template <class T>
Json WriteSection(const Section<T>& s, T& target)
{
  Json o = Json::object();
  for (const Field<T>& f : s.Fields)
  {
    if (f.Get && f.Key.Type != Kind::External && (!f.Written || f.Written(target)))
    {
      o[f.Key.Name] = ToJson(f.Key, f.Get(target));
    }
  }
  return o;
}
}

#endif
