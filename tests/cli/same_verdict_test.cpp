// One verifier, one verdict: every plan of tests/fixtures, every shipped plan and mutations of the shipped valid plans
// (a step dropped, two steps swapped, the plan truncated, down to no step at all) go through `t2r validate`,
// `t2r llm parse`, engine::verify_plan in-process and an LLM method's verification (the bench's), which must give the
// same verdict, the same text, the same exit code and the same diagnostic codes.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r/engine/episode/memory.hpp"
#include "t2r/engine/episode/method.hpp"
#include "t2r/engine/grounding.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/llm/planners.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/plan.hpp"
#include "t2r_test/cli.hpp"
#include "t2r_test/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace t2r;

struct Case {
  std::string domain, task, plan;  // paths relative to the source directory (plan: or absolute)
  bool motion = false;             // the task has a scene: the commands check motion unless --no-motion
  // The same plan as an LLM's reply, when the plan file is not one: a reply without any plan text is E310 ("no plan"),
  // so a plan without steps is the reply `Final Plan: []`.
  std::string reply = {};
};

const std::string& empty_reply() {
  static t2r_test::TempDir dir("same_verdict_reply");
  static const std::string path = dir.write("empty.txt", "Final Plan: []\n");
  return path;
}

// The engine's own verdict for a plan file, from the task's initial state; nullopt when a name does not resolve.
struct EngineVerdict {
  bool resolved = false;
  std::string text;
  bool valid = false;
};

EngineVerdict engine_verdict(const Case& c) {
  auto problem = translators::load_problem(c.domain, c.task);
  REQUIRE(problem.ok());
  auto plan = translators::load_plan(c.plan, *problem->task);
  if (!plan) return {};
  engine::GroundingOptions gopt;
  gopt.may_change = problem->task->interference_atoms();
  auto g = engine::ground(problem->task, gopt);
  REQUIRE(g.ok());
  std::vector<engine::ActionCall> calls;
  std::vector<domain::SourceRange> ranges;
  for (const auto& s : plan->steps) {
    calls.push_back({s.schema, s.args});
    ranges.push_back(s.range);
  }
  auto v = engine::verify_plan(g.value(), g->initial_state(), calls, {}, &ranges);
  return {true, v.text, v.valid()};
}

// A backend whose every reply is the plan file's text, so the LLM method verifies exactly that plan.
class Replying : public llm::LlmBackend {
 public:
  explicit Replying(std::string reply) : m_reply(std::move(reply)) {}
  llm::ChatResult complete(const llm::ChatRequest&) override {
    llm::ChatResult r;
    r.content = m_reply;
    return r;
  }
  std::string describe() const override { return "replying"; }

 private:
  std::string m_reply;
};

// The bench's verification of a reply (llm planners' check_reply, through Text2Reaction's Off-Planner with no repair
// round): "" for an accepted plan, else the verdict it executes unverified.
std::string method_verdict(const Case& c, bool require_declared = true) {
  auto problem = translators::load_problem(c.domain, c.task);
  REQUIRE(problem.ok());
  engine::GroundingOptions gopt;
  gopt.may_change = problem->task->interference_atoms();
  auto g = engine::ground(problem->task, gopt);
  REQUIRE(g.ok());
  llm::LlmMethodOptions o;
  o.repair_rounds = 0;
  o.require_declared = require_declared;
  const std::string reply = t2r_test::slurp(c.reply.empty() ? c.plan : c.reply);
  auto method = llm::make_llm_method("text2reaction", std::make_shared<Replying>(reply), o);
  REQUIRE(method);
  engine::Memory memory;
  std::vector<engine::ExecutedStep> history;
  engine::EpisodeView view{g.value(), g->initial_state(), history, memory};
  engine::Proposal p = (*method)->react(view, engine::Event{});
  const std::string prefix = "executed unverified (--repair-rounds 0): ";
  if (p.note.rfind(prefix, 0) == 0) return p.note.substr(prefix.size());
  return p.note;
}

// The diagnostic codes on stderr, in order ("error[E401]" ...).
std::vector<std::string> codes(const std::string& err) {
  std::vector<std::string> out;
  static const std::regex code(R"((error|warning)\[([EW][0-9]{3})\])");
  for (auto it = std::sregex_iterator(err.begin(), err.end(), code); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[2]);
  return out;
}

// The verdict lines of `t2r llm parse` (after "Verdict: "), without the lines before it.
std::string parse_verdict(const std::string& out) {
  const std::size_t at = out.find("Verdict: ");
  return at == std::string::npos ? std::string("(no verdict)") : out.substr(at + 9);
}

std::vector<std::string> plan_lines(const std::string& text) {
  std::vector<std::string> steps;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == ';') continue;
    steps.push_back(line);
  }
  return steps;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// Drop a step, swap two, truncate: the plans an LLM gets wrong.
std::vector<std::pair<std::string, std::string>> mutations(const std::vector<std::string>& steps) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::size_t n = steps.size(), mid = n / 2;
  for (std::size_t drop : {std::size_t{0}, mid, n - 1}) {
    auto m = steps;
    m.erase(m.begin() + static_cast<std::ptrdiff_t>(drop));
    out.emplace_back("drop" + std::to_string(drop), join_lines(m));
  }
  for (std::size_t i : {std::size_t{0}, mid > 0 ? mid - 1 : 0}) {
    if (i + 1 >= n) continue;
    auto m = steps;
    std::swap(m[i], m[i + 1]);
    out.emplace_back("swap" + std::to_string(i), join_lines(m));
  }
  out.emplace_back("truncate" + std::to_string(mid),
                   join_lines({steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(mid)}));
  out.emplace_back("truncate0", "[]\n");  // no step left: a plan file and a reply alike
  return out;
}

std::vector<fs::path> files_in(const std::string& dir, const std::string& suffix) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(t2r_test::source_dir() / dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(fs::relative(e.path(), t2r_test::source_dir()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string task_beside(const fs::path& plan, const std::string& ext) {
  const std::string name = plan.filename().string();
  return (plan.parent_path() / (name.substr(0, name.find('.')) + ext)).string();
}

// Every plan in tests/fixtures and every shipped plan, with the domain and task it is for.
std::vector<Case> shipped_cases() {
  std::vector<Case> out{{"tests/fixtures/pddl/blocksworld-domain.pddl", "tests/fixtures/pddl/blocksworld-p01.pddl",
                         "tests/fixtures/pddl/blocksworld-p01.plan"},
                        {"tests/fixtures/validate/wash.t2r", "tests/fixtures/validate/wash.task",
                         "tests/fixtures/validate/wash_apple.plan"}};
  for (const auto& p : files_in("tests/fixtures/validate", ".plan")) {
    if (p.filename() == "wash_apple.plan") continue;
    out.push_back({"tasks/domains/kitchen.t2r", "tasks/kitchen/wash_lettuce.task", p.string()});
    if (plan_lines(t2r_test::slurp(t2r_test::source_dir() / p)).empty()) out.back().reply = empty_reply();
  }
  for (const auto& p : files_in("tasks/kitchen", ".plan"))
    out.push_back({"tasks/domains/kitchen.t2r", task_beside(p, ".task"), p.string()});
  for (const auto& p : files_in("tasks/alfred20", ".plan"))
    out.push_back({"tasks/domains/kitchen.t2r", task_beside(p, ".task"), p.string()});
  for (const auto& p : files_in("tasks/realworld", ".plan"))
    out.push_back({"tasks/domains/walkplace.t2r", task_beside(p, ".task"), p.string(), true});
  return out;
}

// Runs a case through every entry point and compares.
void check_same_verdict(const Case& c) {
  INFO(c.domain + " " + c.task + " " + c.plan);
  const std::string files = c.domain + " " + c.task + " " + t2r_test::quote(c.plan);
  const std::string reply = c.domain + " " + c.task + " " + t2r_test::quote(c.reply.empty() ? c.plan : c.reply);
  // With the motion checks of a scene: the two commands agree.
  if (c.motion) {
    auto v = t2r_test::run_cli("validate " + files);
    auto p = t2r_test::run_cli("llm parse " + reply);
    INFO(v.out << v.err << p.out << p.err);
    CHECK(v.exit_code == p.exit_code);
    CHECK(parse_verdict(p.out) == v.out);
    CHECK(codes(v.err) == codes(p.err));
  }
  // Symbolically: the commands, the engine and the LLM method agree.
  const std::string no_motion = c.motion ? " --no-motion" : "";
  auto v = t2r_test::run_cli("validate " + files + no_motion);
  auto p = t2r_test::run_cli("llm parse " + reply + no_motion);
  INFO(v.out << v.err << p.out << p.err);
  CHECK(v.exit_code == p.exit_code);
  CHECK(codes(v.err) == codes(p.err));
  const EngineVerdict e = engine_verdict(c);
  if (!e.resolved) {
    CHECK(v.exit_code == 2);  // a name the task does not have: bad input, no verdict
    return;
  }
  CHECK(v.exit_code == (e.valid ? 0 : 1));
  CHECK(v.out == e.text + "\n");
  CHECK(parse_verdict(p.out) == e.text + "\n");
  if (!c.motion) CHECK(method_verdict(c) == (e.valid ? "" : e.text));
}

}  // namespace

TEST_CASE("same verdict: every plan of tests/fixtures and every shipped plan", "[cli][verdict]") {
  const auto cases = shipped_cases();
  CHECK(cases.size() >= 40);
  for (const auto& c : cases) check_same_verdict(c);
}

TEST_CASE("same verdict: mutations of the shipped valid plans (dropped, swapped, truncated steps)", "[cli][verdict]") {
  static t2r_test::TempDir scratch("same_verdict");
  std::size_t mutated = 0, rejected = 0;
  for (const auto& c : shipped_cases()) {
    if (c.plan.find(".bad.") != std::string::npos || c.plan.find("fixtures") != std::string::npos) continue;
    const auto steps = plan_lines(t2r_test::slurp(t2r_test::source_dir() / c.plan));
    if (steps.size() < 2) continue;
    for (const auto& [what, text] : mutations(steps)) {
      Case m = c;
      m.plan = scratch.write(fs::path(c.plan).filename().string() + "." + what, text);
      check_same_verdict(m);
      ++mutated;
      rejected += engine_verdict(m).valid ? 0 : 1;
    }
  }
  CHECK(mutated >= 100);
  CHECK(rejected * 10 >= mutated * 8);  // the mutations are mostly wrong plans: the test compares rejections
}

TEST_CASE("same verdict: --allow-undeclared relaxes the one rule for every entry point alike", "[cli][verdict]") {
  const Case wash{"tests/fixtures/validate/wash.t2r", "tests/fixtures/validate/wash.task",
                  "tests/fixtures/validate/wash_apple.plan"};
  const std::string files = wash.domain + " " + wash.task + " " + wash.plan;
  const std::string undeclared =
      "Operation not allowed: step 1, Wash(Apple): 'Wash' is not declared for Apple, which is Apple (Fruit, Pickable) "
      "(the domain declares 'Wash' for Tableware).\nApart from that, the plan executes and reaches the goal.";
  // By default an error everywhere: the commands, the engine, the LLM methods.
  CHECK(t2r_test::run_cli("validate " + files).exit_code == 1);
  CHECK(t2r_test::run_cli("llm parse " + files).exit_code == 1);
  CHECK(engine_verdict(wash).text == undeclared);
  CHECK(method_verdict(wash) == undeclared);
  // Relaxed: valid everywhere.
  CHECK(t2r_test::run_cli("validate --allow-undeclared " + files).exit_code == 0);
  CHECK(t2r_test::run_cli("llm parse --allow-undeclared " + files).exit_code == 0);
  CHECK(method_verdict(wash, false) == "");
  // The bench passes it to its LLM methods and records it, so a run is not resumed under the other rule.
  static t2r_test::TempDir scratch("same_verdict_bench");
  const std::string out = t2r_test::quote(scratch.path() / "run");
  auto bench = t2r_test::run_cli("bench --suite alfred20 --methods strips --allow-undeclared --quiet --out " + out);
  REQUIRE(bench.exit_code == 0);
  CHECK_THAT(t2r_test::slurp(scratch.path() / "run/manifest.json"), Catch::Contains("\"require_declared\": false"));
  CHECK_THAT(t2r_test::slurp(scratch.path() / "run/report.md"),
             Catch::Contains("undeclared operations accepted (--allow-undeclared)"));
  auto resume = t2r_test::run_cli("bench --suite alfred20 --methods strips --resume --quiet --out " + out);
  CHECK(resume.exit_code == 2);
  CHECK_THAT(resume.err, Catch::Contains("error[E269]: cannot resume in '" + (scratch.path() / "run").string() +
                                         "': it was run with require_declared false, not true"));
}
