// sdftraceOptionParser.cxx -- see sdftraceOptionParser.h.
#include "sdftraceOptionParser.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <utility>

namespace sdftrace_cli
{
namespace
{
constexpr int HelpWidth = 92;
constexpr int HelpColumn = 28;

/** The whole of s read as a floating-point number (nan and inf included). */
bool ReadDouble(const std::string& s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

/** "--out" is an option name, "-3" and "-" are values. */
bool IsOptionLike(const std::string& s)
{
  double v;
  return s.size() > 1 && s[0] == '-' && !ReadDouble(s, v);
}

std::string Format(double v)
{
  std::ostringstream s;
  s << std::setprecision(15) << v;
  return s.str();
}

std::string CountWord(int n)
{
  static const char* words[] = { "zero", "one", "two", "three", "four", "five", "six", "seven",
    "eight", "nine" };
  return n >= 0 && n <= 9 ? words[n] : std::to_string(n);
}

/** "a, b or c". */
std::string JoinAlternatives(const std::vector<std::string>& items)
{
  std::string s;
  for (size_t k = 0; k < items.size(); ++k)
  {
    s += (k == 0 ? "" : k + 1 == items.size() ? " or " : ", ") + items[k];
  }
  return s;
}

std::vector<std::string> SplitList(const std::string& s)
{
  std::vector<std::string> items;
  std::string item;
  std::istringstream list(s);
  while (std::getline(list, item, ','))
  {
    items.push_back(item);
  }
  return items;
}

/** text wrapped to HelpWidth, continuation lines indented by indent spaces. */
std::string Wrap(const std::string& text, size_t first, size_t indent)
{
  std::istringstream words(text);
  std::string word;
  std::string out;
  size_t column = first;
  bool lineStart = true;
  while (words >> word)
  {
    // A range such as "[1, 16384]" or "(0, 1]" stays on one line.
    std::string rest;
    while ((word[0] == '[' || word[0] == '(') && word.back() == ',' && words >> rest)
    {
      word += " " + rest;
    }
    if (!lineStart && column + 1 + word.size() > HelpWidth)
    {
      out += "\n" + std::string(indent, ' ');
      column = indent;
      lineStart = true;
    }
    if (!lineStart)
    {
      out += " ";
      ++column;
    }
    out += word;
    column += word.size();
    lineStart = false;
  }
  return out;
}
}

//------------------------------------------------------------------------------
OptionParser::Option::Option(std::string name, std::string metavar, std::string help, Kind kind,
  std::vector<int> counts, Store store)
  : Name(std::move(name))
  , Metavar(std::move(metavar))
  , Help(std::move(help))
  , Type(kind)
  , Counts(std::move(counts))
  , Assign(std::move(store))
  , Lo(-std::numeric_limits<double>::infinity())
  , Hi(std::numeric_limits<double>::infinity())
  , TypeLimit(std::numeric_limits<double>::max())
{
}

OptionParser::Option& OptionParser::Option::Range(double lo, double hi)
{
  this->Lo = lo;
  this->Hi = hi;
  this->LoOpen = false;
  return *this;
}

OptionParser::Option& OptionParser::Option::AtLeast(double lo)
{
  this->Lo = lo;
  this->LoOpen = false;
  return *this;
}

OptionParser::Option& OptionParser::Option::Above(double lo)
{
  this->Lo = lo;
  this->LoOpen = true;
  return *this;
}

OptionParser::Option& OptionParser::Option::Required()
{
  this->IsRequired = true;
  return *this;
}

OptionParser::Option& OptionParser::Option::NonEmpty()
{
  this->IsNonEmpty = true;
  return *this;
}

OptionParser::Option& OptionParser::Option::Seen(bool* given)
{
  this->GivenTarget = given;
  return *this;
}

std::string OptionParser::Option::Need(bool withMetavar) const
{
  const double inf = std::numeric_limits<double>::infinity();
  std::string adjective;
  std::string range;
  if (this->Lo == 0.0 && this->Hi == inf)
  {
    adjective = this->LoOpen ? "positive " : "non-negative ";
  }
  else if (this->Lo > -inf && this->Hi < inf)
  {
    range = std::string(" in ") + (this->LoOpen ? "(" : "[") + Format(this->Lo) + ", " +
      Format(this->Hi) + "]";
  }
  else if (this->Lo > -inf)
  {
    range = (this->LoOpen ? " above " : " of at least ") + Format(this->Lo);
  }
  else if (this->Hi < inf)
  {
    range = " of at most " + Format(this->Hi);
  }
  switch (this->Type)
  {
    case FLAG:
      return "no value";
    case STRING:
      return std::string(this->IsNonEmpty ? "a non-empty value" : "a value") + " (" +
        this->Metavar + ")";
    case CHOICE:
      return JoinAlternatives(this->Choices);
    case INTEGER_LIST:
      return "a comma-separated list of " + adjective + "integers" + range;
    case NUMBER:
    case INTEGER:
      break;
  }
  const std::string noun = this->Type == INTEGER ? "integer" : "number";
  const bool one = this->Counts.size() == 1 && this->Counts[0] == 1;
  std::string words = adjective + noun + (one ? "" : "s") + range;
  std::string count;
  if (one)
  {
    count = words.find_first_of("aeiou") == 0 ? "an" : "a";
  }
  else
  {
    std::vector<std::string> counts;
    for (int n : this->Counts)
    {
      counts.push_back(CountWord(n));
    }
    count = JoinAlternatives(counts);
  }
  return count + " " + words +
    (withMetavar && !this->Metavar.empty() ? " (" + this->Metavar + ")" : std::string());
}

std::string OptionParser::Option::Check(const std::string& value, double& number) const
{
  const std::string quoted = "'" + value + "'";
  switch (this->Type)
  {
    case FLAG:
      return std::string();
    case STRING:
      return this->IsNonEmpty && value.empty() ? "the value is empty" : std::string();
    case CHOICE:
      for (size_t k = 0; k < this->Choices.size(); ++k)
      {
        if (value == this->Choices[k])
        {
          number = static_cast<double>(k);
          return std::string();
        }
      }
      return "got " + quoted;
    case INTEGER_LIST:
    {
      const std::vector<std::string> items = SplitList(value);
      if (items.empty())
      {
        return "the list is empty";
      }
      for (const std::string& item : items)
      {
        const std::string problem = this->CheckNumber(item, true, number);
        if (!problem.empty())
        {
          return problem;
        }
      }
      return std::string();
    }
    case NUMBER:
    case INTEGER:
      break;
  }
  return this->CheckNumber(value, this->Type == INTEGER, number);
}

std::string OptionParser::Option::CheckNumber(
  const std::string& value, bool integer, double& number) const
{
  const std::string quoted = "'" + value + "'";
  if (!ReadDouble(value, number))
  {
    return quoted + (integer ? " is not an integer" : " is not a number");
  }
  if (!std::isfinite(number))
  {
    return quoted + " is not finite";
  }
  if (integer && number != std::floor(number))
  {
    return quoted + " is not an integer";
  }
  const bool aboveLo = this->LoOpen ? number > this->Lo : number >= this->Lo;
  if (!aboveLo || number > this->Hi || std::abs(number) > this->TypeLimit)
  {
    return quoted + " is out of range";
  }
  return std::string();
}

std::string OptionParser::Option::Synopsis() const
{
  if (this->Name.empty())
  {
    return this->Metavar;
  }
  return this->Metavar.empty() ? this->Name : this->Name + " " + this->Metavar;
}

//------------------------------------------------------------------------------
OptionParser::OptionParser(std::string command, std::string about)
  : Command(std::move(command))
  , About(std::move(about))
{
}

OptionParser::Option& OptionParser::Add(std::unique_ptr<Option> option)
{
  this->Options.push_back(std::move(option));
  return *this->Options.back();
}

OptionParser::Option* OptionParser::Find(const std::string& name) const
{
  for (const auto& option : this->Options)
  {
    if (!option->Name.empty() && option->Name == name)
    {
      return option.get();
    }
  }
  return nullptr;
}

OptionParser::Option& OptionParser::Positional(
  const std::string& metavar, std::string* target, const std::string& help)
{
  Option& option = this->Add(std::unique_ptr<Option>(new Option(std::string(), metavar, help,
    Option::STRING, { 1 }, [target](const auto& values, const auto&) { *target = values[0]; })));
  this->PositionalOption = &option;
  return option;
}

OptionParser::Option& OptionParser::Flag(
  const std::string& name, bool* target, const std::string& help, bool value)
{
  return this->Add(std::unique_ptr<Option>(new Option(name, std::string(), help, Option::FLAG,
    { 0 }, [target, value](const auto&, const auto&) { *target = value; })));
}

OptionParser::Option& OptionParser::String(
  const std::string& name, const std::string& metavar, std::string* target, const std::string& help)
{
  return this->Add(std::unique_ptr<Option>(new Option(name, metavar, help, Option::STRING, { 1 },
    [target](const auto& values, const auto&) { *target = values[0]; })));
}

OptionParser::Option& OptionParser::Number(
  const std::string& name, const std::string& metavar, double* target, const std::string& help)
{
  return this->Numbers(name, metavar, 1, target, help);
}

OptionParser::Option& OptionParser::Numbers(const std::string& name, const std::string& metavar,
  int count, double* target, const std::string& help)
{
  return this->Add(
    std::unique_ptr<Option>(new Option(name, metavar, help, Option::NUMBER, { count },
      [target](const auto&, const std::vector<double>& numbers)
      { std::copy(numbers.begin(), numbers.end(), target); })));
}

OptionParser::Option& OptionParser::Numbers(const std::string& name, const std::string& metavar,
  std::vector<int> counts, std::vector<double>* target, const std::string& help)
{
  return this->Add(
    std::unique_ptr<Option>(new Option(name, metavar, help, Option::NUMBER, std::move(counts),
      [target](const auto&, const std::vector<double>& numbers) { *target = numbers; })));
}

OptionParser::Option& OptionParser::Integer(
  const std::string& name, const std::string& metavar, int* target, const std::string& help)
{
  return this->Integers(name, metavar, 1, target, help);
}

OptionParser::Option& OptionParser::Integer(
  const std::string& name, const std::string& metavar, long long* target, const std::string& help)
{
  Option& option =
    this->Add(std::unique_ptr<Option>(new Option(name, metavar, help, Option::INTEGER, { 1 },
      [target](const auto&, const std::vector<double>& numbers)
      { *target = static_cast<long long>(numbers[0]); })));
  option.TypeLimit = 9007199254740992.0; // 2^53: every integer up to it is a double
  return option;
}

OptionParser::Option& OptionParser::Integers(const std::string& name, const std::string& metavar,
  int count, int* target, const std::string& help)
{
  Option& option =
    this->Add(std::unique_ptr<Option>(new Option(name, metavar, help, Option::INTEGER, { count },
      [target](const auto&, const std::vector<double>& numbers)
      {
        for (size_t k = 0; k < numbers.size(); ++k)
        {
          target[k] = static_cast<int>(numbers[k]);
        }
      })));
  option.TypeLimit = std::numeric_limits<int>::max();
  return option;
}

OptionParser::Option& OptionParser::IntegerList(const std::string& name, const std::string& metavar,
  std::vector<int>* target, const std::string& help)
{
  Option& option =
    this->Add(std::unique_ptr<Option>(new Option(name, metavar, help, Option::INTEGER_LIST, { 1 },
      [target](const std::vector<std::string>& values, const auto&)
      {
        target->clear();
        for (const std::string& item : SplitList(values[0]))
        {
          target->push_back(static_cast<int>(std::strtod(item.c_str(), nullptr)));
        }
      })));
  option.TypeLimit = std::numeric_limits<int>::max();
  return option;
}

OptionParser::Option& OptionParser::Choice(const std::string& name,
  const std::vector<std::string>& choices, int* target, const std::string& help)
{
  std::string metavar;
  for (const std::string& c : choices)
  {
    metavar += (metavar.empty() ? "" : "|") + c;
  }
  Option& option =
    this->Add(std::unique_ptr<Option>(new Option(name, metavar, help, Option::CHOICE, { 1 },
      [target](const auto&, const std::vector<double>& numbers)
      { *target = static_cast<int>(numbers[0]); })));
  option.Choices = choices;
  return option;
}

OptionParser::Option& OptionParser::Switch(
  const std::string& name, bool* target, const std::string& help)
{
  Option& option =
    this->Add(std::unique_ptr<Option>(new Option(name, "on|off", help, Option::CHOICE, { 1 },
      [target](const auto&, const std::vector<double>& numbers) { *target = numbers[0] == 0.0; })));
  option.Choices = { "on", "off" };
  return option;
}

void OptionParser::Exclusive(const std::string& a, const std::string& b)
{
  this->Exclusions.emplace_back(a, b);
}

//------------------------------------------------------------------------------
bool OptionParser::ParseValues(Option& option, int argc, char** argv, int& i)
{
  const int fewest = option.Counts.front();
  int available = 0;
  while (available < option.Counts.back() && i + 1 + available < argc &&
    !IsOptionLike(argv[i + 1 + available]))
  {
    ++available;
  }
  int n = fewest;
  bool between = false;
  double v;
  // More values than the fewest only when the next one is a number: anything else is
  // the positional argument (or an error of its own).
  if (available > fewest && ReadDouble(argv[i + 1 + fewest], v))
  {
    for (int c : option.Counts)
    {
      n = c <= available ? c : n;
    }
    between = n == fewest; // e.g. 8 numbers for --camera's 6 or 9
  }
  if (available < fewest || between)
  {
    this->Fail(option.Name + " needs " + option.Need() +
      (available > 0 ? ": " + std::to_string(available) + " given" : std::string()));
    return false;
  }
  std::vector<std::string> values;
  std::vector<double> numbers;
  for (int k = 1; k <= n; ++k)
  {
    values.emplace_back(argv[i + k]);
    double number = 0.0;
    const std::string problem = option.Check(values.back(), number);
    if (!problem.empty())
    {
      this->Fail(option.Name + " needs " + option.Need() + ": " + problem);
      return false;
    }
    numbers.push_back(number);
  }
  option.Assign(values, numbers);
  i += n;
  return true;
}

bool OptionParser::Parse(int argc, char** argv, int& status)
{
  status = 0;
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
    {
      this->PrintHelp(std::cout);
      return false;
    }
  }
  status = 2;
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    Option* option = nullptr;
    if (IsOptionLike(a))
    {
      option = this->Find(a);
      if (!option)
      {
        this->Fail("unknown option '" + a + "'");
        return false;
      }
      if (option->Type == Option::FLAG)
      {
        option->Assign({}, {});
      }
      else if (!this->ParseValues(*option, argc, argv, i))
      {
        return false;
      }
    }
    else if (this->PositionalOption && !this->PositionalOption->Given)
    {
      option = this->PositionalOption;
      double unused;
      const std::string problem = option->Check(a, unused);
      if (!problem.empty())
      {
        this->Fail(option->Metavar + ": " + problem);
        return false;
      }
      option->Assign({ a }, {});
    }
    else
    {
      this->Fail("unexpected argument '" + a + "'");
      return false;
    }
    option->Given = true;
    if (option->GivenTarget)
    {
      *option->GivenTarget = true;
    }
  }
  for (const auto& pair : this->Exclusions)
  {
    const Option* a = this->Find(pair.first);
    const Option* b = this->Find(pair.second);
    if (a && b && a->Given && b->Given)
    {
      this->Fail("give " + pair.first + " or " + pair.second + ", not both");
      return false;
    }
  }
  for (const auto& option : this->Options)
  {
    if (option->IsRequired && !option->Given)
    {
      this->Fail(this->Command + " needs " + option->Synopsis());
      return false;
    }
  }
  status = 0;
  return true;
}

int OptionParser::Fail(const std::string& message) const
{
  std::cerr << "sdftrace: " << message << "\n"
            << "run 'sdftrace " << this->Command << " --help' for its options\n";
  return 2;
}

bool OptionParser::CheckBox(const std::string& option, const double box[6], int& status) const
{
  for (int k = 0; k < 3; ++k)
  {
    if (!(box[2 * k] < box[2 * k + 1]))
    {
      status = this->Fail(option + " are empty: each minimum must be below its maximum");
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
std::string OptionParser::Usage() const
{
  std::vector<std::string> pieces;
  for (const auto& option : this->Options)
  {
    bool second = false;
    std::string piece = option->Synopsis();
    for (const auto& pair : this->Exclusions)
    {
      if (option->Name == pair.second)
      {
        second = true;
      }
      else if (option->Name == pair.first)
      {
        const Option* other = this->Find(pair.second);
        piece += " | " + (other ? other->Synopsis() : pair.second);
      }
    }
    if (second)
    {
      continue;
    }
    if (!option->IsRequired)
    {
      piece = "[" + piece + "]";
    }
    // The positional argument leads, as it is usually written.
    pieces.insert(option.get() == this->PositionalOption ? pieces.begin() : pieces.end(), piece);
  }
  const std::string prefix = "usage: sdftrace " + this->Command;
  std::string usage = prefix;
  size_t column = prefix.size();
  for (const std::string& piece : pieces)
  {
    if (column + 1 + piece.size() > HelpWidth && column > prefix.size())
    {
      usage += "\n" + std::string(prefix.size(), ' ');
      column = prefix.size();
    }
    usage += " " + piece;
    column += 1 + piece.size();
  }
  return usage;
}

void OptionParser::PrintHelp(std::ostream& os) const
{
  os << this->Usage() << "\n\n" << Wrap(this->About, 0, 0) << "\n";
  auto row = [&os](const std::string& left, const std::string& help)
  {
    os << "  " << left;
    if (left.size() + 2 >= HelpColumn - 1)
    {
      os << "\n" << std::string(HelpColumn, ' ');
    }
    else
    {
      os << std::string(HelpColumn - 2 - left.size(), ' ');
    }
    os << Wrap(help, HelpColumn, HelpColumn) << "\n";
  };
  if (this->PositionalOption)
  {
    os << "\narguments:\n";
    row(this->PositionalOption->Metavar,
      this->PositionalOption->Help + (this->PositionalOption->IsRequired ? " (required)" : ""));
  }
  os << "\noptions:\n";
  for (const auto& option : this->Options)
  {
    if (option.get() == this->PositionalOption)
    {
      continue;
    }
    std::string help = option->Help;
    // The accepted values, from the same declaration the parser checks them with.
    const bool plainNumber = option->Need(false) == "a number";
    if ((option->IsNumeric() && !plainNumber) || option->Type == Option::INTEGER_LIST)
    {
      help += "; " + option->Need(false);
    }
    if (option->IsRequired)
    {
      help += " (required)";
    }
    row(option->Synopsis(), help);
  }
  row("-h, --help", "print this help and exit");
}
}
