// A scene's E160 in the words nlohmann's parser used for it, so that the messages and positions of the scene reader
// stay what they were when it parsed with nlohmann (docs and users quote them). The JSON reader (json_source.hpp) has
// found the error and read the tree before it; nlohmann's lexer is replayed only from the token the error is in, which
// is where the two can differ: nlohmann reads a number or a literal by its grammar, so `1.2.3` is the number 1.2 and
// then a bad '.', where the JSON reader sees one bad word. Its "last read" is the text since the start of the last
// string or number, and its position counts the bytes read, the end of the text as one more.
#include <cmath>
#include <cstdlib>
#include <initializer_list>

#include <fmt/format.h>

#include "scene_reading.hpp"

namespace t2r::translators::scene_reading {

namespace {

using json::ErrorKind;
using json::SyntaxError;
using json::Value;

constexpr int end_of_text = -1;

enum class Token {
  BeginArray,
  EndArray,
  BeginObject,
  EndObject,
  Colon,
  Comma,
  String,
  Number,
  True,
  False,
  Null,
  End,
  Error,
  LiteralOrValue
};

const char* token_name(Token t) {
  switch (t) {
    case Token::BeginArray: return "'['";
    case Token::EndArray: return "']'";
    case Token::BeginObject: return "'{'";
    case Token::EndObject: return "'}'";
    case Token::Colon: return "':'";
    case Token::Comma: return "','";
    case Token::String: return "string literal";
    case Token::Number: return "number literal";
    case Token::True: return "true literal";
    case Token::False: return "false literal";
    case Token::Null: return "null literal";
    case Token::End: return "end of input";
    case Token::Error: return "<parse error>";
    case Token::LiteralOrValue: return "'[', '{', or a literal";
  }
  return "<uninitialized>";
}

std::string control_character_message(int c) {
  static constexpr const char* names[32] = {"NUL", "SOH", "STX", "ETX", "EOT", "ENQ", "ACK", "BEL", "BS",  "HT",  "LF",
                                            "VT",  "FF",  "CR",  "SO",  "SI",  "DLE", "DC1", "DC2", "DC3", "DC4", "NAK",
                                            "SYN", "ETB", "CAN", "EM",  "SUB", "ESC", "FS",  "GS",  "RS",  "US"};
  const char* shorter = c == 0x08 ? "b" : c == 0x09 ? "t" : c == 0x0A ? "n" : c == 0x0C ? "f" : c == 0x0D ? "r" : "";
  return fmt::format("invalid string: control character U+{0:04X} ({1}) must be escaped to \\u{0:04X}{2}", c, names[c],
                     *shorter ? fmt::format(" or \\{}", shorter) : "");
}

// nlohmann's lexer, from one byte of the text on.
class Lexer {
 public:
  Lexer(std::string_view text, std::size_t from, std::size_t last_read_from)
      : m_t(text), m_pos(from), m_reset(last_read_from) {}

  Token scan() {
    if (m_pos == 0 && !skip_bom()) return fail("invalid BOM; must be 0xEF 0xBB 0xBF if given");
    do {
      get();
    } while (m_c == ' ' || m_c == '\t' || m_c == '\n' || m_c == '\r');
    switch (m_c) {
      case '[': return Token::BeginArray;
      case ']': return Token::EndArray;
      case '{': return Token::BeginObject;
      case '}': return Token::EndObject;
      case ':': return Token::Colon;
      case ',': return Token::Comma;
      case 't': return literal("true", Token::True);
      case 'f': return literal("false", Token::False);
      case 'n': return literal("null", Token::Null);
      case '"': return string();
      case 0:
      case end_of_text: return Token::End;
      default: return m_c == '-' || (m_c >= '0' && m_c <= '9') ? number() : fail("invalid literal");
    }
  }

  // The byte an error points at: the last one read.
  std::uint32_t at() const { return static_cast<std::uint32_t>(std::min(m_pos == 0 ? 0 : m_pos - 1, m_t.size())); }
  const std::string& error() const { return m_error; }
  // The text since the start of the last string or number, control characters written <U+XXXX>.
  std::string last_read() const {
    std::string out;
    for (char c : m_t.substr(m_reset, std::min(m_pos, m_t.size()) - m_reset)) {
      if (static_cast<unsigned char>(c) <= 0x1F)
        out += fmt::format("<U+{:04X}>", static_cast<unsigned char>(c));
      else
        out += c;
    }
    return out;
  }
  bool number_overflows() const {
    const std::string number(m_t.substr(m_reset, m_pos - m_reset));
    return !std::isfinite(std::strtod(number.c_str(), nullptr));
  }

 private:
  int get() {
    m_c = m_pos < m_t.size() ? static_cast<unsigned char>(m_t[m_pos]) : end_of_text;
    ++m_pos;
    return m_c;
  }
  void unget() { --m_pos; }
  Token fail(const char* message) {
    m_error = message;
    return Token::Error;
  }
  bool is_digit() const { return m_c >= '0' && m_c <= '9'; }

  bool skip_bom() {
    if (get() == 0xEF) return get() == 0xBB && get() == 0xBF;
    unget();
    return true;
  }

  Token literal(std::string_view word, Token type) {
    for (std::size_t i = 1; i < word.size(); ++i) {
      if (get() != static_cast<unsigned char>(word[i])) return fail("invalid literal");
    }
    return type;
  }

  Token string() {
    m_reset = m_pos - 1;
    for (;;) {
      get();
      if (m_c == end_of_text) return fail("invalid string: missing closing quote");
      if (m_c == '"') return Token::String;
      if (m_c == '\\') {
        if (!escape()) return Token::Error;
      } else if (m_c < 0x20) {
        m_error = control_character_message(m_c);
        return Token::Error;
      } else if (m_c >= 0x80 && !utf8()) {
        return fail("invalid string: ill-formed UTF-8 byte");
      }
    }
  }

  bool escape() {
    switch (get()) {
      case '"':
      case '\\':
      case '/':
      case 'b':
      case 'f':
      case 'n':
      case 'r':
      case 't': return true;
      case 'u': break;
      default: fail("invalid string: forbidden character after backslash"); return false;
    }
    const int first = codepoint();
    if (first < 0) return false;
    if (first >= 0xDC00 && first <= 0xDFFF) {
      fail("invalid string: surrogate U+DC00..U+DFFF must follow U+D800..U+DBFF");
      return false;
    }
    if (first < 0xD800 || first > 0xDBFF) return true;
    const char* unpaired = "invalid string: surrogate U+D800..U+DBFF must be followed by U+DC00..U+DFFF";
    if (get() != '\\' || get() != 'u') {
      fail(unpaired);
      return false;
    }
    const int second = codepoint();
    if (second < 0) return false;
    if (second < 0xDC00 || second > 0xDFFF) {
      fail(unpaired);
      return false;
    }
    return true;
  }

  int codepoint() {
    int cp = 0;
    for (int k = 0; k < 4; ++k) {
      get();
      const int d = is_digit()                 ? m_c - '0'
                    : m_c >= 'A' && m_c <= 'F' ? m_c - 'A' + 10
                    : m_c >= 'a' && m_c <= 'f' ? m_c - 'a' + 10
                                               : -1;
      if (d < 0) {
        fail("invalid string: '\\u' must be followed by 4 hex digits");
        return -1;
      }
      cp = cp * 16 + d;
    }
    return cp;
  }

  // At a byte of 0x80 or more: the rest of its sequence, byte by byte as nlohmann checks it.
  bool utf8() {
    auto in = [&](std::initializer_list<int> ranges) {
      for (auto r = ranges.begin(); r != ranges.end(); r += 2) {
        get();
        if (m_c < r[0] || m_c > r[1]) return false;
      }
      return true;
    };
    const int b = m_c;
    if (b >= 0xC2 && b <= 0xDF) return in({0x80, 0xBF});
    if (b == 0xE0) return in({0xA0, 0xBF, 0x80, 0xBF});
    if ((b >= 0xE1 && b <= 0xEC) || b == 0xEE || b == 0xEF) return in({0x80, 0xBF, 0x80, 0xBF});
    if (b == 0xED) return in({0x80, 0x9F, 0x80, 0xBF});
    if (b == 0xF0) return in({0x90, 0xBF, 0x80, 0xBF, 0x80, 0xBF});
    if (b >= 0xF1 && b <= 0xF3) return in({0x80, 0xBF, 0x80, 0xBF, 0x80, 0xBF});
    if (b == 0xF4) return in({0x80, 0x8F, 0x80, 0xBF, 0x80, 0xBF});
    return false;
  }

  // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?, ended by the first byte that cannot continue it.
  Token number() {
    m_reset = m_pos - 1;
    if (m_c == '-' && (get(), !is_digit())) return fail("invalid number; expected digit after '-'");
    if (m_c != '0') {
      while (get(), is_digit()) {
      }
    } else {
      get();
    }
    if (m_c == '.') {
      if (get(), !is_digit()) return fail("invalid number; expected digit after '.'");
      while (get(), is_digit()) {
      }
    }
    if (m_c == 'e' || m_c == 'E') {
      get();
      if (m_c == '+' || m_c == '-') {
        if (get(), !is_digit()) return fail("invalid number; expected digit after exponent sign");
      } else if (!is_digit()) {
        return fail("invalid number; expected '+', '-', or digit after exponent");
      }
      while (get(), is_digit()) {
      }
    }
    unget();
    return Token::Number;
  }

  std::string_view m_t;
  std::size_t m_pos;    // the bytes read, the end of the text counted at each read of it
  std::size_t m_reset;  // where "last read" starts
  int m_c = end_of_text;
  std::string m_error;
};

// Where nlohmann's parser was when it met the token the error is in.
enum class Expecting { Value, Key, Colon, CommaOrClose };

// The array or object the error interrupted, innermost; null outside of any.
const Value* open_container(const json::Document& doc) {
  if (!doc.root || doc.root->complete) return nullptr;
  const Value* open = &*doc.root;
  while (!open->items.empty() && !open->items.back().complete) open = &open->items.back();
  return open;
}

Expecting expecting(const json::Document& doc, const SyntaxError& e) {
  switch (e.kind) {
    case ErrorKind::ExpectedKey: return Expecting::Key;
    case ErrorKind::ExpectedColon: return Expecting::Colon;
    case ErrorKind::ExpectedCommaOrClose:
    case ErrorKind::TrailingText: return Expecting::CommaOrClose;
    default: break;
  }
  const Value* open = open_container(doc);
  // A key that failed was not kept; the key of a value that failed was.
  if (json::is_string_error(e.kind) && open && open->is_object() && open->keys.size() == open->items.size())
    return Expecting::Key;
  return Expecting::Value;
}

// The start of the last string or number (value or key) before `before`: where nlohmann's "last read" begins.
void last_token_start(const Value& v, std::uint32_t before, std::uint32_t& start) {
  if ((v.is_string() || v.is_number()) && v.begin < before) start = std::max(start, v.begin);
  for (const auto& k : v.keys) {
    if (k.begin < before) start = std::max(start, k.begin);
  }
  for (const auto& item : v.items) last_token_start(item, before, start);
}

// The first number, in the order of the text, that a double cannot hold: nlohmann refused it.
const Value* first_overflow(const Value& v) {
  if (v.is_number()) return std::isfinite(v.number()) ? nullptr : &v;
  for (const auto& item : v.items) {
    if (const Value* o = first_overflow(item)) return o;
  }
  return nullptr;
}

SyntaxMessage overflow(std::uint32_t at, const std::string& number) {
  return {at, fmt::format("[json.exception.out_of_range.406] number overflow parsing '{}'", number)};
}

}  // namespace

std::optional<SyntaxMessage> syntax_error(const json::Document& doc, std::string_view text) {
  if (doc.root) {
    if (const Value* o = first_overflow(*doc.root))
      return overflow(o->end - 1, std::string(text.substr(o->begin, o->end - o->begin)));
  }
  if (!doc.error || doc.error->kind == ErrorKind::TooDeep) return std::nullopt;
  const SyntaxError& e = *doc.error;
  std::uint32_t last_read_from = 0;
  if (doc.root) last_token_start(*doc.root, e.token, last_read_from);
  Lexer lexer(text, e.token, last_read_from);
  Token t = lexer.scan();
  Expecting state = expecting(doc, e);
  if (state == Expecting::Value) {
    if (t == Token::Number && lexer.number_overflows()) return overflow(lexer.at(), lexer.last_read());
    // A number or literal that the JSON reader saw as the start of a longer bad word: the value ends here, and the
    // rest of the word is the next token.
    if (t == Token::Number || t == Token::True || t == Token::False || t == Token::Null || t == Token::String) {
      state = Expecting::CommaOrClose;
      t = lexer.scan();
    }
  }
  auto words = [&](const char* context, std::optional<Token> expected) {
    std::string found = t == Token::Error ? fmt::format("{}; last read: '{}'", lexer.error(), lexer.last_read())
                                          : fmt::format("unexpected {}", token_name(t));
    std::string tail = expected ? fmt::format("; expected {}", token_name(*expected)) : "";
    return SyntaxMessage{lexer.at(), fmt::format("syntax error while parsing {} - {}{}", context, found, tail)};
  };
  switch (state) {
    case Expecting::Value:
      return t == Token::Error ? words("value", std::nullopt) : words("value", Token::LiteralOrValue);
    case Expecting::Key: return words("object key", Token::String);
    case Expecting::Colon: return words("object separator", Token::Colon);
    case Expecting::CommaOrClose:
      if (e.container == Value::Kind::Array) return words("array", Token::EndArray);
      if (e.container == Value::Kind::Object) return words("object", Token::EndObject);
      return words("value", Token::End);
  }
  return SyntaxMessage{e.at, json::message(e, text)};
}

}  // namespace t2r::translators::scene_reading
