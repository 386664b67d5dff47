// What a subcommand is: a declaration of its arguments (from which the dispatcher
// parses the command line and prints --help) and a function that runs it.
// How to add a command: see the comment at the top of framework/src/cli/commands.cpp.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hdisim/core/usage_error.hpp"

namespace hdisim::cli {

// Exit codes of every command: success, user error (bad config, unknown plugin, a
// failed run), usage error (bad command line).
inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;
inline constexpr int kExitUsage = 2;

// A malformed command line (core/usage_error.hpp); the dispatcher prints it with a
// pointer to --help and exits with kExitUsage.
using hdisim::UsageError;

struct Option {
  std::string name;        // long name without the dashes: "set" for --set
  char short_name = 0;     // 'o' for -o; 0 for none
  std::string value_name;  // shown in help ("DIR"); empty: a flag that takes no value
  std::string help;        // one line
  bool repeatable = false; // may be given more than once (values are collected in order)
};

struct Positional {
  std::string name;  // shown in help, upper case: "CONFIG"
  std::string help;
  bool required = true;
  bool repeats = false;  // the last positional only: takes every remaining argument ("RUN_DIR...")
};

struct CommandSpec {
  std::string name;         // the word after `hdisim`
  std::string summary;      // one line, for `hdisim --help`
  std::string description = {};  // paragraph(s) for `hdisim NAME --help`; may be empty
  std::vector<Positional> positionals = {};  // required ones first
  std::vector<Option> options = {};          // --help/-h is always added by the dispatcher
};

class ParsedArgs {
 public:
  bool flag(const std::string& name) const { return values_.count(name) != 0; }
  // The value of a (non-repeatable) option, if given.
  std::optional<std::string> value(const std::string& name) const;
  // Every value of a repeatable option, in command-line order (empty when absent).
  const std::vector<std::string>& values(const std::string& name) const;
  // Positionals in order; optional ones that were not given are absent.
  const std::vector<std::string>& positionals() const { return positionals_; }
  const std::string& positional(std::size_t i) const { return positionals_.at(i); }
  bool help() const { return help_; }

 private:
  friend ParsedArgs parse_args(const CommandSpec&, const std::vector<std::string>&);
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positionals_;
  bool help_ = false;
};

// Throws UsageError for an unknown option, a missing value or a wrong number of
// positionals (unless --help was given, which wins).
ParsedArgs parse_args(const CommandSpec& spec, const std::vector<std::string>& args);
std::string help_text(const CommandSpec& spec);

struct Command {
  CommandSpec (*spec)();
  int (*run)(const ParsedArgs& args, std::ostream& out);  // returns the exit code
};

// The table in commands.cpp, in the order `hdisim --help` lists them.
const std::vector<Command>& commands();

}  // namespace hdisim::cli
