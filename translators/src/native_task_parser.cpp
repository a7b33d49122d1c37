// The task grammar: the sections of a .task file (docs/language.md), read into a TaskAst.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "native_parse.hpp"
#include "t2r/domain/task.hpp"

namespace t2r::translators::native {

// `name` or `name: Category`, separated by commas; the list goes on on the next line after a trailing comma.
bool Parser::object_list(TaskAst& t) {
  bool ok = true;
  while (ok && task_continues()) {
    auto o = name("an object name");
    if (!o) return false;
    ObjectAst obj{*o, std::nullopt};
    if (at(TokenKind::Colon) && !cur().line_start) {
      advance();
      auto ty = name("the object's category after ':'");
      if (!ty) return false;
      obj.type = *ty;
    }
    t.objects.push_back(std::move(obj));
    if (!at_line_end() && at(TokenKind::Comma)) {
      advance();
      if (at_line_end() && !task_continues()) ok = fail("an object name after ','");
    } else {
      ok = end_of_line("the object");
    }
  }
  return ok;
}

bool Parser::interference(TaskAst& t) {
  advance();  // 'interference'
  InterferenceAst i;
  auto n = name("the interference's name");
  if (!n || !end_of_line("the interference's name")) return false;
  i.name = *n;
  auto props_continue = [this] { return task_continues() && !at_any_line_keyword(k_interference_props); };
  bool ok = true;
  while (ok && !at(TokenKind::End) && !at_any_line_keyword(k_task_sections)) {
    const Token& kw = cur();
    if (!at_any_line_keyword(k_interference_props))
      return fail("'at step N', 'when', 'says', 'type', 'unseen' or 'effects' in the interference");
    std::string word(kw.text);
    advance();
    if (word == "at") {
      if (!at_word("step")) return fail("'step' after 'at' (at step N)");
      advance();
      if (!at(TokenKind::Number)) return fail("a step number");
      i.step = static_cast<std::size_t>(cur().number);
      i.step_range = {m_file, kw.begin, cur().end};
      advance();
    } else if (word == "when") {
      std::vector<LiteralAst> c;
      if (!literal_list(c, true, props_continue)) return false;
      i.when = std::move(c);
      i.when_range = span(kw.begin);
    } else if (word == "says") {
      if (!at(TokenKind::String)) return fail("a quoted sentence after 'says'");
      i.says = advance().value;
    } else if (word == "type") {
      auto l = name("'none-impactful', 'facilitative' or 'obstructive'");
      if (!l) return false;
      if (l->text == "none-impactful") {
        i.label = domain::Interference::Label::NoneImpactful;
      } else if (l->text == "facilitative") {
        i.label = domain::Interference::Label::Facilitative;
      } else if (l->text == "obstructive") {
        i.label = domain::Interference::Label::Obstructive;
      } else {
        auto s = domain::suggest(l->text, {"none-impactful", "facilitative", "obstructive"});
        auto& e = m_diags.error("E122",
                                fmt::format("unknown interference type '{}': expected 'none-impactful', "
                                            "'facilitative' or 'obstructive'",
                                            l->text),
                                l->range);
        if (!s.empty()) e.note(domain::did_you_mean(s));
        return false;
      }
    } else if (word == "unseen") {
      i.unseen = true;
    } else {  // effects
      if (!literal_list(i.effects, true, props_continue)) return false;
    }
    ok = end_of_line(fmt::format("'{}'", word));
  }
  t.interferences.push_back(std::move(i));
  return ok;
}

domain::Expected<TaskAst> Parser::task_file() {
  TaskAst t;
  if (!at_line_keyword("task")) {
    auto& e = m_diags.error("E125", "a task file starts with 'task NAME'", range(cur()));
    if (m_file->text().find("(define") != std::string::npos)
      e.note("this looks like a PDDL problem; PDDL problems are read by the PDDL parser");
    return std::move(m_diags);
  }
  advance();
  auto n = name("the task's name after 'task'");
  if (!n || !end_of_line("the task's name")) return std::move(m_diags);
  t.name = *n;
  std::vector<std::pair<std::string, SourceRange>> seen;
  auto once = [&](const Token& kw) {
    for (auto& [w, r] : seen) {
      if (w == kw.text) {
        m_diags.error("E126", fmt::format("a second '{}' section", kw.text), range(kw))
            .note(fmt::format("the first '{}' section is here", w), r);
        return false;
      }
    }
    seen.emplace_back(std::string(kw.text), range(kw));
    return true;
  };
  auto items_continue = [this] { return task_continues(); };
  while (!at(TokenKind::End)) {
    bool ok = true;
    std::size_t start = m_pos;
    const Token& kw = cur();
    if (!kw.line_start) {
      ok = end_of_line("the section");
    } else if (at_line_keyword("task")) {
      m_diags.error("E126", "a task file has one 'task' line", range(kw)).note("the task is named here", t.name.range);
      ok = false;
    } else if (at_line_keyword("domain")) {
      ok = once(kw);
      advance();
      auto d = name("the domain's name after 'domain'");
      if (d) t.domain = *d;
      ok = d && ok && end_of_line("the domain's name");
    } else if (at_line_keyword("directive")) {
      ok = once(kw);
      advance();
      if (at(TokenKind::String)) {
        t.directive = advance().value;
        ok = ok && end_of_line("the directive");
      } else {
        ok = fail("a quoted sentence after 'directive'");
      }
    } else if (at_line_keyword("objects")) {
      ok = once(kw);
      advance();
      ok = ok && object_list(t);
    } else if (at_line_keyword("init") || at_line_keyword("goal")) {
      ok = once(kw);
      bool init = kw.text == "init";
      advance();
      auto& list = init ? t.init : t.goal;
      if (task_continues()) ok = literal_list(list, true, items_continue) && ok && end_of_line("the literal");
    } else if (at_line_keyword("interference")) {
      ok = interference(t);
    } else {
      ok = fail("a section ('domain', 'directive', 'objects', 'init', 'goal' or 'interference')");
    }
    if (!ok) {
      if (m_pos == start || !cur().line_start) skip_line();
      while (task_continues() && !at(TokenKind::End)) skip_line();
    }
  }
  if (m_diags.has_errors()) return std::move(m_diags);
  return t;
}

}  // namespace t2r::translators::native
