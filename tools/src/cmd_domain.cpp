// `t2r domain check|show|convert`: domain authoring commands.
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/domain_lint.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/output.hpp"
#include "t2r/translators/constraint_statement.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/native_parser.hpp"
#include "t2r/translators/native_printer.hpp"
#include "t2r/translators/pddl.hpp"

namespace t2r::tools {
namespace {

constexpr const char* k_usage =
    "usage: t2r domain check FILE [--task TASK]... [--werror]\n"
    "       t2r domain show FILE [--task TASK]\n"
    "       t2r domain convert IN --to pddl|native [--domain DOMAIN] [-o OUT] [--force]\n"
    "\n"
    "check    parse FILE (native .t2r or PDDL) and the tasks, then lint: unused groups, operations declared for a\n"
    "         group no parameter accepts, operations no group declares, predicates never made true or never used,\n"
    "         goals that can never hold. Exit 0 when there are only warnings (1 with --werror), 1 when the lint\n"
    "         finds errors, 2 when a file does not parse.\n"
    "show     print the Constraint Statement (the paper's object and operation declarations) exactly as the LLM\n"
    "         prompt contains it; with --task, the scene's objects too.\n"
    "convert  write a domain (or, with --domain, a task or problem over that domain) in the other language. The\n"
    "         input language is detected by content (a leading '(define' is PDDL). Writes to standard output unless\n"
    "         -o OUT is given; an existing OUT is kept unless --force.\n";

int usage_error(const Args& args, const std::string& message) {
  std::cerr << args.program << ": " << message << "\n" << k_usage;
  return exit_usage;
}

std::vector<domain::TaskPtr> load_tasks(const std::vector<std::string>& paths, const domain::DomainPtr& d, bool& ok,
                                        std::size_t& warnings) {
  std::vector<domain::TaskPtr> out;
  for (const auto& p : paths) {
    auto t = translators::load_task(p, d);
    warnings += t.diagnostics().size();
    if (report(t.diagnostics())) {
      ok = false;
      continue;
    }
    out.push_back(t.value());
  }
  return out;
}

int run_check(const Args& args, const ParsedFlags& f) {
  if (f.positional.size() != 2) return usage_error(args, "check needs exactly one domain FILE");
  auto d = translators::load_domain(f.positional[1]);
  if (report(d.diagnostics())) return exit_usage;
  bool ok = true;
  std::size_t task_warnings = 0;
  auto tasks = load_tasks(f.all("--task"), d.value(), ok, task_warnings);
  if (!ok) return exit_usage;
  domain::Diagnostics lint = lint_domain(*d.value(), tasks);
  report(lint);
  std::size_t errors = 0, warnings = 0;
  for (const auto& x : lint) (x.severity == domain::Severity::Error ? errors : warnings) += 1;
  warnings += d.diagnostics().size() + task_warnings;
  std::cout << fmt::format("{}: {} error(s), {} warning(s)\n", f.positional[1], errors, warnings);
  if (errors > 0) return exit_no;
  return warnings > 0 && f.has("--werror") ? exit_no : exit_ok;
}

int run_show(const Args& args, const ParsedFlags& f) {
  if (f.positional.size() != 2) return usage_error(args, "show needs exactly one domain FILE");
  if (f.all("--task").size() > 1) return usage_error(args, "show takes at most one --task");
  auto d = translators::load_domain(f.positional[1]);
  if (report(d.diagnostics())) return exit_usage;
  domain::TaskPtr task;
  if (f.has("--task")) {
    auto t = translators::load_task(f.get("--task"), d.value());
    if (report(t.diagnostics())) return exit_usage;
    task = t.value();
  }
  std::cout << translators::render_constraint_statement(*d.value(), task.get());
  return exit_ok;
}

// The native language has constant action costs and conjunctive conditions only: a cost read from a PDDL function,
// an ADL condition (or, imply, exists, forall) and a derived predicate have no native form.
bool native_can_write(const Args& args, const domain::Domain& d) {
  if (d.has_axioms()) {
    std::cerr << args.program << ": the domain cannot be written in the native language: '"
              << d.predicate(d.axioms().front().head).name
              << "' is a derived predicate (:derived), and the native language has no axioms\n";
    return false;
  }
  for (const auto& s : d.schemas()) {
    const domain::Condition* adl = s.precondition.formulas.empty() ? nullptr : &s.precondition;
    for (const auto& e : s.effects)
      if (!adl && !e.when.formulas.empty()) adl = &e.when;
    if (adl) {
      std::cerr << args.program << ": the domain cannot be written in the native language: "
                << (adl == &s.precondition ? "the precondition" : "an effect condition") << " of '" << s.name
                << "' has '" << domain::connective_name(adl->formulas.front().kind)
                << "', and native conditions are conjunctions of literals\n";
      return false;
    }
    if (!s.cost_function.valid()) continue;
    std::cerr << args.program << ": the domain cannot be written in the native language: the cost of '" << s.name
              << "' is read from function '" << d.function(s.cost_function).name
              << "', and native operations have constant costs only\n";
    return false;
  }
  return true;
}

int run_convert(const Args& args, const ParsedFlags& f) {
  if (f.positional.size() != 2) return usage_error(args, "convert needs exactly one input file");
  std::string to = f.get("--to");
  if (to != "pddl" && to != "native")
    return usage_error(args, to.empty() ? std::string("convert needs --to pddl or --to native")
                                        : "--to: " + domain::unknown_choice("language", to, {"pddl", "native"}));
  if (f.has("--force") && !f.has("-o")) return usage_error(args, "--force only applies with -o OUT");
  const std::string& in = f.positional[1];
  std::string text;
  if (f.has("--domain")) {
    auto d = translators::load_domain(f.get("--domain"));
    if (report(d.diagnostics())) return exit_usage;
    auto t = translators::load_task(in, d.value());
    if (report(t.diagnostics())) return exit_usage;
    if (to == "pddl") {
      if (!t.value()->interferences().empty())
        std::cerr << fmt::format(
            "{}: note: PDDL has no interferences; the {} interference(s) of '{}' are not written\n", args.program,
            t.value()->interferences().size(), t.value()->name());
      text = translators::write_pddl_problem(*t.value());
    } else {
      if (!native_can_write(args, *d.value())) return exit_no;
      text = translators::print_native_task(*t.value());
      auto back = translators::parse_native_task(domain::make_source("<converted>", text), d.value());
      if (!back) {
        std::cerr << args.program << ": the task cannot be written in the native language:\n";
        report(back.diagnostics());
        return exit_no;
      }
    }
  } else {
    auto d = translators::load_domain(in);
    if (report(d.diagnostics())) return exit_usage;
    if (to == "pddl") {
      text = translators::write_pddl_domain(*d.value());
    } else {
      if (!native_can_write(args, *d.value())) return exit_no;
      text = translators::print_native_domain(*d.value());
      // PDDL allows names the native language cannot spell; say so instead of writing a file that does not parse.
      auto back = translators::parse_native_domain(domain::make_source("<converted>", text));
      if (!back) {
        std::cerr << args.program << ": the domain cannot be written in the native language:\n";
        report(back.diagnostics());
        return exit_no;
      }
    }
  }
  if (!f.has("-o")) {
    std::cout << text;
    return exit_ok;
  }
  return write_output_file(args.program, f.get("-o"), text, f.has("--force")) ? exit_ok : exit_usage;
}

int run_domain(const Args& args) {
  if (wants_help(args)) {
    std::cout << k_usage;
    return exit_ok;
  }
  FlagSpec spec{{"--task", true, "", true}, {"--werror", false},      {"--to", true},
                {"--domain", true},         {"-o", true, "--output"}, {"--force", false}};
  ParsedFlags f;
  if (!parse_flags(args, spec, f, std::cerr)) return exit_usage;
  if (f.positional.empty()) return usage_error(args, "missing action: check, show or convert");
  const std::string& action = f.positional[0];
  if (action != "convert" && (f.has("--to") || f.has("--domain") || f.has("-o") || f.has("--force")))
    return usage_error(args, "--to, --domain, -o and --force belong to 'convert'");
  if (action != "check" && f.has("--werror")) return usage_error(args, "--werror belongs to 'check'");
  if (action == "check") return run_check(args, f);
  if (action == "show") return run_show(args, f);
  if (action == "convert") {
    if (f.has("--task")) return usage_error(args, "convert takes the task as its input; use --domain for its domain");
    return run_convert(args, f);
  }
  return usage_error(args, domain::unknown_choice("action", action, {"check", "show", "convert"}));
}

const Registration reg{{"domain", "check, show (as a Constraint Statement) or convert a domain", run_domain}};

}  // namespace
}  // namespace t2r::tools
