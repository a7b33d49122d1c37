// Plan text as steps: PDDL `(pick a b)` lines and the paper's `Pick(A, B)` notation.
#include <fmt/format.h>

#include "plan_reading.hpp"

namespace t2r::translators::plan_reading {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_name_char(char c) {
  auto u = static_cast<unsigned char>(c);
  if (u <= 0x20 || u == 0x7f) return false;
  switch (c) {
    case '(':
    case ')':
    case '[':
    case ']':
    case ',':
    case ';':
    case '"':
    case '{':
    case '}': return false;
    default: return true;
  }
}

}  // namespace

void Reporter::error(std::string code, std::string message, domain::SourceRange where) {
  if (m_count > max_errors) return;
  if (m_count == max_errors) {
    m_ds.error("E551", fmt::format("too many errors; stopped after {}", max_errors), std::move(where));
  } else {
    m_ds.error(std::move(code), std::move(message), std::move(where));
  }
  ++m_count;
}

void StepScanner::run() {
  while (!m_rep.full()) {
    skip_separators();
    if (m_i >= m_s.size()) return;
    if (!(m_notation == Notation::Pddl ? pddl_step() : paper_step())) skip_line();
  }
}

void StepScanner::skip_line() {
  while (m_i < m_s.size() && m_s[m_i] != '\n') ++m_i;
}

void StepScanner::skip_blanks() {
  while (m_i < m_s.size() && (m_s[m_i] == ' ' || m_s[m_i] == '\t' || m_s[m_i] == '\r')) ++m_i;
}

void StepScanner::skip_separators() {
  while (m_i < m_s.size()) {
    char c = m_s[m_i];
    if (is_space(c)) {
      ++m_i;
    } else if (c == ';' && m_notation == Notation::Pddl) {
      skip_line();
    } else if ((c == ';' || c == ',') && m_notation == Notation::Paper) {
      // A `;` that starts a line is a comment in both notations; between steps it separates them.
      std::size_t j = m_i;
      while (j > 0 && (m_s[j - 1] == ' ' || m_s[j - 1] == '\t')) --j;
      if (c == ';' && (j == 0 || m_s[j - 1] == '\n'))
        skip_line();
      else
        ++m_i;
    } else {
      return;
    }
  }
}

std::string_view StepScanner::name_at(std::size_t& b) {
  b = m_i;
  while (m_i < m_s.size() && is_name_char(m_s[m_i])) ++m_i;
  return m_s.substr(b, m_i - b);
}

std::string StepScanner::describe_here() const {
  if (m_i >= m_s.size()) return "end of input";
  char c = m_s[m_i];
  if (c == '\n') return "end of line";
  auto u = static_cast<unsigned char>(c);
  if (u < 0x20 || u >= 0x7f) return fmt::format("byte 0x{:02x}", u);
  return fmt::format("'{}'", c);
}

void StepScanner::error_here(std::string message) {
  std::size_t e = m_i < m_s.size() ? m_i + 1 : m_i;
  m_rep.error("E302", std::move(message), m_v.range(m_i, e));
}

// `N:` (Fast Downward, VAL, optic: `0.000: (pick a b) [1.000]`) or `N.`/`N)` (the paper's numbering).
void StepScanner::skip_step_number(bool paper) {
  std::size_t j = m_i;
  if (j >= m_s.size() || !is_digit(m_s[j])) return;
  while (j < m_s.size() && (is_digit(m_s[j]) || m_s[j] == '.')) ++j;
  std::size_t k = j;
  while (k < m_s.size() && (m_s[k] == ' ' || m_s[k] == '\t')) ++k;
  if (k < m_s.size() && m_s[k] == ':') {
    m_i = k + 1;
  } else if (paper && k < m_s.size() && m_s[k] == ')') {
    m_i = k + 1;
  } else if (paper && m_s[j - 1] == '.') {
    m_i = j;
  } else if (paper && k < m_s.size() && m_s[k] == '.') {
    m_i = k + 1;
  }
  skip_blanks();
}

bool StepScanner::pddl_step() {
  skip_step_number(false);
  if (m_i >= m_s.size() || m_s[m_i] != '(') {
    error_here(fmt::format("expected '(' to start a plan step, found {}", describe_here()));
    return false;
  }
  std::size_t open = m_i++;
  PlanStepText& step = fresh_step();
  bool first = true;
  for (;;) {
    skip_blanks();
    if (m_i >= m_s.size() || m_s[m_i] == '\n' || m_s[m_i] == ';') {
      m_rep.error("E302", "plan step is not closed: expected ')' before the end of the line", m_v.range(open, open + 1));
      return false;
    }
    if (m_s[m_i] == ')') break;
    std::size_t b = 0;
    std::string_view name = name_at(b);
    if (name.empty()) {
      error_here(fmt::format("expected a name in the plan step, found {}", describe_here()));
      return false;
    }
    if (first) {
      step.operation.assign(name);
      step.op_range = m_v.range(b, m_i);
      first = false;
    } else {
      step.args.emplace_back(name);
      step.arg_ranges.push_back(m_v.range(b, m_i));
    }
  }
  ++m_i;  // ')'
  if (first) {
    m_rep.error("E302", "empty plan step '()': expected an operation name", m_v.range(open, m_i));
    return false;
  }
  step.range = m_v.range(open, m_i);
  skip_blanks();
  if (m_i < m_s.size() && m_s[m_i] == '[') {  // a duration, which classical validation ignores
    std::size_t b = m_i;
    while (m_i < m_s.size() && m_s[m_i] != ']' && m_s[m_i] != '\n') ++m_i;
    if (m_i >= m_s.size() || m_s[m_i] != ']') {
      m_rep.error("E302", "duration is not closed: expected ']'", m_v.range(b, b + 1));
      return false;
    }
    ++m_i;
  }
  m_out(step);
  return true;
}

bool StepScanner::paper_step() {
  skip_step_number(true);
  PlanStepText& step = fresh_step();
  std::size_t b = 0;
  std::string_view op = name_at(b);
  if (op.empty()) {
    error_here(fmt::format("expected an operation such as 'Pick(Apple, Table)', found {}", describe_here()));
    return false;
  }
  step.operation.assign(op);
  step.op_range = m_v.range(b, m_i);
  skip_blanks();
  if (m_i >= m_s.size() || m_s[m_i] != '(') {
    error_here(fmt::format("expected '(' after operation '{}', found {}", op, describe_here()));
    return false;
  }
  ++m_i;
  skip_blanks();
  if (m_i < m_s.size() && m_s[m_i] == ')') {
    ++m_i;
  } else if (!paper_args(op, step)) {
    return false;
  }
  step.range = m_v.range(b, m_i);
  m_out(step);
  return true;
}

// The arguments after `op(`, through the closing ')'.
bool StepScanner::paper_args(std::string_view op, PlanStepText& step) {
  for (;;) {
    skip_blanks();
    std::size_t ab = 0;
    std::string_view arg = name_at(ab);
    if (arg.empty()) {
      error_here(fmt::format("expected an object name in '{}(...)', found {}", op, describe_here()));
      return false;
    }
    step.args.emplace_back(arg);
    step.arg_ranges.push_back(m_v.range(ab, m_i));
    skip_blanks();
    if (m_i < m_s.size() && m_s[m_i] == ',') {
      ++m_i;
      continue;
    }
    if (m_i < m_s.size() && m_s[m_i] == ')') {
      ++m_i;
      return true;
    }
    error_here(fmt::format("expected ',' or ')' in '{}(...)', found {}", op, describe_here()));
    return false;
  }
}

Notation detect_notation(std::string_view s) {
  std::size_t i = 0;
  for (;;) {
    while (i < s.size() && is_space(s[i])) ++i;
    if (i < s.size() && s[i] == ';') {
      while (i < s.size() && s[i] != '\n') ++i;
      continue;
    }
    break;
  }
  if (i < s.size() && s[i] == '(') return Notation::Pddl;
  if (i < s.size() && is_digit(s[i])) {
    while (i < s.size() && (is_digit(s[i]) || s[i] == '.')) ++i;
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i < s.size() && s[i] == ':') {
      ++i;
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
      if (i < s.size() && s[i] == '(') return Notation::Pddl;
    }
  }
  return Notation::Paper;
}

}  // namespace t2r::translators::plan_reading
