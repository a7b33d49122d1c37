#include "t2r/bench/report.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "t2r/domain/text.hpp"

namespace t2r::bench {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

using domain::xml_escape;

std::string f2(double v) { return fmt::format("{:.2f}", v); }
std::string f3(double v) { return fmt::format("{:.3f}", v); }

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string safe_name(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "_" : out;
}

json rates_json(const Rates& r) {
  return {{"n", r.n},
          {"er", r.er()},
          {"sr", r.sr()},
          {"spl", r.spl()},
          {"successes", r.successes},
          {"executable", r.executable}};
}

// A diff of two plans by longest common subsequence: each entry is (op, action) with op ' ', '+' or '-'.
std::vector<std::pair<char, std::string>> plan_diff(const std::vector<std::string>& a,
                                                    const std::vector<std::string>& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> l(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;) l[i][j] = a[i] == b[j] ? l[i + 1][j + 1] + 1 : std::max(l[i + 1][j], l[i][j + 1]);
  std::vector<std::pair<char, std::string>> out;
  std::size_t i = 0, j = 0;
  while (i < n && j < m) {
    if (a[i] == b[j]) {
      out.push_back({' ', a[i]});
      ++i, ++j;
    } else if (l[i + 1][j] >= l[i][j + 1]) {
      out.push_back({'-', a[i++]});
    } else {
      out.push_back({'+', b[j++]});
    }
  }
  while (i < n) out.push_back({'-', a[i++]});
  while (j < m) out.push_back({'+', b[j++]});
  return out;
}

}  // namespace

std::string episode_page_path(const EpisodeRecord& r) {
  return "episodes/" + safe_name(r.method) + "/" + safe_name(r.variant) + ".html";
}

std::string render_results_json(const Metrics& m, const std::vector<EpisodeRecord>& records, const ReportOptions& o) {
  json j;
  j["suite"] = o.suite;
  j["backend"] = o.backend_label;
  j["episodes"] = records.size();
  j["complete"] = o.expected_episodes == 0 || records.size() == o.expected_episodes;
  json methods = json::array();
  for (const auto& mm : m.methods) {
    json x;
    x["method"] = mm.method;
    x["describe"] = mm.backend;
    x["all"] = rates_json(mm.all);
    json bt = json::object();
    for (const auto& [t, r] : mm.by_type) bt[t] = rates_json(r);
    x["by_type"] = std::move(bt);
    x["ssr"] = mm.seen.n ? json(mm.seen.sr()) : json(nullptr);
    x["usr"] = mm.unseen.n ? json(mm.unseen.sr()) : json(nullptr);
    json bg = json::object();
    for (const auto& [g, r] : mm.by_group) bg[g] = {{"successes", r.successes}, {"rounds", r.n}};
    x["by_group"] = std::move(bg);
    x["per_episode"] = {{"llm_calls", mm.llm_calls},
                        {"prompt_tokens", mm.prompt_tokens},
                        {"completion_tokens", mm.completion_tokens},
                        {"repair_rounds", mm.repair_rounds},
                        {"seconds", mm.seconds},
                        {"planning_seconds", mm.planning_seconds},
                        {"prompting_seconds", mm.prompting_seconds},
                        {"verification_seconds", mm.verification_seconds},
                        {"motion_seconds", mm.motion_seconds}};
    x["classification"] = {{"labelled", mm.labelled_changes},
                           {"agreeing", mm.agreeing_changes},
                           {"accuracy", mm.classification_accuracy()}};
    methods.push_back(std::move(x));
  }
  j["methods"] = std::move(methods);
  json eps = json::array();
  for (const auto& r : records)
    eps.push_back({{"variant", r.variant},
                   {"method", r.method},
                   {"type", r.type},
                   {"group", r.group},
                   {"seen", r.seen},
                   {"success", r.success},
                   {"executable", r.executable},
                   {"L", r.actions},
                   {"L_gt", r.l_gt},
                   {"spl", r.spl()},
                   {"end_reason", r.end_reason},
                   {"page", episode_page_path(r)}});
  j["episodes_list"] = std::move(eps);
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string render_results_csv(const std::vector<EpisodeRecord>& records) {
  std::string out =
      "variant,group,type,seen,method,success,executable,L,L_gt,base_length,spl,failed_actions,reactions,llm_calls,"
      "prompt_tokens,completion_tokens,repair_rounds,rejected_plans,seconds,planning_seconds,prompting_seconds,"
      "verification_seconds,motion_seconds,end_reason\n";
  for (const auto& r : records) {
    out += fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{:.4f},{},{},{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}\n",
        csv_cell(r.variant), csv_cell(r.group), r.type, r.seen ? 1 : 0, csv_cell(r.method), r.success ? 1 : 0,
        r.executable ? 1 : 0, r.actions, r.l_gt, r.base_length, r.spl(), r.failed_actions, r.reactions, r.llm_calls,
        r.prompt_tokens, r.completion_tokens, r.repair_rounds, r.rejected_plans, r.seconds, r.planning_seconds,
        r.prompting_seconds, r.verification_seconds, r.motion_seconds, csv_cell(r.end_reason));
  }
  return out;
}

namespace {

// The run's facts and the definitions the tables use.
std::string md_preamble(const Metrics& m, const std::vector<EpisodeRecord>& records, const ReportOptions& o) {
  std::string md = fmt::format("# Benchmark report: {}\n\n", o.suite);
  if (!o.description.empty()) md += o.description + "\n\n";
  md += fmt::format("- episodes: {}", records.size());
  if (o.expected_episodes && records.size() != o.expected_episodes)
    md += fmt::format(" of {} (INCOMPLETE: resume the run to finish it)", o.expected_episodes);
  md += "\n";
  md += fmt::format("- LLM backend: {}\n", o.backend_label.empty() ? "none" : o.backend_label);
  for (const auto& mm : m.methods) md += fmt::format("- `{}`: {}\n", mm.method, mm.backend);
  if (!o.command.empty()) md += fmt::format("- command: `{}`\n", o.command);
  for (const auto& n : o.notes) md += "- " + n + "\n";
  std::size_t external = 0;
  for (const auto& r : records) external += r.external_error ? 1 : 0;
  if (external) {
    md += fmt::format(
        "- **{} episode(s) ended with an external error** (the LLM endpoint failed); they count as failed and not "
        "executable, so the rates below understate the method: see the `end` column of the episodes\n",
        external);
  }
  md +=
      "- L_gt is the length of the episode the optimal full-model STRIPS planner executes; "
      "SPL = (1/n) sum L_gt / max(L_gt, L) * SR.\n\n";
  return md;
}

std::string md_table_by_type(const Metrics& m) {
  const auto types = present_types(m);
  std::string md = "## Table I: executability, success and SPL per interference type\n\n| Method |";
  for (const auto& t : types) md += fmt::format(" {0} ER | {0} SR | {0} SPL |", interference_type_title(t));
  md += "\n|---|";
  for (std::size_t i = 0; i < types.size(); ++i) md += "---:|---:|---:|";
  md += "\n";
  for (const auto& mm : m.methods) {
    md += fmt::format("| {} |", mm.method);
    for (const auto& t : types) {
      auto it = mm.by_type.find(t);
      if (it == mm.by_type.end())
        md += " - | - | - |";
      else
        md += fmt::format(" {} | {} | {} |", f2(it->second.er()), f2(it->second.sr()), f2(it->second.spl()));
    }
    md += "\n";
  }
  md += "\n![SR per interference type](charts/sr.svg)\n![SPL per interference type](charts/spl.svg)\n\n";
  return md;
}

std::string md_table_examples(const Metrics& m, const std::vector<EpisodeRecord>& records) {
  std::string md = "## Table II: example tasks, required actions |A| and extra actions per interference\n\n";
  md += "| Task | \\|A\\| | Interference | Δ\\|A\\| (optimal) |";
  for (const auto& mm : m.methods) md += fmt::format(" {} L |", mm.method);
  md += "\n|---|---:|---|---:|";
  for (std::size_t i = 0; i < m.methods.size(); ++i) md += "---:|";
  md += "\n";
  std::vector<std::string> seen_variants;
  for (const auto& r : records) {
    if (!r.example || std::find(seen_variants.begin(), seen_variants.end(), r.variant) != seen_variants.end()) continue;
    seen_variants.push_back(r.variant);
    std::string inter;
    for (const auto& n : r.interferences) inter += (inter.empty() ? "" : ", ") + n;
    long delta = static_cast<long>(r.l_gt) - static_cast<long>(r.base_length);
    md += fmt::format("| {} | {} | {} | {:+d} |", md_cell(r.directive.empty() ? r.group : r.directive), r.base_length,
                      md_cell(inter), delta);
    for (const auto& mm : m.methods) {
      auto it = std::find_if(records.begin(), records.end(),
                             [&](const EpisodeRecord& x) { return x.variant == r.variant && x.method == mm.method; });
      if (it == records.end())
        md += " - |";
      else
        md += fmt::format(" {} {} |", it->actions, it->success ? "✓" : "✗");
    }
    md += "\n";
  }
  md += "\n";
  return md;
}

std::string md_table_seen_unseen(const Metrics& m) {
  std::string md =
      "## Table III: seen and unseen success rates\n\n| Method | SSR | USR | seen | unseen "
      "|\n|---|---:|---:|---:|---:|\n";
  for (const auto& mm : m.methods)
    md += fmt::format("| {} | {} | {} | {} | {} |\n", mm.method, mm.seen.n ? f3(mm.seen.sr()) : "-",
                      mm.unseen.n ? f3(mm.unseen.sr()) : "-", mm.seen.n, mm.unseen.n);
  md += "\n![SSR and USR per method](charts/seen_unseen.svg)\n\n";
  return md;
}

std::string md_table_per_task(const Metrics& m, const std::vector<EpisodeRecord>& records) {
  std::vector<std::string> groups;
  for (const auto& r : records)
    if (std::find(groups.begin(), groups.end(), r.group) == groups.end()) groups.push_back(r.group);
  std::string md = "## Table IV: successful rounds per task\n\n| Method |";
  for (const auto& g : groups) md += fmt::format(" {} |", md_cell(g));
  md += "\n|---|";
  for (std::size_t i = 0; i < groups.size(); ++i) md += "---:|";
  md += "\n";
  for (const auto& mm : m.methods) {
    md += fmt::format("| {} |", mm.method);
    for (const auto& g : groups) {
      auto it = mm.by_group.find(g);
      md += it == mm.by_group.end() ? " - |" : fmt::format(" {}/{} |", it->second.successes, it->second.n);
    }
    md += "\n";
  }
  md += "\n![Successful rounds per task](charts/per_task.svg)\n\n";
  return md;
}

std::string md_table(TableKind table, const Metrics& m, const std::vector<EpisodeRecord>& records) {
  switch (table) {
    case TableKind::ByType: return md_table_by_type(m);
    case TableKind::Examples: return md_table_examples(m, records);
    case TableKind::SeenUnseen: return md_table_seen_unseen(m);
    case TableKind::PerTask: return md_table_per_task(m, records);
  }
  return {};
}

std::string md_costs(const Metrics& m) {
  std::string md =
      "## Cost per episode (means)\n\n| Method | ER | SR | SPL | LLM calls | prompt tokens | completion tokens | "
      "repair rounds | wall s | planning s | prompting s | verification s | motion s |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& mm : m.methods)
    md += fmt::format(
        "| {} | {} | {} | {} | {:.1f} | {:.0f} | {:.0f} | {:.2f} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | "
        "{:.4f} |\n",
        mm.method, f2(mm.all.er()), f2(mm.all.sr()), f2(mm.all.spl()), mm.llm_calls, mm.prompt_tokens,
        mm.completion_tokens, mm.repair_rounds, mm.seconds, mm.planning_seconds, mm.prompting_seconds,
        mm.verification_seconds, mm.motion_seconds);
  return md;
}

// Each disagreement is listed once, with the first method whose plan showed it.
std::string md_classification(const Metrics& m) {
  std::string md =
      "\n## The engine's interference classification against the suite's labels\n\n"
      "| Method | labelled changes | agreeing | accuracy |\n|---|---:|---:|---:|\n";
  for (const auto& mm : m.methods)
    md += fmt::format("| {} | {} | {} | {} |\n", mm.method, mm.labelled_changes, mm.agreeing_changes,
                      mm.labelled_changes ? f3(mm.classification_accuracy()) : "-");
  std::set<std::string> listed;
  std::string dis;
  for (const auto& mm : m.methods)
    for (const auto& d : mm.disagreements) {
      std::string line = fmt::format("- `{}` / `{}`: suite says {}, engine says {} (with `{}`'s plan)\n", d.variant,
                                     d.change, d.suite_label, d.engine_label, mm.method);
      if (listed.insert(d.variant + d.change + d.engine_label).second) dis += line;
    }
  md += dis.empty() ? "\nNo disagreements.\n" : "\nDisagreements:\n\n" + dis;
  return md;
}

std::string md_episodes(const std::vector<EpisodeRecord>& records) {
  std::string md =
      "\n## Episodes\n\n| Variant | Type | Method | result | L | L_gt | end |\n|---|---|---|---|---:|---:|---|\n";
  for (const auto& r : records)
    md += fmt::format("| [{}]({}) | {} | {} | {} | {} | {} | {} |\n", md_cell(r.variant), episode_page_path(r), r.type,
                      r.method, r.success ? "success" : (r.executable ? "failed" : "failed, not executable"), r.actions,
                      r.l_gt, md_cell(r.end_reason));
  return md;
}

}  // namespace

std::string render_markdown(const Metrics& m, const std::vector<EpisodeRecord>& records, const ReportOptions& o) {
  std::string md = md_preamble(m, records, o);
  for (auto table : o.tables) md += md_table(table, m, records);
  md += md_costs(m);
  md += md_classification(m);
  md += md_episodes(records);
  return md;
}

std::string render_episode_html(const EpisodeRecord& r) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  h += fmt::format("<title>{} / {}</title>\n", xml_escape(r.method), xml_escape(r.variant));
  h += "<style>\nbody{font-family:sans-serif;margin:2em;max-width:70em}\n"
       ".a{display:inline-block;margin:2px;padding:2px 6px;border-radius:4px;border:1px solid #999;"
       "font-family:monospace;font-size:90%}\n"
       ".keep{background:#eee}.add{background:#c8f0c8;border-color:#3a3}.del{background:#f6c6c6;border-color:#c33;"
       "text-decoration:line-through}\n.ok{background:#dff5df}.fail{background:#f9d0d0}\n"
       ".change{background:#fff1c6;padding:4px 8px;margin:6px 0;border-left:4px solid #e0a800}\n"
       "td,th{padding:2px 8px;text-align:left}pre{white-space:pre-wrap;background:#f6f6f6;padding:6px}\n</style>\n";
  h += "</head>\n<body>\n";
  h += fmt::format("<h1>{} on {}</h1>\n", xml_escape(r.method), xml_escape(r.variant));
  h += "<table>\n";
  auto row = [&](const std::string& k, const std::string& v) {
    h += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", xml_escape(k), xml_escape(v));
  };
  row("directive", r.directive);
  row("task", r.group);
  row("interference type", r.type);
  row("result", r.success ? "success" : "failure");
  row("executable", r.executable ? "yes" : "no");
  row("actions L / L_gt", fmt::format("{} / {}", r.actions, r.l_gt));
  row("SPL", fmt::format("{:.3f}", r.spl()));
  row("end", r.end_reason);
  row("method", r.backend);
  row("LLM calls / tokens", fmt::format("{} / {}+{}", r.llm_calls, r.prompt_tokens, r.completion_tokens));
  h += "</table>\n";

  h += "<h2>Plans across re-planning steps</h2>\n<p>Each plan is compared with what was left of the previous one: "
       "<span class=\"a keep\">kept</span> <span class=\"a add\">added</span> "
       "<span class=\"a del\">dropped</span>.</p>\n";
  std::vector<std::string> previous;
  std::size_t previous_at = 0;
  for (std::size_t k = 0; k < r.plans.size(); ++k) {
    const auto& p = r.plans[k];
    // The previous plan minus the steps executed since it was stored.
    std::vector<std::string> left = previous;
    std::size_t executed = p.at_step >= previous_at ? p.at_step - previous_at : 0;
    left.erase(left.begin(), left.begin() + static_cast<long>(std::min(executed, left.size())));
    h += fmt::format("<h3>P{} after {} actions: {}</h3>\n", k, p.at_step, xml_escape(p.reason));
    std::vector<std::string> before = left;
    for (std::size_t s = 0; s < p.intermediate.size(); ++s) {
      h += fmt::format("<div>step {} of the reasoning:", s + 1);
      for (const auto& [op, a] : plan_diff(before, p.intermediate[s]))
        h += fmt::format(" <span class=\"a {}\">{}</span>",
                         op == '+'   ? "add"
                         : op == '-' ? "del"
                                     : "keep",
                         xml_escape(a));
      h += "</div>\n";
      before = p.intermediate[s];
    }
    h += "<div>";
    if (k > 0 || !p.intermediate.empty()) {
      for (const auto& [op, a] : plan_diff(before, p.plan))
        h += fmt::format(" <span class=\"a {}\">{}</span>",
                         op == '+'   ? "add"
                         : op == '-' ? "del"
                                     : "keep",
                         xml_escape(a));
    } else {
      for (const auto& a : p.plan) h += fmt::format(" <span class=\"a keep\">{}</span>", xml_escape(a));
    }
    if (p.plan.empty()) h += " (empty plan)";
    h += "</div>\n";
    previous = p.plan;
    previous_at = p.at_step;
  }

  h += "<h2>Timeline</h2>\n<ol>\n";
  for (const auto& e : r.trace) {
    if (e.kind == "step") {
      h += fmt::format("<li><span class=\"a {}\">{}</span>", e.ok ? "ok" : "fail", xml_escape(e.text));
      for (const auto& d : e.details) h += fmt::format(" {};", xml_escape(d));
      h += "</li>\n";
    } else if (e.kind == "change") {
      h += fmt::format("<li><div class=\"change\">{}", xml_escape(e.text));
      for (const auto& d : e.details) h += "<br/>" + xml_escape(d);
      h += "</div></li>\n";
    } else if (e.kind == "plan") {
      h += fmt::format("<li>plan stored ({})", xml_escape(e.text));
      for (const auto& x : e.exchanges)
        h += fmt::format("<details><summary>{}</summary><pre>{}</pre><pre>{}</pre></details>", xml_escape(x.purpose),
                         xml_escape(x.prompt), xml_escape(x.reply));
      h += "</li>\n";
    } else {
      h += fmt::format("<li><b>{}</b></li>\n", xml_escape(e.text));
    }
  }
  h += "</ol>\n";
  if (!r.changes.empty()) {
    h += "<h2>Changes</h2>\n<table>\n<tr><th>change</th><th>after actions</th><th>suite "
         "label</th><th>engine</th></tr>\n";
    for (const auto& c : r.changes)
      h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", xml_escape(c.name), c.at_step,
                       xml_escape(c.suite_label), xml_escape(c.engine_label));
    h += "</table>\n";
  }
  h += "</body>\n</html>\n";
  return h;
}

std::string render_episode_text(const EpisodeRecord& r) {
  std::string t = fmt::format("{} on {}: {}\n", r.method, r.variant, r.directive);
  t += fmt::format("method: {}\n", r.backend);
  for (const auto& e : r.trace) {
    if (e.kind == "plan") {
      auto it = std::find_if(r.plans.begin(), r.plans.end(), [&](const EpisodeRecord::PlanVersion& p) {
        return p.at_step == e.executed && p.reason == e.text;
      });
      t += fmt::format("  plan ({}):", e.text);
      if (it != r.plans.end()) {
        if (it->plan.empty()) t += " (empty)";
        for (std::size_t i = 0; i < it->plan.size(); ++i) t += fmt::format("{} {}", i ? "," : "", it->plan[i]);
      }
      t += "\n";
    } else if (e.kind == "step") {
      t += fmt::format("  {:>3}. {} {}", e.executed + 1, e.ok ? "ok  " : "FAIL", e.text);
      for (const auto& d : e.details) t += "  [" + d + "]";
      t += "\n";
    } else if (e.kind == "change") {
      t += fmt::format("  !    {}\n", e.text);
    } else {
      t += fmt::format("  end: {}\n", e.text);
    }
  }
  for (const auto& c : r.changes)
    t += fmt::format("change {} after {} actions: suite label {}, engine says {}\n", c.name, c.at_step, c.suite_label,
                     c.engine_label);
  t += fmt::format("result: {}, {} actions (optimal episode: {}), {}executable, SPL {:.3f}\n",
                   r.success ? "success" : "failure", r.actions, r.l_gt, r.executable ? "" : "not ", r.spl());
  if (r.llm_calls)
    t += fmt::format("LLM calls {}, tokens {}+{}, repair rounds {}\n", r.llm_calls, r.prompt_tokens,
                     r.completion_tokens, r.repair_rounds);
  return t;
}

domain::Expected<ReportFiles> write_report(const std::vector<EpisodeRecord>& records, const ReportOptions& o,
                                           const std::string& dir) {
  domain::Diagnostics ds;
  std::error_code ec;
  fs::path base(dir);
  fs::create_directories(base / "charts", ec);
  if (ec) {
    ds.error("E271", fmt::format("cannot create '{}': {}", (base / "charts").string(), ec.message()));
    return ds;
  }
  ReportFiles files;
  auto put = [&](const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path(), ec);
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) ds.error("E271", fmt::format("cannot write '{}'", p.string()));
    return p.string();
  };
  Metrics m = compute_metrics(records, o.methods);
  files.results_json = put(base / "results.json", render_results_json(m, records, o));
  files.results_csv = put(base / "results.csv", render_results_csv(records));
  files.report_md = put(base / "report.md", render_markdown(m, records, o));
  for (const auto& c : render_charts(m, o.tables, {o.suite, o.backend_label, o.expected_episodes}))
    files.charts.push_back(put(base / "charts" / c.file, c.svg));
  for (const auto& r : records) files.episode_pages.push_back(put(base / episode_page_path(r), render_episode_html(r)));
  if (ds.has_errors()) return ds;
  return files;
}

}  // namespace t2r::bench
