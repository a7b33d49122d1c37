// A UTF-8 byte order mark at the start of a file is skipped by every reader alike (domains, tasks and problems in
// both languages, plans, state files, scenes, LLM replies): the answer is the same as for the file without it. One
// anywhere else is an error like any other stray byte. And `t2r run` reports a broken task against the task file.
#include <catch2/catch.hpp>

#include "t2r_test/cli.hpp"
#include "t2r_test/temp_dir.hpp"

using Catch::Matchers::Contains;
using t2r_test::quote;
using t2r_test::run_cli;
using t2r_test::slurp;
using t2r_test::source_dir;

namespace {

const std::string k_bom = "\xEF\xBB\xBF";

// `t2r ARGS` where `files` are copied into a scratch folder (keeping their names) and `with_bom` of them get a BOM.
struct Setup {
  t2r_test::TempDir dir{"bom"};
  std::string copy(const std::string& rel, bool bom) {
    const std::string name = std::filesystem::path(rel).filename().string();
    return dir.write(name, (bom ? k_bom : std::string()) + slurp(source_dir() / rel));
  }
};

}  // namespace

TEST_CASE("bom: every reader skips a byte order mark at the start of its file", "[cli][bom]") {
  struct Case {
    std::string command;             // with {0}, {1}, {2} for the files
    std::vector<std::string> files;  // relative to the source folder
  };
  const std::vector<Case> cases = {
      {"validate {0} {1} {2}",
       {"tasks/domains/kitchen.t2r", "tasks/kitchen/wash_lettuce.task", "tasks/kitchen/wash_lettuce.plan"}},
      {"validate {0} {1} {2}",
       {"tests/fixtures/pddl/blocksworld-domain.pddl", "tests/fixtures/pddl/blocksworld-p01.pddl",
        "tests/fixtures/pddl/blocksworld-p01.plan"}},
      {"llm parse {0} {1} {2}",
       {"tasks/domains/kitchen.t2r", "tasks/kitchen/wash_lettuce.task", "tasks/kitchen/wash_lettuce.plan"}},
      {"scene check {0}", {"tasks/scenes/walkplace.json"}},
  };
  for (const auto& c : cases) {
    for (std::size_t with = 0; with < c.files.size(); ++with) {
      Setup plain, marked;
      std::vector<std::string> p, m;
      for (std::size_t i = 0; i < c.files.size(); ++i) {
        p.push_back(quote(plain.copy(c.files[i], false)));
        m.push_back(quote(marked.copy(c.files[i], i == with)));
      }
      auto fill = [&](const std::vector<std::string>& f) {
        std::string cmd = c.command;
        for (std::size_t i = 0; i < f.size(); ++i) {
          const std::string key = "{" + std::to_string(i) + "}";
          cmd.replace(cmd.find(key), key.size(), f[i]);
        }
        return cmd;
      };
      INFO(c.command << " with a BOM in " << c.files[with]);
      auto a = run_cli(fill(p));
      auto b = run_cli(fill(m));
      CHECK(a.exit_code == 0);
      CHECK(b.exit_code == a.exit_code);
      // The answers name the scratch folders, which differ: compare past them.
      auto strip = [](std::string s, const std::filesystem::path& dir) {
        for (std::size_t at; (at = s.find(dir.string())) != std::string::npos;) s.replace(at, dir.string().size(), "D");
        return s;
      };
      CHECK(strip(b.out, marked.dir.path()) == strip(a.out, plain.dir.path()));
      CHECK(strip(b.err, marked.dir.path()) == strip(a.err, plain.dir.path()));
    }
  }
}

TEST_CASE("bom: a state file with a byte order mark starts the plan as without it", "[cli][bom]") {
  t2r_test::TempDir dir("bom_state");
  const std::string state_text =
      "holding(Lettuce), clean(Lettuce), near(Fridge), in(Apple, CounterTop)\nfeeds(Faucet, SinkBasin)\n";
  const std::string rest = dir.write("rest.plan", k_bom + "(put lettuce fridge)\n(close fridge)\n");
  const std::string state = dir.write("s.state", k_bom + state_text);
  auto r = run_cli("validate tasks/domains/kitchen.t2r tasks/kitchen/wash_lettuce.task " + quote(rest) +
                   " --from-state " + quote(state));
  CHECK(r.exit_code == 0);
  CHECK(r.out == "Plan valid: 2 steps, cost 2, the goal holds.\n");
}

TEST_CASE("bom: one that is not at the start is an error with its position", "[cli][bom]") {
  t2r_test::TempDir dir("bom_mid");
  const std::string plan = dir.write("p.plan", "(open fridge)\n" + k_bom + "(close fridge)\n");
  auto r = run_cli("validate tasks/domains/kitchen.t2r tasks/kitchen/wash_lettuce.task " + quote(plan));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("p.plan:2:1: error"));
}

TEST_CASE("run: a task that does not parse is reported against the task file", "[cli][run]") {
  t2r_test::TempDir dir("run_bad");
  dir.write("domains/kitchen.t2r", slurp(source_dir() / "tasks/domains/kitchen.t2r"));
  const std::string task = dir.write("x/bad.task", "domain kitchen\nthis is not a task (\n");
  auto r = run_cli("run " + quote(task) + " --method strips");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("bad.task:1:1: error[E125]"));
  CHECK_THAT(r.err, !Contains("run.json"));
  SECTION("a task that does not read says why") {
    auto missing = run_cli("run " + quote(dir / "x/none.task") + " --method strips");
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.err, Contains("error[E001]: cannot read"));
    CHECK_THAT(missing.err, Contains("No such file or directory"));
  }
}
