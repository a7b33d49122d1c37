#include "t2r/tools/verdict_output.hpp"

#include <iostream>

#include <fmt/format.h>

#include "t2r/tools/output.hpp"

namespace t2r::tools {

namespace {

const char* severity_word(domain::Severity s) {
  switch (s) {
    case domain::Severity::Error: return "error";
    case domain::Severity::Warning: return "warning";
    case domain::Severity::Note: return "note";
  }
  return "error";
}

// "file", "line", "column" of a range, null without a position.
void put_position(nlohmann::json& j, const domain::SourceRange& r) {
  if (!r.valid()) {
    j["file"] = nullptr;
    j["line"] = nullptr;
    j["column"] = nullptr;
    return;
  }
  auto lc = r.file->line_col(r.begin);
  j["file"] = r.file->name();
  j["line"] = lc.line;
  j["column"] = lc.column;
}

nlohmann::json location_json(const domain::SourceRange& r) {
  if (!r.valid()) return nullptr;
  return domain::location_string(r);
}

nlohmann::json changes_json(const std::vector<engine::FiredChange>& changes, const engine::GroundedTask& g) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : changes) {
    nlohmann::json ignored = nlohmann::json::array();
    for (const auto& a : c.ignored) ignored.push_back(g.task().to_string(a));
    out.push_back({{"step", c.before_step + 1}, {"name", c.name}, {"text", c.text}, {"ignored", ignored}});
  }
  return out;
}

}  // namespace

bool wants_json(const Args& args) {
  for (const auto& a : args.argv) {
    if (a == "--") break;
    if (a == "--json") return true;
  }
  return false;
}

nlohmann::json diagnostics_json(const domain::Diagnostics& ds) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& d : ds) {
    nlohmann::json j{{"code", d.code}, {"severity", severity_word(d.severity)}, {"message", d.message}};
    put_position(j, d.range);
    nlohmann::json notes = nlohmann::json::array();
    for (const auto& n : d.notes) {
      nlohmann::json nj{{"message", n.message}};
      put_position(nj, n.range);
      notes.push_back(std::move(nj));
    }
    j["notes"] = std::move(notes);
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json verification_json(const engine::GroundedTask& g, const engine::Verification& v,
                                 const std::function<domain::SourceRange(std::size_t)>& step_range) {
  const engine::ValidationResult& r = v.validation;
  nlohmann::json j;
  j["valid"] = v.valid();
  j["verdict"] = engine::verdict_id(v.verdict);
  j["text"] = v.text;
  j["steps"] = r.steps;
  j["executed"] = r.executed;
  j["cost"] = r.cost;
  j["failure"] = nullptr;
  if (r.verdict == engine::PlanVerdict::StepFailed) {
    nlohmann::json f;
    f["step"] = r.failure.step + 1;
    f["action"] = r.failure.action;
    f["location"] = location_json(step_range ? step_range(r.failure.step) : domain::SourceRange{});
    f["unsatisfied"] = r.failure.unsatisfied;
    nlohmann::json repair = nlohmann::json::array();
    for (const auto& l : r.failure.repair)
      repair.push_back({{"atom", g.task().to_string(l.atom)}, {"set_to", !l.negated}});
    f["repair"] = repair;
    f["motion"] = r.failure.check_reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.failure.check_reason);
    f["motion_undecided"] = r.failure.check_unknown;
    f["undefined_cost"] =
        r.failure.undefined_cost.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.failure.undefined_cost);
    j["failure"] = f;
  }
  j["unmet_goals"] = r.unmet_goals;
  j["changes"] = changes_json(r.changes, g);
  j["unknown_checks"] = r.unknown_checks;
  if (!r.trace.empty()) {
    nlohmann::json t = nlohmann::json::array();
    for (const auto& s : r.trace) {
      nlohmann::json step{
          {"action", s.action}, {"added", nlohmann::json::array()}, {"deleted", nlohmann::json::array()}};
      for (auto a : s.added) step["added"].push_back(g.atom_name(a));
      for (auto a : s.deleted) step["deleted"].push_back(g.atom_name(a));
      t.push_back(std::move(step));
    }
    j["trace"] = t;
  }
  return j;
}

nlohmann::json no_verification_json() {
  return {{"valid", false},
          {"verdict", nullptr},
          {"text", nullptr},
          {"steps", nullptr},
          {"executed", nullptr},
          {"cost", nullptr},
          {"failure", nullptr},
          {"unmet_goals", nlohmann::json::array()},
          {"changes", nlohmann::json::array()},
          {"unknown_checks", 0}};
}

std::string verification_text(const engine::GroundedTask& g, const engine::Verification& v, std::size_t plan_steps,
                              const Start& start, const std::string& scene_path, const std::string& verdict_prefix,
                              bool trace) {
  const engine::ValidationResult& r = v.validation;
  std::string out;
  if (trace) {
    for (std::size_t i = 0; i < r.trace.size(); ++i) {
      out += fmt::format("step {}: {}\n", i + 1, r.trace[i].action);
      for (auto a : r.trace[i].added) out += "  + " + g.atom_name(a) + "\n";
      for (auto a : r.trace[i].deleted) out += "  - " + g.atom_name(a) + "\n";
    }
  }
  for (const auto& line : engine::describe_changes(start.prefix_changes, start.executed, "prefix step"))
    out += line + "\n";
  for (const auto& line : engine::describe_changes(r.changes, plan_steps)) out += line + "\n";
  out += verdict_prefix + v.text + "\n";
  if (!scene_path.empty()) {
    out += "Motion checked in " + scene_path;
    if (r.unknown_checks) out += fmt::format("; {} step(s) undecided within the budget", r.unknown_checks);
    out += ".\n";
  }
  return out;
}

Answer::Answer(const Args& args) : m_program(args.program), m_json(wants_json(args)) {}

Answer Answer::silent(std::string program) {
  Answer a(Args{std::move(program), {"--json"}});
  a.m_silent = true;
  return a;
}

bool Answer::report(const domain::Diagnostics& ds) {
  m_diagnostics.append(ds);
  if (m_silent) return ds.has_errors();
  return tools::report(ds);
}

std::ostream& Answer::usage() {
  if (!m_json) return std::cerr;
  return m_usage;
}

int Answer::finish(nlohmann::json doc, int exit_code) {
  if (!m_json) return exit_code;
  std::cerr << m_usage.str();
  std::cout << document(std::move(doc), exit_code).dump(2) << "\n";
  return exit_code;
}

nlohmann::json Answer::document(nlohmann::json doc, int exit_code) const {
  const std::string usage = m_usage.str();
  nlohmann::json diagnostics = diagnostics_json(m_diagnostics);
  const std::string lead = m_program + ": ";
  std::istringstream lines(usage);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(lead, 0) != 0) continue;  // the usage text after the message
    diagnostics.push_back({{"code", "usage"},
                           {"severity", "error"},
                           {"message", line.substr(lead.size())},
                           {"file", nullptr},
                           {"line", nullptr},
                           {"column", nullptr},
                           {"notes", nlohmann::json::array()}});
  }
  doc["diagnostics"] = std::move(diagnostics);
  doc["exit_code"] = exit_code;
  return doc;
}

}  // namespace t2r::tools
