#include "json_source.hpp"

#include <algorithm>
#include <cstdlib>
#include <unordered_map>

#include <fmt/format.h>

#include "t2r/domain/text.hpp"

namespace t2r::translators::json {

namespace {

using u32 = std::uint32_t;

bool is_ws(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
// The bytes of a literal or number, read as one word so that `tru` or `1.2.3` is one bad token, not a good one
// followed by garbage.
bool is_word(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || is_digit(c) || c == '-' || c == '+' || c == '.';
}

// -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
bool is_number(std::string_view w) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < w.size() && is_digit(w[i])) ++i;
    return i > from;
  };
  if (i < w.size() && w[i] == '-') ++i;
  if (i < w.size() && w[i] == '0') {
    ++i;
  } else if (!digits()) {
    return false;
  }
  if (i < w.size() && w[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
    ++i;
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == w.size();
}

int hex_digit(char c) {
  if (is_digit(c)) return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Reads without recursion: the open arrays and objects are a stack, each pushed into its parent as soon as it opens,
// so that when an error stops the reading the tree up to it is already in place.
class Parser {
 public:
  Parser(std::string_view text, u32 begin, u32 end) : m_t(text.substr(0, end)), m_i(begin) {}

  Document run(Rest rest) {
    Document doc;
    doc.root.emplace();
    if (!value(*doc.root)) {
      doc.root.reset();
    } else {
      members();
      if (!m_error && rest == Rest::Refused) {
        skip_ws();
        if (m_i < m_t.size()) fail(ErrorKind::TrailingText, m_i, m_i);
      }
    }
    doc.error = m_error;
    return doc;
  }

 private:
  enum class Next { FirstOrClose, Member, CommaOrClose };
  struct Frame {
    Value* value;
    Next next;
  };

  u32 pos() const { return static_cast<u32>(m_i); }
  void skip_ws() {
    while (m_i < m_t.size() && is_ws(m_t[m_i])) ++m_i;
  }

  bool fail(ErrorKind kind, std::size_t at, std::size_t token) {
    m_error = SyntaxError{kind, static_cast<u32>(at), static_cast<u32>(token),
                          m_stack.empty() ? Value::Kind::Null : m_stack.back().value->kind};
    for (auto& f : m_stack) f.value->end = static_cast<u32>(at);
    return false;
  }

  // A scalar, or the opening of an array or object (then pushed, to be filled by members()).
  bool value(Value& out) {
    skip_ws();
    out.begin = pos();
    if (m_i >= m_t.size()) return fail(ErrorKind::ExpectedValue, m_i, m_i);
    const char c = m_t[m_i];
    if (c == '"') {
      out.kind = Value::Kind::String;
      return string(out.text, out.escaped, out.end);
    }
    if (c == '[' || c == '{') {
      if (m_stack.size() >= static_cast<std::size_t>(max_depth)) return fail(ErrorKind::TooDeep, m_i, m_i);
      out.kind = c == '[' ? Value::Kind::Array : Value::Kind::Object;
      out.complete = false;
      ++m_i;
      m_stack.push_back({&out, Next::FirstOrClose});
      return true;
    }
    return literal(out);
  }

  bool literal(Value& out) {
    const std::size_t b = m_i;
    while (m_i < m_t.size() && is_word(m_t[m_i])) ++m_i;
    const std::string_view w = m_t.substr(b, m_i - b);
    if (w.empty()) return fail(ErrorKind::ExpectedValue, b, b);
    if (w == "true" || w == "false") {
      out.kind = Value::Kind::Bool;
      out.boolean = w == "true";
    } else if (w == "null") {
      out.kind = Value::Kind::Null;
    } else if (is_number(w)) {
      out.kind = Value::Kind::Number;
      out.text = std::string(w);
    } else {
      m_i = b;
      return fail(ErrorKind::InvalidLiteral, b, b);
    }
    out.end = pos();
    return true;
  }

  // The members of the open arrays and objects, until the stack is empty or an error.
  void members() {
    while (!m_stack.empty()) {
      Frame& f = m_stack.back();
      Value& c = *f.value;
      const char close = c.is_object() ? '}' : ']';
      skip_ws();
      if (f.next == Next::CommaOrClose || f.next == Next::FirstOrClose) {
        if (m_i < m_t.size() && m_t[m_i] == close) {
          c.end = static_cast<u32>(++m_i);
          c.complete = true;
          m_stack.pop_back();
          continue;
        }
        if (f.next == Next::CommaOrClose) {
          if (m_i >= m_t.size() || m_t[m_i] != ',') {
            fail(ErrorKind::ExpectedCommaOrClose, m_i, m_i);
            return;
          }
          ++m_i;
          f.next = Next::Member;
          continue;
        }
      }
      if (c.is_object() && !key(c)) return;
      f.next = Next::CommaOrClose;  // before value(), which may push and move `f`
      c.items.emplace_back();
      if (!value(c.items.back())) {
        c.items.pop_back();
        return;
      }
    }
  }

  bool key(Value& object) {
    skip_ws();
    if (m_i >= m_t.size() || m_t[m_i] != '"') return fail(ErrorKind::ExpectedKey, m_i, m_i);
    Key k;
    k.begin = pos();
    bool escaped = false;
    if (!string(k.name, escaped, k.end)) return false;
    object.keys.push_back(std::move(k));
    skip_ws();
    if (m_i >= m_t.size() || m_t[m_i] != ':') return fail(ErrorKind::ExpectedColon, m_i, m_i);
    ++m_i;
    return true;
  }

  // At the opening quote; `end` is set just past the closing one.
  bool string(std::string& out, bool& escaped, u32& end) {
    const std::size_t quote = m_i++;
    for (;;) {
      const std::size_t run = m_i;
      while (m_i < m_t.size()) {
        const auto u = static_cast<unsigned char>(m_t[m_i]);
        if (u < 0x20 || u >= 0x80 || u == '"' || u == '\\') break;
        ++m_i;
      }
      out.append(m_t.substr(run, m_i - run));
      if (m_i >= m_t.size()) return fail(ErrorKind::UnclosedString, m_i, quote);
      const auto u = static_cast<unsigned char>(m_t[m_i]);
      if (u == '"') break;
      if (u < 0x20) return fail(ErrorKind::ControlCharacter, m_i, quote);
      if (u == '\\') {
        escaped = true;
        if (!escape(out, quote)) return false;
        continue;
      }
      const std::size_t n = domain::utf8_sequence_length(m_t, m_i);
      if (n == 0) return fail(ErrorKind::InvalidUtf8, m_i, quote);
      out.append(m_t.substr(m_i, n));
      m_i += n;
    }
    end = static_cast<u32>(++m_i);
    return true;
  }

  // At the backslash.
  bool escape(std::string& out, std::size_t quote) {
    const std::size_t backslash = m_i;
    if (m_i + 1 >= m_t.size()) return fail(ErrorKind::UnclosedString, m_t.size(), quote);
    const char e = m_t[m_i + 1];
    m_i += 2;
    switch (e) {
      case '"': out += '"'; return true;
      case '\\': out += '\\'; return true;
      case '/': out += '/'; return true;
      case 'b': out += '\b'; return true;
      case 'f': out += '\f'; return true;
      case 'n': out += '\n'; return true;
      case 'r': out += '\r'; return true;
      case 't': out += '\t'; return true;
      case 'u': break;
      default: return fail(ErrorKind::InvalidEscape, m_i - 1, quote);
    }
    std::uint32_t cp = 0;
    if (!hex4(cp, quote)) return false;
    if (cp >= 0xDC00 && cp <= 0xDFFF) return fail(ErrorKind::LoneSurrogate, backslash, quote);
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      if (m_i + 1 >= m_t.size() || m_t[m_i] != '\\' || m_t[m_i + 1] != 'u')
        return fail(ErrorKind::LoneSurrogate, backslash, quote);
      m_i += 2;
      std::uint32_t low = 0;
      if (!hex4(low, quote)) return false;
      if (low < 0xDC00 || low > 0xDFFF) return fail(ErrorKind::LoneSurrogate, backslash, quote);
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    }
    append_utf8(out, cp);
    return true;
  }

  bool hex4(std::uint32_t& cp, std::size_t quote) {
    for (int k = 0; k < 4; ++k) {
      const int d = m_i < m_t.size() ? hex_digit(m_t[m_i]) : -1;
      if (d < 0) return fail(ErrorKind::InvalidUnicodeEscape, m_i, quote);
      cp = cp * 16 + static_cast<std::uint32_t>(d);
      ++m_i;
    }
    return true;
  }

  std::string_view m_t;
  std::size_t m_i;
  std::vector<Frame> m_stack;
  std::optional<SyntaxError> m_error;
};

// How nlohmann names the token at `at`, for "unexpected ...".
std::string token_name(std::string_view text, u32 at) {
  if (at >= text.size()) return "end of input";
  const char c = text[at];
  if (c == '"') return "string literal";
  if (is_digit(c) || c == '-') return "number literal";
  std::size_t e = at;
  while (e < text.size() && is_word(text[e])) ++e;
  if (e > at) return fmt::format("'{}'", text.substr(at, std::min<std::size_t>(e - at, 40)));
  const auto u = static_cast<unsigned char>(c);
  if (u < 0x20 || u >= 0x7f) return fmt::format("<U+{:04X}>", u);
  return fmt::format("'{}'", c);
}

}  // namespace

const Value* Value::find(std::string_view key) const {
  for (std::size_t k = std::min(keys.size(), items.size()); k-- > 0;) {
    if (keys[k].name == key) return &items[k];
  }
  return nullptr;
}

double Value::number() const { return std::strtod(text.c_str(), nullptr); }

std::optional<std::uint64_t> Value::unsigned_integer() const {
  if (!is_number() || text.empty() || !std::all_of(text.begin(), text.end(), is_digit)) return std::nullopt;
  std::uint64_t v = 0;
  for (char c : text) {
    const auto d = static_cast<std::uint64_t>(c - '0');
    if (v > (UINT64_MAX - d) / 10) return std::nullopt;
    v = v * 10 + d;
  }
  return v;
}

Document parse(std::string_view text, std::uint32_t begin, std::uint32_t end, Rest rest) {
  return Parser(text, begin, std::min<std::uint32_t>(end, static_cast<std::uint32_t>(text.size()))).run(rest);
}

bool is_string_error(ErrorKind k) {
  switch (k) {
    case ErrorKind::UnclosedString:
    case ErrorKind::ControlCharacter:
    case ErrorKind::InvalidEscape:
    case ErrorKind::InvalidUnicodeEscape:
    case ErrorKind::LoneSurrogate:
    case ErrorKind::InvalidUtf8: return true;
    default: return false;
  }
}

std::string message(const SyntaxError& e, std::string_view text) {
  const std::string found = token_name(text, e.at);
  const char* literal = "'[', '{', or a literal";
  switch (e.kind) {
    case ErrorKind::ExpectedValue:
      return fmt::format("syntax error while parsing value - unexpected {}; expected {}", found, literal);
    case ErrorKind::InvalidLiteral: {
      std::size_t end = e.at;
      while (end < text.size() && end - e.at < 40 && is_word(text[end])) ++end;
      return fmt::format("syntax error while parsing value - invalid literal '{}'", text.substr(e.at, end - e.at));
    }
    case ErrorKind::ExpectedKey:
      return fmt::format("syntax error while parsing object key - unexpected {}; expected string literal", found);
    case ErrorKind::ExpectedColon:
      return fmt::format("syntax error while parsing object separator - unexpected {}; expected ':'", found);
    case ErrorKind::ExpectedCommaOrClose:
      return e.container == Value::Kind::Object
                 ? fmt::format("syntax error while parsing object - unexpected {}; expected ',' or '}}'", found)
                 : fmt::format("syntax error while parsing array - unexpected {}; expected ',' or ']'", found);
    case ErrorKind::UnclosedString: return "syntax error while parsing value - invalid string: missing closing quote";
    case ErrorKind::ControlCharacter:
      return fmt::format(
          "syntax error while parsing value - invalid string: control character U+{:04X} must be escaped",
          e.at < text.size() ? static_cast<unsigned char>(text[e.at]) : 0);
    case ErrorKind::InvalidEscape:
      return "syntax error while parsing value - invalid string: forbidden character after backslash";
    case ErrorKind::InvalidUnicodeEscape:
      return "syntax error while parsing value - invalid string: '\\u' must be followed by 4 hex digits";
    case ErrorKind::LoneSurrogate:
      return "syntax error while parsing value - invalid string: a surrogate U+D800..U+DBFF must be followed by "
             "U+DC00..U+DFFF";
    case ErrorKind::InvalidUtf8: return "syntax error while parsing value - invalid string: ill-formed UTF-8 byte";
    case ErrorKind::TooDeep: return fmt::format("arrays and objects nest deeper than {} levels", max_depth);
    case ErrorKind::TrailingText:
      return fmt::format("syntax error while parsing value - unexpected {}; expected end of input", found);
  }
  return "syntax error";
}

std::string pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

const Value* PointerIndex::member(const Value& object, const std::string& key) {
  constexpr std::size_t small = 16;  // a scan is as fast below this
  if (object.keys.size() <= small) return object.find(key);
  auto [it, fresh] = m_members.try_emplace(&object);
  if (fresh) {
    const std::size_t n = std::min(object.keys.size(), object.items.size());
    for (std::size_t k = 0; k < n; ++k) it->second[object.keys[k].name] = k;  // a later duplicate wins
  }
  auto m = it->second.find(key);
  return m == it->second.end() ? nullptr : &object.items[m->second];
}

const Value* PointerIndex::find(const Value& root, std::string_view pointer) {
  const Value* at = &root;
  std::size_t start = 0;
  while (start < pointer.size()) {
    if (pointer[start] != '/') return nullptr;
    const std::size_t slash = std::min(pointer.find('/', start + 1), pointer.size());
    const std::string_view raw = pointer.substr(start + 1, slash - start - 1);
    start = slash;
    std::string token;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] == '~' && i + 1 < raw.size() && (raw[i + 1] == '0' || raw[i + 1] == '1'))
        token += raw[++i] == '0' ? '~' : '/';
      else
        token += raw[i];
    }
    if (at->is_object()) {
      at = member(*at, token);
    } else if (at->is_array()) {
      if (token.empty() || token.size() > 18 || !std::all_of(token.begin(), token.end(), is_digit)) return nullptr;
      const std::size_t index = std::stoull(token);
      at = index < at->items.size() ? &at->items[index] : nullptr;
    } else {
      return nullptr;
    }
    if (!at) return nullptr;
  }
  return at;
}

namespace {

// Nesting is at most max_depth levels, so the walk may recurse.
void find_duplicates(const Value& v, std::string& pointer, std::vector<DuplicateKey>& out) {
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      const std::size_t length = pointer.size();
      pointer += "/" + std::to_string(i);
      find_duplicates(v.items[i], pointer, out);
      pointer.resize(length);
    }
  }
  if (!v.is_object()) return;
  std::unordered_map<std::string_view, const Key*> seen;
  for (std::size_t k = 0; k < v.keys.size(); ++k) {
    const Key& key = v.keys[k];
    const std::size_t length = pointer.size();
    pointer += "/" + pointer_token(key.name);
    auto [it, fresh] = seen.emplace(key.name, &key);
    if (!fresh) out.push_back({pointer, key.name, *it->second, key});
    if (k < v.items.size()) find_duplicates(v.items[k], pointer, out);
    pointer.resize(length);
  }
}

}  // namespace

std::vector<DuplicateKey> duplicate_keys(const Value& root) {
  std::vector<DuplicateKey> out;
  std::string pointer;
  find_duplicates(root, pointer, out);
  return out;
}

}  // namespace t2r::translators::json
