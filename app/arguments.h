// The command line's grammar, strict and in order: `ocplab COMMAND [ARGUMENT...] [--OPTION
// [VALUE]]...`.  Each command declares its positional arguments and options; the parser
// takes the words as typed and refuses, with the one-line InvalidInput form, an unknown
// option, a value option at the end or followed by another option (`--out --json` does not
// make a directory "--json"), a value given to a flag, an option given twice that is not
// repeatable, and arguments beyond the declared ones.  `--name=value` is the same as
// `--name value`.  Values stay text here: each command reads its numbers with
// core/number_text.h, against the ranges its help shows.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace ocplab::cli {

/// One option of a command.
struct OptionSpec {
  std::string name;          ///< "--nodes".
  std::string value_name;    ///< "N"; empty for a flag.
  std::string help;          ///< What it does and the values it accepts.
  bool repeatable = false;   ///< May be given more than once (--set).
  std::string default_text;  ///< Shown in the help; empty: none.
};

/// A positional argument.
struct PositionalSpec {
  std::string name;  ///< "problem".
  std::string help;
  bool required = true;
};

/// A command: its name, one-line summary, arguments and options.
struct CommandSpec {
  std::string name;
  std::string summary;
  std::vector<PositionalSpec> positionals;
  std::vector<OptionSpec> options;
};

/// The words of one command, sorted by option.
class ParsedArguments {
 public:
  /// The positional arguments in order.
  const std::vector<std::string>& positionals() const { return positionals_; }
  /// Whether the option (value or flag) was given.
  bool Has(const std::string& option) const { return values_.count(option) > 0; }
  /// The option's value, if given.
  std::optional<std::string> Value(const std::string& option) const;
  /// Every value of a repeatable option, in the order given.
  std::vector<std::string> Values(const std::string& option) const;
  /// True when `--help` or `-h` was given.
  bool help() const { return help_; }

 private:
  friend ParsedArguments ParseArguments(const CommandSpec&, std::span<const std::string>);
  std::vector<std::string> positionals_;
  std::map<std::string, std::vector<std::string>> values_;
  bool help_ = false;
};

/// Parses `words` (after the command name) for `command`; throws InvalidInput naming the
/// first word that does not fit the grammar above.
ParsedArguments ParseArguments(const CommandSpec& command, std::span<const std::string> words);

/// The arguments as words again: the positionals, then the options in `command`'s order
/// (each value of a repeatable one), without the options named in `left_out`.
std::vector<std::string> CommandWords(const CommandSpec& command, const ParsedArguments& arguments,
                                      const std::set<std::string>& left_out);

/// The help text of `command` (usage line, arguments, options with their values and
/// defaults), for `ocplab COMMAND --help`.
std::string CommandHelp(const CommandSpec& command);

}  // namespace ocplab::cli
