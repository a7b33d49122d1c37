// A small flag parser for subcommands: `--name`, `--name value`, `--name=value`, `-x`, positionals, and `--` ending
// the flags. Unknown flags and missing values are usage errors (exit code 2) with a message naming the flag.
//
//   FlagSpec spec{{"--json", false}, {"--format", true}};
//   ParsedFlags f;
//   if (!parse_flags(args, spec, f, std::cerr)) return exit_usage;
//   bool json = f.has("--json");
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "t2r/tools/command.hpp"

namespace t2r::tools {

struct FlagDef {
  std::string name;  // "--format"
  bool takes_value = false;
  std::string alias = {};  // "-v"
  bool repeatable = false;
};
using FlagSpec = std::vector<FlagDef>;

struct ParsedFlags {
  std::map<std::string, std::vector<std::string>> values;  // by canonical name; flags without value get ""
  std::vector<std::string> positional;

  bool has(const std::string& name) const { return values.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const {
    auto it = values.find(name);
    return it == values.end() || it->second.empty() ? fallback : it->second.back();
  }
  std::vector<std::string> all(const std::string& name) const {
    auto it = values.find(name);
    return it == values.end() ? std::vector<std::string>{} : it->second;
  }
};

// Returns false after printing "PROGRAM: message" to err.
bool parse_flags(const Args& args, const FlagSpec& spec, ParsedFlags& out, std::ostream& err);

// Parses a number flag; prints a usage error and returns nullopt when malformed or out of [lo, hi].
std::optional<double> number_flag(const Args& args, const ParsedFlags& f, const std::string& name, double fallback,
                                  double lo, double hi, std::ostream& err);

// The items of a comma-separated flag value, empty ones included ("a,,b" gives a, "", b; "" gives one empty item),
// so that each command decides what an empty item means.
std::vector<std::string> comma_items(const std::string& list);

// True if `--help`/`-h` was given (it is accepted by every command).
bool wants_help(const Args& args);

}  // namespace t2r::tools
