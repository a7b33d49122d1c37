#include "t2r/llm/program_run.hpp"

#include <algorithm>

namespace t2r::llm {

using translators::ProgramStatement;

ProgramStretch next_stretch(const translators::Program& program, std::size_t pc, const AssertHolds& holds) {
  ProgramStretch s;
  std::size_t i = pc;
  for (; i < program.statements.size(); ++i) {
    const auto& st = program.statements[i];
    if (st.kind == ProgramStatement::Kind::Action) break;
    if (!holds) continue;
    if (s.recovery) {
      ++s.unchecked;
      continue;
    }
    ++s.checked;
    if (!holds(st) && st.has_recovery) s.recovery = i;
  }
  s.action = i;
  return s;
}

ProgramRun run_program(const translators::Program& program, const engine::GroundedTask& grounded, engine::State state) {
  ProgramRun run;
  for (const auto& st : program.statements) run.asserts += st.kind == ProgramStatement::Kind::Assert ? 1 : 0;
  auto perform = [&](const ProgramStatement& st) {
    engine::ActionCall call{st.action.schema, st.action.args};
    auto id = grounded.find_action(call.schema, call.args, state);
    if (id.valid() && grounded.is_applicable(id, state)) state = grounded.successor(state, id);
    run.calls.push_back(std::move(call));
    run.ranges.push_back(st.range);
  };
  AssertHolds holds = [&](const ProgramStatement& st) {
    return std::all_of(st.condition.begin(), st.condition.end(),
                       [&](const auto& l) { return grounded.holds(l, state); });
  };
  for (std::size_t pc = 0;;) {
    ProgramStretch s = next_stretch(program, pc, holds);
    run.checked += s.checked;
    run.unchecked += s.unchecked;
    if (s.recovery) {
      ++run.recoveries;
      perform(program.statements[*s.recovery]);
    }
    if (s.action >= program.statements.size()) break;
    perform(program.statements[s.action]);
    pc = s.action + 1;
  }
  return run;
}

}  // namespace t2r::llm
