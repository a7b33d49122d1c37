// Private to the reply parser (reply_parser.hpp): the pieces that find a plan in an LLM reply.
//
//   - names (reply_names.cpp): the normal form of a name and the task's operations and objects by it;
//   - steps (reply_steps.cpp): `Reader` turns a piece of text into plan steps in any notation;
//   - lines (reply_lines.cpp): the reply's lines, their labels ("Final Plan:"), code fences and comments;
//   - JSON (reply_json.cpp): a plan from a JSON value in the reply, read by the JSON reader (json_source.hpp);
//   - reply_parser.cpp puts them together: which of the plans found is the reply's final plan.
//
// Every position is a byte offset into the reply's text, so diagnostics point into the reply.
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/domain/task.hpp"
#include "t2r/domain/text.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::translators::reply_reading {

using u32 = std::uint32_t;

inline bool alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }
inline bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// A byte of no well-formed UTF-8 sequence (domain::utf8_sequence_length). Such a byte inside a name stays part of the
// name, so that `Lettuce\xff` is reported as an unknown object instead of silently becoming `Lettuce`. Scans move
// over a well-formed sequence as a whole (step()), so `i` is never inside one.
inline bool damaged(std::string_view s, std::size_t i) {
  return static_cast<unsigned char>(s[i]) >= 0x80 && domain::utf8_sequence_length(s, i) == 0;
}

// How far a scan moves from s[i]: a well-formed sequence at once, any other byte alone.
inline std::size_t step(std::string_view s, std::size_t i) {
  return std::max<std::size_t>(1, domain::utf8_sequence_length(s, i));
}

// A byte that continues a word: letters, digits, '_', and damaged bytes (see damaged()).
inline bool word_byte(std::string_view s, std::size_t i) { return alnum(s[i]) || s[i] == '_' || damaged(s, i); }

// Lower case, letters and digits only: "Toggle_On" and "toggle on" both become "toggleon". Damaged bytes are kept, so
// that a name with one never matches a name without it.
std::string norm(std::string_view s);

// `prefix` is lower case.
bool starts_with_ci(std::string_view s, std::string_view prefix);

// Words that are not arguments ("the", "from") and words before an operation that are not it ("then", "robot").
bool is_stop_word(std::string_view normed);
bool is_filler_word(std::string_view normed);

// Operation and object names of a task by their normal form, plus the usual other spellings of the kitchen's
// operations (ALFRED's PickupObject, "turn on", "go to") for domains that have them.
class Names {
 public:
  explicit Names(const domain::Task& task);

  struct Op {
    std::string name;
    std::size_t arity = 0;
  };
  const Op* op(const std::string& normed) const;
  const std::string* object(const std::string& normed) const;

 private:
  std::unordered_map<std::string, Op> m_ops;
  std::unordered_map<std::string, Op> m_aliases;
  std::unordered_map<std::string, std::string> m_objects;
};

struct Word {
  u32 b = 0, e = 0;
};

// Plan steps from pieces of the reply, in every notation the reply parser accepts.
class Reader {
 public:
  Reader(const domain::SourceFilePtr& file, const domain::Task& task)
      : m_file(file), m_text(file->text()), m_names(task) {}

  domain::SourceRange range(u32 b, u32 e) const { return domain::SourceRange{m_file, b, e}; }
  std::string_view view(u32 b, u32 e) const { return std::string_view(m_text).substr(b, e - b); }
  const std::string& text() const { return m_text; }
  const domain::SourceFilePtr& file() const { return m_file; }

  // Skips numbering, bullets, Markdown markers and the usual prefixes ("Robot:", "Step 3:") at b.
  u32 strip_prefix(u32 b, u32 e) const;
  u32 strip_suffix(u32 b, u32 e) const;
  std::vector<Word> words(u32 b, u32 e) const;

  // One argument written between commas: `Apple`, `'sink basin'`, `obj='apple'`, `the fridge`.
  void arg_group(u32 b, u32 e, PlanStepText& st) const;
  // Does the text from b start a step (after numbering and prefixes)?
  bool starts_step(u32 b, u32 e) const;
  // Steps written in [b, e): split at top-level separators (`,` `;` `->` `=>` `→`), then at each step's end when
  // another step follows on the same line ("1. A(x) 2. B(y)", "(pick a b) (put a c)"). Text that names no operation
  // is skipped, with a W311 into `skipped` when given.
  void segment(u32 b, u32 e, PlanText& out, domain::Diagnostics* skipped) const;

 private:
  u32 strip_prefix_once(u32 b, u32 e) const;
  std::string joined_norm(const std::vector<Word>& ws, std::size_t from, std::size_t count) const;
  void args_from_words(const std::vector<Word>& ws, std::size_t from, std::size_t arity, PlanStepText& st) const;
  void set_op(PlanStepText& st, const std::vector<Word>& ws, std::size_t count) const;
  // One step, or nothing when the text names no operation. `end_used` is where the step's text ends.
  std::optional<PlanStepText> item(u32 b, u32 e, u32& end_used) const;
  std::optional<PlanStepText> sexpr_item(u32 b, u32 e, u32& end_used) const;
  std::optional<PlanStepText> call_item(u32 b, u32 paren, u32 e, const std::vector<Word>& head, u32& end_used) const;
  std::optional<PlanStepText> words_item(u32 b, u32 e, u32& end_used) const;
  u32 match(u32 open, u32 e) const;
  void pieces(u32 b, u32 e, PlanText& out, domain::Diagnostics* skipped) const;

  domain::SourceFilePtr m_file;
  const std::string& m_text;
  Names m_names;
};

struct Line {
  u32 b = 0, e = 0;
};

std::vector<Line> split_lines(const std::string& t);

enum class Label { None, Final, Step, Other };

struct LabelInfo {
  Label kind = Label::None;
  u32 content = 0;        // where the text after the label starts
  bool numbered = false;  // "Step 3: ...": may be a numbered plan step rather than a reasoning header
};

// "Final Plan:", "**New plan (P_{t+1}):**", "### Final Plan", "Plan:", "Cause:", ...
LabelInfo label_of(const Reader& r, Line ln);
bool fence_line(const Reader& r, Line ln);
// A program comment: an indented `#` followed by a space (Markdown headers carry labels and were seen first).
bool comment_line(const Reader& r, Line ln);
bool blank(const Reader& r, Line ln);

// A plan found in the reply, before the reply parser picks the final one.
struct Candidate {
  PlanText plan;
  domain::SourceRange range;
  domain::Diagnostics warnings;
  bool says_no_plan = false;
  std::string content;  // the text after the label, for messages
};

// The plan of the JSON value in [b, e) of the reply (text after the value is ignored): an array of steps, or an
// object holding one ("final_plan", "plan", ...); with `intermediate`, also the plans of the object's per-step
// "steps". False when the text is no JSON or holds no plan.
bool json_plan(const Reader& r, u32 b, u32 e, Candidate& out, std::vector<PlanText>* intermediate);

}  // namespace t2r::translators::reply_reading
