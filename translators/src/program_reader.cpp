#include "t2r/translators/program_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"
#include "t2r/translators/reply_parser.hpp"

namespace t2r::translators {

namespace {

std::string strip(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (std::isspace(static_cast<unsigned char>(s[b])) || s[b] == '\'' || s[b] == '"')) ++b;
  while (e > b && (std::isspace(static_cast<unsigned char>(s[e - 1])) || s[e - 1] == '\'' || s[e - 1] == '"')) --e;
  return std::string(s.substr(b, e - b));
}

// One line of the program: its text without leading blanks, [begin, end) in the reply.
struct Line {
  const domain::SourceFilePtr& reply;
  const domain::Task& task;
  std::string_view text;
  std::size_t begin, end;

  domain::SourceRange range() const {
    return domain::SourceRange{reply, static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end)};
  }
};

// `assert(a and b)`: a guard of the conjunction, or W320 when a part does not read.
void read_assert(const Line& line, Program& prog, domain::Diagnostics& ds) {
  std::size_t open = line.text.find('('), close = line.text.rfind(')');
  ProgramStatement st;
  st.kind = ProgramStatement::Kind::Assert;
  st.text = std::string(line.text);
  st.range = line.range();
  bool ok = open != std::string_view::npos && close != std::string_view::npos && close > open;
  std::string why = "expected assert(<fact>)";
  if (ok) {
    std::string inner(line.text.substr(open + 1, close - open - 1));
    std::size_t pos = 0;
    while (ok) {
      std::size_t and_pos = domain::to_lower(inner).find(" and ", pos);
      std::string part = inner.substr(pos, and_pos == std::string::npos ? std::string::npos : and_pos - pos);
      domain::GroundLiteral lit;
      ok = parse_ground_literal(part, line.task, lit, why);
      if (ok) st.condition.push_back(std::move(lit));
      if (and_pos == std::string::npos) break;
      pos = and_pos + 5;
    }
  }
  if (ok) {
    prog.statements.push_back(std::move(st));
  } else {
    ds.warning("W320", fmt::format("skipped '{}': {}", line.text, why), line.range());
  }
}

// `else: Open(Fridge)`: the recovery step of the assert just before it.
void read_else(const Line& line, Program& prog, domain::Diagnostics& ds) {
  std::size_t colon = line.text.find(':');
  std::size_t from = line.begin + (colon == std::string_view::npos ? 4 : colon + 1);
  PlanText pt =
      read_reply_steps(line.reply, static_cast<std::uint32_t>(from), static_cast<std::uint32_t>(line.end), line.task);
  domain::Diagnostics step_ds;
  Plan p = resolve_plan_partially(pt, line.task, step_ds);
  if (!prog.statements.empty() && prog.statements.back().kind == ProgramStatement::Kind::Assert && !p.steps.empty()) {
    prog.statements.back().has_recovery = true;
    prog.statements.back().action = p.steps[0];
  } else {
    ds.warning("W320", fmt::format("skipped '{}': not a recovery step of an assert", line.text), line.range());
  }
}

// A line of calls: each step that resolves is an action statement, each other one a W320 with the resolver's notes.
void read_actions(const Line& line, Program& prog, domain::Diagnostics& ds) {
  PlanText pt = read_reply_steps(line.reply, static_cast<std::uint32_t>(line.begin),
                                 static_cast<std::uint32_t>(line.end), line.task);
  for (const auto& step : pt.steps) {
    PlanText one{line.reply, {step}};
    auto p = resolve_plan(one, line.task);
    if (!p) {
      auto& w = ds.warning("W320", fmt::format("skipped '{}': it cannot be executed", line.text), line.range());
      for (const auto& d : p.diagnostics()) w.note(d.message, d.range);
      continue;
    }
    ProgramStatement st;
    st.kind = ProgramStatement::Kind::Action;
    st.action = p->steps[0];
    st.text = std::string(line.text);
    st.range = step.range;
    prog.statements.push_back(std::move(st));
  }
}

}  // namespace

bool parse_ground_literal(std::string_view text, const domain::Task& task, domain::GroundLiteral& out,
                          std::string& why) {
  std::string t = strip(text);
  bool negated = false;
  if (domain::to_lower(t).rfind("not ", 0) == 0) {
    negated = true;
    t = strip(t.substr(4));
  }
  std::string pred;
  std::vector<std::string> args;
  std::size_t is = domain::to_lower(t).find(" is ");
  std::size_t paren = t.find('(');
  if (paren == std::string::npos && is != std::string::npos) {
    args.push_back(strip(t.substr(0, is)));
    pred = strip(t.substr(is + 4));
    if (domain::to_lower(pred).rfind("not ", 0) == 0) {
      negated = !negated;
      pred = strip(pred.substr(4));
    }
  } else if (paren != std::string::npos) {
    pred = strip(t.substr(0, paren));
    std::size_t close = t.rfind(')');
    std::string inner = t.substr(paren + 1, close == std::string::npos ? std::string::npos : close - paren - 1);
    std::stringstream ss(inner);
    for (std::string a; std::getline(ss, a, ',');) {
      if (!strip(a).empty()) args.push_back(strip(a));
    }
  } else {
    pred = t;
  }
  domain::PredicateId p = task.domain().find_predicate(pred);
  if (!p.valid()) {
    why = fmt::format("unknown predicate '{}'", pred);
    return false;
  }
  out.negated = negated;
  out.atom.predicate = p;
  out.atom.args.clear();
  for (const auto& a : args) {
    domain::ObjectId o = task.find_object(a);
    if (!o.valid()) {
      why = fmt::format("unknown object '{}'", a);
      return false;
    }
    out.atom.args.push_back(o);
  }
  if (out.atom.args.size() != task.domain().predicate(p).params.size()) {
    why = fmt::format("'{}' takes {} arguments", task.domain().predicate(p).name,
                      task.domain().predicate(p).params.size());
    return false;
  }
  return true;
}

domain::Expected<Program> parse_program(const domain::SourceFilePtr& reply, const domain::Task& task) {
  Program prog;
  domain::Diagnostics ds;
  const std::string& text = reply->text();
  std::size_t b = 0;
  while (b <= text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    std::size_t s = b;
    while (s < e && std::isspace(static_cast<unsigned char>(text[s]))) ++s;
    Line line{reply, task, std::string_view(text.data() + s, e - s), s, e};
    std::string low = domain::to_lower(std::string(line.text));
    // Python scaffolding around the calls.
    bool skip = line.text.empty() || line.text[0] == '#' || low.rfind("def ", 0) == 0 || low.rfind("```", 0) == 0 ||
                low.rfind("from ", 0) == 0 || low.rfind("import ", 0) == 0 || low.rfind("objects", 0) == 0;
    if (!skip && low.rfind("assert", 0) == 0) {
      read_assert(line, prog, ds);
    } else if (!skip && low.rfind("else", 0) == 0) {
      read_else(line, prog, ds);
    } else if (!skip) {
      read_actions(line, prog, ds);
    }
    b = e + 1;
  }
  if (prog.statements.empty()) {
    ds.error("E320", "the reply holds no plan program: no action or assert line",
             domain::SourceRange{reply, 0, static_cast<std::uint32_t>(std::min<std::size_t>(text.size(), 80))});
    return ds;
  }
  return domain::Expected<Program>(std::move(prog), std::move(ds));
}

}  // namespace t2r::translators
