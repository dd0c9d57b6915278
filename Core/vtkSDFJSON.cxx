#include "vtkSDFJSON.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace sdftrace
{
namespace json
{
namespace
{
// Levenshtein distance, for "did you mean" hints on misspelt names.
std::size_t EditDistance(const std::string& a, const std::string& b)
{
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
  {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i)
  {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
    {
      std::size_t up = row[j];
      row[j] = std::min({ row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1) });
      diagonal = up;
    }
  }
  return row[b.size()];
}

}

std::string Member(const std::string& path, const std::string& key)
{
  std::string out = path + "/";
  for (char c : Excerpt(key))
  {
    out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  }
  return out;
}

std::string Item(const std::string& path, std::size_t i)
{
  return path + "/" + std::to_string(i);
}

std::string Where(const std::string& path)
{
  return path.empty() ? std::string("(root)") : path;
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

std::string FormatNumber(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

Json NumberJson(double v)
{
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9007199254740992.0)
  {
    return Json(static_cast<std::int64_t>(v));
  }
  return Json(v);
}

std::string ExceptionMessage(const std::exception& e)
{
  std::string s = e.what();
  if (!s.empty() && s[0] == '[')
  {
    const std::size_t end = s.find("] ");
    if (end != std::string::npos)
    {
      s.erase(0, end + 2);
    }
  }
  // A syntax error quotes the token it stopped in, which may be a whole long string.
  const std::string lastRead = "last read: '";
  const std::size_t token = s.find(lastRead);
  if (token != std::string::npos && s.size() > token + lastRead.size() && s.back() == '\'')
  {
    const std::size_t start = token + lastRead.size();
    s = s.substr(0, start) + Excerpt(s.substr(start, s.size() - start - 1)) + "'";
  }
  return s;
}

int NestingDepth(const std::string& text, int limit, std::size_t& at)
{
  int depth = 0;
  int deepest = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i)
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
      if (deepest > limit)
      {
        at = i + 1;
        return deepest;
      }
    }
    else if (c == ']' || c == '}')
    {
      --depth;
    }
  }
  return deepest;
}

bool Parse(const std::string& text, Json& out, std::string& error, int maximumNesting)
{
  std::size_t at = 0;
  if (maximumNesting >= 0 && NestingDepth(text, maximumNesting, at) > maximumNesting)
  {
    error = "JSON nested deeper than " + std::to_string(maximumNesting) + " levels at byte " +
      std::to_string(at);
    return false;
  }
  try
  {
    out = Json::parse(text);
    return true;
  }
  catch (const Json::parse_error& e)
  {
    error = "invalid JSON at byte " + std::to_string(e.byte) + ": " + ExceptionMessage(e);
  }
  catch (const Json::exception& e)
  {
    error = "invalid JSON: " + ExceptionMessage(e);
  }
  return false;
}

std::string Suggest(const std::string& word, const std::vector<std::string>& candidates)
{
  std::string best;
  std::size_t bestDistance = 3;
  for (const std::string& c : candidates)
  {
    // The distance is at least the difference of the lengths (and a long word is slow).
    if (word.size() >= c.size() + bestDistance || c.size() >= word.size() + bestDistance)
    {
      continue;
    }
    std::size_t d = EditDistance(word, c);
    if (d < bestDistance)
    {
      best = c;
      bestDistance = d;
    }
  }
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

namespace
{
std::string Scalar(const Json& j)
{
  // Replace rather than throw on invalid UTF-8 from strings set through the C++ API.
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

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
    for (std::size_t i = 0; i < j.size(); ++i)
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
    out.append(static_cast<std::size_t>(indent + 2), ' ');
    if (isObject)
    {
      out += Scalar(Json(it.key())) + ": ";
    }
    Print(it.value(), indent + 2, out);
  }
  out += "\n";
  out.append(static_cast<std::size_t>(indent), ' ');
  out += isObject ? "}" : "]";
}
}

std::string PrettyPrint(const Json& j)
{
  std::string out;
  Print(j, 0, out);
  return out + "\n";
}
}
}
