// Plan steps in a piece of a reply: `Pick(Apple, Table)`, `(pick apple table)`, `pick apple table`,
// `pick('apple', 'table')`, `Pick the apple from the table`, after numbering, bullets and the usual prefixes.
#include <fmt/format.h>

#include "reply_reading.hpp"

namespace t2r::translators::reply_reading {

u32 Reader::strip_prefix(u32 b, u32 e) const {
  for (bool changed = true; changed && b < e;) {
    const u32 start = b;
    b = strip_prefix_once(b, e);
    changed = b != start;
  }
  return b;
}

// One round of strip_prefix: markers, then a number, then one of the usual prefixes.
u32 Reader::strip_prefix_once(u32 b, u32 e) const {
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
  return b;
}

u32 Reader::strip_suffix(u32 b, u32 e) const {
  while (e > b && (space(m_text[e - 1]) || m_text[e - 1] == '*' || m_text[e - 1] == '`' || m_text[e - 1] == '|')) --e;
  return e;
}

std::vector<Word> Reader::words(u32 b, u32 e) const {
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

std::string Reader::joined_norm(const std::vector<Word>& ws, std::size_t from, std::size_t count) const {
  std::string s;
  for (std::size_t k = from; k < from + count; ++k) s += norm(view(ws[k].b, ws[k].e));
  return s;
}

// Arguments from words: the longest runs of words naming objects; stop words are skipped. When the named objects
// are as many as the operation takes, other words are adjectives; otherwise they are kept as (unknown) arguments so
// that resolution reports them.
void Reader::args_from_words(const std::vector<Word>& ws, std::size_t from, std::size_t arity,
                             PlanStepText& st) const {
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
    if (!is_stop_word(n)) all.push_back({std::string(view(ws[i].b, ws[i].e)), ws[i], false});
    ++i;
  }
  bool only_known = known == arity;
  for (const auto& a : all) {
    if (only_known && !a.known) continue;
    st.args.push_back(a.name);
    st.arg_ranges.push_back(range(a.w.b, a.w.e));
  }
}

void Reader::arg_group(u32 b, u32 e, PlanStepText& st) const {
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

void Reader::set_op(PlanStepText& st, const std::vector<Word>& ws, std::size_t count) const {
  std::string n = joined_norm(ws, 0, count);
  if (const Names::Op* op = m_names.op(n)) {
    st.operation = op->name;
  } else {
    st.operation = std::string(view(ws[0].b, ws[count - 1].e));
  }
  st.op_range = range(ws[0].b, ws[count - 1].e);
}

std::optional<PlanStepText> Reader::item(u32 b, u32 e, u32& end_used) const {
  end_used = e;
  b = strip_prefix(b, e);
  while (b < e && (m_text[b] == '"' || m_text[b] == '\'' || m_text[b] == '[')) ++b;
  e = strip_suffix(b, e);
  if (b >= e) return std::nullopt;
  if (m_text[b] == '(') return sexpr_item(b, e, end_used);
  u32 paren = b;
  while (paren < e && (alnum(m_text[paren]) || m_text[paren] == '_' || m_text[paren] == '-' || m_text[paren] == ' ' ||
                       m_text[paren] == '.'))
    ++paren;
  std::vector<Word> head = words(b, paren);
  // "robot.pick(...)": the last word before the parenthesis is the operation.
  if (!head.empty() && head.back().b > b && m_text[head.back().b - 1] == '.') head.erase(head.begin(), head.end() - 1);
  // Several words before the parenthesis are an operation only if they spell one ("Toggle On(Faucet)"); otherwise
  // the parenthesis is prose: "Pick the apple (from the table)".
  bool call = paren < e && m_text[paren] == '(' && !head.empty() && head.size() <= 3 &&
              (head.size() == 1 || m_names.op(joined_norm(head, 0, head.size())) != nullptr);
  if (call) return call_item(b, paren, e, head, end_used);
  return words_item(b, e, end_used);
}

// (pick apple table)
std::optional<PlanStepText> Reader::sexpr_item(u32 b, u32 e, u32& end_used) const {
  u32 close = match(b, e);
  if (close == e) return std::nullopt;
  std::vector<Word> ws = words(b + 1, close);
  if (ws.empty()) return std::nullopt;
  PlanStepText st;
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

// Pick(Apple, Table): `head` are the words before the parenthesis at `paren`.
std::optional<PlanStepText> Reader::call_item(u32 b, u32 paren, u32 e, const std::vector<Word>& head,
                                              u32& end_used) const {
  PlanStepText st;
  u32 close = match(paren, e);
  set_op(st, head, head.size());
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
std::optional<PlanStepText> Reader::words_item(u32 b, u32 e, u32& end_used) const {
  std::vector<Word> ws = words(b, e);
  std::size_t skip = 0;
  while (skip < ws.size() && is_filler_word(norm(view(ws[skip].b, ws[skip].e)))) ++skip;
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
    PlanStepText st;
    set_op(st, rest, k);
    args_from_words(rest, k, op->arity, st);
    st.range = range(ws.front().b, rest.back().e);
    end_used = stop;
    return st;
  }
  return std::nullopt;
}

// The position of the parenthesis closing the one at `open`, or e.
u32 Reader::match(u32 open, u32 e) const {
  int depth = 0;
  for (u32 i = open; i < e; ++i) {
    if (m_text[i] == '(') ++depth;
    if (m_text[i] == ')' && --depth == 0) return i;
  }
  return e;
}

bool Reader::starts_step(u32 b, u32 e) const {
  u32 used = 0;
  return item(b, e, used).has_value();
}

void Reader::segment(u32 b, u32 e, PlanText& out, domain::Diagnostics* skipped) const {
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

void Reader::pieces(u32 b, u32 e, PlanText& out, domain::Diagnostics* skipped) const {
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

}  // namespace t2r::translators::reply_reading
