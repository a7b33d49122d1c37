// Private to the native reader: the token cursor and the helpers the domain grammar (native_domain_parser.cpp) and
// the task grammar (native_task_parser.cpp) share, as one Parser whose statements are member functions. Literals and
// the entry points are in native_parser.cpp.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "native_ast.hpp"
#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/translators/native_lexer.hpp"
#include "t2r/translators/native_parser.hpp"

namespace t2r::translators::native {

inline constexpr std::array<std::string_view, 4> k_reserved = {"not", "and", "forall", "when"};
inline constexpr std::array<std::string_view, 8> k_domain_statements = {
    "domain", "category", "constant", "predicate", "operation", "requires", "effects", "cost"};
inline constexpr std::array<std::string_view, 7> k_task_sections = {"task", "domain",       "directive", "objects",
                                                                    "init", "interference", "goal"};
inline constexpr std::array<std::string_view, 6> k_interference_props = {"at",   "when",   "says",
                                                                         "type", "unseen", "effects"};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& a, std::string_view w) {
  return std::find(a.begin(), a.end(), w) != a.end();
}

class Parser {
 public:
  Parser(domain::SourceFilePtr file, std::vector<Token> tokens, domain::Diagnostics& diags)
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

  // Domain statements (native_domain_parser.cpp).
  bool category_line(DomainAst& d);
  bool constant_line(DomainAst& d);
  bool predicate_line(DomainAst& d);
  bool group_line(DomainAst& d);
  bool declaration_line(DomainAst& d);
  bool operation(DomainAst& d);
  bool effects_clause(OperationAst& op);
  bool clause_continues() const {
    const Token& t = cur();
    return t.kind != TokenKind::End && t.line_start && t.column > 1 && !at_any_line_keyword(k_domain_statements);
  }

  // Task sections (native_task_parser.cpp).
  bool task_continues() const { return cur().kind != TokenKind::End && !at_any_line_keyword(k_task_sections); }
  bool object_list(TaskAst& t);
  bool interference(TaskAst& t);

  // Open brackets: lists inside () and {} must close on the line they start on.
  struct ListScope {
    explicit ListScope(int& depth) : m_depth(depth) { ++m_depth; }
    ~ListScope() { --m_depth; }
    ListScope(const ListScope&) = delete;
    ListScope& operator=(const ListScope&) = delete;
    int& m_depth;
  };

  domain::SourceFilePtr m_file;
  std::vector<Token> m_tokens;
  std::size_t m_pos = 0;
  int m_list_depth = 0;
  domain::Diagnostics& m_diags;
};

}  // namespace t2r::translators::native
