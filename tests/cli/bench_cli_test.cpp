// End-to-end checks of `t2r bench`, `t2r report` and `t2r run` through the binary.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "t2r_test/cli.hpp"
#include "t2r_test/served_oracle.hpp"
#include "t2r_test/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path k_root = T2R_SOURCE_DIR;

struct Run {
  int exit_code = -1;
  std::string output;
};

// stdout, then stderr, of `t2r ARGS` run in the source directory.
Run t2r(const std::string& args) {
  t2r_test::CliRun r = t2r_test::run_cli(args);
  return {r.exit_code, r.out + r.err};
}

// Every directory the tests make lives under one folder that goes when the test program ends.
const t2r_test::TempDir g_scratch("bench_cli");

fs::path scratch(const std::string& name) {
  fs::path p = g_scratch / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

// results.csv without the wall-time columns, which differ between runs.
std::string csv_without_times(const fs::path& p) {
  std::istringstream in(t2r_test::slurp(p));
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (i < 18 || i > 22) out += cells[i] + ",";
    out += "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("t2r bench runs alfred20 with the symbolic methods, refuses to overwrite and resumes", "[cli][bench]") {
  auto out = scratch("alfred20");
  auto r = t2r("bench --suite alfred20 --methods strips-full,strips --jobs 2 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("120 episodes (120 run now, 0 from the journal)") != std::string::npos);
  CHECK(r.output.find("  strips-full            ER 1.00  SR 1.00  SPL 1.00  (60 episodes)") != std::string::npos);
  CHECK(r.output.find("report: " + (out / "report.md").string()) != std::string::npos);
  // Not a terminal: one plain line per episode.
  CHECK(r.output.find("[120/120] ") != std::string::npos);
  for (const char* f : {"results.json", "results.csv", "report.md", "charts/sr.svg", "charts/spl.svg", "journal.jsonl",
                        "manifest.json", "episodes/strips/wash_lettuce.obstructive.html"})
    CHECK(fs::exists(out / f));
  auto md = t2r_test::slurp(out / "report.md");
  CHECK(md.find("## Table I") != std::string::npos);
  CHECK(md.find("## Table II") != std::string::npos);
  CHECK(md.find("| Put washed lettuce in the refrigerator. | 11 | make_lettuce_dirty_again |") != std::string::npos);

  auto again = t2r("bench --suite alfred20 --methods strips-full,strips --out " + out.string());
  CHECK(again.exit_code == 2);
  CHECK(again.output.find("error[E268]: '" + out.string() + "' holds the outputs of a previous run") !=
        std::string::npos);

  auto resumed = t2r("bench --suite alfred20 --methods strips-full,strips --resume --out " + out.string());
  INFO(resumed.output);
  CHECK(resumed.exit_code == 0);
  CHECK(resumed.output.find("120 episodes (0 run now, 120 from the journal)") != std::string::npos);

  auto report = t2r("report " + out.string());
  CHECK(report.exit_code == 0);
  CHECK(report.output.find("120 episodes from 1 run directory") != std::string::npos);
}

TEST_CASE("t2r bench shards merged by t2r report equal the unsharded run", "[cli][bench]") {
  auto whole = scratch("whole");
  REQUIRE(t2r("bench --suite kitchen51 --methods strips --quiet --out " + whole.string()).exit_code == 0);
  std::string dirs;
  for (int k = 1; k <= 2; ++k) {
    auto d = scratch("shard" + std::to_string(k));
    auto r =
        t2r("bench --suite kitchen51 --methods strips --quiet --shard " + std::to_string(k) + "/2 --out " + d.string());
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    dirs += " " + d.string();
  }
  auto merged = scratch("merged");
  auto r = t2r("report" + dirs + " --out " + merged.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("51 episodes from 2 run directories") != std::string::npos);
  CHECK(csv_without_times(merged / "results.csv") == csv_without_times(whole / "results.csv"));
  CHECK(t2r_test::slurp(merged / "report.md").find("## Table III: seen and unseen success rates") != std::string::npos);
}

TEST_CASE("t2r bench usage errors", "[cli][bench]") {
  auto out = scratch("usage");
  auto r = t2r("bench --suite alfred20 --methods strip --out " + out.string());
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("error[E266]: unknown method 'strip'") != std::string::npos);
  CHECK(r.output.find("did you mean 'strips'") != std::string::npos);
  r = t2r("bench --suite alfred2 --methods strips --out " + out.string());
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("no suite 'alfred2'") != std::string::npos);
  r = t2r("bench --suite alfred20 --methods strips --shard 3/2 --out " + out.string());
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("error[E266]: bad shard '3/2'") != std::string::npos);
  r = t2r("bench --suite alfred20 --methods strips");
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("--out is required") != std::string::npos);
  r = t2r("bench --suite alfred20 --methods learned --learned-model /nonexistent/model.json --out " + out.string());
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("error[E267]: method 'learned' cannot read its model '/nonexistent/model.json'") !=
        std::string::npos);
  CHECK(r.output.find("error[E001]") != std::string::npos);
  r = t2r("bench --suite alfred20 --methods strips --motion-budget-ms fast --out " + out.string());
  CHECK(r.exit_code == 2);
}

TEST_CASE("t2r run prints one episode", "[cli][bench]") {
  auto r = t2r("run tasks/alfred20/wash_lettuce.task --method strips --interferences make_lettuce_dirty_again");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("strips on wash_lettuce: Put washed lettuce in the refrigerator.") != std::string::npos);
  CHECK(r.output.find("  !    Someone made the lettuce dirty again.") != std::string::npos);
  CHECK(r.output.find("change make_lettuce_dirty_again after 9 actions: suite label obstructive, engine says "
                      "obstructive") != std::string::npos);
  CHECK(r.output.find("result: success, 17 actions (optimal episode: 17), executable, SPL 1.000") != std::string::npos);

  auto p = t2r("run tasks/realworld/place1.task --method strips --interferences basket_filled");
  INFO(p.output);
  CHECK(p.exit_code == 1);
  CHECK(p.output.find("FAIL Put(Lemon, PinkBasket)") != std::string::npos);
  CHECK(p.output.find("result: failure") != std::string::npos);

  auto bad = t2r("run tasks/alfred20/wash_lettuce.task --method strips --interferences open_fridg");
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("error[E262]") != std::string::npos);
  CHECK(bad.output.find("did you mean 'open_fridge'?") != std::string::npos);
}

TEST_CASE("t2r learn writes a deterministic model that t2r bench --learned-model uses", "[cli][bench][learned]") {
  auto dir = scratch("learn");
  fs::create_directories(dir);
  auto model = dir / "model.json";
  auto r = t2r("learn --suite kitchen51 --out " + model.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("trained on 8 variants of kitchen51 (") == 0);
  CHECK(r.output.find("model: " + model.string()) != std::string::npos);
  const std::string first = t2r_test::slurp(model);
  CHECK(first.find("\"kind\": \"t2r-learned-policy\"") != std::string::npos);

  auto again = t2r("learn --suite kitchen51 --out " + model.string());
  CHECK(again.exit_code == 2);
  CHECK(again.output == "t2r learn: '" + model.string() + "' exists; pass --force to replace it\n");
  CHECK(t2r_test::slurp(model) == first);
  auto forced = t2r("learn --suite kitchen51 --force --out " + model.string());
  CHECK(forced.exit_code == 0);
  CHECK(t2r_test::slurp(model) == first);  // byte-identical

  auto none = t2r("learn --suite alfred2 --out " + (dir / "x.json").string());
  CHECK(none.exit_code == 2);
  CHECK(none.output.find("no suite 'alfred2'") != std::string::npos);
  auto plain = dir / "plain.json";  // a suite that marks nothing for training
  std::ofstream(plain) << R"({"suite": "plain", "domain": ")" << (k_root / "tasks/domains/kitchen.t2r").string()
                       << R"(", "variants": [{"id": "wa", "task": ")"
                       << (k_root / "tasks/kitchen51/wash_apple.task").string() << R"("}]})";
  auto untrained = t2r("learn --suite " + plain.string() + " --out " + (dir / "x.json").string());
  CHECK(untrained.exit_code == 2);
  CHECK(untrained.output.find("error[E273]: suite 'plain' has no training variants") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "x.json"));

  auto out = scratch("learned_bench");
  auto b = t2r("bench --suite kitchen51 --methods learned --quiet --learned-model " + model.string() + " --out " +
               out.string());
  INFO(b.output);
  REQUIRE(b.exit_code == 0);
  CHECK(b.output.find("learned: model file " + model.string()) != std::string::npos);
  CHECK(t2r_test::slurp(out / "report.md").find("- learned: model file " + model.string()) != std::string::npos);

  auto mem = scratch("learned_memory");
  auto m = t2r("bench --suite kitchen51 --methods learned --quiet --out " + mem.string());
  REQUIRE(m.exit_code == 0);
  CHECK(m.output.find("learned: trained in memory from 8 training variants of kitchen51") != std::string::npos);
  // The same policy either way.
  CHECK(csv_without_times(mem / "results.csv") == csv_without_times(out / "results.csv"));
}

TEST_CASE("t2r run checks motion in a task's scene", "[cli][bench][motion]") {
  auto r = t2r("run tasks/realworld/walk_place.task --method strips-full --interferences door_closed");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("plan (change: door_closed): GoTo(Door1), Open(Door1), GoTo(Microwave)") != std::string::npos);
  CHECK(r.output.find("motion checks: on (scene ") != std::string::npos);
  auto blind = t2r("run tasks/realworld/walk_place.task --method strips-full --interferences door_closed --no-motion");
  CHECK(blind.exit_code == 0);
  CHECK(blind.output.find("engine says none-impactful") != std::string::npos);
  CHECK(blind.output.find("motion checks: on") == std::string::npos);
  auto learned = t2r("run tasks/realworld/walk_place.task --method learned");
  CHECK(learned.exit_code == 2);
  CHECK(learned.output.find("error[E267]: method 'learned' needs a trained policy") != std::string::npos);
}

TEST_CASE("t2r bench against an endpoint that refuses connections: exit 3, and no executability is claimed",
          "[cli][bench][llm]") {
  auto dir = scratch("unreachable");
  fs::create_directories(dir);
  auto suite = dir / "one.json";
  std::ofstream(suite) << R"({"suite": "one", "domain": ")" << (k_root / "tasks/domains/kitchen.t2r").string()
                       << R"(", "variants": [{"id": "wa", "task": ")"
                       << (k_root / "tasks/kitchen51/wash_apple.task").string() << R"("}]})";
  auto out = dir / "out";
  // Port 9 on the loopback interface: nothing listens there, so every request is refused at once.
  auto r = t2r("bench --suite " + suite.string() + " --methods text2reaction --llm openai --base-url " +
               "http://127.0.0.1:9/v1 --model m --retries 0 --quiet --out " + out.string());
  INFO(r.output);
  CHECK(r.exit_code == 3);
  CHECK(r.output.find("some episodes ended with an external error") != std::string::npos);
  const std::string report = t2r_test::slurp(out / "report.md");
  CHECK(report.find("**1 episode(s) ended with an external error**") != std::string::npos);
  CHECK(t2r_test::slurp(out / "journal.jsonl").find("\"external_error\":true") != std::string::npos);
  CHECK(t2r_test::slurp(out / "results.json").find("\"executable\": false") != std::string::npos);
}

TEST_CASE("t2r report never mixes runs; --compare lays them side by side with labelled column groups",
          "[cli][bench][compare]") {
  auto oracle = scratch("cmp_oracle");
  auto mild = scratch("cmp_mild");
  const std::string common = "bench --suite kitchen51 --methods text2reaction,cape --quiet --jobs 2 ";
  REQUIRE(t2r(common + "--llm oracle --out " + oracle.string()).exit_code == 0);
  REQUIRE(t2r(common + "--llm oracle --mistakes mild --seed 7 --out " + mild.string()).exit_code == 0);
  auto mixed = t2r("report " + oracle.string() + " " + mild.string() + " --out " + scratch("cmp_mixed").string());
  CHECK(mixed.exit_code == 2);
  CHECK(mixed.output.find("error[E274]: '" + mild.string() + "' is not a part of the run in '" + oracle.string() +
                          "': its backend is \"oracle+mistakes(mild, seed 7) over oracle") != std::string::npos);
  CHECK(mixed.output.find("its seed is 7, not 1") != std::string::npos);
  auto twice = t2r("report " + oracle.string() + " " + oracle.string() + " --out " + scratch("cmp_twice").string());
  CHECK(twice.exit_code == 2);
  CHECK(twice.output.find("error[E274]: '" + oracle.string() + "' is given twice") != std::string::npos);

  auto out = scratch("cmp_out");
  auto r = t2r("report --compare " + oracle.string() + " " + mild.string() + " --out " + out.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  std::string md = t2r_test::slurp(out / "report.md");
  INFO(md);
  CHECK(md.find("- **run 1: oracle** — backend `oracle (symbolic") != std::string::npos);
  CHECK(md.find("- **run 2: oracle+mistakes(mild, seed 7)** — backend `oracle+mistakes(mild, seed 7) over oracle") !=
        std::string::npos);
  CHECK(md.find("; seed 7; repair rounds 2; 102 episodes;") != std::string::npos);
  CHECK(md.find("| method | run 1: oracle ER | run 1: oracle SR | run 1: oracle SPL | run 2: oracle+mistakes(mild, "
                "seed 7) ER |") != std::string::npos);
  CHECK(md.find("## Table III: seen and unseen success rates") != std::string::npos);
  CHECK(t2r("report --compare " + oracle.string() + " " + oracle.string() + " --out " + scratch("cmp_o2").string())
            .exit_code == 2);
}

TEST_CASE("three shards of an LLM run, each its own process, merge to the unsharded run", "[cli][bench]") {
  const std::string common = "bench --suite alfred20 --methods text2reaction,cape,tot --llm oracle --quiet ";
  auto whole = scratch("llm_whole");
  REQUIRE(t2r(common + "--out " + whole.string()).exit_code == 0);
  std::string dirs;
  for (int k = 1; k <= 3; ++k) {
    auto d = scratch("llm_shard" + std::to_string(k));
    auto r = t2r(common + "--shard " + std::to_string(k) + "/3 --out " + d.string());
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    dirs += " " + d.string();
  }
  auto merged = scratch("llm_merged");
  auto r = t2r("report" + dirs + " --out " + merged.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(csv_without_times(merged / "results.csv") == csv_without_times(whole / "results.csv"));
}

TEST_CASE("the time shares of a run with motion checks count every second once", "[cli][bench]") {
  auto dir = scratch("shares");
  auto r = t2r("bench --suite realworld --methods text2reaction,strips,ours-err-offline --llm oracle --quiet --out " +
               dir.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  std::istringstream journal(t2r_test::slurp(dir / "journal.jsonl"));
  std::size_t n = 0;
  for (std::string line; std::getline(journal, line);) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(line);
    double parts = j["planning_seconds"].get<double>() + j["motion_seconds"].get<double>() +
                   j["prompting_seconds"].get<double>() + j["verification_seconds"].get<double>() +
                   j["classification_seconds"].get<double>();
    INFO(line.substr(0, 120));
    CHECK(parts <= j["seconds"].get<double>() * 1.001 + 1e-4);
    ++n;
  }
  CHECK(n == 120);
  auto shares = r.output.substr(r.output.find("time: "));
  CHECK(shares.find("% other") != std::string::npos);
}

TEST_CASE("t2r bench with an --out it cannot create exits 2 with the reason, like every command", "[cli][bench]") {
  auto file = scratch("a_file");
  { std::ofstream(file.string()) << "not a directory\n"; }
  for (const std::string& out : {std::string("/proc/nope/x"), file.string(), (file / "sub").string()}) {
    INFO(out);
    auto r = t2r("bench --suite kitchen51 --methods strips --quiet --out " + out);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("error[E27") != std::string::npos);
  }
}

TEST_CASE("the model of LLM mistakes makes each kind at its profile's rate over a suite, the same for a seed",
          "[cli][bench][mistakes]") {
  auto a = scratch("mistakes_a"), b = scratch("mistakes_b");
  const std::string cmd =
      "bench --suite kitchen51 --methods text2reaction,cape,progprompt,innermono --llm oracle "
      "--mistakes harsh --seed 7 --jobs 2 --out ";
  auto ra = t2r(cmd + a.string()), rb = t2r(cmd + b.string());
  INFO(ra.output);
  REQUIRE(ra.exit_code == 0);
  REQUIRE(rb.exit_code == 0);
  CHECK(csv_without_times(a / "results.csv") == csv_without_times(b / "results.csv"));
  // "mistakes made in N replies: unknown_object M/P ...", rates of tasks/mistakes/harsh.json.
  auto at = ra.output.find("mistakes made in ");
  REQUIRE(at != std::string::npos);
  std::istringstream line(ra.output.substr(at, ra.output.find('\n', at) - at));
  std::string word;
  for (int i = 0; i < 5; ++i) line >> word;  // mistakes made in N replies:
  const std::map<std::string, double> rates = {{"unknown_object", 0.15}, {"undeclared_operation", 0.15},
                                               {"dropped_step", 0.15},   {"swapped_steps", 0.15},
                                               {"ignored_change", 0.2},  {"broken_format", 0.08}};
  std::size_t kinds = 0;
  for (std::string kind, counts; line >> kind >> counts;) {
    INFO(kind << " " << counts);
    double made = std::stod(counts.substr(0, counts.find('/'))),
           possible = std::stod(counts.substr(counts.find('/') + 1));
    REQUIRE(possible > 30);
    double r = rates.at(kind), sigma = std::sqrt(r * (1 - r) / possible);
    CHECK(std::abs(made / possible - r) < 4 * sigma);
    ++kinds;
  }
  CHECK(kinds == 6);
  CHECK(t2r_test::slurp(a / "report.md").find("- mistakes made in ") != std::string::npos);
}

TEST_CASE("t2r report --compare lays an oracle run and a replay run side by side", "[cli][bench][compare]") {
  t2r_test::ServedOracle served({"--port", "0"});
  REQUIRE(served.read_port());
  const std::string base = "http://127.0.0.1:" + std::to_string(served.port()) + "/v1";
  auto oracle = scratch("cmpr_oracle"), recorded = scratch("cmpr_recorded"), replay = scratch("cmpr_replay");
  auto cache = scratch("cmpr_cache");
  const std::string common = "bench --suite kitchen51 --methods text2reaction,cape --quiet --jobs 2 ";
  REQUIRE(t2r(common + "--llm oracle --out " + oracle.string()).exit_code == 0);
  REQUIRE(t2r(common + "--llm openai --model oracle --base-url " + base + " --cache " + cache.string() + " --out " +
              recorded.string())
              .exit_code == 0);
  auto r = t2r(common + "--llm replay --cache " + cache.string() + " --out " + replay.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  auto mixed = t2r("report " + oracle.string() + " " + replay.string() + " --out " + scratch("cmpr_mixed").string());
  CHECK(mixed.exit_code == 2);
  CHECK(mixed.output.find("its backend is \"replay of openai model=oracle") != std::string::npos);
  auto out = scratch("cmpr_out");
  auto c = t2r("report --compare " + oracle.string() + " " + replay.string() + " --out " + out.string());
  INFO(c.output);
  REQUIRE(c.exit_code == 0);
  std::string md = t2r_test::slurp(out / "report.md");
  INFO(md);
  CHECK(md.find("| method | run 1: oracle ER | run 1: oracle SR | run 1: oracle SPL | run 2: replay oracle ER |") !=
        std::string::npos);
  CHECK(md.find("- **run 2: replay oracle** — backend `replay of openai model=oracle temperature=0") !=
        std::string::npos);
  // The replayed answers are the oracle's: the two groups hold the same numbers.
  auto at = md.find("| `text2reaction` |");
  REQUIRE(at != std::string::npos);
  CHECK(md.substr(at, md.find('\n', at) - at) == "| `text2reaction` | 1.00 | 1.00 | 1.00 | 1.00 | 1.00 | 1.00 |");
  served.signal(SIGTERM);
  CHECK(served.wait_exit() == 0);
}
