#include "t2r/translators/native_parser.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "native_ast.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/translators/native_lexer.hpp"

namespace t2r::translators {

using domain::Diagnostic;
using domain::Diagnostics;
using domain::SourceFilePtr;
using domain::SourceRange;
using domain::to_lower;
using domain::TypeId;

namespace native {
namespace {

constexpr std::array<std::string_view, 4> k_reserved = {"not", "and", "forall", "when"};
constexpr std::array<std::string_view, 8> k_domain_statements = {"domain",    "category", "constant", "predicate",
                                                                 "operation", "requires", "effects",  "cost"};
constexpr std::array<std::string_view, 7> k_task_sections = {"task", "domain",       "directive", "objects",
                                                             "init", "interference", "goal"};
constexpr std::array<std::string_view, 6> k_interference_props = {"at", "when", "says", "type", "unseen", "effects"};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& a, std::string_view w) {
  return std::find(a.begin(), a.end(), w) != a.end();
}

// ---------------------------------------------------------------------------------------------------------------
// The token cursor and the helpers both grammars share.

class Parser {
 public:
  Parser(SourceFilePtr file, std::vector<Token> tokens, Diagnostics& diags)
      : m_file(std::move(file)), m_tokens(std::move(tokens)), m_diags(diags) {}

  domain::Expected<DomainAst> domain_file();
  domain::Expected<TaskAst> task_file();

 private:
  const Token& cur() const { return m_tokens[m_pos]; }
  const Token& peek(std::size_t k = 1) const { return m_tokens[std::min(m_pos + k, m_tokens.size() - 1)]; }
  const Token& advance() {
    const Token& t = m_tokens[m_pos];
    if (m_pos + 1 < m_tokens.size()) ++m_pos;
    return t;
  }
  bool at(TokenKind k) const { return cur().kind == k; }
  bool at_word(std::string_view w) const { return cur().kind == TokenKind::Identifier && cur().text == w; }
  // A keyword opens a line unless it is the predicate of a literal written with parentheses.
  bool opens_line(const Token& t, std::size_t at_index) const {
    if (!t.line_start || t.kind != TokenKind::Identifier) return false;
    const Token& n = m_tokens[std::min(at_index + 1, m_tokens.size() - 1)];
    return !(n.kind == TokenKind::LParen && !n.line_start);
  }
  bool at_line_keyword(std::string_view w) const { return at_word(w) && opens_line(cur(), m_pos); }
  template <std::size_t N>
  bool at_any_line_keyword(const std::array<std::string_view, N>& words) const {
    return cur().kind == TokenKind::Identifier && contains(words, cur().text) && opens_line(cur(), m_pos);
  }
  bool at_line_end() const { return cur().line_start || at(TokenKind::End); }

  SourceRange range(const Token& t) const { return {m_file, t.begin, t.end}; }
  SourceRange span(std::uint32_t begin) const {
    std::uint32_t end = m_pos > 0 ? m_tokens[m_pos - 1].end : begin;
    return {m_file, begin, std::max(begin, end)};
  }

  // "expected X, found Y" at the current token (E123 when the file ends early). Inside a bracketed list, which
  // must close on its line, a new line counts as the list's end.
  bool fail(std::string_view expected) {
    const Token& t = cur();
    if (m_list_depth > 0 && t.line_start && t.kind != TokenKind::End) {
      std::uint32_t end = m_pos > 0 ? m_tokens[m_pos - 1].end : 0;
      m_diags.error("E122", fmt::format("expected {} before the end of the line (a list closes on its line)", expected),
                    SourceRange{m_file, end, end});
      return false;
    }
    if (t.kind == TokenKind::End) {
      m_diags.error("E123", fmt::format("unexpected end of file: expected {}", expected), range(t));
    } else {
      m_diags.error("E122", fmt::format("expected {}, found {}", expected, describe(t)), range(t));
    }
    return false;
  }
  bool in_list_broken() const { return m_list_depth > 0 && cur().line_start; }
  bool expect(TokenKind k, std::string_view what) {
    if (!at(k) || in_list_broken()) return fail(what);
    advance();
    return true;
  }
  // A name in a position where a keyword cannot stand.
  std::optional<Name> name(std::string_view what) {
    if (!at(TokenKind::Identifier) || in_list_broken()) {
      fail(what);
      return std::nullopt;
    }
    const Token& t = advance();
    if (is_reserved_word(t.text)) {
      m_diags.error("E226", fmt::format("'{}' is a reserved word and cannot be used as a name", t.text), range(t));
      return std::nullopt;
    }
    return Name{std::string(t.text), range(t)};
  }
  bool end_of_line(std::string_view after) {
    if (at_line_end()) return true;
    m_diags.error("E122", fmt::format("unexpected {} after {}; expected the end of the line", describe(cur()), after),
                  range(cur()));
    return false;
  }
  // Error recovery: skip to the next line.
  void skip_line() {
    do advance();
    while (!at_line_end());
  }
  void skip_to_line_start() {
    while (!at_line_end()) advance();
  }

  // `name` or `name: Type`, separated by commas, inside parentheses already opened.
  bool typed_names(std::vector<TypedName>& out, TokenKind close) {
    if (at(close) && !in_list_broken()) return true;
    while (true) {
      auto n = name("a parameter name");
      if (!n) return false;
      TypedName tn{*n, std::nullopt};
      if (at(TokenKind::Colon)) {
        advance();
        auto t = name("a type after ':'");
        if (!t) return false;
        tn.type = *t;
      }
      out.push_back(std::move(tn));
      if (!at(TokenKind::Comma)) return true;
      advance();
    }
  }

  std::optional<LiteralAst> literal();
  // Literals separated by ',' or `and`; with `multiline`, a new line that `continues` says belongs to the list
  // continues it too. The list also continues on the next line after a trailing separator.
  template <class Continues>
  bool literal_list(std::vector<LiteralAst>& out, bool multiline, Continues continues) {
    while (true) {
      auto l = literal();
      if (!l) return false;
      out.push_back(std::move(*l));
      if (!at_line_end() && (at(TokenKind::Comma) || at_word("and"))) {
        advance();
        if (at_line_end() && !continues()) return fail("a literal after the separator");
        continue;
      }
      if (multiline && cur().line_start && continues()) continue;
      return true;
    }
  }

  // Domain statements.
  bool group_line(DomainAst& d);
  bool declaration_line(DomainAst& d);
  bool operation(DomainAst& d);
  bool effects_clause(OperationAst& op);
  bool clause_continues() const {
    const Token& t = cur();
    return t.kind != TokenKind::End && t.line_start && t.column > 1 && !at_any_line_keyword(k_domain_statements);
  }

  // Task sections.
  bool task_continues() const { return cur().kind != TokenKind::End && !at_any_line_keyword(k_task_sections); }
  bool interference(TaskAst& t);

  // Open brackets: lists inside () and {} must close on the line they start on.
  struct ListScope {
    explicit ListScope(int& depth) : m_depth(depth) { ++m_depth; }
    ~ListScope() { --m_depth; }
    ListScope(const ListScope&) = delete;
    ListScope& operator=(const ListScope&) = delete;
    int& m_depth;
  };

  SourceFilePtr m_file;
  std::vector<Token> m_tokens;
  std::size_t m_pos = 0;
  int m_list_depth = 0;
  Diagnostics& m_diags;
};

std::optional<LiteralAst> Parser::literal() {
  LiteralAst l;
  std::uint32_t begin = cur().begin;
  if (at_word("not")) {
    advance();
    l.negated = true;
    if (at_word("not")) {
      m_diags.error("E122", "expected a literal after 'not', found 'not' (write the literal without 'not not')",
                    range(cur()));
      return std::nullopt;
    }
  }
  auto first = name(l.negated ? "a literal after 'not'" : "a literal");
  if (!first) return std::nullopt;
  if ((at(TokenKind::Equals) || at(TokenKind::NotEquals)) && !cur().line_start) {
    l.kind = LiteralAst::Kind::Equality;
    if (at(TokenKind::NotEquals)) l.negated = !l.negated;
    advance();
    auto second = name("a term after the comparison");
    if (!second) return std::nullopt;
    l.args = {*first, *second};
    l.range = span(begin);
    return l;
  }
  l.predicate = *first;
  if (at(TokenKind::LParen) && !cur().line_start) {
    advance();
    ListScope list(m_list_depth);
    if (!at(TokenKind::RParen) || in_list_broken()) {
      while (true) {
        auto a = name("an argument");
        if (!a) return std::nullopt;
        l.args.push_back(*a);
        if (!at(TokenKind::Comma)) break;
        advance();
      }
    }
    if (!expect(TokenKind::RParen, "',' or ')' in the argument list")) return std::nullopt;
  }
  l.range = span(begin);
  return l;
}

// ---------------------------------------------------------------------------------------------------------------
// Domain files.

bool Parser::group_line(DomainAst& d) {
  GroupAst g;
  auto n = name("a group name");
  if (!n) return false;
  g.name = *n;
  advance();  // '='
  if (!expect(TokenKind::LBrace, "'{' after '=' (a group is written 'Group = {A, B}')")) return false;
  ListScope list(m_list_depth);
  if (!at(TokenKind::RBrace) || in_list_broken()) {
    while (true) {
      auto m = name("a category or group name");
      if (!m) return false;
      g.members.push_back(*m);
      if (!at(TokenKind::Comma)) break;
      advance();
    }
  }
  if (!expect(TokenKind::RBrace, "',' or '}' in the group")) return false;
  d.type_statements.push_back({true, d.groups.size()});
  d.groups.push_back(std::move(g));
  return end_of_line("the group");
}

bool Parser::declaration_line(DomainAst& d) {
  DeclarationAst decl;
  std::uint32_t begin = cur().begin;
  auto n = name("a group name");
  if (!n) return false;
  decl.group = *n;
  advance();  // '('
  ListScope list(m_list_depth);
  if (!at(TokenKind::RParen) || in_list_broken()) {
    while (true) {
      auto o = name("an operation name");
      if (!o) return false;
      decl.operations.push_back(*o);
      if (!at(TokenKind::Comma)) break;
      advance();
    }
  }
  if (!expect(TokenKind::RParen, "',' or ')' in the operation declaration")) return false;
  decl.range = span(begin);
  d.declarations.push_back(std::move(decl));
  return end_of_line("the operation declaration");
}

bool Parser::effects_clause(OperationAst& op) {
  // Unconditional literals on one line (or joined by trailing separators) form one effect; each `forall`/`when`
  // item is an effect of its own whose literals run to the end of its line.
  std::optional<std::size_t> open_run;
  while (true) {
    if (at_word("forall") || at_word("when")) {
      open_run.reset();
      EffectAst e;
      if (at_word("forall")) {
        advance();
        while (true) {
          auto v = name("a variable name after 'forall'");
          if (!v) return false;
          if (!expect(TokenKind::Colon, "':' and a type after the variable (forall x: Type)")) return false;
          auto t = name("a type");
          if (!t) return false;
          e.forall.push_back({*v, *t});
          if (!at(TokenKind::Comma)) break;
          advance();
        }
      }
      if (at_word("when")) {
        advance();
        while (true) {
          auto l = literal();
          if (!l) return false;
          e.when.push_back(std::move(*l));
          if (at(TokenKind::Comma) || at_word("and")) {
            advance();
            continue;
          }
          break;
        }
      }
      if (!expect(TokenKind::Colon, "':' before the effect's literals")) return false;
      if (at_line_end()) return fail("a literal after ':' on the same line");
      if (!literal_list(e.literals, false, [this] { return clause_continues(); })) return false;
      op.effects.push_back(std::move(e));
    } else {
      auto l = literal();
      if (!l) return false;
      if (!open_run) {
        open_run = op.effects.size();
        op.effects.emplace_back();
      }
      op.effects[*open_run].literals.push_back(std::move(*l));
    }
    if (!at_line_end() && (at(TokenKind::Comma) || at_word("and"))) {
      advance();
      if (at_line_end() && !clause_continues()) return fail("an effect after the separator");
      continue;
    }
    if (cur().line_start && clause_continues()) {
      open_run.reset();
      continue;
    }
    return end_of_line("the effect");
  }
}

bool Parser::operation(DomainAst& d) {
  advance();  // 'operation'
  OperationAst op;
  auto n = name("an operation name");
  if (!n) return false;
  op.name = *n;
  bool ok = true;
  if (at(TokenKind::LParen) && !cur().line_start) {
    advance();
    ListScope list(m_list_depth);
    ok = typed_names(op.params, TokenKind::RParen) && expect(TokenKind::RParen, "',' or ')' after the parameter");
  }
  ok = ok && end_of_line("the operation's parameters");
  if (!ok) skip_to_line_start();
  std::optional<SourceRange> seen_requires, seen_effects, seen_cost;
  auto once = [&](std::optional<SourceRange>& seen, const char* what) {
    if (seen) {
      m_diags.error("E126", fmt::format("operation '{}' has a second '{}' clause", op.name.text, what), range(cur()))
          .note(fmt::format("the first '{}' clause is here", what), *seen);
      return false;
    }
    seen = range(cur());
    return true;
  };
  while (true) {
    bool clause_ok = true;
    if (at_line_keyword("requires")) {
      clause_ok = once(seen_requires, "requires");
      advance();
      clause_ok = literal_list(op.requires_, true, [this] { return clause_continues(); }) && clause_ok &&
                  end_of_line("the precondition");
    } else if (at_line_keyword("effects")) {
      clause_ok = once(seen_effects, "effects");
      advance();
      clause_ok = effects_clause(op) && clause_ok;
    } else if (at_line_keyword("cost")) {
      clause_ok = once(seen_cost, "cost");
      advance();
      if (at(TokenKind::Number)) {
        op.cost = static_cast<std::uint32_t>(advance().number);
        clause_ok = end_of_line("the cost") && clause_ok;
      } else {
        clause_ok = fail("a number after 'cost'");
      }
    } else if (cur().line_start && cur().column > 1 && !at(TokenKind::End) &&
               !at_any_line_keyword(k_domain_statements)) {
      clause_ok = fail("'requires', 'effects' or 'cost' (or a statement in the first column)");
    } else {
      break;
    }
    if (!clause_ok) {
      ok = false;
      // Skip the rest of this clause: its continuation lines are indented.
      skip_to_line_start();
      while (clause_continues()) skip_line();
    }
  }
  d.operations.push_back(std::move(op));
  return ok;
}

domain::Expected<DomainAst> Parser::domain_file() {
  DomainAst d;
  if (!at_line_keyword("domain")) {
    auto& e = m_diags.error("E125", "a domain file starts with 'domain NAME'", range(cur()));
    if (m_file->text().find("(define") != std::string::npos)
      e.note("this looks like PDDL; PDDL domains are read by the PDDL parser (t2r detects them by '(define')");
    return std::move(m_diags);
  }
  advance();
  auto n = name("the domain's name after 'domain'");
  if (!n || !end_of_line("the domain's name")) return std::move(m_diags);
  d.name = *n;
  while (!at(TokenKind::End)) {
    bool ok = true;
    std::size_t start = m_pos;
    if (!cur().line_start) {
      ok = end_of_line("the statement");
    } else if (at_line_keyword("domain")) {
      m_diags.error("E126", "a domain file has one 'domain' line", range(cur()))
          .note("the domain is named here", d.name.range);
      ok = false;
    } else if (at_line_keyword("category")) {
      advance();
      while (ok) {
        auto c = name("a category name");
        if (!c) {
          ok = false;
          break;
        }
        d.type_statements.push_back({false, d.categories.size()});
        d.categories.push_back(*c);
        if (!at(TokenKind::Comma)) break;
        advance();
      }
      ok = ok && end_of_line("the category");
    } else if (at_line_keyword("constant")) {
      advance();
      while (ok) {
        auto c = name("a constant name");
        std::optional<Name> t;
        ok = c && expect(TokenKind::Colon, "':' and the constant's type (constant Robot1: Robot)") &&
             (t = name("a type"));
        if (!ok) break;
        d.constants.push_back({*c, *t});
        if (!at(TokenKind::Comma)) break;
        advance();
      }
      ok = ok && end_of_line("the constant");
    } else if (at_line_keyword("predicate")) {
      advance();
      PredicateAst p;
      auto pn = name("a predicate name");
      ok = pn.has_value();
      if (ok) p.name = *pn;
      if (ok && at(TokenKind::LParen) && !cur().line_start) {
        advance();
        ListScope list(m_list_depth);
        ok = typed_names(p.params, TokenKind::RParen) && expect(TokenKind::RParen, "',' or ')' after the parameter");
      }
      ok = ok && end_of_line("the predicate");
      if (ok) d.predicates.push_back(std::move(p));
    } else if (at_line_keyword("operation")) {
      ok = operation(d);
      if (!ok) continue;  // operation() has recovered already
    } else if (at_line_keyword("requires") || at_line_keyword("effects") || at_line_keyword("cost")) {
      m_diags.error("E126",
                    fmt::format("'{}' is a clause of an operation; write it below 'operation NAME(...)'", cur().text),
                    range(cur()));
      ok = false;
    } else if (at(TokenKind::Identifier) && peek().kind == TokenKind::Equals && !peek().line_start) {
      ok = group_line(d);
    } else if (at(TokenKind::Identifier) && peek().kind == TokenKind::LParen && !peek().line_start) {
      ok = declaration_line(d);
    } else {
      ok = fail(
          "a statement ('Group = {...}', 'Group(Operation, ...)', 'category', 'constant', 'predicate' or "
          "'operation')");
    }
    if (!ok) {
      // The error may be at the first token of a later line (a list left open): that line is a statement of its own.
      if (m_pos == start || !cur().line_start) skip_line();
      while (clause_continues()) skip_line();
    }
  }
  if (m_diags.has_errors()) return std::move(m_diags);
  return d;
}

// ---------------------------------------------------------------------------------------------------------------
// Task files.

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
      while (ok && task_continues()) {
        auto o = name("an object name");
        if (!o) {
          ok = false;
          break;
        }
        ObjectAst obj{*o, std::nullopt};
        if (at(TokenKind::Colon) && !cur().line_start) {
          advance();
          auto ty = name("the object's category after ':'");
          if (!ty) {
            ok = false;
            break;
          }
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

}  // namespace
}  // namespace native

std::string_view implied_category(std::string_view name) {
  std::size_t us = name.rfind('_');
  if (us == std::string_view::npos || us == 0 || us + 1 == name.size()) return name;
  for (std::size_t i = us + 1; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return name;
  }
  return name.substr(0, us);
}

bool is_reserved_word(std::string_view word) { return native::contains(native::k_reserved, word); }

bool is_line_keyword(std::string_view word) {
  using native::contains;
  return contains(native::k_domain_statements, word) || contains(native::k_task_sections, word) ||
         contains(native::k_interference_props, word);
}

domain::Expected<domain::DomainPtr> parse_native_domain(const SourceFilePtr& file) {
  LexResult lx = lex_native(file);
  Diagnostics diags = std::move(lx.diagnostics);
  native::Parser p(file, std::move(lx.tokens), diags);
  auto ast = p.domain_file();
  if (!ast) return std::move(ast.diagnostics());
  if (diags.has_errors()) return diags;
  return native::resolve_domain(ast.value(), file);
}

domain::Expected<domain::TaskPtr> parse_native_task(const SourceFilePtr& file, const domain::DomainPtr& dom) {
  LexResult lx = lex_native(file);
  Diagnostics diags = std::move(lx.diagnostics);
  native::Parser p(file, std::move(lx.tokens), diags);
  auto ast = p.task_file();
  if (!ast) return std::move(ast.diagnostics());
  if (diags.has_errors()) return diags;
  return native::resolve_task(ast.value(), file, dom);
}

}  // namespace t2r::translators
