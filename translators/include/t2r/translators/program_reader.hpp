// Reading a ProgPrompt plan program from an LLM reply: action lines, `assert(...)` lines and their `else:` recovery
// steps, resolved against a task. The program is read, never executed.
//
// Overview: a ProgPrompt reply is Python-like (`def put_lettuce():`, one call per line, `# comments`). Each line is
// read on its own: `assert(not closed(Fridge))` or `assert('fridge' is 'open')` (when the domain has such a predicate)
// is a guard, an `else: Open(Fridge)` line right after it its recovery step, anything else is read as action steps with
// the reply parser's step reader (reply_parser.hpp). Lines naming unknown objects, predicates or operations are
// skipped, as ProgPrompt skips what it cannot execute, and reported as warnings (W320) with the resolver's notes; a
// reply without any statement is E320.
//
//   auto prog = t2r::translators::parse_program(make_source("reply", text), task);
//   if (!prog) std::cerr << render(prog.diagnostics());
//   else for (const auto& st : prog->statements) ...
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/domain/task.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::translators {

struct ProgramStatement {
  enum class Kind { Action, Assert };
  Kind kind = Kind::Action;
  PlanStep action;                               // Action; for Assert: the recovery step when `has_recovery`
  std::vector<domain::GroundLiteral> condition;  // Assert: a conjunction
  std::string text;                              // as written
  bool has_recovery = false;
  domain::SourceRange range;
};

struct Program {
  std::vector<ProgramStatement> statements;
};

domain::Expected<Program> parse_program(const domain::SourceFilePtr& reply, const domain::Task& task);

// `not closed(Fridge)`, `handempty`, `'fridge' is 'closed'` against a task's names (quotes and spaces around names
// are ignored); false with `why` ("unknown predicate 'wet'") otherwise.
bool parse_ground_literal(std::string_view text, const domain::Task& task, domain::GroundLiteral& out,
                          std::string& why);

}  // namespace t2r::translators
