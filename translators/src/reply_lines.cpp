// The reply as lines: where each line starts and ends, the labels that head plans ("Final Plan:", "Plan:") or prose
// ("Cause:"), code fences, program comments and blank lines.
#include "reply_reading.hpp"

namespace t2r::translators::reply_reading {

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

}  // namespace t2r::translators::reply_reading
