// Where a plan starts and what changes while it runs: `--from-state FILE`, `--prefix PLAN` and
// `--interferences NAME[,NAME]`, read the same way by `t2r plan`, `t2r validate` and `t2r llm parse`.
//
// Overview: reading happens in two steps around grounding.
//   - `read_start_flags`, before grounding, reads the state file (the true atoms, E170/E240–E243), the prefix (any plan
//     format) and picks the task's interferences by name (E411 for a name the task does not have), and lists every atom
//     they may make true, for GroundingOptions::may_change, so that such a state has an id.
//   - `make_start`, after grounding, builds the start state — the listed atoms, static facts coming from the task
//     (E244 for a static fact that is false), or the task's initial state — and executes the prefix from it (E410 for a
//     step that is not applicable or, with `check`, motion-infeasible), the selected interferences firing along it as
//     in an episode. The interferences that have not fired yet and the number of steps executed are what the plan's
//     validation goes on with (`apply_start`).
// Steps are counted from the start state: an `at step N` interference fires before the N-th step (0-based) of the
// prefix followed by the plan.
//
//   StartFlags sf;
//   if (!read_start_flags(f, *task, sf, ds)) return exit_usage;
//   gopt.may_change.insert(gopt.may_change.end(), sf.may_change.begin(), sf.may_change.end());
//   auto g = engine::ground(task, gopt);
//   Start start;
//   if (!make_start(*g, sf, motion_check, start, ds)) return exit_usage;
//   engine::VerifyOptions vo;
//   apply_start(start, vo.validation);
//   auto v = engine::verify_plan(*g, start.state, calls, vo);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/task.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::tools {

// `--from-state FILE` (also `--state FILE`), `--prefix PLAN`.
const FlagSpec& start_flag_spec();
// `--interferences NAME[,NAME]`.
const FlagSpec& interference_flag_spec();

struct StartFlags {
  std::string state_path;                           // "" without --from-state
  std::vector<domain::GroundAtom> state_atoms;      // the atoms the state file lists
  std::string prefix_path;                          // "" without --prefix
  translators::Plan prefix;                         // resolved against the task
  std::vector<domain::Interference> interferences;  // --interferences, in the order given
  std::vector<domain::GroundAtom> may_change;       // atoms the state file and the interferences may make true
};

// Reads the flags of start_flag_spec() and, when given, interference_flag_spec(); every problem goes to `ds`.
bool read_start_flags(const ParsedFlags& f, const domain::Task& task, StartFlags& out, domain::Diagnostics& ds);

// A state or prefix given as text (the Python module) or read from a file (the flags): `label` names it in the
// answer ("" when not given), `file` is its text (null when it could not be read, with the reason in `read`).
struct StartSource {
  std::string label;
  domain::SourceFilePtr file;
  domain::Diagnostics read;
};
struct StartSources {
  StartSource state, prefix;
  std::optional<std::vector<std::string>> interferences;  // the names, in the order given
};
// What read_start_flags does once the files are read.
bool read_start(const StartSources& in, const domain::Task& task, StartFlags& out, domain::Diagnostics& ds);

struct Start {
  engine::State state;                              // where the plan starts
  std::size_t executed = 0;                         // prefix steps executed
  std::vector<engine::FiredChange> prefix_changes;  // changes that fired during the prefix (before_step: its step)
  std::vector<domain::Interference> pending;        // the selected interferences that have not fired yet
};

bool make_start(const engine::GroundedTask& g, const StartFlags& flags, const engine::StepCheck& check, Start& out,
                domain::Diagnostics& ds);

// The plan's validation goes on from the start: the pending interferences, counted from the executed steps.
void apply_start(const Start& start, engine::ValidationOptions& options);

// {"from_state": path|null, "prefix": path|null, "prefix_steps": n, "prefix_changes": [...],
//  "interferences": [names]} (docs/schemas/validate.schema.json).
nlohmann::json start_json(const StartFlags& flags, const Start& start);

}  // namespace t2r::tools
