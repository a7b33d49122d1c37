#include "t2r/translators/reply_parser.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/text.hpp"

namespace t2r::translators {

using domain::Diagnostics;
using domain::Expected;
using domain::SourceFilePtr;
using domain::SourceRange;
using domain::Task;

const char* to_string(ReplyPlanSource s) {
  switch (s) {
    case ReplyPlanSource::FinalPlanLine: return "final plan line";
    case ReplyPlanSource::Json: return "JSON";
    case ReplyPlanSource::StepPlanLine: return "last step plan";
    case ReplyPlanSource::ActionBlock: return "last block of actions";
  }
  return "?";
}

namespace {

using u32 = std::uint32_t;

bool alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }
bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

// A byte of no well-formed UTF-8 sequence (domain::utf8_sequence_length). Such a byte inside a name stays part of the
// name, so that `Lettuce\xff` is reported as an unknown object instead of silently becoming `Lettuce`. Scans move
// over a well-formed sequence as a whole (step()), so `i` is never inside one.
bool damaged(std::string_view s, std::size_t i) {
  return static_cast<unsigned char>(s[i]) >= 0x80 && domain::utf8_sequence_length(s, i) == 0;
}

// How far a scan moves from s[i]: a well-formed sequence at once, any other byte alone.
std::size_t step(std::string_view s, std::size_t i) {
  return std::max<std::size_t>(1, domain::utf8_sequence_length(s, i));
}

// A byte that continues a word: letters, digits, '_', and damaged bytes (see damaged()).
bool word_byte(std::string_view s, std::size_t i) { return alnum(s[i]) || s[i] == '_' || damaged(s, i); }

// Lower case, letters and digits only: "Toggle_On" and "toggle on" both become "toggleon". Damaged bytes are kept, so
// that a name with one never matches a name without it.
std::string norm(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); i += step(s, i)) {
    if (alnum(s[i]))
      out.push_back(lower(s[i]));
    else if (damaged(s, i))
      out.push_back(s[i]);
  }
  return out;
}

bool starts_with_ci(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (lower(s[i]) != prefix[i]) return false;
  }
  return true;
}

constexpr std::array<std::string_view, 24> stop_words = {
    "the", "a",    "an", "from", "to",  "in",  "into", "on",    "onto",   "with", "of",   "at",
    "up",  "down", "it", "them", "its", "and", "then", "using", "inside", "by",   "that", "this"};
constexpr std::array<std::string_view, 12> filler_words = {"then", "next", "first",  "finally", "and", "now",
                                                           "i",    "will", "should", "robot",   "we",  "lastly"};

template <std::size_t N>
bool in_list(const std::array<std::string_view, N>& list, std::string_view normed) {
  return std::find(list.begin(), list.end(), normed) != list.end();
}

// Operation and object names of a task by their normal form, plus the usual other spellings of the kitchen's
// operations (ALFRED's PickupObject, "turn on", "go to") for domains that have them.
class Names {
 public:
  explicit Names(const Task& task) {
    const auto& d = task.domain();
    for (const auto& s : d.schemas()) {
      m_ops.emplace(norm(s.name), Op{s.name, s.params.size()});
    }
    static const std::array<std::pair<std::string_view, std::string_view>, 22> aliases = {{
        {"pickup", "pick"},
        {"pickupobject", "pick"},
        {"grab", "pick"},
        {"take", "pick"},
        {"putobject", "put"},
        {"place", "put"},
        {"putdown", "put"},
        {"openobject", "open"},
        {"closeobject", "close"},
        {"toggleobjecton", "toggleon"},
        {"turnon", "toggleon"},
        {"switchon", "toggleon"},
        {"toggleobjectoff", "toggleoff"},
        {"turnoff", "toggleoff"},
        {"switchoff", "toggleoff"},
        {"sliceobject", "slice"},
        {"cut", "slice"},
        {"navigate", "goto"},
        {"navigateto", "goto"},
        {"moveto", "goto"},
        {"walkto", "goto"},
        {"goto", "goto"},
    }};
    for (const auto& [alias, target] : aliases) {
      auto it = m_ops.find(std::string(target));
      if (it != m_ops.end() && !m_ops.count(std::string(alias))) m_aliases.emplace(alias, it->second);
    }
    for (const auto& o : task.objects()) m_objects.emplace(norm(o.name), o.name);
  }

  struct Op {
    std::string name;
    std::size_t arity = 0;
  };
  const Op* op(const std::string& normed) const {
    auto it = m_ops.find(normed);
    if (it != m_ops.end()) return &it->second;
    auto a = m_aliases.find(normed);
    return a == m_aliases.end() ? nullptr : &a->second;
  }
  const std::string* object(const std::string& normed) const {
    auto it = m_objects.find(normed);
    return it == m_objects.end() ? nullptr : &it->second;
  }

 private:
  std::unordered_map<std::string, Op> m_ops;
  std::unordered_map<std::string, Op> m_aliases;
  std::unordered_map<std::string, std::string> m_objects;
};

struct Word {
  u32 b = 0, e = 0;
};

class Reader {
 public:
  Reader(const SourceFilePtr& file, const Task& task) : m_file(file), m_text(file->text()), m_names(task) {}

  SourceRange range(u32 b, u32 e) const { return SourceRange{m_file, b, e}; }
  std::string_view view(u32 b, u32 e) const { return std::string_view(m_text).substr(b, e - b); }
  const std::string& text() const { return m_text; }
  const SourceFilePtr& file() const { return m_file; }

  // Skips numbering, bullets, Markdown markers and the usual prefixes ("Robot:", "Step 3:") at b.
  u32 strip_prefix(u32 b, u32 e) const {
    for (bool changed = true; changed && b < e;) {
      changed = false;
      u32 start = b;
      while (b < e && (space(m_text[b]) || m_text[b] == '>' || m_text[b] == '`')) ++b;
      while (b < e && (m_text[b] == '#' || m_text[b] == '*' || m_text[b] == '_' || m_text[b] == '|')) ++b;
      if (b < e && (m_text[b] == '-' || m_text[b] == '+') && b + 1 < e && space(m_text[b + 1])) b += 2;
      // UTF-8 bullets and arrows: U+2022 bullet, U+2013/U+2014 dashes, U+2192 arrow.
      if (b + 2 < e && static_cast<unsigned char>(m_text[b]) == 0xE2) {
        unsigned char c1 = static_cast<unsigned char>(m_text[b + 1]), c2 = static_cast<unsigned char>(m_text[b + 2]);
        if ((c1 == 0x80 && (c2 == 0xA2 || c2 == 0x93 || c2 == 0x94)) || (c1 == 0x86 && c2 == 0x92)) b += 3;
      }
      // 1.  2)  (3)  10:
      u32 n = b;
      if (n < e && m_text[n] == '(') ++n;
      u32 digits = n;
      while (n < e && std::isdigit(static_cast<unsigned char>(m_text[n]))) ++n;
      if (n > digits && n < e && (m_text[n] == '.' || m_text[n] == ')' || m_text[n] == ':') &&
          (n + 1 == e || space(m_text[n + 1]) || m_text[n + 1] == '*')) {
        b = n + 1;
      } else if (n > digits && n == e) {
        b = n;
      }
      std::string_view rest = view(b, e);
      for (std::string_view p : {"step ", "robot action:", "robot:", "next action:", "action:", "next step:", "answer:",
                                 "a correct step would be to", "then ", "next ", "finally ", "and "}) {
        if (!starts_with_ci(rest, p)) continue;
        u32 after = b + static_cast<u32>(p.size());
        if (p == "step ") {  // "Step 3:" / "Step 3." / "Step 3 -"
          u32 k = after;
          while (k < e && std::isdigit(static_cast<unsigned char>(m_text[k]))) ++k;
          if (k == after) break;
          while (k < e && (m_text[k] == ':' || m_text[k] == '.' || m_text[k] == '-' || m_text[k] == '*' ||
                           m_text[k] == ')' || space(m_text[k])))
            ++k;
          after = k;
        }
        b = after;
        break;
      }
      changed = b != start;
    }
    return b;
  }

  u32 strip_suffix(u32 b, u32 e) const {
    while (e > b && (space(m_text[e - 1]) || m_text[e - 1] == '*' || m_text[e - 1] == '`' || m_text[e - 1] == '|')) --e;
    return e;
  }

  std::vector<Word> words(u32 b, u32 e) const {
    std::vector<Word> out;
    u32 i = b;
    while (i < e) {
      if (!alnum(m_text[i]) && !damaged(m_text, i)) {
        i += static_cast<u32>(step(m_text, i));
        continue;
      }
      u32 s = i;
      while (i < e && (word_byte(m_text, i) || (m_text[i] == '-' && i + 1 < e && alnum(m_text[i + 1])))) ++i;
      out.push_back({s, i});
    }
    return out;
  }

  std::string joined_norm(const std::vector<Word>& ws, std::size_t from, std::size_t count) const {
    std::string s;
    for (std::size_t k = from; k < from + count; ++k) s += norm(view(ws[k].b, ws[k].e));
    return s;
  }

  // Arguments from words: the longest runs of words naming objects; stop words are skipped. When the named objects
  // are as many as the operation takes, other words are adjectives; otherwise they are kept as (unknown) arguments so
  // that resolution reports them.
  void args_from_words(const std::vector<Word>& ws, std::size_t from, std::size_t arity, PlanStepText& st) const {
    struct Arg {
      std::string name;
      Word w;
      bool known;
    };
    std::vector<Arg> all;
    std::size_t known = 0;
    for (std::size_t i = from; i < ws.size();) {
      bool matched = false;
      for (std::size_t k = std::min<std::size_t>(3, ws.size() - i); k >= 1; --k) {
        if (const std::string* o = m_names.object(joined_norm(ws, i, k))) {
          all.push_back({*o, {ws[i].b, ws[i + k - 1].e}, true});
          ++known;
          i += k;
          matched = true;
          break;
        }
      }
      if (matched) continue;
      std::string n = norm(view(ws[i].b, ws[i].e));
      if (!in_list(stop_words, n)) all.push_back({std::string(view(ws[i].b, ws[i].e)), ws[i], false});
      ++i;
    }
    bool only_known = known == arity;
    for (const auto& a : all) {
      if (only_known && !a.known) continue;
      st.args.push_back(a.name);
      st.arg_ranges.push_back(range(a.w.b, a.w.e));
    }
  }

  // One argument written between commas: `Apple`, `'sink basin'`, `obj='apple'`, `the fridge`.
  void arg_group(u32 b, u32 e, PlanStepText& st) const {
    // A keyword argument's name is not the argument.
    for (u32 i = b; i < e; ++i) {
      if (m_text[i] == '=') {
        b = i + 1;
        break;
      }
      if (m_text[i] == '(' || m_text[i] == '\'' || m_text[i] == '"') break;
    }
    std::vector<Word> ws = words(b, e);
    if (ws.empty()) return;
    if (const std::string* o = m_names.object(joined_norm(ws, 0, ws.size()))) {
      st.args.push_back(*o);
      st.arg_ranges.push_back(range(ws.front().b, ws.back().e));
      return;
    }
    if (ws.size() == 1) {
      st.args.emplace_back(view(ws[0].b, ws[0].e));
      st.arg_ranges.push_back(range(ws[0].b, ws[0].e));
      return;
    }
    std::size_t before = st.args.size();
    args_from_words(ws, 0, 1, st);
    if (st.args.size() == before) {  // only stop words: keep the text so resolution names it
      st.args.emplace_back(view(ws.front().b, ws.back().e));
      st.arg_ranges.push_back(range(ws.front().b, ws.back().e));
    }
  }

  void set_op(PlanStepText& st, const std::vector<Word>& ws, std::size_t count) const {
    std::string n = joined_norm(ws, 0, count);
    if (const Names::Op* op = m_names.op(n)) {
      st.operation = op->name;
    } else {
      st.operation = std::string(view(ws[0].b, ws[count - 1].e));
    }
    st.op_range = range(ws[0].b, ws[count - 1].e);
  }

  // One step, or nothing when the text names no operation. `end_used` is where the step's text ends.
  std::optional<PlanStepText> item(u32 b, u32 e, u32& end_used) const {
    end_used = e;
    b = strip_prefix(b, e);
    while (b < e && (m_text[b] == '"' || m_text[b] == '\'' || m_text[b] == '[')) ++b;
    e = strip_suffix(b, e);
    if (b >= e) return std::nullopt;
    PlanStepText st;
    if (m_text[b] == '(') {  // (pick apple table)
      u32 close = match(b, e);
      if (close == e) return std::nullopt;
      std::vector<Word> ws = words(b + 1, close);
      if (ws.empty()) return std::nullopt;
      set_op(st, ws, 1);
      for (std::size_t i = 1; i < ws.size(); ++i) {
        const std::string* o = m_names.object(norm(view(ws[i].b, ws[i].e)));
        st.args.push_back(o ? *o : std::string(view(ws[i].b, ws[i].e)));
        st.arg_ranges.push_back(range(ws[i].b, ws[i].e));
      }
      st.range = range(b, close + 1);
      end_used = close + 1;
      return st;
    }
    u32 paren = b;
    while (paren < e && (alnum(m_text[paren]) || m_text[paren] == '_' || m_text[paren] == '-' || m_text[paren] == ' ' ||
                         m_text[paren] == '.'))
      ++paren;
    std::vector<Word> head = words(b, paren);
    // "robot.pick(...)": the last word before the parenthesis is the operation.
    if (!head.empty() && head.back().b > b && m_text[head.back().b - 1] == '.')
      head.erase(head.begin(), head.end() - 1);
    // Several words before the parenthesis are an operation only if they spell one ("Toggle On(Faucet)"); otherwise
    // the parenthesis is prose: "Pick the apple (from the table)".
    bool paper = paren < e && m_text[paren] == '(' && !head.empty() && head.size() <= 3 &&
                 (head.size() == 1 || m_names.op(joined_norm(head, 0, head.size())) != nullptr);
    if (paper) {  // Pick(Apple, Table)
      std::size_t op_words = head.size();
      u32 close = match(paren, e);
      set_op(st, head, op_words);
      u32 inner_end = close == e ? e : close;
      u32 g = paren + 1;
      int depth = 0;
      for (u32 i = paren + 1; i <= inner_end; ++i) {
        if (i < inner_end && (m_text[i] == '(' || m_text[i] == '[')) ++depth;
        if (i < inner_end && (m_text[i] == ')' || m_text[i] == ']')) --depth;
        if (i == inner_end || (depth == 0 && (m_text[i] == ',' || m_text[i] == ';'))) {
          arg_group(g, i, st);
          g = i + 1;
        }
      }
      st.range = range(b, close == e ? e : close + 1);
      end_used = close == e ? e : close + 1;
      return st;
    }
    // Words: "pick apple table", "Pick the apple from the table", "go to the fridge".
    std::vector<Word> ws = words(b, e);
    std::size_t skip = 0;
    while (skip < ws.size() && in_list(filler_words, norm(view(ws[skip].b, ws[skip].e)))) ++skip;
    ws.erase(ws.begin(), ws.begin() + static_cast<std::ptrdiff_t>(skip));
    if (ws.empty()) return std::nullopt;
    for (std::size_t k = std::min<std::size_t>(3, ws.size()); k >= 1; --k) {
      const Names::Op* op = m_names.op(joined_norm(ws, 0, k));
      if (!op) continue;
      // A sentence ends the step: "goto fridge. This opens ..."
      u32 stop = e;
      for (u32 i = ws[k - 1].e; i < e; ++i) {
        if ((m_text[i] == '.' || m_text[i] == '!' || m_text[i] == '?') && (i + 1 == e || space(m_text[i + 1]))) {
          stop = i;
          break;
        }
      }
      std::vector<Word> rest;
      for (const Word& w : ws) {
        if (w.e <= stop) rest.push_back(w);
      }
      set_op(st, rest, k);
      args_from_words(rest, k, op->arity, st);
      st.range = range(ws.front().b, rest.back().e);
      end_used = stop;
      return st;
    }
    return std::nullopt;
  }

  // The position of the parenthesis closing the one at `open`, or e.
  u32 match(u32 open, u32 e) const {
    int depth = 0;
    for (u32 i = open; i < e; ++i) {
      if (m_text[i] == '(') ++depth;
      if (m_text[i] == ')' && --depth == 0) return i;
    }
    return e;
  }

  // Does the text from b start a step (after numbering and prefixes)?
  bool starts_step(u32 b, u32 e) const {
    u32 used = 0;
    return item(b, e, used).has_value();
  }

  // Steps written in [b, e): split at top-level separators (`,` `;` `->` `=>` `→`), then at each step's end when
  // another step follows on the same line ("1. A(x) 2. B(y)", "(pick a b) (put a c)").
  void segment(u32 b, u32 e, PlanText& out, Diagnostics* skipped) const {
    int depth = 0;
    char quote = 0;
    u32 s = b;
    auto flush = [&](u32 from, u32 to) { pieces(from, to, out, skipped); };
    for (u32 i = b; i < e; ++i) {
      char c = m_text[i];
      if (quote) {
        if (c == quote) quote = 0;
        continue;
      }
      if (c == '"') {
        quote = c;
        continue;
      }
      if (c == '(') ++depth;
      if (c == ')' && depth > 0) --depth;
      if (depth != 0) continue;
      bool sep = c == ',' || c == ';' || c == '[' || c == ']';
      u32 width = 1;
      if ((c == '-' || c == '=') && i + 1 < e && m_text[i + 1] == '>') {
        sep = true;
        width = 2;
      }
      if (static_cast<unsigned char>(c) == 0xE2 && i + 2 < e && static_cast<unsigned char>(m_text[i + 1]) == 0x86 &&
          static_cast<unsigned char>(m_text[i + 2]) == 0x92) {
        sep = true;
        width = 3;
      }
      if (sep) {
        flush(s, i);
        s = i + width;
        i += width - 1;
      }
    }
    flush(s, e);
  }

  void pieces(u32 b, u32 e, PlanText& out, Diagnostics* skipped) const {
    while (b < e) {
      u32 used = e;
      std::optional<PlanStepText> st = item(b, e, used);
      if (!st) {
        u32 tb = strip_prefix(b, e), te = strip_suffix(tb, e);
        std::string_view t = view(tb, te);
        while (!t.empty() && (t.front() == '"' || t.front() == '\'')) t.remove_prefix(1);
        while (!t.empty() && (t.back() == '"' || t.back() == '\'' || t.back() == '.')) t.remove_suffix(1);
        if (skipped && !t.empty()) {
          skipped->warning("W311", fmt::format("skipped '{}' in the plan: it names no operation", t), range(tb, te));
        }
        return;
      }
      out.steps.push_back(std::move(*st));
      b = used;
      // Trailing text after a step that closed with a parenthesis: another step, or commentary to drop.
      u32 next = b;
      while (next < e && (space(m_text[next]) || m_text[next] == '.')) ++next;
      if (next >= e || !starts_step(next, e)) return;
      b = next;
    }
  }

 private:
  SourceFilePtr m_file;
  const std::string& m_text;
  Names m_names;
};

struct Line {
  u32 b = 0, e = 0;
};

std::vector<Line> split_lines(const std::string& t) {
  std::vector<Line> out;
  u32 b = 0;
  for (u32 i = 0; i <= t.size(); ++i) {
    if (i == t.size() || t[i] == '\n') {
      u32 e = i;
      if (e > b && t[e - 1] == '\r') --e;
      out.push_back({b, e});
      b = i + 1;
    }
  }
  return out;
}

enum class Label { None, Final, Step, Other };

struct LabelInfo {
  Label kind = Label::None;
  u32 content = 0;        // where the text after the label starts
  bool numbered = false;  // "Step 3: ...": may be a numbered plan step rather than a reasoning header
};

// "Final Plan:", "**New plan (P_{t+1}):**", "### Final Plan", "Plan:", "Cause:", ...
LabelInfo label_of(const Reader& r, Line ln) {
  const std::string& t = r.text();
  u32 b = ln.b;
  while (b < ln.e && space(t[b])) ++b;
  // JSON members ("final_plan": [...]) are read by the JSON reader, not as labels.
  if (b < ln.e && (t[b] == '"' || t[b] == '{' || t[b] == '[')) return {};
  while (b < ln.e && (space(t[b]) || t[b] == '#' || t[b] == '*' || t[b] == '_' || t[b] == '>' || t[b] == '-')) ++b;
  u32 colon = b;
  while (colon < ln.e && colon < b + 60 && t[colon] != ':' && t[colon] != '(' && t[colon] != '[') ++colon;
  u32 label_end = colon;
  // "Plan (P_t^1):" / "New plan (P_{t+1}):": a parenthesised note before the colon belongs to the label.
  if (colon < ln.e && t[colon] == '(') {
    u32 k = colon;
    while (k < ln.e && t[k] != ')') ++k;
    if (k + 1 < ln.e && (t[k + 1] == ':' || (t[k + 1] == '*' && k + 3 < ln.e))) {
      u32 c2 = k + 1;
      while (c2 < ln.e && t[c2] != ':') ++c2;
      if (c2 < ln.e) colon = c2;
    }
  }
  bool has_colon = colon < ln.e && t[colon] == ':';
  std::string label = norm(r.view(b, label_end));
  u32 content = has_colon ? colon + 1 : ln.e;
  while (content < ln.e && (space(t[content]) || t[content] == '*' || t[content] == '_')) ++content;
  if (!has_colon) {
    // A header without a colon counts only when it is the whole line: "### Final Plan".
    u32 e = ln.e;
    while (e > b && (space(t[e - 1]) || t[e - 1] == '*' || t[e - 1] == '#' || t[e - 1] == '_')) --e;
    if (norm(r.view(b, e)) != label || label.empty()) return {};
  }
  auto starts = [&](std::string_view p) { return label.rfind(p, 0) == 0; };
  if (starts("original") || starts("current") || starts("old") || starts("initial") || starts("previous"))
    return {Label::Other, content};
  if (starts("finalplan") || starts("finalnewplan") || starts("finalanswer") || starts("newplan") ||
      starts("updatedplan") || starts("revisedplan") || starts("correctedplan") || starts("finaladjustedplan") ||
      label == "final" || label.find("pt1") != std::string::npos)
    return {Label::Final, content};
  if (label == "plan" || starts("planadjustment") || starts("adjustedplan") || starts("adjustment") || starts("pt") ||
      label == "plansofar")
    return {Label::Step, content};
  if (has_colon && label.size() <= 30 && !label.empty()) {
    // Only labels known to carry prose; a step such as "Robot action: Pick(...)" must stay readable.
    for (std::string_view p : {"cause", "consequence", "reason", "analysis", "task", "process", "change", "step",
                               "note", "explanation", "thought", "feedback", "hop", "observation", "scene"}) {
      if (starts(p)) return {Label::Other, content, p == "step"};
    }
  }
  return {};
}

bool fence_line(const Reader& r, Line ln) {
  std::string_view v = r.view(ln.b, ln.e);
  std::size_t i = v.find_first_not_of(" \t>");
  return i != std::string_view::npos && v.substr(i).rfind("```", 0) == 0;
}

// A program comment: an indented `#` followed by a space (Markdown headers carry labels and were seen first).
bool comment_line(const Reader& r, Line ln) {
  std::string_view v = r.view(ln.b, ln.e);
  std::size_t i = v.find_first_not_of(" \t");
  return i != std::string_view::npos && i > 0 && v[i] == '#' && i + 1 < v.size() && v[i + 1] == ' ';
}

bool blank(const Reader& r, Line ln) {
  for (u32 i = ln.b; i < ln.e; ++i) {
    if (!space(r.text()[i])) return false;
  }
  return true;
}

// --- a small JSON reader that keeps positions ---

struct JValue {
  enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
  u32 b = 0, e = 0;  // String: the content between the quotes
  std::string str;
  std::string key;  // the member name, when this value is an object's member
  std::vector<JValue> items;
  std::vector<JValue> members;  // each with its key; a vector of the incomplete type itself is allowed, a pair is not
};

class JsonReader {
 public:
  JsonReader(const std::string& t, u32 b, u32 e) : m_t(t), m_i(b), m_e(e) {}
  std::optional<JValue> parse() {
    auto v = value(0);
    ws();
    if (!v) return std::nullopt;
    return v;
  }

 private:
  void ws() {
    while (m_i < m_e && space(m_t[m_i])) ++m_i;
  }
  std::optional<JValue> value(int depth) {
    if (depth > 32) return std::nullopt;
    ws();
    if (m_i >= m_e) return std::nullopt;
    JValue v;
    char c = m_t[m_i];
    if (c == '"') {
      v.kind = JValue::Kind::String;
      ++m_i;
      v.b = m_i;
      while (m_i < m_e && m_t[m_i] != '"') {
        if (m_t[m_i] == '\\' && m_i + 1 < m_e) {
          ++m_i;
          char x = m_t[m_i];
          v.str.push_back(x == 'n' ? '\n' : x == 't' ? '\t' : x);
        } else {
          v.str.push_back(m_t[m_i]);
        }
        ++m_i;
      }
      if (m_i >= m_e) return std::nullopt;
      v.e = m_i++;
      return v;
    }
    if (c == '[' || c == '{') {
      bool arr = c == '[';
      v.kind = arr ? JValue::Kind::Array : JValue::Kind::Object;
      v.b = m_i++;
      ws();
      if (m_i < m_e && m_t[m_i] == (arr ? ']' : '}')) {
        v.e = ++m_i;
        return v;
      }
      while (true) {
        std::string key;
        if (!arr) {
          auto k = value(depth + 1);
          if (!k || k->kind != JValue::Kind::String) return std::nullopt;
          key = k->str;
          ws();
          if (m_i >= m_e || m_t[m_i] != ':') return std::nullopt;
          ++m_i;
        }
        auto item = value(depth + 1);
        if (!item) return std::nullopt;
        if (arr) {
          v.items.push_back(std::move(*item));
        } else {
          item->key = std::move(key);
          v.members.push_back(std::move(*item));
        }
        ws();
        if (m_i < m_e && m_t[m_i] == ',') {
          ++m_i;
          continue;
        }
        if (m_i < m_e && m_t[m_i] == (arr ? ']' : '}')) {
          v.e = ++m_i;
          return v;
        }
        return std::nullopt;
      }
    }
    u32 s = m_i;
    while (m_i < m_e && (alnum(m_t[m_i]) || m_t[m_i] == '.' || m_t[m_i] == '-' || m_t[m_i] == '+')) ++m_i;
    if (s == m_i) return std::nullopt;
    std::string_view word = std::string_view(m_t).substr(s, m_i - s);
    v.kind = word == "null"                        ? JValue::Kind::Null
             : (word == "true" || word == "false") ? JValue::Kind::Bool
                                                   : JValue::Kind::Number;
    v.b = s;
    v.e = m_i;
    return v;
  }
  const std::string& m_t;
  u32 m_i, m_e;
};

const JValue* member(const JValue& obj, std::initializer_list<std::string_view> keys) {
  for (std::string_view k : keys) {
    for (const JValue& v : obj.members) {
      if (norm(v.key) == k) return &v;
    }
  }
  return nullptr;
}

struct Candidate {
  PlanText plan;
  SourceRange range;
  Diagnostics warnings;
  bool says_no_plan = false;
  std::string content;  // the text after the label, for messages
};

// A plan from a JSON value: an array of steps, or an object holding one.
bool json_plan(const Reader& r, const JValue& v, Candidate& out, std::vector<PlanText>* intermediate) {
  const JValue* arr = &v;
  if (v.kind == JValue::Kind::Object) {
    if (intermediate) {
      if (const JValue* steps = member(v, {"steps", "reasoning"}); steps && steps->kind == JValue::Kind::Array) {
        for (const auto& s : steps->items) {
          if (s.kind != JValue::Kind::Object) continue;
          Candidate c;
          if (const JValue* p = member(s, {"plan", "adjustedplan", "planadjustment"});
              p && json_plan(r, *p, c, nullptr))
            intermediate->push_back(std::move(c.plan));
        }
      }
    }
    arr = member(v, {"finalplan", "newplan", "plan", "actions", "answer"});
    if (!arr) return false;
  }
  if (arr->kind != JValue::Kind::Array) return false;
  out.plan.file = r.file();
  out.range = r.range(arr->b, arr->e);
  for (const auto& item : arr->items) {
    if (item.kind == JValue::Kind::String) {
      r.segment(item.b, item.e, out.plan, &out.warnings);
    } else if (item.kind == JValue::Kind::Object || item.kind == JValue::Kind::Array) {
      // {"action": "Pick", "args": ["Apple", "Table"]} or ["pick", "apple", "table"]
      std::vector<const JValue*> names;
      if (item.kind == JValue::Kind::Array) {
        for (const auto& x : item.items) names.push_back(&x);
      } else {
        const JValue* op = member(item, {"action", "operation", "name", "op", "skill"});
        if (!op) continue;
        names.push_back(op);
        if (const JValue* args = member(item, {"args", "arguments", "objects", "params", "parameters"})) {
          if (args->kind == JValue::Kind::Array) {
            for (const auto& x : args->items) names.push_back(&x);
          } else {
            names.push_back(args);
          }
        } else {
          for (const JValue& x : item.members) {
            if (&x != op && x.kind == JValue::Kind::String) names.push_back(&x);
          }
        }
      }
      if (names.empty() || names[0]->kind != JValue::Kind::String) continue;
      // Rebuild the step through the text reader so names are normalised the same way.
      PlanText one;
      r.segment(names[0]->b, names[0]->e, one, nullptr);
      PlanStepText st;
      if (!one.steps.empty() && one.steps[0].args.empty()) {
        st = one.steps[0];
      } else {
        st.operation = names[0]->str;
        st.op_range = r.range(names[0]->b, names[0]->e);
      }
      for (std::size_t i = 1; i < names.size(); ++i) {
        if (names[i]->kind != JValue::Kind::String) continue;
        PlanStepText tmp;
        r.arg_group(names[i]->b, names[i]->e, tmp);
        for (std::size_t k = 0; k < tmp.args.size(); ++k) {
          st.args.push_back(tmp.args[k]);
          st.arg_ranges.push_back(tmp.arg_ranges[k]);
        }
      }
      st.range = r.range(item.b, item.e);
      out.plan.steps.push_back(std::move(st));
    }
  }
  return true;
}

class Extractor {
 public:
  Extractor(const SourceFilePtr& file, const Task& task) : m_r(file, task), m_lines(split_lines(file->text())) {}

  Expected<ReplyPlanText> run() {
    std::vector<Candidate> finals, steps;
    std::optional<Candidate> block, json;
    std::vector<PlanText> json_intermediate;
    std::optional<std::size_t> run_start;
    Candidate current_run;
    auto close_run = [&]() {
      if (run_start && !current_run.plan.steps.empty()) block = std::move(current_run);
      run_start.reset();
      current_run = Candidate{};
    };
    bool in_fence = false;
    u32 fence_body = 0;
    const std::string& t = m_r.text();
    for (std::size_t i = 0; i < m_lines.size(); ++i) {
      Line ln = m_lines[i];
      if (fence_line(m_r, ln)) {
        if (!in_fence) {
          fence_body = i + 1 < m_lines.size() ? m_lines[i + 1].b : ln.e;
        } else {
          try_json(fence_body, ln.b, json, json_intermediate);
        }
        in_fence = !in_fence;
        close_run();
        continue;
      }
      LabelInfo lab = label_of(m_r, ln);
      if (lab.numbered && lab.content < ln.e && m_r.starts_step(lab.content, ln.e)) lab.kind = Label::None;
      if (lab.kind == Label::Final || lab.kind == Label::Step) {
        close_run();
        Candidate c;
        c.plan.file = m_r.file();
        u32 ce = m_r.strip_suffix(lab.content, ln.e);
        if (lab.content < ce) {
          c.content = std::string(m_r.view(lab.content, ce));
          c.range = m_r.range(lab.content, ce);
          if (!try_json_candidate(lab.content, ce, c)) m_r.segment(lab.content, ce, c.plan, &c.warnings);
        } else {
          i = read_block(i + 1, c);
        }
        if (c.plan.steps.empty() && !is_empty_plan(c.content)) c.says_no_plan = true;
        (lab.kind == Label::Final ? finals : steps).push_back(std::move(c));
        continue;
      }
      if (lab.kind == Label::Other || blank(m_r, ln)) {
        close_run();
        continue;
      }
      if (comment_line(m_r, ln)) continue;  // `# 2: open the fridge` inside a program keeps the block together
      u32 b = m_r.strip_prefix(ln.b, ln.e);
      if (b < ln.e && m_r.starts_step(ln.b, ln.e)) {
        if (!run_start) {
          run_start = i;
          current_run.plan.file = m_r.file();
          current_run.range = m_r.range(ln.b, ln.e);
        }
        m_r.segment(ln.b, ln.e, current_run.plan, nullptr);
        current_run.range.end = ln.e;
      } else {
        close_run();
      }
    }
    close_run();
    if (!json) {
      u32 b = 0, e = static_cast<u32>(t.size());
      while (b < e && space(t[b])) ++b;
      if (b < e && (t[b] == '[' || t[b] == '{')) try_json(b, e, json, json_intermediate);
    }

    ReplyPlanText out;
    Candidate chosen;
    auto intermediates = [&](std::size_t upto_steps, std::size_t upto_finals) {
      for (std::size_t k = 0; k < upto_steps; ++k) out.intermediate.push_back(steps[k].plan);
      for (std::size_t k = 0; k < upto_finals; ++k) out.intermediate.push_back(finals[k].plan);
    };
    if (!finals.empty()) {
      chosen = std::move(finals.back());
      out.source = ReplyPlanSource::FinalPlanLine;
      intermediates(steps.size(), finals.size() - 1);
    } else if (json) {
      chosen = std::move(*json);
      out.source = ReplyPlanSource::Json;
      out.intermediate = std::move(json_intermediate);
    } else if (!steps.empty()) {
      chosen = std::move(steps.back());
      out.source = ReplyPlanSource::StepPlanLine;
      intermediates(steps.size() - 1, 0);
    } else if (block) {
      chosen = std::move(*block);
      out.source = ReplyPlanSource::ActionBlock;
    } else {
      Diagnostics ds;
      ds.error("E310",
               "no plan found in the reply: expected a line 'Final Plan: ...', a JSON array of actions or a list of "
               "actions",
               first_line_range());
      return ds;
    }
    if (chosen.says_no_plan && chosen.plan.steps.empty()) {
      Diagnostics ds;
      ds.error("E310",
               fmt::format("the reply gives no plan: '{}'",
                           chosen.content.empty() ? std::string("(nothing)") : chosen.content),
               chosen.range.valid() ? chosen.range : first_line_range());
      return ds;
    }
    out.plan = std::move(chosen.plan);
    out.plan.file = m_r.file();
    out.range = chosen.range;
    return Expected<ReplyPlanText>(std::move(out), std::move(chosen.warnings));
  }

 private:
  SourceRange first_line_range() const {
    Line ln = m_lines.empty() ? Line{} : m_lines.front();
    return m_r.range(ln.b, ln.e);
  }

  static bool is_empty_plan(std::string_view content) {
    std::string n = norm(content);
    std::string c(content);
    c.erase(std::remove_if(c.begin(), c.end(), [](char x) { return space(x) || x == '`'; }), c.end());
    return c == "[]" || c == "()" || n == "empty" || n == "emptyplan" || n == "noactions" || n == "noactionsneeded" ||
           n == "nothing" || n == "nothingtodo";
  }

  bool try_json_candidate(u32 b, u32 e, Candidate& c) {
    u32 s = b;
    while (s < e && (space(m_r.text()[s]) || m_r.text()[s] == '`')) ++s;
    if (s >= e || (m_r.text()[s] != '[' && m_r.text()[s] != '{')) return false;
    u32 f = e;
    while (f > s && (space(m_r.text()[f - 1]) || m_r.text()[f - 1] == '`')) --f;
    JsonReader jr(m_r.text(), s, f);
    auto v = jr.parse();
    if (!v) return false;
    Candidate tmp;
    if (!json_plan(m_r, *v, tmp, nullptr)) return false;
    c.plan = std::move(tmp.plan);
    c.warnings = std::move(tmp.warnings);
    return true;
  }

  void try_json(u32 b, u32 e, std::optional<Candidate>& json, std::vector<PlanText>& intermediate) {
    u32 s = b;
    while (s < e && space(m_r.text()[s])) ++s;
    if (s >= e || (m_r.text()[s] != '[' && m_r.text()[s] != '{')) return;
    JsonReader jr(m_r.text(), s, e);
    auto v = jr.parse();
    if (!v) return;
    Candidate c;
    std::vector<PlanText> inter;
    if (!json_plan(m_r, *v, c, &inter)) return;
    json = std::move(c);
    intermediate = std::move(inter);
  }

  // The list or code fence under a header line; returns the index of the last line consumed.
  std::size_t read_block(std::size_t i, Candidate& c) {
    std::size_t last = i - 1;
    while (i < m_lines.size() && blank(m_r, m_lines[i])) ++i;
    if (i >= m_lines.size()) return last;
    if (fence_line(m_r, m_lines[i])) {
      std::size_t j = i + 1;
      while (j < m_lines.size() && !fence_line(m_r, m_lines[j])) ++j;
      u32 body_b = i + 1 < m_lines.size() ? m_lines[i + 1].b : m_lines[i].e;
      u32 body_e = j < m_lines.size() ? m_lines[j].b : static_cast<u32>(m_r.text().size());
      c.range = m_r.range(body_b, body_e);
      c.content = std::string(m_r.view(body_b, body_e));
      if (!try_json_candidate(body_b, body_e, c)) {
        for (std::size_t k = i + 1; k < j; ++k) m_r.segment(m_lines[k].b, m_lines[k].e, c.plan, &c.warnings);
      }
      return std::min(j, m_lines.size() - 1);
    }
    std::size_t j = i;
    for (; j < m_lines.size(); ++j) {
      Line ln = m_lines[j];
      if (blank(m_r, ln) || fence_line(m_r, ln)) break;
      if (comment_line(m_r, ln)) continue;
      LabelInfo lab = label_of(m_r, ln);
      if (lab.kind != Label::None && !(lab.numbered && lab.content < ln.e && m_r.starts_step(lab.content, ln.e))) break;
      if (!m_r.starts_step(ln.b, ln.e)) {
        if (j == i) {  // "No plan: the goal cannot be reached." under the header
          c.content = std::string(m_r.view(ln.b, ln.e));
          c.range = m_r.range(ln.b, ln.e);
          last = j;
        }
        break;
      }
      if (!c.range.valid()) c.range = m_r.range(ln.b, ln.e);
      c.range.end = ln.e;
      m_r.segment(ln.b, ln.e, c.plan, &c.warnings);
      last = j;
    }
    return last;
  }

  Reader m_r;
  std::vector<Line> m_lines;
};

}  // namespace

Expected<ReplyPlanText> extract_reply_plan(const SourceFilePtr& reply, const Task& task) {
  return Extractor(reply, task).run();
}

Expected<ParsedReply> parse_reply(const SourceFilePtr& reply, const Task& task) {
  auto text = extract_reply_plan(reply, task);
  if (!text) return text.diagnostics();
  Diagnostics ds = text.diagnostics();
  auto plan = resolve_plan(text->plan, task);
  ds.append(plan.diagnostics());
  if (!plan) return ds;
  ParsedReply out;
  out.plan = std::move(plan.value());
  for (const auto& inter : text->intermediate) {
    auto p = resolve_plan(inter, task);
    if (p) out.intermediate.push_back(std::move(p.value()));
  }
  out.text = std::move(text.value());
  return Expected<ParsedReply>(std::move(out), std::move(ds));
}

Plan resolve_plan_partially(const PlanText& text, const Task& task, Diagnostics& ds) {
  Plan out;
  for (const auto& st : text.steps) {
    PlanText one{text.file, {st}};
    auto p = resolve_plan(one, task);
    ds.append(p.diagnostics());
    if (p) out.steps.push_back(p->steps.front());
  }
  return out;
}

PlanText read_reply_steps(const SourceFilePtr& reply, std::uint32_t begin, std::uint32_t end, const Task& task) {
  Reader r(reply, task);
  PlanText out;
  out.file = reply;
  r.segment(begin, end, out, nullptr);
  return out;
}

}  // namespace t2r::translators
