#include "t2r/tools/start_state.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "t2r/translators/load.hpp"
#include "t2r/translators/state_text.hpp"

namespace t2r::tools {

const FlagSpec& start_flag_spec() {
  static const FlagSpec spec{{"--from-state", true, "--state"}, {"--prefix", true}};
  return spec;
}

const FlagSpec& interference_flag_spec() {
  static const FlagSpec spec{{"--interferences", true}};
  return spec;
}

namespace {

StartSource read_start_source(const std::string& path) {
  StartSource s;
  s.label = path;
  auto src = translators::read_source(path);
  s.read = src.diagnostics();
  if (src) s.file = src.value();
  return s;
}

}  // namespace

bool read_start_flags(const ParsedFlags& f, const domain::Task& task, StartFlags& out, domain::Diagnostics& ds) {
  StartSources in;
  if (f.has("--from-state")) in.state = read_start_source(f.get("--from-state"));
  if (f.has("--prefix")) in.prefix = read_start_source(f.get("--prefix"));
  if (f.has("--interferences")) in.interferences = comma_items(f.get("--interferences"));
  return read_start(in, task, out, ds);
}

bool read_start(const StartSources& in, const domain::Task& task, StartFlags& out, domain::Diagnostics& ds) {
  const std::size_t errors_before = ds.size();
  if (!in.state.label.empty()) {
    out.state_path = in.state.label;
    ds.append(in.state.read);
    if (in.state.file) {
      auto atoms = translators::read_state_atoms(in.state.file, task);
      ds.append(atoms.diagnostics());
      if (atoms) out.state_atoms = std::move(atoms.value());
    }
  }
  if (!in.prefix.label.empty()) {
    out.prefix_path = in.prefix.label;
    ds.append(in.prefix.read);
    if (in.prefix.file) {
      auto text = translators::read_plan_text(in.prefix.file);
      ds.append(text.diagnostics());
      if (text) {
        auto prefix = translators::resolve_plan(text.value(), task);
        ds.append(prefix.diagnostics());
        if (prefix) out.prefix = std::move(prefix.value());
      }
    }
  }
  if (in.interferences) {
    const auto& all = task.interferences();
    std::vector<std::string> names;
    for (const auto& i : all) names.push_back(i.name);
    for (const std::string& name : *in.interferences) {
      auto it = std::find_if(all.begin(), all.end(), [&](const auto& i) { return i.name == name; });
      if (it == all.end()) {
        if (names.empty())
          ds.error("E411", fmt::format("unknown interference '{}': task '{}' has none", name, task.name()));
        else
          ds.error("E411", domain::unknown_choice("interference", name, names));
        continue;
      }
      const bool repeated = std::any_of(out.interferences.begin(), out.interferences.end(),
                                        [&](const auto& i) { return i.name == name; });
      if (!repeated) out.interferences.push_back(*it);
    }
  }
  // Atoms a state file or an interference makes true become fluent, so that every such state has an id.
  out.may_change = out.state_atoms;
  for (const auto& i : out.interferences)
    for (const auto& e : i.edits) out.may_change.push_back(e.atom);
  for (std::size_t i = errors_before; i < ds.size(); ++i)
    if (ds.items()[i].severity == domain::Severity::Error) return false;
  return true;
}

bool make_start(const engine::GroundedTask& g, const StartFlags& flags, const engine::StepCheck& check, Start& out,
                domain::Diagnostics& ds) {
  out.state = g.initial_state();
  if (!flags.state_path.empty()) {
    out.state = g.make_state();
    bool ok = true;
    for (const auto& a : flags.state_atoms) {
      domain::AtomId id = g.find_atom(a);
      if (id.valid()) {
        out.state.set(id);
      } else if (!g.is_static_fact(a)) {
        ds.error("E244", fmt::format("'{}' is a static fact that is false in task '{}'; a state cannot make it true",
                                     g.task().to_string(a), g.task().name()));
        ok = false;
      }
    }
    if (!ok) return false;
    g.evaluate_axioms(out.state);
  }
  out.pending = flags.interferences;
  if (flags.prefix.steps.empty()) return true;

  // The prefix runs through the validator, as the plan will: the same simulation, motion check and changes.
  std::vector<engine::ActionCall> calls;
  for (const auto& st : flags.prefix.steps) calls.push_back({st.schema, st.args});
  engine::ValidationOptions vo;
  vo.check = check;
  vo.interferences = flags.interferences;
  vo.fire_after_last_step = false;
  auto r = engine::validate_plan(g, out.state, calls, vo);
  if (r.verdict == engine::PlanVerdict::StepFailed) {
    const auto& fail = r.failure;
    const auto& range = flags.prefix.steps[fail.step].range;
    if (!fail.check_reason.empty()) {
      ds.error("E410", fmt::format("prefix step {} {} is motion-infeasible", fail.step + 1, fail.action), range)
          .note(fail.check_reason);
    } else {
      auto& d = ds.error("E410", fmt::format("prefix step {} {} is not applicable", fail.step + 1, fail.action), range);
      for (const auto& u : fail.unsatisfied) d.note(fmt::format("precondition {} is false", u));
      if (!fail.undefined_cost.empty())
        d.note(fmt::format("its cost {} has no value in the task", fail.undefined_cost));
    }
    return false;
  }
  out.state = std::move(r.final_state);
  out.executed = calls.size();
  out.prefix_changes = std::move(r.changes);
  out.pending.clear();
  for (const auto& i : flags.interferences) {
    const bool fired = std::any_of(out.prefix_changes.begin(), out.prefix_changes.end(),
                                   [&](const auto& c) { return c.name == i.name; });
    if (!fired) out.pending.push_back(i);
  }
  return true;
}

void apply_start(const Start& start, engine::ValidationOptions& options) {
  options.interferences = start.pending;
  options.first_step = start.executed;
}

nlohmann::json start_json(const StartFlags& flags, const Start& start) {
  nlohmann::json changes = nlohmann::json::array();
  for (const auto& c : start.prefix_changes)
    changes.push_back({{"step", c.before_step + 1}, {"name", c.name}, {"text", c.text}});
  nlohmann::json names = nlohmann::json::array();
  for (const auto& i : flags.interferences) names.push_back(i.name);
  return {{"from_state", flags.state_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(flags.state_path)},
          {"prefix", flags.prefix_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(flags.prefix_path)},
          {"prefix_steps", start.executed},
          {"prefix_changes", changes},
          {"interferences", names}};
}

}  // namespace t2r::tools
