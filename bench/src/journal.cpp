// Reading runs back: the journal of one run directory, several shards merged, and the --shard argument.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "run_files.hpp"
#include "t2r/bench/runner.hpp"
#include "t2r/translators/load.hpp"

namespace t2r::bench {

namespace fs = std::filesystem;
using json = nlohmann::json;
using run_files::k_journal;
using run_files::k_manifest;
using run_files::read_json_file;

namespace run_files {

std::optional<json> read_json_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream s;
  s << in.rdbuf();
  json j = json::parse(s.str(), nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

}  // namespace run_files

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
