// An operator's view of `t2r bench` stopped on the way: SIGINT and SIGTERM end it cleanly (the running episode
// finishes, the journal holds only whole lines, exit 130/143, a line saying how to continue) and --resume completes
// the run with no episode lost or run twice; damaged journal lines are skipped with a warning at their line.
#include <sys/wait.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "t2r_test/cli.hpp"
#include "t2r_test/temp_dir.hpp"

using Catch::Matchers::Contains;
using t2r_test::quote;

namespace {

namespace fs = std::filesystem;

const t2r_test::TempDir g_scratch("bench_interrupt");

// The journal's lines; each must be a whole JSON record.
std::vector<nlohmann::json> journal(const fs::path& dir) {
  std::vector<nlohmann::json> out;
  std::ifstream in(dir / "journal.jsonl");
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));  // throws on a torn line
  return out;
}

// Starts `t2r bench ARGS` in the background, sends `sig` once the journal has a line (waiting up to 120 s, for slow
// sanitizer builds), and returns the exit code.
int interrupted_run(const std::string& args, const fs::path& dir, int sig, std::string& err) {
  const fs::path err_path = dir.string() + ".err";
  const std::string script = "cd " + quote(T2R_SOURCE_DIR) + " && " + quote(T2R_BINARY) + " bench " + args + " 2>" +
                             quote(err_path) + " >/dev/null & pid=$!; n=0; while [ ! -s " +
                             quote(dir / "journal.jsonl") + " ] && [ $n -lt 2400 ]; do sleep 0.05; n=$((n+1)); done; " +
                             "kill -" + std::to_string(sig) + " $pid; wait $pid; exit $?";
  const int status = std::system(("sh -c " + quote(script)).c_str());
  err = t2r_test::slurp(err_path);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("bench: SIGINT and SIGTERM stop the run cleanly, and --resume completes it", "[cli][bench][signal]") {
  for (int sig : {SIGINT, SIGTERM}) {
    const fs::path dir = g_scratch / ("run" + std::to_string(sig));
    const std::string args = "--suite alfred20 --methods strips,text2reaction --llm oracle --jobs 1 --quiet --out " +
                             quote(dir) + " --force";
    std::string err;
    const int code = interrupted_run(args, dir, sig, err);
    INFO(err);
    CHECK(code == 128 + sig);
    CHECK_THAT(err, Contains(sig == SIGINT ? "interrupted by SIGINT" : "interrupted by SIGTERM"));
    CHECK_THAT(err, Contains("--resume"));
    CHECK_THAT(err, !Contains("--force --resume"));
    const auto before = journal(dir);  // whole lines only
    CHECK(before.size() >= 1);
    CHECK(before.size() < 120);
    CHECK(fs::exists(dir / "report.md"));  // the episodes so far are reported

    auto rest = t2r_test::run_cli("bench " + std::string(args).replace(args.find("--force"), 7, "--resume"));
    CHECK(rest.exit_code == 0);
    const auto after = journal(dir);
    CHECK(after.size() == 120);
    std::set<std::string> keys;
    for (const auto& r : after) keys.insert(r.at("variant").get<std::string>() + "/" + r.at("method").get<std::string>());
    CHECK(keys.size() == 120);  // none lost, none twice
  }
}

TEST_CASE("bench: damaged journal lines are skipped with W275 at their line", "[cli][bench][journal]") {
  const fs::path dir = g_scratch / "damaged";
  auto run = t2r_test::run_cli("bench --suite realworld --methods strips --quiet --out " + quote(dir) + " --force");
  REQUIRE(run.exit_code == 0);
  const std::size_t n = journal(dir).size();
  {
    std::ofstream out(dir / "journal.jsonl", std::ios::app | std::ios::binary);
    out << "this is not a record\n" << "{\"method\": \"strips\", \"vari";  // garbage, then a torn last line
  }
  auto report = t2r_test::run_cli("report " + quote(dir) + " --out " + quote(g_scratch / "damaged_report"));
  CHECK(report.exit_code == 0);
  CHECK_THAT(report.err, Contains("journal.jsonl:" + std::to_string(n + 1) + ":1: warning[W275]: this line of the "
                                  "journal is not an episode record"));
  CHECK_THAT(report.err, Contains("journal.jsonl:" + std::to_string(n + 2) +
                                  ":1: warning[W275]: the last line of the journal is incomplete"));
  CHECK_THAT(report.out, Contains(std::to_string(n) + " episodes"));

  SECTION("--resume says the same and runs the torn episode again") {
    auto resumed = t2r_test::run_cli("bench --suite realworld --methods strips --quiet --out " + quote(dir) +
                                     " --resume");
    CHECK(resumed.exit_code == 0);
    CHECK_THAT(resumed.err, Contains("warning[W275]"));
    CHECK(journal(dir).size() == n);  // the journal is rewritten with its sound lines only
  }
}
