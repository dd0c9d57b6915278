// sdftraceOptionParser.h -- the one command-line parser of the sdftrace sub-commands.
//
// A command declares each option once: its name, its values (how many, of which type,
// in which range), where they go and a line of help. The parser then reads argv, prints
// `--help` / `-h` from the same declarations, and refuses with a message naming the
// option an unknown option, a missing value, a non-number, a non-integer, a value out
// of range or outside its choices:
//
//   OptionParser parser("render", "Renders a scene offscreen.");
//   parser.Positional("SCENE.json", &scenePath, "the scene (default: the embedded one)");
//   parser.Integers("--size", "W H", 2, size, "window size in pixels").Range(1, 16384);
//   int status;
//   if (!parser.Parse(argc, argv, status))
//   {
//     return status; // 0 after --help, 2 after a usage error (printed)
//   }
#ifndef sdftraceOptionParser_h
#define sdftraceOptionParser_h

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sdftrace_cli
{
class OptionParser
{
public:
  /** One declared option (or the positional argument); its setters refine the declaration. */
  class Option
  {
  public:
    /** Numeric values in [lo, hi]. */
    Option& Range(double lo, double hi);
    /** Numeric values >= lo. */
    Option& AtLeast(double lo);
    /** Numeric values > lo. */
    Option& Above(double lo);
    Option& Positive() { return this->Above(0.0); }
    /** The command fails ("COMMAND needs --name VALUES") without it. */
    Option& Required();
    /** A string value may not be empty. */
    Option& NonEmpty();
    /** *given becomes true when the option is on the command line. */
    Option& Seen(bool* given);

  private:
    friend class OptionParser;
    enum Kind
    {
      FLAG,
      STRING,
      NUMBER,
      INTEGER,
      INTEGER_LIST,
      CHOICE
    };
    using Store = std::function<void(const std::vector<std::string>&, const std::vector<double>&)>;

    Option(std::string name, std::string metavar, std::string help, Kind kind,
      std::vector<int> counts, Store store);
    /** What the values must be, e.g. "two integers in [1, 16384]". */
    std::string Need(bool withMetavar = true) const;
    /** Empty when value is acceptable (number receives it, or a choice's index), else why not. */
    std::string Check(const std::string& value, double& number) const;
    std::string CheckNumber(const std::string& value, bool integer, double& number) const;
    bool IsNumeric() const { return this->Type == NUMBER || this->Type == INTEGER; }
    std::string Synopsis() const;

    std::string Name; // "--size"; empty for the positional argument
    std::string Metavar;
    std::string Help;
    Kind Type;
    std::vector<int> Counts; // the numbers of values it accepts, ascending
    Store Assign;
    double Lo;
    double Hi;
    bool LoOpen = false;
    double TypeLimit; // the largest magnitude the target holds
    bool IsRequired = false;
    bool IsNonEmpty = false;
    bool Given = false;
    bool* GivenTarget = nullptr;
    std::vector<std::string> Choices;
  };

  /** command: "render"; about: the paragraph --help prints under the usage. */
  OptionParser(std::string command, std::string about);

  /** The one positional argument, e.g. SCENE.json; optional unless Required(). */
  Option& Positional(const std::string& metavar, std::string* target, const std::string& help);
  /** No value: *target becomes value. */
  Option& Flag(const std::string& name, bool* target, const std::string& help, bool value = true);
  Option& String(const std::string& name, const std::string& metavar, std::string* target,
    const std::string& help);
  Option& Number(
    const std::string& name, const std::string& metavar, double* target, const std::string& help);
  /** count numbers into target[0, count). */
  Option& Numbers(const std::string& name, const std::string& metavar, int count, double* target,
    const std::string& help);
  /**
   * One of counts (ascending) numbers into *target: more than the fewest only when the
   * value after those is a number too, e.g. --camera's optional view-up.
   */
  Option& Numbers(const std::string& name, const std::string& metavar, std::vector<int> counts,
    std::vector<double>* target, const std::string& help);
  Option& Integer(
    const std::string& name, const std::string& metavar, int* target, const std::string& help);
  Option& Integer(const std::string& name, const std::string& metavar, long long* target,
    const std::string& help);
  Option& Integers(const std::string& name, const std::string& metavar, int count, int* target,
    const std::string& help);
  /** One value holding comma-separated integers, e.g. "32,64,128". */
  Option& IntegerList(const std::string& name, const std::string& metavar, std::vector<int>* target,
    const std::string& help);
  /** One of choices; *target receives its index. */
  Option& Choice(const std::string& name, const std::vector<std::string>& choices, int* target,
    const std::string& help);
  /** on or off. */
  Option& Switch(const std::string& name, bool* target, const std::string& help);

  /** Refuses both options at once ("give A or B, not both"); the usage shows [A | B]. */
  void Exclusive(const std::string& a, const std::string& b);

  /**
   * Reads argv into the targets. Returns true when the command should go on; false when
   * it is over, with status 0 after printing the help, 2 after printing a usage error.
   */
  bool Parse(int argc, char** argv, int& status);

  /** Prints "sdftrace: message" and where to find the usage; returns 2. */
  int Fail(const std::string& message) const;

  /**
   * The check a box option needs beyond its six numbers: each minimum below its maximum.
   * False (status 2, after the message) when it is empty.
   */
  bool CheckBox(const std::string& option, const double box[6], int& status) const;

  void PrintHelp(std::ostream& os) const;
  /** "usage: sdftrace COMMAND ...", wrapped. */
  std::string Usage() const;

private:
  Option& Add(std::unique_ptr<Option> option);
  Option* Find(const std::string& name) const;
  /** Reads the values of option at argv[i] on; false after printing why not. */
  bool ParseValues(Option& option, int argc, char** argv, int& i);

  std::string Command;
  std::string About;
  std::vector<std::unique_ptr<Option>> Options; // unique_ptr: references stay valid
  Option* PositionalOption = nullptr;
  std::vector<std::pair<std::string, std::string>> Exclusions;
};

/**
 * A sub-command's entry point: parse (the command's declarations, ending in
 * OptionParser::Parse) reads argv into Options, then body runs on them. Returns parse's
 * status when it stops there (0 after --help, 2 after a usage error), else body's.
 */
template <class Options>
int RunWithOptions(
  int argc, char** argv, bool (*parse)(int, char**, Options&, int&), int (*body)(Options&))
{
  Options o;
  int status;
  if (!parse(argc, argv, o, status))
  {
    return status;
  }
  return body(o);
}
}

#endif
