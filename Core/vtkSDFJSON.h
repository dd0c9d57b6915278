/**
 * @file   vtkSDFJSON.h
 * @brief  JSON helpers shared by the scene reader and writer, vtkSDFScene and the node
 *         kinds' own JSON (not installed).
 *
 * JSON pointers for error paths (Member(), Item(), Where()), the words of error messages
 * (TypeName(), FormatNumber(), Suggest(); values are quoted through Excerpt() of
 * vtkSDFText.h), numbers as the writer spells them
 * (NumberJson()), and Parse(), which refuses text nested deeper than MaximumNesting before
 * nlohmann/json sees it: its parser and destructor keep their own stacks (a million nested
 * arrays parse), but copying, comparing and printing a value recurse once per level and
 * overflow an 8 MiB stack at about 100,000 levels.
 */
#ifndef vtkSDFJSON_h
#define vtkSDFJSON_h

#include "vtkSDFText.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <exception>
#include <string>
#include <vector>

namespace sdftrace
{
namespace json
{
// Ordered, so that files keep "type" first and parameters in declaration order.
using Json = nlohmann::ordered_json;

/** Deepest bracket nesting Parse() accepts (four levels per node of the deepest tree). */
constexpr int MaximumNesting = 1024;

/** JSON pointer (RFC 6901) of member `key` of the value at `path`; a long key as its Excerpt(). */
std::string Member(const std::string& path, const std::string& key);

/** JSON pointer of item i of the array at `path`. */
std::string Item(const std::string& path, std::size_t i);

/** `path`, or "(root)" for the empty pointer (the whole document). */
std::string Where(const std::string& path);

/** "a number", "a string", "an array", ... */
std::string TypeName(const Json& j);

/** v as `ostream << v` writes it ("1e+300", "0.5"). */
std::string FormatNumber(double v);

/** Integral values as integers ("3", not "3.0"), others as doubles. */
Json NumberJson(double v);

/** nlohmann's what() without its "[json.exception.<kind>.<id>] " prefix, cut short. */
std::string ExceptionMessage(const std::exception& e);

/**
 * Deepest bracket nesting of JSON text, outside strings; stops counting once past
 * `limit` and then sets `at` to the 1-based byte that went past it.
 */
int NestingDepth(const std::string& text, int limit, std::size_t& at);

/**
 * Parses text; false and a message naming the byte of a syntax fault, or of the bracket
 * that nests deeper than maximumNesting (negative: no limit, for callers that never copy
 * or print the value whole).
 */
bool Parse(
  const std::string& text, Json& out, std::string& error, int maximumNesting = MaximumNesting);

/** " (did you mean 'c'?)" for the candidate closest to word, or "" when none is close. */
std::string Suggest(const std::string& word, const std::vector<std::string>& candidates);

/** Two-space indent; arrays of scalars on one line ("center": [0, 5, 0]); ends with "\n". */
std::string PrettyPrint(const Json& j);
}
}

#endif
