// The lexer shared by the native domain (.t2r) and task (.task) languages.
//
// Overview: `lex_native` turns a SourceFile into tokens with byte ranges. The languages are line-oriented, so each
// token records whether it is the first on its line and its column; there are no newline tokens. `#` starts a comment
// that runs to the end of the line. Lexical errors (E120 unexpected character, E121 unterminated string, E124 number
// out of range) are collected, not thrown; the offending characters are skipped so that lexing always finishes.
//
//   auto file = t2r::domain::make_source("k.t2r", "domain kitchen\nFruit = {Apple, Pear}\n");
//   t2r::translators::LexResult lx = t2r::translators::lex_native(file);
//   // lx.tokens: domain kitchen Fruit = { Apple , Pear } <end>
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"

namespace t2r::translators {

enum class TokenKind : std::uint8_t {
  Identifier,  // [A-Za-z_][A-Za-z0-9_-]*
  Number,      // [0-9]+
  String,      // "..." with \" \\ \n escapes, on one line
  LBrace,
  RBrace,
  LParen,
  RParen,
  Comma,
  Colon,
  Equals,     // =
  NotEquals,  // !=
  End,        // end of input (its range is empty, at the end of the text)
};

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;               // the source spelling (for String: with the quotes)
  std::string value;                   // String: the unescaped contents
  std::uint64_t number = 0;            // Number: its value
  std::uint32_t begin = 0, end = 0;    // byte range in the file
  std::uint32_t line = 0, column = 0;  // 1-based position of `begin`
  bool line_start = false;             // first token on its line
};

struct LexResult {
  domain::SourceFilePtr file;  // keeps the text the tokens' views point into alive
  std::vector<Token> tokens;   // always ends with an End token
  domain::Diagnostics diagnostics;
};

LexResult lex_native(const domain::SourceFilePtr& file);

// "identifier 'Apple'", "'{'", "end of file": how a token is named in "expected X, found Y" messages.
std::string describe(const Token& t);
const char* token_kind_name(TokenKind k);

// Can `name` be written as a native identifier (so the printer can emit it verbatim)?
bool is_native_identifier(std::string_view name);

}  // namespace t2r::translators
