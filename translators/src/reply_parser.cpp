#include "t2r/translators/reply_parser.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "reply_reading.hpp"

namespace t2r::translators {

using domain::Diagnostics;
using domain::Expected;
using domain::SourceFilePtr;
using domain::SourceRange;
using domain::Task;
using reply_reading::Candidate;
using reply_reading::Label;
using reply_reading::LabelInfo;
using reply_reading::Line;
using reply_reading::norm;
using reply_reading::Reader;
using reply_reading::space;
using reply_reading::split_lines;
using reply_reading::u32;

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

// Every plan the reply holds, collected line by line; then the one the reply ends with is chosen.
class Extractor {
 public:
  Extractor(const SourceFilePtr& file, const Task& task) : m_r(file, task), m_lines(split_lines(file->text())) {}

  Expected<ReplyPlanText> run() {
    scan();
    if (!m_json) {
      const std::string& t = m_r.text();
      u32 b = 0, e = static_cast<u32>(t.size());
      while (b < e && space(t[b])) ++b;
      if (b < e && (t[b] == '[' || t[b] == '{')) try_json(b, e);
    }
    return choose();
  }

 private:
  void scan() {
    bool in_fence = false;
    u32 fence_body = 0;
    for (std::size_t i = 0; i < m_lines.size(); ++i) {
      Line ln = m_lines[i];
      if (fence_line(m_r, ln)) {
        if (!in_fence) {
          fence_body = i + 1 < m_lines.size() ? m_lines[i + 1].b : ln.e;
        } else {
          try_json(fence_body, ln.b);
        }
        in_fence = !in_fence;
        close_run();
        continue;
      }
      LabelInfo lab = label_of(m_r, ln);
      if (lab.numbered && lab.content < ln.e && m_r.starts_step(lab.content, ln.e)) lab.kind = Label::None;
      if (lab.kind == Label::Final || lab.kind == Label::Step) {
        close_run();
        i = labelled_plan(i, lab);
        continue;
      }
      if (lab.kind == Label::Other || blank(m_r, ln)) {
        close_run();
        continue;
      }
      if (comment_line(m_r, ln)) continue;  // `# 2: open the fridge` inside a program keeps the block together
      action_line(i);
    }
    close_run();
  }

  // The plan after a "Final Plan:" or "Plan:" label on line i, on the line or under it; returns the last line used.
  std::size_t labelled_plan(std::size_t i, const LabelInfo& lab) {
    const Line ln = m_lines[i];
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
    (lab.kind == Label::Final ? m_finals : m_steps).push_back(std::move(c));
    return i;
  }

  // A line without a label: one more of a block of action lines, or the end of one.
  void action_line(std::size_t i) {
    const Line ln = m_lines[i];
    u32 b = m_r.strip_prefix(ln.b, ln.e);
    if (b < ln.e && m_r.starts_step(ln.b, ln.e)) {
      if (!m_run_start) {
        m_run_start = i;
        m_run.plan.file = m_r.file();
        m_run.range = m_r.range(ln.b, ln.e);
      }
      m_r.segment(ln.b, ln.e, m_run.plan, nullptr);
      m_run.range.end = ln.e;
    } else {
      close_run();
    }
  }

  void close_run() {
    if (m_run_start && !m_run.plan.steps.empty()) m_block = std::move(m_run);
    m_run_start.reset();
    m_run = Candidate{};
  }

  // The final plan line wins, then JSON, then the last per-step plan line, then the last block of actions.
  Expected<ReplyPlanText> choose() {
    ReplyPlanText out;
    Candidate chosen;
    auto intermediates = [&](std::size_t upto_steps, std::size_t upto_finals) {
      for (std::size_t k = 0; k < upto_steps; ++k) out.intermediate.push_back(m_steps[k].plan);
      for (std::size_t k = 0; k < upto_finals; ++k) out.intermediate.push_back(m_finals[k].plan);
    };
    if (!m_finals.empty()) {
      chosen = std::move(m_finals.back());
      out.source = ReplyPlanSource::FinalPlanLine;
      intermediates(m_steps.size(), m_finals.size() - 1);
    } else if (m_json) {
      chosen = std::move(*m_json);
      out.source = ReplyPlanSource::Json;
      out.intermediate = std::move(m_json_intermediate);
    } else if (!m_steps.empty()) {
      chosen = std::move(m_steps.back());
      out.source = ReplyPlanSource::StepPlanLine;
      intermediates(m_steps.size() - 1, 0);
    } else if (m_block) {
      chosen = std::move(*m_block);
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
    Candidate tmp;
    if (!json_plan(m_r, s, f, tmp, nullptr)) return false;
    c.plan = std::move(tmp.plan);
    c.warnings = std::move(tmp.warnings);
    return true;
  }

  // A JSON plan in [b, e) (a code fence's body, or the whole reply) becomes the reply's JSON plan.
  void try_json(u32 b, u32 e) {
    u32 s = b;
    while (s < e && space(m_r.text()[s])) ++s;
    if (s >= e || (m_r.text()[s] != '[' && m_r.text()[s] != '{')) return;
    Candidate c;
    std::vector<PlanText> inter;
    if (!json_plan(m_r, s, e, c, &inter)) return;
    m_json = std::move(c);
    m_json_intermediate = std::move(inter);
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
  std::vector<Candidate> m_finals, m_steps;  // after "Final Plan:" and after "Plan:" labels, in order
  std::optional<Candidate> m_block, m_json;  // the last block of action lines; the last JSON plan
  std::vector<PlanText> m_json_intermediate;
  std::optional<std::size_t> m_run_start;  // the first line of the block of action lines being read
  Candidate m_run;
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
