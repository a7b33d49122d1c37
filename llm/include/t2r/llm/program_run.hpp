// How a ProgPrompt plan program runs: the one rule for its asserts, used by the ProgPrompt method (progprompt.cpp)
// and by `t2r llm answer --method progprompt`.
//
// Overview: a program is read, never executed (translators/program_reader.hpp). The asserts between two actions
// guard the second one and are checked when it is about to run, in order, until the first false one with an `else:`
// step: that step runs first, the group's later asserts are not checked, and the guarded action follows. A false
// assert without an `else:` step changes nothing. Asserts after the last action guard nothing but are checked the
// same way when the program reaches them. `next_stretch` is that rule for one group; `run_program` runs a whole
// program in the simulator as the method's episode would when nothing else changes the world.
//
//   ProgramRun run = run_program(program, grounded, start);
//   auto v = engine::verify_plan(grounded, start, run.calls, {}, &run.ranges);
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "t2r/domain/source.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/translators/program_reader.hpp"

namespace t2r::llm {

// Whether an assert holds now: by the simulator's state, or by asking a model.
using AssertHolds = std::function<bool(const translators::ProgramStatement& assert_statement)>;

// The asserts from statement `pc` up to the next action, and what they make run.
struct ProgramStretch {
  std::size_t action = 0;               // the guarded action's statement; statements.size() when no action follows
  std::optional<std::size_t> recovery;  // the assert whose else: step runs before the action
  std::size_t checked = 0;              // asserts asked
  std::size_t unchecked = 0;            // asserts of the group left unasked after the recovery
};

// `holds` is asked for the group's asserts in order until one is false and has an else: step; an empty `holds` asks
// nothing (the group was checked before, as when the recovery step has just run).
ProgramStretch next_stretch(const translators::Program& program, std::size_t pc, const AssertHolds& holds);

struct ProgramRun {
  std::vector<engine::ActionCall> calls;    // what runs, in order, else: steps included
  std::vector<domain::SourceRange> ranges;  // where each is written (an else: step: at its assert)
  std::size_t asserts = 0;                  // in the program
  std::size_t checked = 0;                  // asked, by the simulator
  std::size_t recoveries = 0;               // else: steps run
  std::size_t unchecked = 0;                // left unasked after a recovery in their group
};

// The program from `state`: asserts answered by the simulator's state at their point, each call applied when it is
// applicable there (a step that cannot run changes nothing, as in an episode, and the program goes on).
ProgramRun run_program(const translators::Program& program, const engine::GroundedTask& grounded, engine::State state);

}  // namespace t2r::llm
