// The oracle is a model: it sees words only. Every LLM method on alfred20 and kitchen51 gives the same results with the
// oracle in-process, recorded in a reply cache, answered from it, and served over loopback HTTP to `--llm openai`;
// methods whose prompts do not mention a change cannot react to it; the paper's ER; failures reach the On-Planner.
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r/llm/planners.hpp"
#include "t2r_test/cli.hpp"
#include "t2r_test/llm_server.hpp"
#include "t2r_test/served_oracle.hpp"
#include "t2r_test/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

// results.csv as "variant,method" -> every field but the wall times.
std::map<std::string, std::string> outcomes(const fs::path& dir) {
  std::ifstream in(dir / "results.csv");
  std::string header;
  std::getline(in, header);
  auto names = split(header);
  std::map<std::string, std::string> out;
  for (std::string line; std::getline(in, line);) {
    auto f = split(line);
    std::string key, rest;
    for (std::size_t i = 0; i < f.size() && i < names.size(); ++i) {
      if (names[i].find("seconds") != std::string::npos) continue;
      if (names[i] == "variant" || names[i] == "method") key += f[i] + ",";
      rest += names[i] + "=" + f[i] + " ";
    }
    out[key] = rest;
  }
  return out;
}

std::string all_llm_methods() {
  std::string s;
  for (const auto& m : t2r::llm::llm_method_names()) s += (s.empty() ? "" : ",") + m;
  return s;
}

// (method, variant) -> the results.csv row, as a field map.
std::map<std::string, std::map<std::string, std::string>> rows(const fs::path& dir) {
  std::ifstream in(dir / "results.csv");
  std::string header;
  std::getline(in, header);
  auto names = split(header);
  std::map<std::string, std::map<std::string, std::string>> out;
  for (std::string line; std::getline(in, line);) {
    auto f = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < f.size() && i < names.size(); ++i) row[names[i]] = f[i];
    out[row["method"] + " " + row["variant"]] = row;
  }
  return out;
}

}  // namespace

TEST_CASE("the oracle gives the same results in-process, cached, replayed and served over HTTP", "[cli][oracle]") {
  t2r_test::TempDir tmp("oracle_words");
  t2r_test::ServedOracle served({"--port", "0"});
  REQUIRE(served.read_port());
  const std::string base = "http://127.0.0.1:" + std::to_string(served.port()) + "/v1";
  for (const std::string suite : {"alfred20", "kitchen51"}) {
    INFO(suite);
    auto run = [&](const std::string& name, const std::string& llm) {
      auto r = t2r_test::run_cli("bench --suite " + suite + " --methods " + all_llm_methods() +
                                 " --jobs 2 --quiet --out " + t2r_test::quote(tmp.path() / (suite + name)) + " " + llm);
      INFO(r.err);
      REQUIRE(r.exit_code == 0);
      return outcomes(tmp.path() / (suite + name));
    };
    auto plain = run("plain", "--llm oracle");
    REQUIRE(plain.size() == (suite == "alfred20" ? 60u : 51u) * t2r::llm::llm_method_names().size());
    const std::string cache = t2r_test::quote(tmp.path() / (suite + "cache"));
    auto recorded = run("recorded", "--llm oracle --cache " + cache);
    auto replayed = run("replayed", "--llm oracle --cache " + cache);  // every reply from the cache now
    auto http = run("http", "--llm openai --model oracle --base-url " + base + " --retries 0");
    for (const auto& [key, value] : plain) {
      INFO(key);
      CHECK(recorded[key] == value);
      CHECK(replayed[key] == value);
      CHECK(http[key] == value);
    }
  }
  served.signal(SIGTERM);
  CHECK(served.wait_exit() == 0);
}

TEST_CASE("methods see only what their prompts say: CAPE ignores a change it is not told of; ER as the paper",
          "[cli][oracle]") {
  t2r_test::TempDir tmp("oracle_methods");
  auto r = t2r_test::run_cli(
      "bench --suite alfred20 --methods text2reaction,ours-no-online,ours-err-offline,"
      "progprompt,cape --llm oracle --jobs 2 --quiet --out " +
      t2r_test::quote(tmp.path() / "run"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  auto rs = rows(tmp.path() / "run");
  // CAPE's prompt has the task, the steps so far and the last error only: after "the lettuce is dirty again" no
  // precondition fails, it says Done and fails; Text2Reaction's Change line tells it and it washes the lettuce again.
  CHECK(rs["cape wash_lettuce.obstructive"]["success"] == "0");
  CHECK(rs["text2reaction wash_lettuce.obstructive"]["success"] == "1");
  // The paper's ER: w/o Online always generates executable plans (the world breaks them later), 1.00 on alfred20.
  std::size_t n = 0, executable = 0, err_success = 0, none_success = 0, prog_success = 0, err_called = 0,
              err_failed = 0;
  for (const auto& [key, row] : rs) {
    if (row.at("method") == "ours-no-online") {
      ++n;
      executable += row.at("executable") == "1";
      none_success += row.at("success") == "1";
    }
    if (row.at("method") == "progprompt") prog_success += row.at("success") == "1";
    if (row.at("method") == "ours-err-offline") {
      err_success += row.at("success") == "1";
      if (row.at("failed_actions") != "0") {
        ++err_failed;
        // Its P0 is given, not generated: every On-Planner call is a reaction to a change or a failure.
        err_called += std::stoul(row.at("llm_calls")) >= 1;
      }
    }
  }
  CHECK(n == 60);
  CHECK(executable == 60);
  // ours-err-offline calls the On-Planner in every episode whose erroneous step fails and beats w/o Online.
  CHECK(err_failed > 0);
  CHECK(err_called == err_failed);
  CHECK(err_success > none_success);
  // ProgPrompt's asserts save the episode where the drawer is closed before the knife is put in (assert(not
  // closed(Drawer)) else: open('Drawer')), and cannot help where the lettuce is made dirty again.
  CHECK(prog_success > none_success);
  CHECK(rs["progprompt knife_drawer.obstructive"]["success"] == "1");
  CHECK(rs["ours-no-online knife_drawer.obstructive"]["success"] == "0");
  CHECK(rs["progprompt wash_lettuce.obstructive"]["success"] == "0");
}

TEST_CASE("a model whose answers hold no plan has ER 0 and SR 0, and nothing it said is executed", "[cli][oracle]") {
  auto& server = t2r_test::LlmTestServer::shared();
  t2r_test::TempDir tmp("oracle_garbage");
  auto r = t2r_test::run_cli(
      "bench --suite alfred20 --methods text2reaction,cape --llm openai --model garbage --base-url " +
      server.openai_base() + " --retries 0 --jobs 2 --quiet --out " + t2r_test::quote(tmp.path() / "run"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  auto rs = rows(tmp.path() / "run");
  REQUIRE(rs.size() == 120);
  for (const auto& [key, row] : rs) {
    INFO(key);
    CHECK(row.at("executable") == "0");
    CHECK(row.at("success") == "0");
    CHECK(row.at("L") == "0");
  }
}
