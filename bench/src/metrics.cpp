#include "t2r/bench/metrics.hpp"

#include <algorithm>

namespace t2r::bench {

void Rates::add(const EpisodeRecord& r) {
  ++n;
  if (r.executable) ++executable;
  if (r.success) ++successes;
  spl_sum += r.spl();
}

TimeShares time_shares(const std::vector<EpisodeRecord>& records) {
  TimeShares t;
  for (const auto& r : records) {
    t.total += r.seconds;
    t.planning += r.planning_seconds;
    t.motion += r.motion_seconds;
    t.prompting += r.prompting_seconds;
    t.verification += r.verification_seconds;
    t.classification += r.classification_seconds;
  }
  return t;
}

const MethodMetrics* Metrics::find(const std::string& method) const {
  for (const auto& m : methods)
    if (m.method == method) return &m;
  return nullptr;
}

Metrics compute_metrics(const std::vector<EpisodeRecord>& records, const std::vector<std::string>& order) {
  Metrics out;
  std::vector<std::string> names = order;
  for (const auto& r : records)
    if (std::find(names.begin(), names.end(), r.method) == names.end()) names.push_back(r.method);
  for (const auto& name : names) {
    MethodMetrics m;
    m.method = name;
    for (const auto& r : records) {
      if (r.method != name) continue;
      if (m.backend.empty()) m.backend = r.backend;
      m.all.add(r);
      m.by_type[r.type].add(r);
      (r.seen ? m.seen : m.unseen).add(r);
      m.by_group[r.group].add(r);
      m.llm_calls += static_cast<double>(r.llm_calls);
      m.prompt_tokens += static_cast<double>(r.prompt_tokens);
      m.completion_tokens += static_cast<double>(r.completion_tokens);
      m.repair_rounds += static_cast<double>(r.repair_rounds);
      m.seconds += r.seconds;
      m.planning_seconds += r.planning_seconds;
      m.prompting_seconds += r.prompting_seconds;
      m.verification_seconds += r.verification_seconds;
      m.motion_seconds += r.motion_seconds;
      for (const auto& c : r.changes) {
        if (c.suite_label == "unlabelled") continue;
        ++m.labelled_changes;
        if (c.suite_label == c.engine_label)
          ++m.agreeing_changes;
        else
          m.disagreements.push_back({r.variant, c.name, c.suite_label, c.engine_label});
      }
    }
    if (m.all.n == 0) continue;
    m.total_seconds = m.seconds;
    const double n = static_cast<double>(m.all.n);
    for (double* v : {&m.llm_calls, &m.prompt_tokens, &m.completion_tokens, &m.repair_rounds, &m.seconds,
                      &m.planning_seconds, &m.prompting_seconds, &m.verification_seconds, &m.motion_seconds})
      *v /= n;
    out.episodes += m.all.n;
    out.methods.push_back(std::move(m));
  }
  return out;
}

std::string interference_type_title(const std::string& type) {
  if (type == "none-impactful") return "None-Impactful";
  if (type == "facilitative") return "Facilitative";
  if (type == "obstructive") return "Obstructive";
  if (type == "mixed") return "Mixed";
  return type;
}

std::vector<std::string> present_types(const Metrics& m) {
  std::vector<std::string> out;
  auto add = [&out](const std::string& t) {
    if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
  };
  for (const char* t : {"none-impactful", "facilitative", "obstructive", "mixed"})
    for (const auto& mm : m.methods)
      if (mm.by_type.count(t)) add(t);
  for (const auto& mm : m.methods)
    for (const auto& [t, r] : mm.by_type) add(t);
  return out;
}

}  // namespace t2r::bench
