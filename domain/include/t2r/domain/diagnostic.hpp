// Diagnostics and Expected<T>: how bad external input is reported.
//
// Overview: a parser or checker returns Expected<T>: either the value or *all* the diagnostics it found (not just the
// first). Each Diagnostic has a stable code (listed in docs/error-codes.md), a message, a source range and notes.
// `render` prints them clang-style:
//
//   kitchen.t2r:12:7: error[E104]: unknown group 'Fruits'
//      12 | Fruits(Pick, Slice)
//         | ^~~~~~
//   note: did you mean 'Fruit'?
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "t2r/domain/source.hpp"

namespace t2r::domain {

enum class Severity { Error, Warning, Note };

struct DiagnosticNote {
  std::string message;
  SourceRange range;  // may be invalid
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;  // stable id such as "E104"
  std::string message;
  SourceRange range;  // may be invalid
  std::vector<DiagnosticNote> notes;

  Diagnostic& note(std::string text, SourceRange where = {}) {
    notes.push_back({std::move(text), std::move(where)});
    return *this;
  }
};

Diagnostic make_error(std::string code, std::string message, SourceRange range = {});
Diagnostic make_warning(std::string code, std::string message, SourceRange range = {});

class Diagnostics {
 public:
  Diagnostic& add(Diagnostic d) {
    m_items.push_back(std::move(d));
    return m_items.back();
  }
  Diagnostic& error(std::string code, std::string message, SourceRange range = {}) {
    return add(make_error(std::move(code), std::move(message), std::move(range)));
  }
  Diagnostic& warning(std::string code, std::string message, SourceRange range = {}) {
    return add(make_warning(std::move(code), std::move(message), std::move(range)));
  }
  void append(const Diagnostics& other) { m_items.insert(m_items.end(), other.m_items.begin(), other.m_items.end()); }
  bool has_errors() const;
  bool empty() const { return m_items.empty(); }
  std::size_t size() const { return m_items.size(); }
  const std::vector<Diagnostic>& items() const { return m_items; }
  auto begin() const { return m_items.begin(); }
  auto end() const { return m_items.end(); }

 private:
  std::vector<Diagnostic> m_items;
};

// "file:line:col: error[code]: message", the source line with a caret, then the notes.
std::string render(const Diagnostic& d);
// At most `limit` diagnostics, then "... and N more (E errors, W warnings; ...)"; the one-argument form takes the
// limit from $T2R_MAX_DIAGNOSTICS (0: all), default 50, so a file with thousands of findings stays readable.
std::string render(const Diagnostics& ds);
std::string render(const Diagnostics& ds, std::size_t limit);
std::size_t default_diagnostic_limit();
// "file:line:col" or "file" or "" for a range.
std::string location_string(const SourceRange& r);

// The value, or the diagnostics explaining why there is none. Warnings may accompany a value.
template <class T>
class Expected {
 public:
  Expected(T value) : m_value(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Expected(Diagnostics ds) : m_diags(std::move(ds)) {}  // NOLINT(google-explicit-constructor)
  Expected(T value, Diagnostics warnings) : m_value(std::move(value)), m_diags(std::move(warnings)) {}

  bool ok() const { return m_value.has_value(); }
  explicit operator bool() const { return ok(); }
  // Checked: asking a failed result for its value throws std::bad_optional_access (exit 4 at the top level) instead of
  // reading nothing. operator* and -> stay unchecked for code that has just tested ok().
  T& value() & { return m_value.value(); }
  const T& value() const& { return m_value.value(); }
  T&& value() && { return std::move(m_value.value()); }
  T* operator->() { return &*m_value; }
  const T* operator->() const { return &*m_value; }
  T& operator*() & { return *m_value; }
  const T& operator*() const& { return *m_value; }
  const Diagnostics& diagnostics() const { return m_diags; }
  Diagnostics& diagnostics() { return m_diags; }

 private:
  std::optional<T> m_value;
  Diagnostics m_diags;
};

// Edit distance based suggestions: the candidates closest to `name` (case-insensitive), best first.
std::vector<std::string> suggest(std::string_view name, const std::vector<std::string>& candidates,
                                 std::size_t max_results = 3);
// Items as a sentence lists them: "a", "a or b", "a, b or c" (`last` is " or " or " and ").
std::string spoken_list(const std::vector<std::string>& items, std::string_view last);
// "did you mean 'A'?" / "did you mean 'A' or 'B'?" or "" when there are no suggestions.
std::string did_you_mean(const std::vector<std::string>& suggestions);
// What a name outside a fixed set of choices gets (a flag value, a method, a subcommand): "unknown method 'bogus':
// expected one of text2reaction, strips, learned" and, when suggest() finds near ones, "; did you mean 'strips'?".
std::string unknown_choice(std::string_view what, std::string_view value, const std::vector<std::string>& choices);

}  // namespace t2r::domain
