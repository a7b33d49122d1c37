#include "t2r/translators/native_parser.hpp"

#include <optional>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "native_ast.hpp"
#include "native_parse.hpp"
#include "t2r/translators/native_lexer.hpp"

namespace t2r::translators {

using domain::Diagnostics;
using domain::SourceFilePtr;

namespace native {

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
