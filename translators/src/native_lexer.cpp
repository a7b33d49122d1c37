#include "t2r/translators/native_lexer.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

namespace t2r::translators {

namespace {

// The bytes that start a name, and those that continue one, in one table: the lexer looks at every byte.
enum : std::uint8_t { k_starts = 1, k_continues = 2 };

constexpr std::array<std::uint8_t, 256> name_classes() {
  std::array<std::uint8_t, 256> t{};
  for (int c = 'a'; c <= 'z'; ++c) t[static_cast<unsigned char>(c)] = k_starts | k_continues;
  for (int c = 'A'; c <= 'Z'; ++c) t[static_cast<unsigned char>(c)] = k_starts | k_continues;
  t['_'] = k_starts | k_continues;
  for (int c = '0'; c <= '9'; ++c) t[static_cast<unsigned char>(c)] = k_continues;
  t['-'] = k_continues;
  return t;
}

constexpr std::array<std::uint8_t, 256> k_name_classes = name_classes();

bool ident_start(char c) { return (k_name_classes[static_cast<unsigned char>(c)] & k_starts) != 0; }
bool ident_char(char c) { return (k_name_classes[static_cast<unsigned char>(c)] & k_continues) != 0; }
bool digit(char c) { return c >= '0' && c <= '9'; }

std::string printable(char c) {
  auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return fmt::format("'{}'", c);
  return fmt::format("byte 0x{:02X}", u);
}

// One pass over the text. Each token kind has its reader, called at the token's first byte `b`; it leaves m_i after
// what it consumed, having pushed the token or reported why there is none.
class Lexer {
 public:
  explicit Lexer(const domain::SourceFilePtr& file)
      : m_file(file), m_s(file->text()), m_n(static_cast<std::uint32_t>(m_s.size())) {
    m_out.file = file;
    // Written text has a token every few bytes: one reservation instead of a dozen reallocations, each moving every
    // token read so far (capped, so a huge file does not reserve for tokens it may not have).
    m_out.tokens.reserve(std::min<std::size_t>(m_n / 4 + 1, std::size_t{1} << 20));
  }

  LexResult run() {
    while (m_i < m_n) {
      char c = m_s[m_i];
      if (c == '\n') {
        ++m_i;
        ++m_line;
        m_line_begin = m_i;
        m_at_line_start = true;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') {
        ++m_i;
        continue;
      }
      if (c == '#') {
        while (m_i < m_n && m_s[m_i] != '\n') ++m_i;
        continue;
      }
      std::uint32_t b = m_i;
      if (ident_start(c)) {
        identifier(b);
      } else if (digit(c)) {
        number(b);
      } else if (c == '"') {
        string(b);
      } else {
        punctuation(b);
      }
    }
    Token end;
    end.kind = TokenKind::End;
    end.begin = end.end = m_n;
    end.line = m_line;
    end.column = m_n - m_line_begin + 1;
    end.line_start = true;
    m_out.tokens.push_back(end);
    return std::move(m_out);
  }

 private:
  domain::SourceRange range(std::uint32_t b, std::uint32_t e) const { return domain::SourceRange{m_file, b, e}; }

  Token& push(TokenKind k, std::uint32_t b, std::uint32_t e) {
    Token t;
    t.kind = k;
    t.text = std::string_view(m_s).substr(b, e - b);
    t.begin = b;
    t.end = e;
    t.line = m_line;
    t.column = b - m_line_begin + 1;
    t.line_start = m_at_line_start;
    m_at_line_start = false;
    m_out.tokens.push_back(std::move(t));
    return m_out.tokens.back();
  }

  void identifier(std::uint32_t b) {
    while (m_i < m_n && ident_char(m_s[m_i])) ++m_i;
    push(TokenKind::Identifier, b, m_i);
  }

  void number(std::uint32_t b) {
    while (m_i < m_n && digit(m_s[m_i])) ++m_i;
    std::uint64_t v = 0;
    bool overflow = false;
    for (std::uint32_t k = b; k < m_i; ++k) {
      if (v > (UINT32_MAX - static_cast<std::uint64_t>(m_s[k] - '0')) / 10) overflow = true;
      if (!overflow) v = v * 10 + static_cast<std::uint64_t>(m_s[k] - '0');
    }
    if (overflow)
      m_out.diagnostics.error("E124",
                              fmt::format("number '{}' is too large (at most {})", m_s.substr(b, m_i - b), UINT32_MAX),
                              range(b, m_i));
    if (m_i < m_n && ident_start(m_s[m_i])) {
      // `2apples`: a name cannot start with a digit; report once and skip the whole word.
      while (m_i < m_n && ident_char(m_s[m_i])) ++m_i;
      m_out.diagnostics.error(
          "E120", fmt::format("'{}' is not a name: names start with a letter or '_'", m_s.substr(b, m_i - b)),
          range(b, m_i));
      return;
    }
    push(TokenKind::Number, b, m_i).number = overflow ? 0 : v;
  }

  void string(std::uint32_t b) {
    std::string value;
    ++m_i;
    bool closed = false;
    while (m_i < m_n && m_s[m_i] != '\n') {
      if (m_s[m_i] == '"') {
        closed = true;
        ++m_i;
        break;
      }
      if (m_s[m_i] == '\\' && m_i + 1 < m_n && m_s[m_i + 1] != '\n') {
        char e = m_s[m_i + 1];
        if (e == 'n')
          value += '\n';
        else if (e == '"' || e == '\\')
          value += e;
        else
          m_out.diagnostics.error("E121", fmt::format("unknown escape '\\{}' in string (use \\\" \\\\ or \\n)", e),
                                  range(m_i, m_i + 2));
        m_i += 2;
        continue;
      }
      value += m_s[m_i++];
    }
    if (!closed) {
      m_out.diagnostics.error("E121", "unterminated string: a string must end with '\"' on the same line",
                              range(b, b + 1));
      return;
    }
    push(TokenKind::String, b, m_i).value = std::move(value);
  }

  void punctuation(std::uint32_t b) {
    const char c = m_s[b];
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
        if (m_i + 1 < m_n && m_s[m_i + 1] == '=') {
          k = TokenKind::NotEquals;
          len = 2;
        }
        break;
      default: break;
    }
    if (k == TokenKind::End) {
      // Skip a whole run of bytes that cannot start a token, reporting it once.
      while (m_i < m_n && !ident_start(m_s[m_i]) && !digit(m_s[m_i]) &&
             std::string_view("{}(),:=\"# \t\r\n").find(m_s[m_i]) == std::string_view::npos)
        ++m_i;
      if (m_i == b) ++m_i;
      m_out.diagnostics.error("E120", fmt::format("unexpected character {}", printable(m_s[b])), range(b, m_i));
      return;
    }
    m_i += len;
    push(k, b, m_i);
  }

  const domain::SourceFilePtr& m_file;
  const std::string& m_s;
  const std::uint32_t m_n;
  std::uint32_t m_i = 0, m_line = 1, m_line_begin = 0;
  bool m_at_line_start = true;
  LexResult m_out;
};

}  // namespace

LexResult lex_native(const domain::SourceFilePtr& file) { return Lexer(file).run(); }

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
