#include <string>
#include <string_view>

#include "plan_reading.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::translators {

using domain::Diagnostics;
using domain::Expected;
using domain::SourceFilePtr;
using plan_reading::Notation;

namespace {

bool starts_with_bracket(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n' || s[i] == '\f' || s[i] == '\v'))
    ++i;
  return i < s.size() && s[i] == '[';
}

}  // namespace

namespace plan_reading {

void read_steps(const SourceFilePtr& file, PlanFormat format, Reporter& rep, StepSink& sink) {
  const std::string& s = file->text();
  if (format == PlanFormat::Auto) {
    format = starts_with_bracket(s)                 ? PlanFormat::Json
             : detect_notation(s) == Notation::Pddl ? PlanFormat::Pddl
                                                    : PlanFormat::Paper;
  }
  // A plan without steps (an empty file, only comments, `[]`) is a plan: it is valid exactly when the goal already
  // holds, as VAL judges it.
  if (format == PlanFormat::Json) {
    read_json_plan(file, rep, sink);
  } else {
    View v{s, file, 0, true, 0, 0};
    StepScanner(v, format == PlanFormat::Pddl ? Notation::Pddl : Notation::Paper, rep, sink).run();
  }
}

}  // namespace plan_reading

Expected<PlanText> read_plan_text(SourceFilePtr file, PlanFormat format) {
  Diagnostics ds;
  plan_reading::Reporter rep(ds);
  PlanText out;
  out.file = file;
  plan_reading::StepSink sink{[&](PlanStepText& s) { out.steps.push_back(std::move(s)); }};
  plan_reading::read_steps(file, format, rep, sink);
  if (ds.has_errors()) return ds;
  return out;
}

}  // namespace t2r::translators
