/**
 * @file   vtkSDFText.h
 * @brief  What error messages quote of their input, and the longest expression (not
 *         installed).
 *
 * Messages quote at most an excerpt of a value (a 1 MB node type or expression is
 * echoed as its first ExcerptLength characters), and the text handed to callers is
 * valid UTF-8, so that Python receives a str and never bytes.
 */
#ifndef vtkSDFText_h
#define vtkSDFText_h

#include <cstddef>
#include <string>

namespace sdftrace
{
/**
 * Longest time expression a parameter takes, in characters (vtkFunctionParser's parse
 * recurses once per term and its time grows with the square of the length).
 */
constexpr int MaximumExpressionLength = 1024;

/** Characters of an input value an error message quotes before "...". */
constexpr std::size_t ExcerptLength = 60;

/**
 * s, or its first ExcerptLength characters and "..." when it is longer (never cutting a
 * UTF-8 sequence).
 */
std::string Excerpt(const std::string& s);

/** s with every byte that is not part of valid UTF-8 written as "\xNN". */
std::string ValidUTF8(const std::string& s);
}

#endif
