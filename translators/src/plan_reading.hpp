// Private to read_plan_text (plan.hpp): the error reporter with its limit, the scanner that splits plan text into
// steps (PDDL or the paper's notation), and the reader of JSON plans, which hands each string step to the scanner.
//
//   Diagnostics ds;
//   Reporter rep(ds);
//   StepScanner(View{text, file}, detect_notation(text), rep, steps).run();  // or read_json_plan(file, rep, steps)
#pragma once

#include <cstdint>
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

// The notation of a text plan, from its first significant characters.
Notation detect_notation(std::string_view s);

// Splits plan text into steps. One pass, no backtracking beyond the current line: linear in the input.
class StepScanner {
 public:
  StepScanner(const View& v, Notation n, Reporter& r, std::vector<PlanStepText>& out)
      : m_v(v), m_s(v.text), m_notation(n), m_rep(r), m_out(out) {}

  void run();

 private:
  void skip_line();
  void skip_blanks();
  void skip_separators();
  std::string_view name_at(std::size_t& b);
  std::string describe_here() const;
  void error_here(std::string message);
  void skip_step_number(bool paper);
  bool pddl_step();
  bool paper_step();
  bool paper_args(std::string_view op, PlanStepText& step);

  const View& m_v;
  std::string_view m_s;
  Notation m_notation;
  Reporter& m_rep;
  std::vector<PlanStepText>& m_out;
  std::size_t m_i = 0;
};

// A JSON array of steps, each a string in either notation or an object {"action": ..., "args": [...]}; every step
// keeps its position in the file.
void read_json_plan(const domain::SourceFilePtr& file, Reporter& rep, std::vector<PlanStepText>& out);

}  // namespace t2r::translators::plan_reading
