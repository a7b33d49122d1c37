// The benchmark runner: every (variant, method) episode of a suite, in parallel, journalled, resumable, shardable.
//
// Overview: the jobs are the suite's variants times the methods, in a fixed order; shard k of n takes every n-th job
// starting at the k-th. A thread pool runs them; each finished episode is appended to DIR/journal.jsonl as one JSON
// line and flushed at once, so a killed run loses nothing finished: `resume` reads the journal back (dropping a line
// a kill cut short) and runs only what is missing. DIR/manifest.json records the suite, methods, shard, backend and
// where `learned` gets its policy; a run refuses a directory holding another run's outputs unless `force` (start
// over) or `resume` (same manifest).
// L_gt of each variant is the length of the episode that the optimal full-model STRIPS method executes; it is
// computed once per variant and never read from the suite.
//
//   BenchOptions o;
//   o.out_dir = "results/alfred20";
//   o.methods = {"strips", "text2reaction"};
//   o.jobs = 2;
//   auto outcome = run_bench(suite, o);   // Expected<BenchOutcome>: records of the shard, in job order
//   write_report(outcome->records, report_options(suite, o), o.out_dir);
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "t2r/bench/methods.hpp"
#include "t2r/bench/record.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/domain/diagnostic.hpp"

namespace t2r::llm {
class LlmBackend;
}

namespace t2r::bench {

struct Progress {
  std::size_t done = 0, total = 0;  // episodes of this run (already journalled ones count as done)
  double elapsed_seconds = 0;
  const EpisodeRecord* last = nullptr;
};

struct BenchOptions {
  std::string out_dir;
  std::vector<std::string> methods;
  std::size_t jobs = 1;
  std::size_t shard_index = 0;  // 0-based
  std::size_t shard_count = 1;
  bool resume = false;
  bool force = false;
  std::shared_ptr<llm::LlmBackend> backend;  // needed when an LLM method is run
  std::string backend_label = "none";
  // `learned`: the policy to use; else the model file; else it is trained once from the suite's training variants.
  std::shared_ptr<const engine::LearnedPolicy> learned_policy;
  std::string learned_model_path;
  MotionSettings motion;  // variants with a scene run with motion checks unless motion.enabled is false
  std::uint64_t seed = 1;
  std::size_t repair_rounds = 2;  // LLM methods (`--repair-rounds`)
  bool require_declared = true;   // LLM methods: E403 rejects an undeclared operation (false: `--allow-undeclared`)
  std::size_t stop_after = 0;     // stop after this many new episodes (0: run all); a deliberate interruption
  // Set (e.g. by a signal handler) to start no further episode: the running ones finish and are journaled, and the
  // outcome is `interrupted`. Must stay valid for the whole run.
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const Progress&)> on_progress;  // called under a lock after each episode
};

struct BenchOutcome {
  std::vector<EpisodeRecord> records;  // every record of this shard, in job order
  std::size_t resumed = 0;             // records taken from the journal
  std::size_t ran = 0;                 // episodes run now
  bool complete = false;               // every job of the shard has a record
  bool interrupted = false;            // BenchOptions::interrupt stopped the run before its last episode
  double seconds = 0;
  // Where `learned` got its policy ("model FILE", "trained in memory from ..."); empty when it was not run.
  std::string learned_source;
};

// Errors: E268 the output directory holds another run (use --force or --resume), E269 --resume with a different
// manifest, E266 unknown method, E267 a method cannot be made, E270 a variant cannot be prepared, E271 I/O, E273 the
// suite has nothing to train `learned` on.
domain::Expected<BenchOutcome> run_bench(const Suite& suite, const BenchOptions& options);

// L_gt and |A| of a prepared variant: the length of the episode the optimal full-model STRIPS method executes, and the
// optimal plan length from the initial state without interferences. `solved` is false (with the reason) when the
// optimal planner does not reach the goal: the variant is then unsolvable and must not be scored.
struct GroundTruth {
  bool solved = false;
  std::size_t l_gt = 0, base_length = 0;
  std::string why;
};
GroundTruth measure_ground_truth(const PreparedVariant& prepared, const MotionSettings& motion = {});

// "k/n" with 1 <= k <= n: the 0-based index and the count.
domain::Expected<std::pair<std::size_t, std::size_t>> parse_shard(const std::string& text);

// The records of DIR/journal.jsonl (later duplicates win). A line that is not an episode record is skipped with a
// warning W275 at its line in `warnings` (when given): a torn last line, left by a run stopped while writing it, says
// that --resume runs that episode again; other damage says the line is not a record.
std::vector<EpisodeRecord> read_journal(const std::string& dir, domain::Diagnostics* warnings = nullptr);

// Merges the journals of several run directories (shards) into one list in a canonical order: by the suite's
// variant order when `suite` is given, then method order of the manifests. E271 when a directory has no journal.
struct MergedRuns {
  std::vector<EpisodeRecord> records;
  std::string suite_path;
  std::vector<std::string> methods;
  std::string backend_label;
  std::optional<std::uint64_t> seed, repair_rounds;  // as the manifests say (older runs do not)
};
// The journals of the directories as one run (the shards of one run). E274 when they are not one run: the suite,
// the backend (its model, temperature and seed are part of its label), the seed or the repair rounds differ, a
// directory is given twice, or an episode is in two of them — `t2r report --compare` lays different runs side by side.
domain::Expected<MergedRuns> merge_runs(const std::vector<std::string>& dirs);

}  // namespace t2r::bench
