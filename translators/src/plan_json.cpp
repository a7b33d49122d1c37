// JSON plans: the array is read by the JSON reader (json_source.hpp), then judged in the order of the text, so the
// findings are those of a reader that streams: the steps before a syntax error are judged first, a step that cannot
// be read ends the reading, and the syntax error is worded for the place it is in (the array of steps, a step object,
// its "args", or a value the plan does not use).
#include <fmt/format.h>

#include "json_source.hpp"
#include "plan_reading.hpp"

namespace t2r::translators::plan_reading {

namespace {

using domain::SourceFilePtr;
using domain::SourceRange;
using json::ErrorKind;
using json::SyntaxError;
using json::Value;

constexpr const char* step_kinds =
    "a plan step must be a string such as \"Pick(Apple, Table)\" or an object {\"action\": ..., \"args\": [...]}";
constexpr const char* args_kind = "\"args\" must be an array of object names";

bool is_action_key(const std::string& k) { return k == "action" || k == "operation"; }
bool is_args_key(const std::string& k) { return k == "args" || k == "arguments"; }

class JsonPlanReader {
 public:
  JsonPlanReader(const SourceFilePtr& f, Reporter& r, StepSink& out)
      : m_file(f), m_s(f->text()), m_rep(r), m_out(out), m_doc(json::parse(m_s)) {}

  void run() {
    if (!m_doc.root || !m_doc.root->is_array()) {
      std::size_t i = 0;
      while (i < m_s.size() && (m_s[i] == ' ' || m_s[i] == '\t' || m_s[i] == '\r' || m_s[i] == '\n')) ++i;
      error_at(i, "expected a JSON array of plan steps");
      return;
    }
    const Value& steps = *m_doc.root;
    for (const Value& item : steps.items) {
      if (m_rep.full() || !element(item)) return;
    }
    if (!steps.complete) {
      array_error(*m_doc.error);
    } else if (m_doc.error) {
      error_at(m_doc.error->at, "unexpected text after the JSON array of plan steps");
    }
  }

 private:
  SourceRange range(std::size_t b, std::size_t e) const {
    return {m_file, static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e)};
  }
  void error_at(std::size_t at, std::string message) {
    m_rep.error("E308", std::move(message), range(at, at < m_s.size() ? at + 1 : at));
  }
  // The range of a string's content when it maps byte for byte onto the file, else of the whole literal.
  SourceRange name_range(const Value& s) const {
    return s.escaped ? range(s.begin, s.end) : range(s.begin + 1, s.end - 1);
  }

  bool element(const Value& item) {
    if (item.is_string()) {
      step_from_string(item);
      return true;
    }
    if (item.is_object()) return object(item);
    error_at(item.begin, step_kinds);
    return false;
  }

  void step_from_string(const Value& s) {
    View v{s.text, m_file, s.begin + 1, !s.escaped, s.begin, s.end};
    std::size_t before = m_out.count;
    StepScanner(v, detect_notation(s.text), m_rep, m_out).run();
    if (m_out.count == before && !m_rep.full())
      m_rep.error("E302", "this string holds no plan step", range(s.begin, s.end));
  }

  bool object(const Value& obj) {
    PlanStepText step;
    bool have_action = false;
    for (std::size_t k = 0; k < obj.items.size(); ++k) {
      const std::string& key = obj.keys[k].name;
      const Value& v = obj.items[k];
      if (is_action_key(key)) {
        if (!v.is_string()) {
          error_at(v.begin, fmt::format("\"{}\" must be a string", key));
          return false;
        }
        step.operation = v.text;
        step.op_range = name_range(v);
        have_action = true;
      } else if (is_args_key(key)) {
        if (!args(v, step)) return false;
      } else if (!v.complete) {
        unused_value_error(*m_doc.error);
        return false;
      }
    }
    if (!obj.complete) {
      object_error(obj, *m_doc.error);
      return false;
    }
    step.range = range(obj.begin, obj.end);
    if (!have_action || step.operation.empty()) {
      m_rep.error("E308", "plan step object has no \"action\"", range(obj.begin, obj.begin + 1));
      return true;
    }
    m_out(step);
    return true;
  }

  bool args(const Value& v, PlanStepText& step) {
    if (!v.is_array()) {
      error_at(v.begin, args_kind);
      return false;
    }
    for (const Value& a : v.items) {
      if (!a.is_string()) {
        error_at(a.begin, args_kind);
        return false;
      }
      step.args.push_back(a.text);
      step.arg_ranges.push_back(name_range(a));
    }
    if (v.complete) return true;
    const SyntaxError& e = *m_doc.error;
    if (json::is_string_error(e.kind))
      string_error(e);
    else if (e.kind == ErrorKind::ExpectedCommaOrClose)
      error_at(e.at, "expected ',' or ']' in \"args\"");
    else
      error_at(e.token, args_kind);
    return false;
  }

  // A syntax error between the steps of the array (the steps before it were read).
  void array_error(const SyntaxError& e) {
    if (json::is_string_error(e.kind))
      string_error(e);
    else if (e.kind == ErrorKind::ExpectedCommaOrClose)
      error_at(e.at, "expected ',' or ']' in the JSON array of plan steps");
    else if (e.at >= m_s.size())
      error_at(e.at, "the JSON array of plan steps is not closed: expected ']'");
    else
      error_at(e.token, step_kinds);
  }

  // A syntax error between the members of a step object (the members before it were read).
  void object_error(const Value& obj, const SyntaxError& e) {
    const bool after_key = obj.keys.size() > obj.items.size();
    if (e.kind == ErrorKind::ExpectedKey) {
      error_at(e.at, "expected a key string in the plan step object");
    } else if (e.kind == ErrorKind::ExpectedColon) {
      error_at(e.at, "expected ':' after the key");
    } else if (e.kind == ErrorKind::ExpectedCommaOrClose) {
      error_at(e.at, "expected ',' or '}' in the plan step object");
    } else if (!after_key) {
      string_error(e);  // in the key
    } else if (const std::string& key = obj.keys.back().name; is_action_key(key)) {
      if (json::is_string_error(e.kind))
        string_error(e);
      else
        error_at(e.token, fmt::format("\"{}\" must be a string", key));
    } else if (is_args_key(key)) {
      error_at(e.token, args_kind);
    } else {
      unused_value_error(e);
    }
  }

  // A syntax error inside a value the plan does not use, which must still be JSON.
  void unused_value_error(const SyntaxError& e) {
    switch (e.kind) {
      case ErrorKind::TooDeep:
        m_rep.error("E550", fmt::format("JSON nests deeper than {} levels", json::max_depth), range(e.at, e.at + 1));
        return;
      case ErrorKind::ExpectedValue:
      case ErrorKind::InvalidLiteral: error_at(e.token, "expected a JSON value"); return;
      case ErrorKind::ExpectedKey: error_at(e.at, "expected a key string"); return;
      case ErrorKind::ExpectedColon: error_at(e.at, "expected ':' after the key"); return;
      case ErrorKind::ExpectedCommaOrClose:
        error_at(e.at, fmt::format("expected ',' or '{}'", e.container == Value::Kind::Object ? '}' : ']'));
        return;
      default: string_error(e); return;
    }
  }

  void string_error(const SyntaxError& e) {
    switch (e.kind) {
      case ErrorKind::ControlCharacter:
        // A line break is where a string left open ends in a plan that is written by hand.
        if (m_s[e.at] != '\n') {
          error_at(e.at, "control character in a JSON string");
          return;
        }
        [[fallthrough]];
      case ErrorKind::UnclosedString:
        m_rep.error("E308", "JSON string is not closed", range(e.token, e.token + 1));
        return;
      case ErrorKind::InvalidEscape: error_at(e.at, "invalid escape in a JSON string"); return;
      case ErrorKind::InvalidUtf8: error_at(e.at, "ill-formed UTF-8 in a JSON string"); return;
      default: error_at(e.at, "invalid \\u escape in a JSON string"); return;
    }
  }

  const SourceFilePtr& m_file;
  const std::string& m_s;
  Reporter& m_rep;
  StepSink& m_out;
  json::Document m_doc;
};

}  // namespace

void read_json_plan(const SourceFilePtr& file, Reporter& rep, StepSink& out) {
  JsonPlanReader(file, rep, out).run();
}

}  // namespace t2r::translators::plan_reading
