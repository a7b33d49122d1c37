#include "t2r/llm/oracle_reading.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace t2r::llm {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool contains(std::string_view text, std::string_view what) { return text.find(what) != std::string_view::npos; }

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t b = 0;
  while (b <= text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string_view::npos) e = text.size();
    std::string_view l = text.substr(b, e - b);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    out.push_back(l);
    b = e + 1;
  }
  return out;
}

// The text after `prefix` on the last line that starts with it (the query comes after the demonstrations).
std::optional<std::string> last_field(std::string_view text, std::string_view prefix) {
  std::optional<std::string> found;
  for (auto l : lines_of(text)) {
    std::string_view t = trim(l);
    if (t.substr(0, prefix.size()) == prefix) found = std::string(trim(t.substr(prefix.size())));
  }
  return found;
}

ReplyFormat format_of(std::string_view system) {
  if (contains(system, "answer with one line and no reasoning")) return ReplyFormat::AnswerOnly;
  if (contains(system, "reason in one single step")) return ReplyFormat::OneStep;
  if (contains(system, "only the last step also has a Plan line")) return ReplyFormat::NoAdjust;
  if (contains(system, "each with exactly these two lines")) return ReplyFormat::NoConsequence;
  if (contains(system, "each with one line")) return ReplyFormat::NoCauseConsequence;
  return ReplyFormat::ThreeHop;
}

std::vector<std::string> names_in(std::string_view list) {
  std::vector<std::string> out;
  for (auto& item : split_items(list)) {
    std::string s = item;
    s.erase(std::remove_if(s.begin(), s.end(), [](char c) { return c == '\'' || c == '"'; }), s.end());
    if (!s.empty()) out.push_back(s);
  }
  return out;
}

// The objects a prompt lists: the Constraint Statement's "Objects in the scene:" line or a program's objects = [...].
std::vector<std::string> listed_objects(std::string_view text) {
  if (auto l = last_field(text, "Objects in the scene:")) return names_in(*l);
  if (auto l = last_field(text, "objects = [")) {
    std::string s = *l;
    if (!s.empty() && s.back() == ']') s.pop_back();
    return names_in(s);
  }
  return {};
}

bool is_def_line(std::string_view l) {
  l = trim(l);
  return l.substr(0, 4) == "def " && l.size() > 7 && l.substr(l.size() - 3) == "():";
}

std::string_view last_nonempty_line(std::string_view text) {
  auto ls = lines_of(text);
  for (auto it = ls.rbegin(); it != ls.rend(); ++it)
    if (!trim(*it).empty()) return trim(*it);
  return {};
}

// "Write candidate 2 for Step 3 in ..." / "Write candidate 1 for the Final Plan line in ..."
void read_tot_request(std::string_view last, PromptReading& r) {
  std::size_t at = last.find("Write candidate ");
  if (at == std::string_view::npos) return;
  std::size_t i = at + 16, n = 0;
  while (i < last.size() && std::isdigit(static_cast<unsigned char>(last[i]))) n = n * 10 + (last[i++] - '0');
  r.candidate = n > 0 ? n - 1 : 0;
  std::size_t step = last.find(" for Step ", i);
  std::size_t line_end = last.find('\n', at);
  if (step != std::string_view::npos && step < line_end) {
    std::size_t j = step + 10, d = 0;
    while (j < last.size() && std::isdigit(static_cast<unsigned char>(last[j]))) d = d * 10 + (last[j++] - '0');
    r.depth = d;
  }
}

std::vector<std::string> read_candidates(std::string_view last) {
  std::vector<std::string> out;
  std::string* cur = nullptr;
  bool in_list = false;
  for (auto l : lines_of(last)) {
    std::string_view t = trim(l);
    if (t == "Candidates for the next part:") {
      in_list = true;
      continue;
    }
    if (!in_list) continue;
    if (t.substr(0, 10) == "Candidate " && !t.empty() && t.back() == ':') {
      out.emplace_back();
      cur = &out.back();
      continue;
    }
    if (t.substr(0, 15) == "Which candidate") break;
    if (cur) {
      if (!cur->empty()) *cur += "\n";
      *cur += std::string(l);
    }
  }
  return out;
}

// The query fields of a Re-planning Prompt or of CAPE's prompt.
void read_query(std::string_view user, PromptReading& r) {
  if (auto t = last_field(user, "Task:")) r.directive = *t;
  r.objects = listed_objects(user);
  r.process = last_field(user, "Process:");
  if (auto c = last_field(user, "Change:")) r.change = *c;
  r.original_plan = last_field(user, "Original Plan:");
}

void read_repairs(const std::vector<ChatMessage>& messages, std::size_t first_user, PromptReading& r) {
  for (std::size_t i = first_user + 1; i + 1 < messages.size(); ++i) {
    if (messages[i].role == "assistant" && messages[i + 1].role == "user") {
      r.repairs.push_back({messages[i].content, messages[i + 1].content});
      ++i;
    }
  }
}

}  // namespace

std::vector<std::string> split_items(std::string_view text) {
  std::vector<std::string> out;
  int depth = 0;
  std::size_t b = 0;
  auto push = [&](std::size_t e) {
    std::string_view item = trim(text.substr(b, e - b));
    if (!item.empty() && item != "(none)" && item != "[]") out.emplace_back(item);
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '(' || c == '[') ++depth;
    if ((c == ')' || c == ']') && depth > 0) --depth;
    if (c == ',' && depth == 0) {
      push(i);
      b = i + 1;
    }
  }
  push(text.size());
  return out;
}

PromptReading read_prompt(const std::vector<ChatMessage>& messages) {
  PromptReading r;
  std::string system;
  std::size_t first_user = messages.size(), last_user = messages.size();
  for (std::size_t i = 0; i < messages.size(); ++i) {
    if (messages[i].role == "system") system += messages[i].content + "\n";
    if (messages[i].role == "user") {
      if (first_user == messages.size()) first_user = i;
      last_user = i;
    }
  }
  if (first_user == messages.size()) return r;
  const std::string& first = messages[first_user].content;
  const std::string& last = messages[last_user].content;
  r.format = format_of(system);

  if (contains(last, "Tree-of-Thought")) {
    r.understood = true;
    read_query(first, r);
    if (contains(last, "Candidates for the next part:")) {
      r.purpose = PromptPurpose::TotVote;
      r.candidates = read_candidates(last);
    } else {
      r.purpose = PromptPurpose::TotPropose;
      read_tot_request(last, r);
    }
    return r;
  }
  if (contains(last, "Question: is ") && contains(last, "True or False")) {
    r.understood = true;
    r.purpose = PromptPurpose::AssertCheck;
    r.format = ReplyFormat::TrueFalse;
    r.scene = last_field(last, "Scene:");
    std::size_t q = last.rfind("Question: is ");
    std::size_t e = last.find(" true?", q);
    if (e != std::string::npos) r.question = std::string(trim(std::string_view(last).substr(q + 13, e - q - 13)));
    return r;
  }
  std::string_view tail = last_nonempty_line(last);
  if (tail == "Robot:") {  // Inner Monologue: the dialogue so far, the task in the system message
    r.understood = true;
    r.purpose = PromptPurpose::NextAction;
    r.format = ReplyFormat::Action;
    if (auto t = last_field(system, "Task:")) r.directive = *t;
    r.objects = listed_objects(system);
    r.scene = last_field(last, "Scene:");
    return r;
  }
  if (tail == "Next step:") {  // CAPE
    r.understood = true;
    r.purpose = PromptPurpose::NextAction;
    r.format = ReplyFormat::Action;
    read_query(last, r);
    r.process = last_field(last, "Steps so far:");
    if (auto e = last_field(last, "Error:")) {
      std::string s = *e;
      std::size_t cut = s.find(" A correct step would be to");
      r.error = cut == std::string::npos ? s : s.substr(0, cut);
    }
    return r;
  }
  if (last_field(first, "Original Plan:")) {
    r.understood = true;
    r.purpose = PromptPurpose::OnPlanner;
    read_query(first, r);
    read_repairs(messages, first_user, r);
    return r;
  }
  if (is_def_line(last_nonempty_line(first))) {
    r.understood = true;
    r.purpose = contains(first, "assert(") ? PromptPurpose::Program : PromptPurpose::OffPlanner;
    r.format = ReplyFormat::Program;
    if (auto t = last_field(first, "# Task:")) r.directive = *t;
    r.objects = listed_objects(first);
    r.initial_facts = last_field(first, "# Facts at the start:");
    read_repairs(messages, first_user, r);
    return r;
  }
  return r;
}

}  // namespace t2r::llm
