#include "t2r/translators/native_lexer.hpp"

#include <fmt/format.h>

namespace t2r::translators {

namespace {

bool ident_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool ident_char(char c) { return ident_start(c) || (c >= '0' && c <= '9') || c == '-'; }
bool digit(char c) { return c >= '0' && c <= '9'; }

std::string printable(char c) {
  auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return fmt::format("'{}'", c);
  return fmt::format("byte 0x{:02X}", u);
}

}  // namespace

LexResult lex_native(const domain::SourceFilePtr& file) {
  LexResult out;
  out.file = file;
  const std::string& s = file->text();
  const auto n = static_cast<std::uint32_t>(s.size());
  std::uint32_t i = 0, line = 1, line_begin = 0;
  bool at_line_start = true;
  auto range = [&](std::uint32_t b, std::uint32_t e) { return domain::SourceRange{file, b, e}; };
  auto push = [&](TokenKind k, std::uint32_t b, std::uint32_t e) -> Token& {
    Token t;
    t.kind = k;
    t.text = std::string_view(s).substr(b, e - b);
    t.begin = b;
    t.end = e;
    t.line = line;
    t.column = b - line_begin + 1;
    t.line_start = at_line_start;
    at_line_start = false;
    out.tokens.push_back(std::move(t));
    return out.tokens.back();
  };
  while (i < n) {
    char c = s[i];
    if (c == '\n') {
      ++i;
      ++line;
      line_begin = i;
      at_line_start = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (c == '#') {
      while (i < n && s[i] != '\n') ++i;
      continue;
    }
    std::uint32_t b = i;
    if (ident_start(c)) {
      while (i < n && ident_char(s[i])) ++i;
      push(TokenKind::Identifier, b, i);
      continue;
    }
    if (digit(c)) {
      while (i < n && digit(s[i])) ++i;
      std::uint64_t v = 0;
      bool overflow = false;
      for (std::uint32_t k = b; k < i; ++k) {
        if (v > (UINT32_MAX - static_cast<std::uint64_t>(s[k] - '0')) / 10) overflow = true;
        if (!overflow) v = v * 10 + static_cast<std::uint64_t>(s[k] - '0');
      }
      if (overflow)
        out.diagnostics.error(
            "E124", fmt::format("number '{}' is too large (at most {})", s.substr(b, i - b), UINT32_MAX), range(b, i));
      if (i < n && ident_start(s[i])) {
        // `2apples`: a name cannot start with a digit; report once and skip the whole word.
        while (i < n && ident_char(s[i])) ++i;
        out.diagnostics.error("E120",
                              fmt::format("'{}' is not a name: names start with a letter or '_'", s.substr(b, i - b)),
                              range(b, i));
        continue;
      }
      push(TokenKind::Number, b, i).number = overflow ? 0 : v;
      continue;
    }
    if (c == '"') {
      std::string value;
      ++i;
      bool closed = false;
      while (i < n && s[i] != '\n') {
        if (s[i] == '"') {
          closed = true;
          ++i;
          break;
        }
        if (s[i] == '\\' && i + 1 < n && s[i + 1] != '\n') {
          char e = s[i + 1];
          if (e == 'n')
            value += '\n';
          else if (e == '"' || e == '\\')
            value += e;
          else
            out.diagnostics.error("E121", fmt::format("unknown escape '\\{}' in string (use \\\" \\\\ or \\n)", e),
                                  range(i, i + 2));
          i += 2;
          continue;
        }
        value += s[i++];
      }
      if (!closed) {
        out.diagnostics.error("E121", "unterminated string: a string must end with '\"' on the same line",
                              range(b, b + 1));
        continue;
      }
      push(TokenKind::String, b, i).value = std::move(value);
      continue;
    }
    TokenKind k = TokenKind::End;
    std::uint32_t len = 1;
    switch (c) {
      case '{': k = TokenKind::LBrace; break;
      case '}': k = TokenKind::RBrace; break;
      case '(': k = TokenKind::LParen; break;
      case ')': k = TokenKind::RParen; break;
      case ',': k = TokenKind::Comma; break;
      case ':': k = TokenKind::Colon; break;
      case '=': k = TokenKind::Equals; break;
      case '!':
        if (i + 1 < n && s[i + 1] == '=') {
          k = TokenKind::NotEquals;
          len = 2;
        }
        break;
      default: break;
    }
    if (k == TokenKind::End) {
      // Skip a whole run of bytes that cannot start a token, reporting it once.
      while (i < n && !ident_start(s[i]) && !digit(s[i]) &&
             std::string_view("{}(),:=\"# \t\r\n").find(s[i]) == std::string_view::npos)
        ++i;
      if (i == b) ++i;
      out.diagnostics.error("E120", fmt::format("unexpected character {}", printable(s[b])), range(b, i));
      continue;
    }
    i += len;
    push(k, b, i);
  }
  Token end;
  end.kind = TokenKind::End;
  end.begin = end.end = n;
  end.line = line;
  end.column = n - line_begin + 1;
  end.line_start = true;
  out.tokens.push_back(end);
  return out;
}

const char* token_kind_name(TokenKind k) {
  switch (k) {
    case TokenKind::Identifier: return "a name";
    case TokenKind::Number: return "a number";
    case TokenKind::String: return "a string";
    case TokenKind::LBrace: return "'{'";
    case TokenKind::RBrace: return "'}'";
    case TokenKind::LParen: return "'('";
    case TokenKind::RParen: return "')'";
    case TokenKind::Comma: return "','";
    case TokenKind::Colon: return "':'";
    case TokenKind::Equals: return "'='";
    case TokenKind::NotEquals: return "'!='";
    case TokenKind::End: return "end of file";
  }
  return "?";
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::Identifier: return fmt::format("'{}'", t.text);
    case TokenKind::Number: return fmt::format("number {}", t.text);
    case TokenKind::String: return "a string";
    default: return token_kind_name(t.kind);
  }
}

bool is_native_identifier(std::string_view name) {
  if (name.empty() || !ident_start(name[0])) return false;
  for (char c : name) {
    if (!ident_char(c)) return false;
  }
  return true;
}

}  // namespace t2r::translators
