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

#include "t2r/bench/learned.hpp"
#include "t2r/bench/methods.hpp"
#include "t2r/engine/episode/executor.hpp"
#include "t2r/translators/load.hpp"

namespace t2r::bench {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* k_journal = "journal.jsonl";
constexpr const char* k_manifest = "manifest.json";

// What a run leaves in its directory; --force removes exactly these.
const std::vector<std::string> k_outputs = {k_journal,   k_manifest, "results.json", "results.csv",
                                            "report.md", "charts",   "episodes",     "index.html"};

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

std::optional<json> read_json_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream s;
  s << in.rdbuf();
  json j = json::parse(s.str(), nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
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

domain::Expected<std::pair<std::size_t, std::size_t>> parse_shard(const std::string& text) {
  auto slash = text.find('/');
  domain::Diagnostics ds;
  try {
    if (slash != std::string::npos) {
      std::size_t used_k = 0, used_n = 0;
      std::string ks = text.substr(0, slash), ns = text.substr(slash + 1);
      unsigned long k = std::stoul(ks, &used_k), n = std::stoul(ns, &used_n);
      if (used_k == ks.size() && used_n == ns.size() && n >= 1 && k >= 1 && k <= n && ks[0] != '-' && ns[0] != '-')
        return std::pair<std::size_t, std::size_t>{k - 1, n};
    }
  } catch (const std::exception&) {
    // fall through to the diagnostic
  }
  ds.error("E266", fmt::format("bad shard '{}': expected k/n with 1 <= k <= n, e.g. 2/4", text));
  return ds;
}

std::vector<EpisodeRecord> read_journal(const std::string& dir, domain::Diagnostics* warnings) {
  std::vector<EpisodeRecord> out;
  const fs::path path = fs::path(dir) / k_journal;
  auto src = translators::read_source(path.string());
  if (!src) return out;  // no journal (yet): no episode is done
  const auto& file = src.value();
  const std::string& t = file->text();
  std::map<std::string, std::size_t> at;
  std::size_t skipped = 0;
  for (std::size_t b = 0; b < t.size();) {
    std::size_t e = t.find('\n', b);
    const bool torn = e == std::string::npos;  // no line break: the write of this line never finished
    if (torn) e = t.size();
    auto r = record_from_json_line(t.substr(b, e - b));
    if (!r) {
      if (warnings && e > b && ++skipped <= 50) {
        domain::SourceRange where{file, static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(b + 1)};
        warnings->warning("W275",
                          torn ? "the last line of the journal is incomplete (the run stopped while writing "
                                 "it); --resume runs that episode again"
                               : "this line of the journal is not an episode record; it is skipped",
                          where);
      }
    } else if (auto it = at.find(r->key()); it != at.end()) {
      out[it->second] = std::move(*r);
    } else {
      at[r->key()] = out.size();
      out.push_back(std::move(*r));
    }
    b = e + 1;
  }
  if (warnings && skipped > 50)
    warnings->warning("W275", fmt::format("{}: {} lines in all are not episode records", path.string(), skipped));
  return out;
}

domain::Expected<BenchOutcome> run_bench(const Suite& suite, const BenchOptions& o) {
  domain::Diagnostics ds;
  auto t0 = Clock::now();
  std::vector<const MethodInfo*> infos;
  for (const auto& name : o.methods) {
    const MethodInfo* m = find_method(name);
    if (!m) {
      std::vector<std::string> names;
      for (const auto& x : methods()) names.push_back(x.name);
      ds.error("E266", domain::unknown_choice("method", name, names));
    }
    infos.push_back(m);
  }
  if (o.shard_count == 0 || o.shard_index >= o.shard_count) ds.error("E266", "bad shard");
  if (ds.has_errors()) return ds;

  // The directory: a fresh one, a resumed one with the same manifest, or a forced restart.
  fs::path dir(o.out_dir);
  std::error_code ec;
  json manifest = make_manifest(suite, o);
  bool previous = false;
  for (const auto& f : k_outputs)
    if (fs::exists(dir / f, ec)) previous = true;
  if (previous && o.force) {
    for (const auto& f : k_outputs) fs::remove_all(dir / f, ec);
    previous = false;
  } else if (previous && !o.resume) {
    ds.error("E268", fmt::format("'{}' holds the outputs of a previous run; use --resume to continue it or --force to "
                                 "replace it",
                                 o.out_dir));
    return ds;
  } else if (previous) {
    auto old = read_json_file(dir / k_manifest);
    if (!old) {
      ds.error("E269", fmt::format("cannot resume in '{}': its manifest.json is missing or damaged", o.out_dir));
      return ds;
    }
    for (const char* key :
         {"suite", "methods", "shard", "backend", "learned", "seed", "repair_rounds", "require_declared"}) {
      if (std::string(key) == "learned" && !old->contains(key) && manifest[key] == "") continue;  // older manifests
      if ((std::string(key) == "seed" || std::string(key) == "repair_rounds") && !old->contains(key)) continue;
      // Older manifests: their runs rejected undeclared operations.
      if (std::string(key) == "require_declared" && !old->contains(key) && manifest[key] == true) continue;
      if (!old->contains(key) || (*old)[key] != manifest[key]) {
        ds.error("E269", fmt::format("cannot resume in '{}': it was run with {} {}, not {}", o.out_dir, key,
                                     old->contains(key) ? (*old)[key].dump() : "unset", manifest[key].dump()));
      }
    }
    if (ds.has_errors()) return ds;
  }
  fs::create_directories(dir, ec);
  if (ec) {
    ds.error("E271", fmt::format("cannot create '{}': {}", o.out_dir, ec.message()));
    return ds;
  }
  {
    std::ofstream mf(dir / k_manifest, std::ios::binary | std::ios::trunc);
    mf << manifest.dump(2) << "\n";
    if (!mf) {
      ds.error("E271", fmt::format("cannot write '{}'", (dir / k_manifest).string()));
      return ds;
    }
  }

  // Jobs of this shard, and what the journal already has.
  std::vector<Job> jobs;
  std::size_t index = 0;
  for (std::size_t v = 0; v < suite.variants.size(); ++v)
    for (std::size_t m = 0; m < o.methods.size(); ++m, ++index)
      if (index % o.shard_count == o.shard_index) jobs.push_back({v, m});
  std::map<std::string, EpisodeRecord> done;
  domain::Diagnostics journal_warnings;  // what a resumed journal had to skip (the other warnings stay as before)
  if (previous) {
    for (auto& r : read_journal(o.out_dir, &journal_warnings)) done[r.key()] = std::move(r);
  }
  // Rewrite the journal with only its sound lines, so that appending never continues a line a kill cut short.
  {
    fs::path tmp = dir / (std::string(k_journal) + ".tmp");
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    for (const auto& job : jobs) {
      auto it = done.find(suite.variants[job.variant].id + "\t" + o.methods[job.method]);
      if (it != done.end()) out << to_json_line(it->second) << "\n";
    }
    out.close();
    fs::rename(tmp, dir / k_journal, ec);
    if (ec || !out) {
      ds.error("E271", fmt::format("cannot write the journal in '{}'", o.out_dir));
      return ds;
    }
  }
  std::vector<std::size_t> pending;
  std::size_t resumed = 0;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (done.count(suite.variants[jobs[j].variant].id + "\t" + o.methods[jobs[j].method]))
      ++resumed;
    else
      pending.push_back(j);
  }
  if (o.stop_after > 0 && pending.size() > o.stop_after) pending.resize(o.stop_after);

  // Phase 1: prepare the variants still needed and measure L_gt.
  std::vector<std::size_t> needed;
  for (auto j : pending)
    if (std::find(needed.begin(), needed.end(), jobs[j].variant) == needed.end()) needed.push_back(jobs[j].variant);
  std::vector<Truth> truth(suite.variants.size());
  std::atomic<bool> stop{false};
  parallel_for(needed.size(), o.jobs, stop,
               [&](std::size_t i) { truth[needed[i]] = ground_truth(suite, suite.variants[needed[i]], o.motion); });
  for (auto v : needed) ds.append(truth[v].diagnostics);
  if (ds.has_errors()) return ds;

  // The learned baseline's policy, once for the whole run: given, read from its file, or trained from the suite.
  std::shared_ptr<const engine::LearnedPolicy> policy = o.learned_policy;
  std::string learned_source;
  const bool runs_learned = std::find(o.methods.begin(), o.methods.end(), "learned") != o.methods.end();
  if (runs_learned && !pending.empty()) {
    if (policy) {
      learned_source = "the policy given to the run";
    } else if (!o.learned_model_path.empty()) {
      auto loaded = load_learned_model(o.learned_model_path);
      if (!loaded) {
        ds.error("E267", fmt::format("method 'learned' cannot read its model '{}'", o.learned_model_path));
        ds.append(loaded.diagnostics());
        return ds;
      }
      policy = loaded.value();
      learned_source = "model file " + o.learned_model_path;
    } else {
      auto trained = train_learned(suite, {}, o.motion);
      if (!trained) return std::move(trained.diagnostics());
      policy = trained->policy;
      learned_source = fmt::format(
          "trained in memory from {} training variant{} of {} ({} decisions)", trained->file.training_variants.size(),
          trained->file.training_variants.size() == 1 ? "" : "s", suite.name, trained->file.examples);
    }
  }

  // The prompt templates, read once for every episode of the run.
  const std::shared_ptr<const llm::PromptLibrary> prompts = load_prompts_once(infos);

  // Every method must be makeable before hours of episodes start.
  if (!needed.empty()) {
    const auto& first = *truth[needed.front()].prepared;
    for (std::size_t m = 0; m < infos.size(); ++m) {
      if (infos[m]->uses_llm && !o.backend) {
        ds.error("E267", fmt::format("method '{}' needs an LLM backend (--llm)", infos[m]->name));
        continue;
      }
      MethodContext ctx{.variant = first,
                        .backend = o.backend,
                        .seed = o.seed,
                        .learned_model_path = o.learned_model_path,
                        .learned_policy = policy,
                        .repair_rounds = o.repair_rounds,
                        .require_declared = o.require_declared,
                        .prompts = prompts};
      auto made = infos[m]->make(ctx);
      if (!made) {
        ds.error("E267", fmt::format("method '{}' cannot run", infos[m]->name));
        ds.append(made.diagnostics());
      }
    }
    if (ds.has_errors()) return ds;
  }

  // Phase 2: the episodes.
  std::ofstream journal(dir / k_journal, std::ios::binary | std::ios::app);
  if (!journal) {
    ds.error("E271", fmt::format("cannot append to the journal in '{}'", o.out_dir));
    return ds;
  }
  std::mutex lock;
  std::size_t ran = 0;
  domain::Diagnostics failures;
  Progress progress;
  progress.total = jobs.size();
  progress.done = resumed;
  bool interrupted = false;
  parallel_for(pending.size(), o.jobs, stop, [&](std::size_t i) {
    if (o.interrupt && o.interrupt->load()) {
      std::lock_guard<std::mutex> g(lock);
      interrupted = stop = true;
      return;
    }
    const Job& job = jobs[pending[i]];
    const Variant& v = suite.variants[job.variant];
    const Truth& t = truth[job.variant];
    auto motion = make_episode_motion(*t.prepared, o.motion);
    MethodContext ctx{.variant = *t.prepared,
                      .backend = o.backend,
                      .seed = o.seed,
                      .learned_model_path = o.learned_model_path,
                      .learned_policy = policy,
                      .motion = motion.get(),
                      .repair_rounds = o.repair_rounds,
                      .require_declared = o.require_declared,
                      .prompts = prompts};
    auto method = infos[job.method]->make(ctx);
    if (!method) {
      std::lock_guard<std::mutex> g(lock);
      failures.append(method.diagnostics());
      stop = true;
      return;
    }
    double classification_seconds = 0;
    auto result = engine::run_episode(t.prepared->world, **method,
                                      episode_options(*t.prepared, k_classification_search_seconds, motion.get(),
                                                      &classification_seconds, t.costs.get()));
    EpisodeRecord rec =
        make_record(v, o.methods[job.method], (*method)->describe(), t.l_gt, t.base_length, t.prepared->world, result);
    // Every motion query of the episode: the executor's step checks, the planners' filters, the classification's.
    if (motion) rec.motion_seconds = motion->seconds();
    rec.classification_seconds = classification_seconds;
    std::string line = to_json_line(rec);
    std::lock_guard<std::mutex> g(lock);
    journal << line << "\n";
    journal.flush();
    ++ran;
    done[rec.key()] = std::move(rec);
    ++progress.done;
    progress.elapsed_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    progress.last = &done[v.id + "\t" + o.methods[job.method]];
    if (o.on_progress) o.on_progress(progress);
  });
  if (!journal) {
    ds.error("E271", fmt::format("writing the journal in '{}' failed", o.out_dir));
    return ds;
  }
  if (failures.has_errors()) return failures;

  BenchOutcome out;
  out.resumed = resumed;
  out.ran = ran;
  out.interrupted = interrupted;
  out.complete = true;
  for (const auto& job : jobs) {
    auto it = done.find(suite.variants[job.variant].id + "\t" + o.methods[job.method]);
    if (it == done.end()) {
      out.complete = false;
      continue;
    }
    out.records.push_back(it->second);
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  out.learned_source = learned_source;
  return {std::move(out), std::move(journal_warnings)};
}

domain::Expected<MergedRuns> merge_runs(const std::vector<std::string>& dirs) {
  domain::Diagnostics ds;
  MergedRuns out;
  std::map<std::string, EpisodeRecord> all;
  std::map<std::string, std::string> from;  // episode key -> the directory it came from
  std::vector<std::string> variant_order;   // the suite's order, as the manifests recorded it
  std::vector<fs::path> seen_dirs;
  std::string first_dir;
  json first;  // the identity of the run: the first manifest's suite, backend, seed and repair rounds
  for (const auto& d : dirs) {
    std::error_code ec;
    if (!fs::is_regular_file(fs::path(d) / k_journal, ec)) {
      ds.error("E271", fmt::format("'{}' holds no benchmark run (no {})", d, k_journal));
      continue;
    }
    auto canonical = fs::weakly_canonical(d, ec);
    if (std::find(seen_dirs.begin(), seen_dirs.end(), canonical) != seen_dirs.end()) {
      ds.error("E274", fmt::format("'{}' is given twice", d));
      continue;
    }
    seen_dirs.push_back(canonical);
    if (auto m = read_json_file(fs::path(d) / k_manifest)) {
      if (first_dir.empty()) {
        first_dir = d;
        first = *m;
      } else {
        bool other_run = false;
        for (const char* key : {"suite_path", "backend", "seed", "repair_rounds", "require_declared"}) {
          if (!m->contains(key) || !first.contains(key) || (*m)[key] == first[key]) continue;
          other_run = true;
          ds.error("E274",
                   fmt::format("'{}' is not a part of the run in '{}': its {} is {}, not {}", d, first_dir,
                               std::string(key) == "suite_path" ? "suite" : key, (*m)[key].dump(), first[key].dump()))
              .note("to lay different runs side by side: t2r report --compare DIR DIR ... --out OUT");
        }
        if (other_run) continue;
      }
      if (out.suite_path.empty() && m->contains("suite_path")) out.suite_path = (*m)["suite_path"].get<std::string>();
      if (out.backend_label.empty() && m->contains("backend")) out.backend_label = (*m)["backend"].get<std::string>();
      if (!out.seed && m->contains("seed")) out.seed = (*m)["seed"].get<std::uint64_t>();
      if (!out.repair_rounds && m->contains("repair_rounds"))
        out.repair_rounds = (*m)["repair_rounds"].get<std::uint64_t>();
      if (variant_order.empty() && m->contains("variants"))
        variant_order = (*m)["variants"].get<std::vector<std::string>>();
      if (m->contains("methods"))
        for (const auto& x : (*m)["methods"])
          if (std::find(out.methods.begin(), out.methods.end(), x.get<std::string>()) == out.methods.end())
            out.methods.push_back(x.get<std::string>());
    }
    std::map<std::string, std::pair<std::size_t, std::string>> twice;  // other directory -> count, first episode
    for (auto& r : read_journal(d, &ds)) {
      auto [it, fresh] = from.emplace(r.key(), d);
      if (!fresh && it->second != d) {
        auto& t = twice[it->second];
        if (t.first++ == 0) t.second = r.method + " on " + r.variant;
        continue;
      }
      all[r.key()] = std::move(r);
    }
    for (const auto& [other, t] : twice)
      ds.error("E274", fmt::format("{} episode{} of '{}' {} also in '{}' (the first: {})", t.first,
                                   t.first == 1 ? "" : "s", d, t.first == 1 ? "is" : "are", other, t.second));
  }
  if (ds.has_errors()) return ds;
  for (auto& [key, r] : all) {
    (void)key;
    if (std::find(out.methods.begin(), out.methods.end(), r.method) == out.methods.end())
      out.methods.push_back(r.method);
    out.records.push_back(std::move(r));
  }
  auto rank = [](const std::vector<std::string>& order, const std::string& x) {
    auto it = std::find(order.begin(), order.end(), x);
    return static_cast<std::size_t>(it - order.begin());
  };
  std::stable_sort(out.records.begin(), out.records.end(), [&](const EpisodeRecord& a, const EpisodeRecord& b) {
    auto va = rank(variant_order, a.variant), vb = rank(variant_order, b.variant);
    if (va != vb) return va < vb;
    if (a.variant != b.variant) return a.variant < b.variant;
    return rank(out.methods, a.method) < rank(out.methods, b.method);
  });
  return {std::move(out), std::move(ds)};  // the journals' warnings, if any
}

}  // namespace t2r::bench
