// Reading an LLM reply: find the final plan in free text and resolve it against a task.
//
// Overview: an LLM reply is external input like a user's file. `extract_reply_plan` finds the plan the reply ends
// with, whatever the model's style, and keeps the position of every name in the reply so diagnostics point into it:
//
//   - a `Final Plan: ...` line (also `New Plan`, `Final Answer`, `**Final plan:**`, `### Final Plan` followed by a list
//     or a code fence); when the plan is repeated per step the last such line wins, and the per-step `Plan: ...`
//     lines become the intermediate plans P_t^1 .. P_t^{n-1};
//   - a JSON array (`["Pick(Apple, Table)", ...]`, `[{"action": "Pick", "args": ["Apple", "Table"]}]`,
//     `[["pick", "apple", "table"]]`) or an object with a `final_plan`/`plan` array, bare or in a ```json fence;
//   - otherwise the last per-step `Plan:` line, otherwise the last block of consecutive action lines.
//
// Each step may be written `Pick(Apple, Table)`, `(pick apple table)`, `pick apple table`, `pick('apple', 'table')`,
// `Toggle On(Faucet)`, `toggle_on faucet` or `Pick the apple from the table`; numbering (`1.`, `2)`, `Step 3:`),
// bullets, Markdown emphasis, backticks and trailing commentary are ignored. Names are matched against the task's
// operations and objects ignoring case, spaces, `_` and `-`; a name that matches nothing is kept as written so
// `resolve_plan` reports it (E303/E304 with "did you mean") instead of silently replacing it.
//
//   auto reply = t2r::domain::make_source("reply", text);
//   auto parsed = t2r::translators::parse_reply(reply, task);  // extract + resolve_plan
//   if (!parsed) std::cerr << render(parsed.diagnostics());     // E310 no plan, E303 unknown operation, ...
//   else for (const auto& step : parsed->plan.steps) ...
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/domain/task.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::translators {

// Where in the reply the final plan was found.
enum class ReplyPlanSource { FinalPlanLine, Json, StepPlanLine, ActionBlock };
const char* to_string(ReplyPlanSource s);

struct ReplyPlanText {
  PlanText plan;                       // the final plan's steps, positions in the reply
  std::vector<PlanText> intermediate;  // the per-step plans before it, in order
  ReplyPlanSource source = ReplyPlanSource::FinalPlanLine;
  domain::SourceRange range;  // the text the final plan was read from
};

// E310 when the reply holds no plan (or says there is none); W311 for text inside a plan that names no operation and
// was skipped. An explicitly empty final plan (`Final Plan: []`) is a plan without steps.
domain::Expected<ReplyPlanText> extract_reply_plan(const domain::SourceFilePtr& reply, const domain::Task& task);

struct ParsedReply {
  Plan plan;                       // the final plan, resolved
  std::vector<Plan> intermediate;  // the intermediate plans whose steps all resolve
  ReplyPlanText text;
};

// extract_reply_plan, then resolve_plan on the final plan; all diagnostics of both (warnings ride along on success).
domain::Expected<ParsedReply> parse_reply(const domain::SourceFilePtr& reply, const domain::Task& task);

// The steps of the final plan that resolve, each on its own; the diagnostics of the others go to `ds`. For methods
// that, like ProgPrompt, skip what they cannot execute (and say so).
Plan resolve_plan_partially(const PlanText& text, const domain::Task& task, domain::Diagnostics& ds);

// Reads one piece of a reply (e.g. one line of a ProgPrompt program) as plan steps, names normalised as above.
// Pieces that name no operation produce no step.
PlanText read_reply_steps(const domain::SourceFilePtr& reply, std::uint32_t begin, std::uint32_t end,
                          const domain::Task& task);

}  // namespace t2r::translators
