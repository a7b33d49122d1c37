// Private to the benchmark runner: the files a run leaves in its directory and how they are read back.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace t2r::bench::run_files {

constexpr const char* k_journal = "journal.jsonl";
constexpr const char* k_manifest = "manifest.json";

// What a run leaves in its directory; --force removes exactly these.
inline const std::vector<std::string> k_outputs = {k_journal,   k_manifest, "results.json", "results.csv",
                                                   "report.md", "charts",   "episodes",     "index.html"};

// A JSON file, or none when it is missing or damaged.
std::optional<nlohmann::json> read_json_file(const std::filesystem::path& p);

}  // namespace t2r::bench::run_files
