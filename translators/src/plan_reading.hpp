// Private to read_plan_text (plan.hpp): the error reporter with its limit, the scanner that splits plan text into
// steps (PDDL or the paper's notation), and the reader of JSON plans, which hands each string step to the scanner.
//
//   Diagnostics ds;
//   Reporter rep(ds);
//   StepSink sink{[&](PlanStepText& s) { steps.push_back(std::move(s)); }};
//   StepScanner(View{text, file}, detect_notation(text), rep, sink).run();  // or read_json_plan(file, rep, sink)
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::translators::plan_reading {

// Beyond this many errors the reader stops: a megabyte of garbage should give a readable report, not a megabyte of it.
inline constexpr std::size_t max_errors = 100;

// Collects errors up to the limit; afterwards one E551 says the rest was suppressed.
class Reporter {
 public:
  explicit Reporter(domain::Diagnostics& ds) : m_ds(ds) {}
  bool full() const { return m_count > max_errors; }
  void error(std::string code, std::string message, domain::SourceRange where);

 private:
  domain::Diagnostics& m_ds;
  std::size_t m_count = 0;
};

// A view of (part of) the file. When the text is the decoded content of a JSON string with escapes, offsets inside
// it do not match the file, and every range is the whole string literal instead.
struct View {
  std::string_view text;
  domain::SourceFilePtr file;
  std::uint32_t base = 0;  // file offset of text[0] when exact
  bool exact = true;
  std::uint32_t lit_begin = 0, lit_end = 0;

  domain::SourceRange range(std::size_t b, std::size_t e) const {
    if (!exact) return {file, lit_begin, lit_end};
    return {file, static_cast<std::uint32_t>(base + b), static_cast<std::uint32_t>(base + e)};
  }
};

enum class Notation { Pddl, Paper };

// Where the readers hand each step as they read it: into a vector (read_plan_text), or resolved and indexed at once
// (read_compact_plan), so a long plan is never held as text.
// The step is the reader's: a sink that keeps it moves from it, and the reader reuses it for the next step.
struct StepSink {
  std::function<void(PlanStepText&)> put;
  std::size_t count = 0;
  void operator()(PlanStepText& s) {
    ++count;
    put(s);
  }
};

// The notation of a text plan, from its first significant characters.
Notation detect_notation(std::string_view s);

// Splits plan text into steps. One pass, no backtracking beyond the current line: linear in the input.
class StepScanner {
 public:
  StepScanner(const View& v, Notation n, Reporter& r, StepSink& out)
      : m_v(v), m_s(v.text), m_notation(n), m_rep(r), m_out(out) {}

  void run();

 private:
  void skip_line();
  void skip_blanks();
  void skip_separators();
  std::string_view name_at(std::size_t& b);
  std::string describe_here() const;
  void error_here(std::string message);
  // m_step emptied for the next step, its buffers kept.
  PlanStepText& fresh_step() {
    m_step.operation.clear();
    m_step.args.clear();
    m_step.arg_ranges.clear();
    return m_step;
  }
  void skip_step_number(bool paper);
  bool pddl_step();
  bool paper_step();
  bool paper_args(std::string_view op, PlanStepText& step);

  const View& m_v;
  std::string_view m_s;
  Notation m_notation;
  Reporter& m_rep;
  StepSink& m_out;
  PlanStepText m_step;  // reused from step to step
  std::size_t m_i = 0;
};

// A JSON array of steps, each a string in either notation or an object {"action": ..., "args": [...]}; every step
// keeps its position in the file.
void read_json_plan(const domain::SourceFilePtr& file, Reporter& rep, StepSink& out);

// Resolves steps against a task one at a time, each problem reported (E303-E306) as resolve_plan reports it.
class StepResolver {
 public:
  StepResolver(const domain::Task& task, domain::Diagnostics& ds) : m_task(task), m_ds(ds) {}
  // Into `out` (its vectors reused); false after reporting why the step does not resolve.
  bool resolve(const PlanStepText& st, PlanStep& out);

 private:
  const domain::Task& m_task;
  domain::Diagnostics& m_ds;
  std::vector<std::string> m_schema_names, m_object_names;  // built on the first unknown name only
};

// The steps of a plan file in `format` (Auto: told apart by content), each handed to `sink` as it is read.
void read_steps(const domain::SourceFilePtr& file, PlanFormat format, Reporter& rep, StepSink& sink);

}  // namespace t2r::translators::plan_reading
