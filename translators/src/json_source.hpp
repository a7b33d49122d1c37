// The one JSON reader of the translators: JSON plan files, JSON plans inside LLM replies and scene files all read
// their text through it, so they agree on what JSON is and every value keeps its place in the file.
//
// Overview: `parse` reads RFC 8259 JSON into a tree of `Value`s, each with the byte range it covers in the text (a
// string's quotes included) and, in an object, the range of each key. Strings are decoded (every escape, `\u` with
// surrogate pairs) and must be well-formed UTF-8; arrays and objects nest at most `max_depth` levels. The first syntax
// error ends the reading, and the tree read up to it is kept: the arrays and objects it interrupted are marked
// incomplete and hold the values read before it, so a caller can judge that part as a streaming reader would have and
// word the error for where it happened. `message` words an error the way nlohmann's parser does.
//
//   auto doc = json::parse(file->text());
//   if (doc.error) return report(doc.error->at, json::message(*doc.error, file->text()));
//   if (const json::Value* name = doc.root->find("name"); name && name->is_string()) use(name->text, name->begin);
//
// Everything is a plain value; nothing refers to the text after `parse` returns except the offsets.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace t2r::translators::json {

// Deeper nesting than any plan or scene needs is refused while reading, so nothing that walks a tree recurses far.
inline constexpr int max_depth = 64;

struct Key {
  std::string name;                  // decoded
  std::uint32_t begin = 0, end = 0;  // the key string, quotes included
};

struct Value {
  enum class Kind { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;
  std::uint32_t begin = 0, end = 0;  // the value's text; a string with its quotes
  std::string text;                  // String: decoded; Number: as written
  bool boolean = false;
  bool escaped = false;      // String: holds an escape, so text[k] is not the byte at begin + 1 + k
  bool complete = true;      // false for an array or object that the syntax error interrupted
  std::vector<Value> items;  // Array: the elements; Object: the members' values, in order
  std::vector<Key> keys;     // Object: keys[k] names items[k]; one key more when the error came after a key

  bool is_null() const { return kind == Kind::Null; }
  bool is_bool() const { return kind == Kind::Bool; }
  bool is_number() const { return kind == Kind::Number; }
  bool is_string() const { return kind == Kind::String; }
  bool is_array() const { return kind == Kind::Array; }
  bool is_object() const { return kind == Kind::Object; }
  // Object: the value of `key`; of a key given twice the last, as in nlohmann's DOM. Null when absent.
  const Value* find(std::string_view key) const;
  // Number: its value as a double (infinite when beyond the range of one).
  double number() const;
  // Number: its value when written as an integer (no fraction, no exponent, no sign) that fits 64 bits.
  std::optional<std::uint64_t> unsigned_integer() const;
};

enum class ErrorKind {
  ExpectedValue,         // nothing that starts a value: a stray character or the end of the text
  InvalidLiteral,        // a word that is neither true, false, null nor a JSON number
  ExpectedKey,           // an object member must start with a string
  ExpectedColon,         // after a key
  ExpectedCommaOrClose,  // after an element or member
  UnclosedString,        // the text ends inside a string
  ControlCharacter,      // a byte below 0x20 inside a string (a line break included)
  InvalidEscape,         // a backslash followed by a character that JSON does not escape
  InvalidUnicodeEscape,  // `\u` not followed by four hex digits
  LoneSurrogate,         // `\u` of half a surrogate pair without its other half
  InvalidUtf8,           // a byte of no well-formed UTF-8 sequence inside a string
  TooDeep,               // an array or object opening level max_depth + 1
  TrailingText,          // text after the value, where the caller wants none
};

// Whether the error is inside a string (its quotes, escapes or bytes), where a reader words it for the string.
bool is_string_error(ErrorKind k);

struct SyntaxError {
  ErrorKind kind = ErrorKind::ExpectedValue;
  std::uint32_t at = 0;     // the offending byte (the end of the text when it ended too soon)
  std::uint32_t token = 0;  // the start of what was being read: a string's opening quote, a literal's first byte
  Value::Kind container = Value::Kind::Null;  // the innermost open array or object; Null outside of any
};

struct Document {
  std::optional<Value> root;  // none when the error came before any value
  std::optional<SyntaxError> error;
};

enum class Rest { Refused, Ignored };  // text after the value: an error (TrailingText), or left for the caller

// The JSON value in text[begin, end) (whitespace around it allowed); offsets are those of `text`.
Document parse(std::string_view text, std::uint32_t begin, std::uint32_t end, Rest rest = Rest::Refused);
inline Document parse(std::string_view text, Rest rest = Rest::Refused) {
  return parse(text, 0, static_cast<std::uint32_t>(text.size()), rest);
}

// The error in nlohmann's words, e.g. "syntax error while parsing value - unexpected '}'; expected '[', '{', or a
// literal", so that every E160 reads alike whichever reader found it.
std::string message(const SyntaxError& e, std::string_view text);

// JSON pointers (RFC 6901): a key as one token ('~' and '/' written "~0" and "~1").
std::string pointer_token(std::string_view key);

// The value a pointer names, or null (of a key given twice, the last), for many lookups in one document (a reader
// locating each of its diagnostics): an object gets a hash index of its keys at its first lookup, so n diagnostics
// in an object of n keys cost O(n), not O(n^2). The document must outlive it and stay unchanged.
class PointerIndex {
 public:
  const Value* find(const Value& root, std::string_view pointer);

 private:
  const Value* member(const Value& object, const std::string& key);
  std::unordered_map<const Value*, std::unordered_map<std::string_view, std::size_t>> m_members;
};

// Every key that appears again in the same object, in the order of the text: the pointer to its member, the key,
// and both key strings.
struct DuplicateKey {
  std::string pointer;
  std::string key;
  Key first, again;
};
std::vector<DuplicateKey> duplicate_keys(const Value& root);

}  // namespace t2r::translators::json
