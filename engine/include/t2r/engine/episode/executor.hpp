// The executor: one reactive episode of a Method on a task with scheduled interferences.
//
// Overview: the method proposes P0 on Start; Memory holds it; the executor takes the next action, checks it in the
// simulator (symbolic preconditions, then the optional StepCheck such as motion feasibility) and applies it. Before
// each step the scheduled interferences whose trigger holds fire (several at once are delivered together as one
// Change, or one by one with `one_change_at_a_time`); the method then reacts with a new plan or keeps its own. An
// action that fails is recorded (it counts in L), changes nothing and is reported to the method (StepFailed), which
// may re-plan. Every plan a method generates is simulated from the state it is generated in, for the executability
// rate. The episode ends when the goal holds and the plan is finished (or empty), when the method gives up or its plan
// is rejected, when the plan runs out without the goal, at the step limit, or after `failure_limit` failed actions.
//
//   EpisodeResult r = run_episode(grounded, method, options);
//   r.success, r.executable, r.actions, r.counters.llm_calls ...
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "t2r/engine/episode/interference.hpp"
#include "t2r/engine/episode/memory.hpp"
#include "t2r/engine/episode/method.hpp"

namespace t2r::engine {

struct EpisodeOptions {
  std::size_t step_limit = 200;        // attempted actions
  std::size_t reaction_limit = 400;    // calls to Method::react
  std::size_t failure_limit = 10;      // failed actions: the episode ends with "too many failed actions"
  bool one_change_at_a_time = false;   // the paper's behaviour: each interference is its own Change
  StepCheck check;                     // e.g. motion feasibility; empty: symbolic only
  CostToGo cost_to_go;                 // for classifying changes; empty: not classified
  bool stop_when_goal_reached = true;  // end as soon as the goal holds, even with actions left in the plan
};

// One record per interesting moment, in order, for traces and reports.
struct TraceEntry {
  enum class Kind { Plan, Step, Change, End };
  Kind kind = Kind::Step;
  std::size_t executed = 0;          // actions attempted before this entry
  std::string text;                  // action, change sentence, or end reason
  bool ok = true;                    // Step: succeeded
  std::vector<std::string> details;  // unsatisfied preconditions, edits, ...
  std::vector<ActionCall> plan;      // Plan: the stored plan
  std::vector<std::vector<ActionCall>> intermediate;
  std::vector<Exchange> exchanges;  // Plan: prompts and replies that produced it
};

struct ChangeRecord {
  std::string name;
  std::string sentence;
  std::size_t at_step = 0;
  Label suite_label = Label::Unlabelled;
  ChangeImpact engine;  // the engine's own classification
  bool unseen = false;
};

struct EpisodeResult {
  bool success = false;  // goal reached
  // The paper's ER: every plan the method generated was executable from the state it was generated in (symbolically
  // and, with a check, in motion); later changes by the world do not count against it. A malformed or rejected
  // answer, an empty plan while the goal does not hold, and an endpoint failure make the episode not executable.
  bool executable = true;
  std::size_t actions = 0;             // attempted actions, failed ones included (L in SPL)
  std::size_t inexecutable_plans = 0;  // generated plans that were not executable when generated
  std::size_t failed_actions = 0;
  std::uint64_t cost = 0;  // cost of the executed actions
  std::size_t reactions = 0;
  std::string end_reason;  // "goal reached", "plan exhausted", "step limit", "gave up: ...", "external error: ..."
  bool external_error = false;
  MethodCounters counters;
  double seconds = 0;        // wall time of the episode
  double check_seconds = 0;  // time in the StepCheck (motion)
  std::vector<ChangeRecord> changes;
  std::vector<TraceEntry> trace;
  std::vector<PlanVersion> plans;
  State final_state;
};

EpisodeResult run_episode(const GroundedTask& task, Method& method, const EpisodeOptions& options = {});

}  // namespace t2r::engine
