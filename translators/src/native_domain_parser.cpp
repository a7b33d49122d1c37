// The domain grammar: the statements of a .t2r file (docs/language.md), read into a DomainAst.
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "native_parse.hpp"

namespace t2r::translators::native {

bool Parser::category_line(DomainAst& d) {
  advance();  // 'category'
  while (true) {
    auto c = name("a category name");
    if (!c) return false;
    d.type_statements.push_back({false, d.categories.size()});
    d.categories.push_back(*c);
    if (!at(TokenKind::Comma)) break;
    advance();
  }
  return end_of_line("the category");
}

bool Parser::constant_line(DomainAst& d) {
  advance();  // 'constant'
  while (true) {
    auto c = name("a constant name");
    std::optional<Name> t;
    const bool ok =
        c && expect(TokenKind::Colon, "':' and the constant's type (constant Robot1: Robot)") && (t = name("a type"));
    if (!ok) return false;
    d.constants.push_back({*c, *t});
    if (!at(TokenKind::Comma)) break;
    advance();
  }
  return end_of_line("the constant");
}

bool Parser::predicate_line(DomainAst& d) {
  advance();  // 'predicate'
  PredicateAst p;
  auto pn = name("a predicate name");
  if (!pn) return false;
  p.name = *pn;
  bool ok = true;
  if (at(TokenKind::LParen) && !cur().line_start) {
    advance();
    ListScope list(m_list_depth);
    ok = typed_names(p.params, TokenKind::RParen) && expect(TokenKind::RParen, "',' or ')' after the parameter");
  }
  ok = ok && end_of_line("the predicate");
  if (ok) d.predicates.push_back(std::move(p));
  return ok;
}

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
      ok = category_line(d);
    } else if (at_line_keyword("constant")) {
      ok = constant_line(d);
    } else if (at_line_keyword("predicate")) {
      ok = predicate_line(d);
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

}  // namespace t2r::translators::native
