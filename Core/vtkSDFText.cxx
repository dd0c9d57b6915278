#include "vtkSDFText.h"

#include <cstdio>

namespace sdftrace
{
namespace
{
// Length of the valid UTF-8 sequence starting at s[i], or 0 when there is none.
std::size_t SequenceLength(const std::string& s, std::size_t i)
{
  const auto byte = [&s](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = c < 0x80 ? 1
    : (c >> 5) == 0x6      ? 2
    : (c >> 4) == 0xE      ? 3
    : (c >> 3) == 0x1E     ? 4
                           : 0;
  if (n == 0 || i + n > s.size() || (n == 2 && c < 0xC2) || (n == 4 && c > 0xF4))
  {
    return 0;
  }
  for (std::size_t k = 1; k < n; ++k)
  {
    if ((byte(i + k) >> 6) != 0x2)
    {
      return 0;
    }
  }
  // Overlong three- and four-byte forms, UTF-16 surrogates and code points past U+10FFFF.
  const unsigned char d = n > 1 ? byte(i + 1) : 0;
  if ((n == 3 && ((c == 0xE0 && d < 0xA0) || (c == 0xED && d >= 0xA0))) ||
    (n == 4 && ((c == 0xF0 && d < 0x90) || (c == 0xF4 && d >= 0x90))))
  {
    return 0;
  }
  return n;
}
}

std::string Excerpt(const std::string& s)
{
  std::size_t end = 0;
  for (std::size_t kept = 0; end < s.size() && kept < ExcerptLength; ++kept)
  {
    const std::size_t n = SequenceLength(s, end);
    end += n == 0 ? 1 : n;
  }
  return end >= s.size() ? s : s.substr(0, end) + "...";
}

std::string ValidUTF8(const std::string& s)
{
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();)
  {
    const std::size_t n = SequenceLength(s, i);
    if (n == 0)
    {
      char escaped[5];
      std::snprintf(escaped, sizeof(escaped), "\\x%02X", static_cast<unsigned char>(s[i]));
      out += escaped;
      ++i;
    }
    else
    {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}
}
