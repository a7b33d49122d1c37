// Metrics over episode records: the paper's ER, SR, SPL (Table I), SSR/USR (Table III), successes per task
// (Table IV), plus cost figures and the engine's interference classification accuracy.
//
// Overview: `compute_metrics` groups records by method (in the order given) and, within a method, by interference
// type, seen mark and task group. Every rate is over the records in that cell:
//   ER  = share of episodes in which every attempted action was executable,
//   SR  = share of successful episodes,
//   SPL = (1/n) sum_i L_gt_i / max(L_gt_i, L_i) * SR_i.
// The classification accuracy compares the engine's own label of each change with the suite's label (changes without
// a suite label are not counted); the disagreements are listed.
//
//   Metrics m = compute_metrics(records, {"text2reaction", "strips"});
//   m.methods[0].by_type.at("obstructive").sr
#pragma once

#include <map>
#include <string>
#include <vector>

#include "t2r/bench/record.hpp"

namespace t2r::bench {

struct Rates {
  std::size_t n = 0;
  std::size_t executable = 0, successes = 0;
  double spl_sum = 0;
  double er() const { return n ? static_cast<double>(executable) / static_cast<double>(n) : 0.0; }
  double sr() const { return n ? static_cast<double>(successes) / static_cast<double>(n) : 0.0; }
  double spl() const { return n ? spl_sum / static_cast<double>(n) : 0.0; }
  void add(const EpisodeRecord& r);
};

struct Disagreement {
  std::string variant, change, suite_label, engine_label;
};

struct MethodMetrics {
  std::string method;
  std::string backend;
  Rates all;
  std::map<std::string, Rates> by_type;   // "none-impactful", "facilitative", "obstructive", "mixed"
  Rates seen, unseen;                     // SSR = seen.sr(), USR = unseen.sr()
  std::map<std::string, Rates> by_group;  // Table IV: successes out of n per task
  // Per episode means.
  double llm_calls = 0, prompt_tokens = 0, completion_tokens = 0, repair_rounds = 0, seconds = 0;
  double planning_seconds = 0, prompting_seconds = 0, verification_seconds = 0, motion_seconds = 0;
  double total_seconds = 0;
  std::size_t labelled_changes = 0, agreeing_changes = 0;
  double classification_accuracy() const {
    return labelled_changes ? static_cast<double>(agreeing_changes) / static_cast<double>(labelled_changes) : 0.0;
  }
  std::vector<Disagreement> disagreements;
};

struct Metrics {
  std::vector<MethodMetrics> methods;
  std::size_t episodes = 0;
  const MethodMetrics* find(const std::string& method) const;
};

// Where the episodes' wall time went, every second counted once: motion queries (the executor's step checks, the
// planners' filters, the verifier's checks, the classification's) are motion; planning, verification and classifying
// changes exclude them; prompting is the time waiting for answers (a symbolic backend's own reasoning included);
// `other` is the executor and bookkeeping. The parts add up to `total`.
struct TimeShares {
  double total = 0, planning = 0, motion = 0, prompting = 0, verification = 0, classification = 0;
  double other() const { return total - planning - motion - prompting - verification - classification; }
};
TimeShares time_shares(const std::vector<EpisodeRecord>& records);

// The paper's column title of an interference type ("None-Impactful", "Facilitative", "Obstructive", "Mixed"); another
// type's name as it is.
std::string interference_type_title(const std::string& type);
// The interference types the metrics have results for: the paper's order first, then others in the order met.
std::vector<std::string> present_types(const Metrics& m);

// `order` fixes the method order; methods not listed follow in order of appearance.
Metrics compute_metrics(const std::vector<EpisodeRecord>& records, const std::vector<std::string>& order = {});

}  // namespace t2r::bench
