// Plans as text (PDDL plan files, the paper's notation, JSON) and plans resolved against a task.
//
// Overview: reading a plan is two steps. `read_plan_text` splits the text into steps of names, keeping the position
// of every name; it knows nothing of the domain. `resolve_plan` turns names into ids of a Task and reports every
// problem at once (unknown operation or object with "did you mean", wrong argument count, wrongly typed argument).
// Names are matched case-insensitively. Whether an operation is declared for its object's group (the Constraint
// Statement) is the verifier's finding, E403 (engine/plan_verifier.hpp), not the reader's.
//
//   Accepted inputs (PlanFormat::Auto tells them apart by content):
//     Pddl   `(pick ball1 rooma left)` per line, `;` comments, optional `N:` prefixes and `[duration]` suffixes
//     Paper  `Pick(Apple, Table)` one per line or separated by `,`/`;`, optional numbering `1.` or `1)`
//     Json   `["Pick(Apple, Table)", "(put apple fridge)", {"action": "Open", "args": ["Fridge"]}]`
//
//   auto text = read_plan_text(make_source("plan.txt", body));
//   if (!text) return render(text.diagnostics());
//   auto plan = resolve_plan(text.value(), *task);
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/ids.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/domain/task.hpp"

namespace t2r::translators {

struct PlanStepText {
  std::string operation;
  std::vector<std::string> args;
  domain::SourceRange range, op_range;  // the whole step; the operation name
  std::vector<domain::SourceRange> arg_ranges;
};

struct PlanText {
  domain::SourceFilePtr file;
  std::vector<PlanStepText> steps;
};

enum class PlanFormat { Auto, Pddl, Paper, Json };

// A text without steps (an empty file, only comments or blank lines, the JSON array `[]`) is a plan of zero steps.
domain::Expected<PlanText> read_plan_text(domain::SourceFilePtr file, PlanFormat format = PlanFormat::Auto);

struct PlanStep {
  domain::SchemaId schema;
  std::vector<domain::ObjectId> args;
  domain::SourceRange range;
};

struct Plan {
  std::vector<PlanStep> steps;
};

domain::Expected<Plan> resolve_plan(const PlanText& text, const domain::Task& task);

// A plan read for validation: each distinct step once, and per step which one it is and where it is written. Steps are
// resolved as they are read, so the plan is never held as text or as one record a step: a plan of a million steps
// over a few dozen actions takes twelve bytes a step (`t2r validate`).
struct CompactPlan {
  domain::SourceFilePtr file;
  std::vector<PlanStep> calls;            // distinct (schema, args) in the order they first appear (range: the first)
  std::vector<std::uint32_t> steps;       // per step: its index in `calls`
  std::vector<std::uint32_t> begin, end;  // per step: its byte range in `file`
  std::size_t size() const { return steps.size(); }
  domain::SourceRange range(std::size_t step) const { return {file, begin[step], end[step]}; }
};

// The compact form of a resolved plan (its steps' ranges must be in one file, or have none).
CompactPlan compact_plan(const Plan& plan);
// read_plan_text and resolve_plan in one pass, with the same diagnostics.
domain::Expected<CompactPlan> read_compact_plan(domain::SourceFilePtr file, const domain::Task& task,
                                                PlanFormat format = PlanFormat::Auto);

// Lower-case `(pick apple table)` lines, then `; cost = N (unit cost)` (or `(general cost)`) as Fast Downward writes.
std::string write_plan_pddl(const domain::Task& task, const Plan& plan);
// `Pick(Apple, Table)` lines in the author's spelling.
std::string write_plan_paper(const domain::Task& task, const Plan& plan);

}  // namespace t2r::translators
