#include "t2r/tools/flags.hpp"

#include <charconv>
#include <cmath>

#include "t2r/domain/diagnostic.hpp"

namespace t2r::tools {

bool wants_help(const Args& args) {
  for (const auto& a : args.argv) {
    if (a == "--") break;
    if (a == "--help" || a == "-h") return true;
  }
  return false;
}

bool parse_flags(const Args& args, const FlagSpec& spec, ParsedFlags& out, std::ostream& err) {
  auto find = [&](const std::string& name) -> const FlagDef* {
    for (const auto& d : spec) {
      if (d.name == name || (!d.alias.empty() && d.alias == name)) return &d;
    }
    return nullptr;
  };
  bool flags_done = false;
  for (std::size_t i = 0; i < args.argv.size(); ++i) {
    const std::string& a = args.argv[i];
    if (flags_done || a.size() < 2 || a[0] != '-') {
      out.positional.push_back(a);
      continue;
    }
    if (a == "--") {
      flags_done = true;
      continue;
    }
    std::string name = a, value;
    bool inline_value = false;
    if (auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      name = a.substr(0, eq);
      value = a.substr(eq + 1);
      inline_value = true;
    }
    const FlagDef* d = find(name);
    if (!d) {
      std::vector<std::string> names;
      for (const auto& x : spec) {
        names.push_back(x.name);
        if (x.alias.rfind("--", 0) == 0) names.push_back(x.alias);
      }
      std::string hint = domain::did_you_mean(domain::suggest(name, names));
      err << args.program << ": unknown option '" << name << "'" << (hint.empty() ? "" : " (" + hint + ")") << "; see `"
          << args.program << " --help`\n";
      return false;
    }
    if (d->takes_value) {
      if (!inline_value) {
        if (i + 1 >= args.argv.size()) {
          err << args.program << ": option '" << d->name << "' needs a value\n";
          return false;
        }
        value = args.argv[++i];
      }
    } else if (inline_value) {
      err << args.program << ": option '" << d->name << "' takes no value\n";
      return false;
    }
    auto& slot = out.values[d->name];
    if (!slot.empty() && !d->repeatable && d->takes_value) slot.clear();  // the last one wins
    slot.push_back(value);
  }
  return true;
}

std::vector<std::string> comma_items(const std::string& list) {
  std::vector<std::string> out;
  for (std::size_t b = 0;;) {
    const std::size_t e = list.find(',', b);
    out.push_back(list.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) return out;
    b = e + 1;
  }
}

std::optional<double> number_flag(const Args& args, const ParsedFlags& f, const std::string& name, double fallback,
                                  double lo, double hi, std::ostream& err) {
  if (!f.has(name)) return fallback;
  std::string s = f.get(name);
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || p != s.data() + s.size() || !std::isfinite(v) || v < lo || v > hi) {
    err << args.program << ": option '" << name << "' needs a number in [" << lo << ", " << hi << "], got '" << s
        << "'\n";
    return std::nullopt;
  }
  return v;
}

}  // namespace t2r::tools
