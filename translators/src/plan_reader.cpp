#include <cctype>
#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "t2r/translators/plan.hpp"

namespace t2r::translators {

using domain::Diagnostics;
using domain::Expected;
using domain::SourceFilePtr;
using domain::SourceRange;

namespace {

// Beyond this many errors the reader stops: a megabyte of garbage should give a readable report, not a megabyte of it.
constexpr std::size_t max_errors = 100;
constexpr int max_json_depth = 64;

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

// Collects errors up to the limit; afterwards one E551 says the rest was suppressed.
class Reporter {
 public:
  explicit Reporter(Diagnostics& ds) : m_ds(ds) {}
  bool full() const { return m_count > max_errors; }
  void error(std::string code, std::string message, SourceRange where) {
    if (m_count > max_errors) return;
    if (m_count == max_errors) {
      m_ds.error("E551", fmt::format("too many errors; stopped after {}", max_errors), std::move(where));
    } else {
      m_ds.error(std::move(code), std::move(message), std::move(where));
    }
    ++m_count;
  }

 private:
  Diagnostics& m_ds;
  std::size_t m_count = 0;
};

// A view of (part of) the file. When the text is the decoded content of a JSON string with escapes, offsets inside
// it do not match the file, and every range is the whole string literal instead.
struct View {
  std::string_view text;
  SourceFilePtr file;
  std::uint32_t base = 0;  // file offset of text[0] when exact
  bool exact = true;
  std::uint32_t lit_begin = 0, lit_end = 0;

  SourceRange range(std::size_t b, std::size_t e) const {
    if (!exact) return {file, lit_begin, lit_end};
    return {file, static_cast<std::uint32_t>(base + b), static_cast<std::uint32_t>(base + e)};
  }
};

enum class Notation { Pddl, Paper };

// Splits plan text into steps. One pass, no backtracking beyond the current line: linear in the input.
class StepScanner {
 public:
  StepScanner(const View& v, Notation n, Reporter& r, std::vector<PlanStepText>& out)
      : m_v(v), m_s(v.text), m_notation(n), m_rep(r), m_out(out) {}

  void run() {
    while (!m_rep.full()) {
      skip_separators();
      if (m_i >= m_s.size()) return;
      if (!(m_notation == Notation::Pddl ? pddl_step() : paper_step())) skip_line();
    }
  }

 private:
  void skip_line() {
    while (m_i < m_s.size() && m_s[m_i] != '\n') ++m_i;
  }
  void skip_blanks() {
    while (m_i < m_s.size() && (m_s[m_i] == ' ' || m_s[m_i] == '\t' || m_s[m_i] == '\r')) ++m_i;
  }
  void skip_separators() {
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
  std::string_view name_at(std::size_t& b) {
    b = m_i;
    while (m_i < m_s.size() && is_name_char(m_s[m_i])) ++m_i;
    return m_s.substr(b, m_i - b);
  }
  std::string describe_here() const {
    if (m_i >= m_s.size()) return "end of input";
    char c = m_s[m_i];
    if (c == '\n') return "end of line";
    auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f) return fmt::format("byte 0x{:02x}", u);
    return fmt::format("'{}'", c);
  }
  void error_here(std::string message) {
    std::size_t e = m_i < m_s.size() ? m_i + 1 : m_i;
    m_rep.error("E302", std::move(message), m_v.range(m_i, e));
  }

  // `N:` (Fast Downward, VAL, optic: `0.000: (pick a b) [1.000]`) or `N.`/`N)` (the paper's numbering).
  void skip_step_number(bool paper) {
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

  bool pddl_step() {
    skip_step_number(false);
    if (m_i >= m_s.size() || m_s[m_i] != '(') {
      error_here(fmt::format("expected '(' to start a plan step, found {}", describe_here()));
      return false;
    }
    std::size_t open = m_i++;
    PlanStepText step;
    bool first = true;
    for (;;) {
      skip_blanks();
      if (m_i >= m_s.size() || m_s[m_i] == '\n' || m_s[m_i] == ';') {
        m_rep.error("E302", "plan step is not closed: expected ')' before the end of the line",
                    m_v.range(open, open + 1));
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
        step.operation = std::string(name);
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
    m_out.push_back(std::move(step));
    return true;
  }

  bool paper_step() {
    skip_step_number(true);
    PlanStepText step;
    std::size_t b = 0;
    std::string_view op = name_at(b);
    if (op.empty()) {
      error_here(fmt::format("expected an operation such as 'Pick(Apple, Table)', found {}", describe_here()));
      return false;
    }
    step.operation = std::string(op);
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
    } else {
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
          break;
        }
        error_here(fmt::format("expected ',' or ')' in '{}(...)', found {}", op, describe_here()));
        return false;
      }
    }
    step.range = m_v.range(b, m_i);
    m_out.push_back(std::move(step));
    return true;
  }

  const View& m_v;
  std::string_view m_s;
  Notation m_notation;
  Reporter& m_rep;
  std::vector<PlanStepText>& m_out;
  std::size_t m_i = 0;
};

// The notation of a text plan, from its first significant characters.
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

bool starts_with_bracket(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && is_space(s[i])) ++i;
  return i < s.size() && s[i] == '[';
}

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// A JSON array of steps. Hand-written rather than a JSON library so that every step keeps its position in the file.
class JsonPlanReader {
 public:
  JsonPlanReader(const SourceFilePtr& f, Reporter& r, std::vector<PlanStepText>& out)
      : m_file(f), m_s(f->text()), m_rep(r), m_out(out) {}

  void run() {
    skip_ws();
    if (m_i >= m_s.size() || m_s[m_i] != '[') {
      error_here("expected a JSON array of plan steps");
      return;
    }
    ++m_i;
    skip_ws();
    if (m_i < m_s.size() && m_s[m_i] == ']') {
      ++m_i;
    } else {
      for (;;) {
        if (m_rep.full()) return;
        skip_ws();
        if (!element()) return;
        skip_ws();
        if (m_i < m_s.size() && m_s[m_i] == ',') {
          ++m_i;
          continue;
        }
        if (m_i < m_s.size() && m_s[m_i] == ']') {
          ++m_i;
          break;
        }
        error_here("expected ',' or ']' in the JSON array of plan steps");
        return;
      }
    }
    skip_ws();
    if (m_i < m_s.size()) error_here("unexpected text after the JSON array of plan steps");
  }

 private:
  struct Str {
    std::string value;
    std::uint32_t begin = 0, end = 0;  // the literal, quotes included
    bool exact = true;                 // no escapes: value[k] is at begin + 1 + k
  };

  SourceRange range(std::size_t b, std::size_t e) const {
    return {m_file, static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e)};
  }
  void error_here(std::string message) {
    std::size_t e = m_i < m_s.size() ? m_i + 1 : m_i;
    m_rep.error("E308", std::move(message), range(m_i, e));
  }
  void skip_ws() {
    while (m_i < m_s.size() && (m_s[m_i] == ' ' || m_s[m_i] == '\t' || m_s[m_i] == '\r' || m_s[m_i] == '\n')) ++m_i;
  }

  bool string(Str& out) {
    out.begin = static_cast<std::uint32_t>(m_i);
    ++m_i;  // '"'
    for (;;) {
      if (m_i >= m_s.size() || m_s[m_i] == '\n') {
        m_rep.error("E308", "JSON string is not closed", range(out.begin, out.begin + 1));
        return false;
      }
      char c = m_s[m_i];
      if (c == '"') break;
      if (static_cast<unsigned char>(c) < 0x20) {
        error_here("control character in a JSON string");
        return false;
      }
      if (c != '\\') {
        out.value += c;
        ++m_i;
        continue;
      }
      out.exact = false;
      if (m_i + 1 >= m_s.size()) {
        error_here("JSON string is not closed");
        return false;
      }
      char e = m_s[m_i + 1];
      m_i += 2;
      switch (e) {
        case '"': out.value += '"'; break;
        case '\\': out.value += '\\'; break;
        case '/': out.value += '/'; break;
        case 'b': out.value += '\b'; break;
        case 'f': out.value += '\f'; break;
        case 'n': out.value += '\n'; break;
        case 'r': out.value += '\r'; break;
        case 't': out.value += '\t'; break;
        case 'u': {
          std::uint32_t cp = 0;
          if (!hex4(cp)) return false;
          if (cp >= 0xD800 && cp <= 0xDBFF && m_i + 1 < m_s.size() && m_s[m_i] == '\\' && m_s[m_i + 1] == 'u') {
            m_i += 2;
            std::uint32_t lo = 0;
            if (!hex4(lo)) return false;
            if (lo >= 0xDC00 && lo <= 0xDFFF) cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          append_utf8(out.value, cp);
          break;
        }
        default:
          m_i -= 1;
          error_here("invalid escape in a JSON string");
          return false;
      }
    }
    ++m_i;
    out.end = static_cast<std::uint32_t>(m_i);
    return true;
  }
  bool hex4(std::uint32_t& cp) {
    for (int k = 0; k < 4; ++k) {
      if (m_i >= m_s.size() || !std::isxdigit(static_cast<unsigned char>(m_s[m_i]))) {
        error_here("invalid \\u escape in a JSON string");
        return false;
      }
      char c = m_s[m_i++];
      cp = cp * 16 + static_cast<std::uint32_t>(is_digit(c) ? c - '0' : (std::tolower(c) - 'a' + 10));
    }
    return true;
  }

  bool element() {
    if (m_i >= m_s.size()) {
      error_here("the JSON array of plan steps is not closed: expected ']'");
      return false;
    }
    if (m_s[m_i] == '"') {
      Str s;
      if (!string(s)) return false;
      step_from_string(s);
      return true;
    }
    if (m_s[m_i] == '{') return object();
    error_here(
        "a plan step must be a string such as \"Pick(Apple, Table)\" or an object {\"action\": ..., \"args\": [...]}");
    return false;
  }

  void step_from_string(const Str& s) {
    View v{s.value, m_file, s.begin + 1, s.exact, s.begin, s.end};
    std::size_t before = m_out.size();
    StepScanner(v, detect_notation(s.value), m_rep, m_out).run();
    if (m_out.size() == before && !m_rep.full())
      m_rep.error("E302", "this string holds no plan step", range(s.begin, s.end));
  }

  bool object() {
    std::size_t open = m_i++;
    PlanStepText step;
    bool have_action = false;
    skip_ws();
    if (m_i < m_s.size() && m_s[m_i] == '}') {
      ++m_i;
    } else {
      for (;;) {
        skip_ws();
        if (m_i >= m_s.size() || m_s[m_i] != '"') {
          error_here("expected a key string in the plan step object");
          return false;
        }
        Str key;
        if (!string(key)) return false;
        skip_ws();
        if (m_i >= m_s.size() || m_s[m_i] != ':') {
          error_here("expected ':' after the key");
          return false;
        }
        ++m_i;
        skip_ws();
        if (key.value == "action" || key.value == "operation") {
          if (m_i >= m_s.size() || m_s[m_i] != '"') {
            error_here(fmt::format("\"{}\" must be a string", key.value));
            return false;
          }
          Str op;
          if (!string(op)) return false;
          step.operation = op.value;
          step.op_range = range(op.exact ? op.begin + 1 : op.begin, op.exact ? op.end - 1 : op.end);
          have_action = true;
        } else if (key.value == "args" || key.value == "arguments") {
          if (!args(step)) return false;
        } else if (!skip_value(0)) {
          return false;
        }
        skip_ws();
        if (m_i < m_s.size() && m_s[m_i] == ',') {
          ++m_i;
          continue;
        }
        if (m_i < m_s.size() && m_s[m_i] == '}') {
          ++m_i;
          break;
        }
        error_here("expected ',' or '}' in the plan step object");
        return false;
      }
    }
    step.range = range(open, m_i);
    if (!have_action || step.operation.empty()) {
      m_rep.error("E308", "plan step object has no \"action\"", range(open, open + 1));
      return true;
    }
    m_out.push_back(std::move(step));
    return true;
  }

  bool args(PlanStepText& step) {
    if (m_i >= m_s.size() || m_s[m_i] != '[') {
      error_here("\"args\" must be an array of object names");
      return false;
    }
    ++m_i;
    skip_ws();
    if (m_i < m_s.size() && m_s[m_i] == ']') {
      ++m_i;
      return true;
    }
    for (;;) {
      skip_ws();
      if (m_i >= m_s.size() || m_s[m_i] != '"') {
        error_here("\"args\" must be an array of object names");
        return false;
      }
      Str a;
      if (!string(a)) return false;
      step.args.push_back(a.value);
      step.arg_ranges.push_back(range(a.exact ? a.begin + 1 : a.begin, a.exact ? a.end - 1 : a.end));
      skip_ws();
      if (m_i < m_s.size() && m_s[m_i] == ',') {
        ++m_i;
        continue;
      }
      if (m_i < m_s.size() && m_s[m_i] == ']') {
        ++m_i;
        return true;
      }
      error_here("expected ',' or ']' in \"args\"");
      return false;
    }
  }

  // Values of keys we do not use are skipped, but still checked to be JSON.
  bool skip_value(int depth) {
    if (depth > max_json_depth) {
      m_rep.error("E550", fmt::format("JSON nests deeper than {} levels", max_json_depth), range(m_i, m_i + 1));
      return false;
    }
    skip_ws();
    if (m_i >= m_s.size()) {
      error_here("expected a JSON value");
      return false;
    }
    char c = m_s[m_i];
    if (c == '"') {
      Str s;
      return string(s);
    }
    if (c == '[' || c == '{') {
      char close = c == '[' ? ']' : '}';
      ++m_i;
      skip_ws();
      if (m_i < m_s.size() && m_s[m_i] == close) {
        ++m_i;
        return true;
      }
      for (;;) {
        skip_ws();
        if (c == '{') {
          Str k;
          if (m_i >= m_s.size() || m_s[m_i] != '"' || !string(k)) {
            if (m_i >= m_s.size() || m_s[m_i] != '"') error_here("expected a key string");
            return false;
          }
          skip_ws();
          if (m_i >= m_s.size() || m_s[m_i] != ':') {
            error_here("expected ':' after the key");
            return false;
          }
          ++m_i;
        }
        if (!skip_value(depth + 1)) return false;
        skip_ws();
        if (m_i < m_s.size() && m_s[m_i] == ',') {
          ++m_i;
          continue;
        }
        if (m_i < m_s.size() && m_s[m_i] == close) {
          ++m_i;
          return true;
        }
        error_here(fmt::format("expected ',' or '{}'", close));
        return false;
      }
    }
    std::size_t b = m_i;
    while (m_i < m_s.size() && (std::isalnum(static_cast<unsigned char>(m_s[m_i])) || m_s[m_i] == '-' ||
                                m_s[m_i] == '+' || m_s[m_i] == '.'))
      ++m_i;
    std::string_view word(m_s.data() + b, m_i - b);
    if (word == "true" || word == "false" || word == "null") return true;
    if (!word.empty() && (is_digit(word[0]) || word[0] == '-')) return true;
    m_i = b;
    error_here("expected a JSON value");
    return false;
  }

  const SourceFilePtr& m_file;
  const std::string& m_s;
  Reporter& m_rep;
  std::vector<PlanStepText>& m_out;
  std::size_t m_i = 0;
};

}  // namespace

Expected<PlanText> read_plan_text(SourceFilePtr file, PlanFormat format) {
  Diagnostics ds;
  Reporter rep(ds);
  PlanText out;
  out.file = file;
  const std::string& s = file->text();
  if (format == PlanFormat::Auto) {
    format = starts_with_bracket(s)                 ? PlanFormat::Json
             : detect_notation(s) == Notation::Pddl ? PlanFormat::Pddl
                                                    : PlanFormat::Paper;
  }
  // A plan without steps (an empty file, only comments, `[]`) is a plan: it is valid exactly when the goal already
  // holds, as VAL judges it.
  if (format == PlanFormat::Json) {
    JsonPlanReader(file, rep, out.steps).run();
  } else {
    View v{s, file, 0, true, 0, 0};
    StepScanner(v, format == PlanFormat::Pddl ? Notation::Pddl : Notation::Paper, rep, out.steps).run();
  }
  if (ds.has_errors()) return ds;
  return out;
}

}  // namespace t2r::translators
