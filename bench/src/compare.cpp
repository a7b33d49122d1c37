#include "t2r/bench/compare.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "t2r/bench/metrics.hpp"

namespace t2r::bench {

namespace {

std::string f2(double v) { return fmt::format("{:.2f}", v); }

std::string value_after(const std::string& label, const std::string& key) {
  auto at = label.find(key + "=");
  if (at == std::string::npos) return "";
  auto end = label.find(' ', at);
  return label.substr(at + key.size() + 1, end == std::string::npos ? std::string::npos : end - at - key.size() - 1);
}

struct Column {
  std::string name;  // "run 1: oracle"
  Metrics metrics;
};

const char* kTypes[] = {"none-impactful", "facilitative", "obstructive", "mixed"};

// The rates of one cell of a method's table, or null when the run has no such cell.
const Rates* find_in(const MethodMetrics* mm, std::map<std::string, Rates> MethodMetrics::*table,
                     const std::string& key) {
  if (!mm) return nullptr;
  auto it = (mm->*table).find(key);
  return it == (mm->*table).end() ? nullptr : &it->second;
}

}  // namespace

std::string short_label(const std::string& backend_label) {
  if (backend_label.rfind("oracle+mistakes(", 0) == 0) return backend_label.substr(0, backend_label.find(')') + 1);
  std::string kind = backend_label.substr(0, backend_label.find(' '));
  std::string model = value_after(backend_label, "model");
  return model.empty() ? kind : kind + " " + model;
}

std::string render_comparison(const std::vector<ComparedRun>& runs, const Suite& suite) {
  std::vector<std::string> methods;
  std::vector<Column> cols;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (const auto& m : runs[i].run.methods)
      if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
    cols.push_back({fmt::format("run {}: {}", i + 1, short_label(runs[i].run.backend_label)),
                    compute_metrics(runs[i].run.records, runs[i].run.methods)});
  }
  std::string md = fmt::format("# Comparison: {}\n\n", suite.name);
  md += "Column groups (each a separate run; nothing is merged):\n\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i].run;
    md += fmt::format("- **{}** — backend `{}`; seed {}; repair rounds {}; {} episodes; `{}`\n", cols[i].name,
                      r.backend_label.empty() ? "none" : r.backend_label, r.seed ? std::to_string(*r.seed) : "?",
                      r.repair_rounds ? std::to_string(*r.repair_rounds) : "?", r.records.size(), runs[i].dir);
  }
  auto header = [&](const std::vector<std::string>& per_run) {
    std::string h = "| method |", sep = "|---|";
    for (const auto& c : cols)
      for (const auto& p : per_run) {
        h += fmt::format(" {} {} |", c.name, p);
        sep += "---|";
      }
    return h + "\n" + sep + "\n";
  };
  auto cell_rates = [&](const Rates* r, bool er_sr_spl) -> std::string {
    if (!r || r->n == 0) return er_sr_spl ? " — | — | — |" : " — |";
    return er_sr_spl ? fmt::format(" {} | {} | {} |", f2(r->er()), f2(r->sr()), f2(r->spl())) : "";
  };
  md += "\n## All episodes: ER, SR, SPL\n\n" + header({"ER", "SR", "SPL"});
  for (const auto& m : methods) {
    md += "| `" + m + "` |";
    for (const auto& c : cols) {
      const auto* mm = c.metrics.find(m);
      md += cell_rates(mm ? &mm->all : nullptr, true);
    }
    md += "\n";
  }
  bool by_type = std::find(suite.tables.begin(), suite.tables.end(), TableKind::ByType) != suite.tables.end();
  for (const char* type : kTypes) {
    if (!by_type) break;
    bool any = false;
    for (const auto& c : cols)
      for (const auto& mm : c.metrics.methods) any = any || mm.by_type.count(type);
    if (!any) continue;
    md += fmt::format("\n## Table I: {} interference\n\n", type) + header({"ER", "SR", "SPL"});
    for (const auto& m : methods) {
      md += "| `" + m + "` |";
      for (const auto& c : cols) {
        md += cell_rates(find_in(c.metrics.find(m), &MethodMetrics::by_type, type), true);
      }
      md += "\n";
    }
  }
  if (std::find(suite.tables.begin(), suite.tables.end(), TableKind::SeenUnseen) != suite.tables.end()) {
    md += "\n## Table III: seen and unseen success rates\n\n" + header({"SSR", "USR"});
    for (const auto& m : methods) {
      md += "| `" + m + "` |";
      for (const auto& c : cols) {
        const auto* mm = c.metrics.find(m);
        md += mm ? fmt::format(" {} | {} |", mm->seen.n ? f2(mm->seen.sr()) : "—",
                               mm->unseen.n ? f2(mm->unseen.sr()) : "—")
                 : " — | — |";
      }
      md += "\n";
    }
  }
  if (std::find(suite.tables.begin(), suite.tables.end(), TableKind::PerTask) != suite.tables.end()) {
    std::vector<std::string> groups;
    for (const auto& v : suite.variants)
      if (std::find(groups.begin(), groups.end(), v.group) == groups.end()) groups.push_back(v.group);
    md += "\n## Table IV: successful rounds per task\n\n";
    std::string h = "| method | task |", sep = "|---|---|";
    for (const auto& c : cols) {
      h += " " + c.name + " |";
      sep += "---|";
    }
    md += h + "\n" + sep + "\n";
    for (const auto& m : methods)
      for (const auto& g : groups) {
        md += "| `" + m + "` | " + g + " |";
        for (const auto& c : cols) {
          const Rates* r = find_in(c.metrics.find(m), &MethodMetrics::by_group, g);
          md += r ? fmt::format(" {}/{} |", r->successes, r->n) : " — |";
        }
        md += "\n";
      }
  }
  return md;
}

}  // namespace t2r::bench
