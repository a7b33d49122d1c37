#include "t2r/bench/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "run_files.hpp"
#include "t2r/bench/learned.hpp"
#include "t2r/bench/methods.hpp"
#include "t2r/engine/episode/executor.hpp"
#include "t2r/translators/load.hpp"

namespace t2r::bench {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;
using run_files::k_journal;
using run_files::k_manifest;
using run_files::k_outputs;
using run_files::read_json_file;

namespace {

std::string shard_text(std::size_t index, std::size_t count) { return fmt::format("{}/{}", index + 1, count); }

// Where `learned` gets its policy; a resumed run must get it from the same place.
std::string learned_label(const BenchOptions& o) {
  if (std::find(o.methods.begin(), o.methods.end(), "learned") == o.methods.end()) return "";
  if (o.learned_policy) return "given";
  return o.learned_model_path.empty() ? "trained from the suite" : "model " + o.learned_model_path;
}

json make_manifest(const Suite& suite, const BenchOptions& o) {
  std::error_code ec;
  auto abs = fs::absolute(suite.path, ec);
  std::vector<std::string> variants;
  for (const auto& v : suite.variants) variants.push_back(v.id);
  return json{{"format", 1},
              {"suite", suite.name},
              {"suite_path", ec ? suite.path : abs.lexically_normal().string()},
              {"methods", o.methods},
              {"shard", shard_text(o.shard_index, o.shard_count)},
              {"backend", o.backend_label},
              {"learned", learned_label(o)},
              {"seed", o.seed},
              {"repair_rounds", o.repair_rounds},
              {"require_declared", o.require_declared},
              {"variants", variants}};
}

// Runs fn(i) for i in [0, n) on `threads` threads; the first exception (an environment failure) is rethrown here.
template <class Fn>
void parallel_for(std::size_t n, std::size_t threads, const std::atomic<bool>& stop, Fn fn) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (;;) {
      if (stop.load()) return;
      std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        return;
      }
    }
  };
  threads = std::max<std::size_t>(1, std::min(threads, n));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

struct Job {
  std::size_t variant = 0;  // index into suite.variants
  std::size_t method = 0;   // index into options.methods
};

struct Truth {
  std::shared_ptr<const PreparedVariant> prepared;
  std::shared_ptr<CostCache> costs = std::make_shared<CostCache>();  // shared by the variant's episodes
  std::size_t l_gt = 0, base_length = 0;
  domain::Diagnostics diagnostics;
};

Truth ground_truth(const Suite& suite, const Variant& v, const MotionSettings& motion) {
  Truth t;
  auto p = prepare_variant(suite, v);
  if (!p) {
    t.diagnostics.error("E270", fmt::format("variant '{}' cannot be prepared", v.id));
    t.diagnostics.append(p.diagnostics());
    return t;
  }
  t.prepared = p.value();
  auto g = measure_ground_truth(*t.prepared, motion);
  if (!g.solved) {
    t.diagnostics.error("E270", fmt::format("variant '{}': the optimal full-model planner does not reach the goal "
                                            "({}); the variant is unsolvable",
                                            v.id, g.why));
    return t;
  }
  t.l_gt = g.l_gt;
  t.base_length = g.base_length;
  return t;
}

}  // namespace

GroundTruth measure_ground_truth(const PreparedVariant& prepared, const MotionSettings& motion) {
  GroundTruth g;
  StripsOptions o;
  o.full_model = true;
  auto checks = make_episode_motion(prepared, motion);
  auto m = make_strips_method(prepared, o, checks.get());
  engine::EpisodeOptions eo;  // no classification needed for L_gt
  if (checks) eo.check = [&checks](const engine::State& s, engine::ActionId a) { return checks->step_check(s, a); };
  auto r = engine::run_episode(prepared.world, *m, eo);
  if (!r.success) {
    g.why = r.end_reason;
    return g;
  }
  g.solved = true;
  g.l_gt = r.actions;
  auto base = optimal_length(prepared.world, prepared.world.initial_state(), 30, checks.get());
  g.base_length = base ? *base : 0;
  return g;
}

namespace {

// One `t2r bench` run, step by step: check the methods and the shard, prepare the directory (fresh, resumed or
// forced), find the jobs still to do, measure the ground truth of their variants, get the learned policy, make sure
// every method can be made, run the episodes and collect the records. A step that fails leaves its errors in `m_ds`.
class BenchRun {
 public:
  BenchRun(const Suite& suite, const BenchOptions& o) : m_suite(suite), m_o(o), m_dir(o.out_dir) {}

  domain::Expected<BenchOutcome> run() {
    if (!resolve_methods() || !prepare_directory() || !plan_jobs() || !measure_truths() || !load_policy() ||
        !check_methods() || !run_episodes())
      return std::move(m_ds);
    return {collect(), std::move(m_journal_warnings)};
  }

 private:
  std::string key(const Job& job) const { return m_suite.variants[job.variant].id + "\t" + m_o.methods[job.method]; }

  MethodContext context(const PreparedVariant& v, EpisodeMotion* motion) const {
    return MethodContext{.variant = v,
                         .backend = m_o.backend,
                         .seed = m_o.seed,
                         .learned_model_path = m_o.learned_model_path,
                         .learned_policy = m_policy,
                         .motion = motion,
                         .repair_rounds = m_o.repair_rounds,
                         .require_declared = m_o.require_declared,
                         .prompts = m_prompts};
  }

  bool resolve_methods() {
    for (const auto& name : m_o.methods) {
      const MethodInfo* m = find_method(name);
      if (!m) {
        std::vector<std::string> names;
        for (const auto& x : methods()) names.push_back(x.name);
        m_ds.error("E266", domain::unknown_choice("method", name, names));
      }
      m_infos.push_back(m);
    }
    if (m_o.shard_count == 0 || m_o.shard_index >= m_o.shard_count) m_ds.error("E266", "bad shard");
    return !m_ds.has_errors();
  }

  // A fresh directory, a resumed one with the same manifest, or a forced restart; the manifest is written.
  bool prepare_directory() {
    std::error_code ec;
    const json manifest = make_manifest(m_suite, m_o);
    for (const auto& f : k_outputs)
      if (fs::exists(m_dir / f, ec)) m_previous = true;
    if (m_previous && m_o.force) {
      for (const auto& f : k_outputs) fs::remove_all(m_dir / f, ec);
      m_previous = false;
    } else if (m_previous && !m_o.resume) {
      m_ds.error("E268", fmt::format("'{}' holds the outputs of a previous run; use --resume to continue it or --force "
                                     "to replace it",
                                     m_o.out_dir));
      return false;
    } else if (m_previous && !same_run(manifest)) {
      return false;
    }
    fs::create_directories(m_dir, ec);
    if (ec) {
      m_ds.error("E271", fmt::format("cannot create '{}': {}", m_o.out_dir, ec.message()));
      return false;
    }
    std::ofstream mf(m_dir / k_manifest, std::ios::binary | std::ios::trunc);
    mf << manifest.dump(2) << "\n";
    if (!mf) {
      m_ds.error("E271", fmt::format("cannot write '{}'", (m_dir / k_manifest).string()));
      return false;
    }
    return true;
  }

  // --resume: the directory's manifest must describe this run.
  bool same_run(const json& manifest) {
    auto old = read_json_file(m_dir / k_manifest);
    if (!old) {
      m_ds.error("E269", fmt::format("cannot resume in '{}': its manifest.json is missing or damaged", m_o.out_dir));
      return false;
    }
    for (const std::string key :
         {"suite", "methods", "shard", "backend", "learned", "seed", "repair_rounds", "require_declared"}) {
      if (key == "learned" && !old->contains(key) && manifest[key] == "") continue;  // older manifests
      if ((key == "seed" || key == "repair_rounds") && !old->contains(key)) continue;
      // Older manifests: their runs rejected undeclared operations.
      if (key == "require_declared" && !old->contains(key) && manifest[key] == true) continue;
      if (!old->contains(key) || (*old)[key] != manifest[key]) {
        m_ds.error("E269", fmt::format("cannot resume in '{}': it was run with {} {}, not {}", m_o.out_dir, key,
                                       old->contains(key) ? (*old)[key].dump() : "unset", manifest[key].dump()));
      }
    }
    return !m_ds.has_errors();
  }

  // The jobs of this shard, what the journal already has (rewritten with only its sound lines, so that appending
  // never continues a line a kill cut short) and what is left to run.
  bool plan_jobs() {
    std::size_t index = 0;
    for (std::size_t v = 0; v < m_suite.variants.size(); ++v)
      for (std::size_t m = 0; m < m_o.methods.size(); ++m, ++index)
        if (index % m_o.shard_count == m_o.shard_index) m_jobs.push_back({v, m});
    if (m_previous) {
      for (auto& r : read_journal(m_o.out_dir, &m_journal_warnings)) m_done[r.key()] = std::move(r);
    }
    std::error_code ec;
    fs::path tmp = m_dir / (std::string(k_journal) + ".tmp");
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    for (const auto& job : m_jobs) {
      auto it = m_done.find(key(job));
      if (it != m_done.end()) out << to_json_line(it->second) << "\n";
    }
    out.close();
    fs::rename(tmp, m_dir / k_journal, ec);
    if (ec || !out) {
      m_ds.error("E271", fmt::format("cannot write the journal in '{}'", m_o.out_dir));
      return false;
    }
    for (std::size_t j = 0; j < m_jobs.size(); ++j) {
      if (m_done.count(key(m_jobs[j])))
        ++m_resumed;
      else
        m_pending.push_back(j);
    }
    if (m_o.stop_after > 0 && m_pending.size() > m_o.stop_after) m_pending.resize(m_o.stop_after);
    return true;
  }

  // Phase 1: prepare the variants still needed and measure L_gt.
  bool measure_truths() {
    for (auto j : m_pending)
      if (std::find(m_needed.begin(), m_needed.end(), m_jobs[j].variant) == m_needed.end())
        m_needed.push_back(m_jobs[j].variant);
    m_truth.resize(m_suite.variants.size());
    parallel_for(m_needed.size(), m_o.jobs, m_stop, [&](std::size_t i) {
      m_truth[m_needed[i]] = ground_truth(m_suite, m_suite.variants[m_needed[i]], m_o.motion);
    });
    for (auto v : m_needed) m_ds.append(m_truth[v].diagnostics);
    return !m_ds.has_errors();
  }

  // The learned baseline's policy, once for the whole run: given, read from its file, or trained from the suite.
  bool load_policy() {
    m_policy = m_o.learned_policy;
    const bool runs_learned = std::find(m_o.methods.begin(), m_o.methods.end(), "learned") != m_o.methods.end();
    if (!runs_learned || m_pending.empty()) return true;
    if (m_policy) {
      m_learned_source = "the policy given to the run";
    } else if (!m_o.learned_model_path.empty()) {
      auto loaded = load_learned_model(m_o.learned_model_path);
      if (!loaded) {
        m_ds.error("E267", fmt::format("method 'learned' cannot read its model '{}'", m_o.learned_model_path));
        m_ds.append(loaded.diagnostics());
        return false;
      }
      m_policy = loaded.value();
      m_learned_source = "model file " + m_o.learned_model_path;
    } else {
      auto trained = train_learned(m_suite, {}, m_o.motion);
      if (!trained) {
        m_ds = std::move(trained.diagnostics());
        return false;
      }
      m_policy = trained->policy;
      const std::size_t n = trained->file.training_variants.size();
      m_learned_source = fmt::format("trained in memory from {} training variant{} of {} ({} decisions)", n,
                                     n == 1 ? "" : "s", m_suite.name, trained->file.examples);
    }
    return true;
  }

  // The prompt templates are read once for every episode; every method must be makeable before hours of episodes.
  bool check_methods() {
    m_prompts = load_prompts_once(m_infos);
    if (m_needed.empty()) return true;
    const auto& first = *m_truth[m_needed.front()].prepared;
    for (const MethodInfo* info : m_infos) {
      if (info->uses_llm && !m_o.backend) {
        m_ds.error("E267", fmt::format("method '{}' needs an LLM backend (--llm)", info->name));
        continue;
      }
      auto made = info->make(context(first, nullptr));
      if (!made) {
        m_ds.error("E267", fmt::format("method '{}' cannot run", info->name));
        m_ds.append(made.diagnostics());
      }
    }
    return !m_ds.has_errors();
  }

  // Phase 2: the episodes, each journalled as it ends.
  bool run_episodes() {
    std::ofstream journal(m_dir / k_journal, std::ios::binary | std::ios::app);
    if (!journal) {
      m_ds.error("E271", fmt::format("cannot append to the journal in '{}'", m_o.out_dir));
      return false;
    }
    std::mutex lock;
    domain::Diagnostics failures;
    Progress progress;
    progress.total = m_jobs.size();
    progress.done = m_resumed;
    parallel_for(m_pending.size(), m_o.jobs, m_stop, [&](std::size_t i) {
      if (m_o.interrupt && m_o.interrupt->load()) {
        std::lock_guard<std::mutex> g(lock);
        m_interrupted = m_stop = true;
        return;
      }
      auto rec = run_episode(m_jobs[m_pending[i]]);
      std::lock_guard<std::mutex> g(lock);
      if (!rec) {
        failures.append(rec.diagnostics());
        m_stop = true;
        return;
      }
      journal << to_json_line(*rec) << "\n";
      journal.flush();
      ++m_ran;
      const std::string k = rec->key();
      m_done[k] = std::move(rec.value());
      ++progress.done;
      progress.elapsed_seconds = std::chrono::duration<double>(Clock::now() - m_t0).count();
      progress.last = &m_done[k];
      if (m_o.on_progress) m_o.on_progress(progress);
    });
    if (!journal) {
      m_ds.error("E271", fmt::format("writing the journal in '{}' failed", m_o.out_dir));
      return false;
    }
    if (failures.has_errors()) {
      m_ds = std::move(failures);
      return false;
    }
    return true;
  }

  domain::Expected<EpisodeRecord> run_episode(const Job& job) const {
    const Variant& v = m_suite.variants[job.variant];
    const Truth& t = m_truth[job.variant];
    auto motion = make_episode_motion(*t.prepared, m_o.motion);
    auto method = m_infos[job.method]->make(context(*t.prepared, motion.get()));
    if (!method) return std::move(method.diagnostics());
    double classification_seconds = 0;
    auto result = engine::run_episode(t.prepared->world, **method,
                                      episode_options(*t.prepared, k_classification_search_seconds, motion.get(),
                                                      &classification_seconds, t.costs.get()));
    EpisodeRecord rec = make_record(v, m_o.methods[job.method], (*method)->describe(), t.l_gt, t.base_length,
                                    t.prepared->world, result);
    // Every motion query of the episode: the executor's step checks, the planners' filters, the classification's.
    if (motion) rec.motion_seconds = motion->seconds();
    rec.classification_seconds = classification_seconds;
    return rec;
  }

  BenchOutcome collect() {
    BenchOutcome out;
    out.resumed = m_resumed;
    out.ran = m_ran;
    out.interrupted = m_interrupted;
    out.complete = true;
    for (const auto& job : m_jobs) {
      auto it = m_done.find(key(job));
      if (it == m_done.end()) {
        out.complete = false;
        continue;
      }
      out.records.push_back(it->second);
    }
    out.seconds = std::chrono::duration<double>(Clock::now() - m_t0).count();
    out.learned_source = m_learned_source;
    return out;
  }

  const Suite& m_suite;
  const BenchOptions& m_o;
  const Clock::time_point m_t0 = Clock::now();
  const fs::path m_dir;
  domain::Diagnostics m_ds;
  domain::Diagnostics m_journal_warnings;  // what a resumed journal had to skip
  std::vector<const MethodInfo*> m_infos;  // per BenchOptions::methods
  bool m_previous = false;                 // the directory holds the run being resumed
  std::vector<Job> m_jobs;                 // this shard's
  std::map<std::string, EpisodeRecord> m_done;
  std::vector<std::size_t> m_pending;  // indices into m_jobs
  std::size_t m_resumed = 0, m_ran = 0;
  std::vector<std::size_t> m_needed;  // variants the pending jobs need
  std::vector<Truth> m_truth;         // per variant (only the needed ones are measured)
  std::atomic<bool> m_stop{false};
  bool m_interrupted = false;
  std::shared_ptr<const engine::LearnedPolicy> m_policy;
  std::string m_learned_source;
  std::shared_ptr<const llm::PromptLibrary> m_prompts;
};

}  // namespace

domain::Expected<BenchOutcome> run_bench(const Suite& suite, const BenchOptions& o) { return BenchRun(suite, o).run(); }

}  // namespace t2r::bench
