// End-to-end checks of the shipped kitchen domain and tasks through the `t2r` binary.
//
// Every tasks/kitchen/<task>[.<variant>].plan must validate; every <task>.<variant>.bad.plan must fail exactly as its
// `; expect-...` header lines say (the step and action that fail and every unsatisfied precondition, or every unmet
// goal), so the comments in the shipped files cannot drift from what the tool reports.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r_test/cli.hpp"
#include "t2r_test/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using t2r_test::read_file;

const fs::path k_root = T2R_SOURCE_DIR;
const fs::path k_domain = k_root / "tasks/domains/kitchen.t2r";
const fs::path k_tasks = k_root / "tasks/kitchen";

struct Run {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs in the current directory (the tests pass absolute paths); stdout, then stderr.
Run run_t2r(const std::string& args) {
  t2r_test::CliRun r = t2r_test::run_cli(args, fs::current_path());
  return {r.exit_code, r.out + r.err};
}

std::string quoted(const fs::path& p) {
  // Appending (rather than "\"" + s) avoids a GCC 12 -Wrestrict false positive in operator+(const char*, string&&).
  std::string s(1, '"');
  s.append(p.string());
  s.push_back('"');
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<fs::path> files_ending(const std::string& suffix) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(k_tasks)) {
    if (e.is_regular_file() && ends_with(e.path().filename().string(), suffix)) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// wash_lettuce.expert.plan -> wash_lettuce.task
fs::path task_of(const fs::path& plan) {
  const std::string name = plan.filename().string();
  return k_tasks / (name.substr(0, name.find('.')) + ".task");
}

struct PlanFile {
  std::size_t steps = 0;
  std::vector<std::string> header;  // the leading `;` comment lines, without "; "
};

PlanFile read_plan_file(const fs::path& p) {
  PlanFile f;
  std::istringstream in(read_file(p));
  std::string line;
  bool in_header = true;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == ';') {
      if (in_header) f.header.push_back(line.size() > 2 ? line.substr(2) : "");
      continue;
    }
    in_header = false;
    ++f.steps;
  }
  return f;
}

std::vector<std::string> expectations(const PlanFile& f, const std::string& key) {
  std::vector<std::string> out;
  const std::string prefix = key + ": ";
  for (const auto& h : f.header) {
    if (h.rfind(prefix, 0) == 0) out.push_back(h.substr(prefix.size()));
  }
  return out;
}

std::size_t count_lines_starting(const std::string& text, const std::string& prefix) {
  std::size_t n = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

// "a, b do not hold": the literals as the verifier lists them.
std::string not_hold(const std::vector<std::string>& literals) {
  std::string s;
  for (const auto& l : literals) s += (s.empty() ? "" : ", ") + l;
  return s + (literals.size() == 1 ? " does not hold" : " do not hold");
}

std::string validate_args(const fs::path& plan) {
  return "validate " + quoted(k_domain) + " " + quoted(task_of(plan)) + " " + quoted(plan);
}

}  // namespace

TEST_CASE("kitchen: the shipped task set is complete", "[cli][kitchen]") {
  const auto tasks = files_ending(".task");
  CHECK(tasks.size() >= 10);
  for (const auto& t : tasks) {
    INFO(t.filename().string());
    const std::string stem = t.stem().string();
    CHECK(fs::exists(k_tasks / (stem + ".plan")));
    const auto bad = files_ending(".bad.plan");
    const auto has_bad = std::any_of(
        bad.begin(), bad.end(), [&](const fs::path& p) { return p.filename().string().rfind(stem + ".", 0) == 0; });
    CHECK(has_bad);
  }
  for (const auto& p : files_ending(".plan")) {
    INFO(p.filename().string());
    CHECK(fs::exists(task_of(p)));
  }
}

TEST_CASE("kitchen: every shipped valid plan validates", "[cli][kitchen]") {
  const auto plans = files_ending(".plan");
  std::size_t checked = 0;
  for (const auto& plan : plans) {
    if (ends_with(plan.filename().string(), ".bad.plan")) continue;
    INFO(plan.filename().string());
    const PlanFile f = read_plan_file(plan);
    REQUIRE(f.steps > 0);
    const Run r = run_t2r(validate_args(plan));
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(r.output.rfind("Plan valid: " + std::to_string(f.steps) + " steps, cost " + std::to_string(f.steps) +
                             ", the goal holds.\n",
                         0) == 0);
    ++checked;
  }
  CHECK(checked >= 11);
}

TEST_CASE("kitchen: every shipped bad plan fails where its header says", "[cli][kitchen]") {
  const auto plans = files_ending(".bad.plan");
  CHECK(plans.size() >= 20);
  for (const auto& plan : plans) {
    INFO(plan.filename().string());
    const PlanFile f = read_plan_file(plan);
    REQUIRE(!f.header.empty());
    CHECK(f.header[0].rfind("Invalid: ", 0) == 0);
    const auto step = expectations(f, "expect-step");
    const auto unsatisfied = expectations(f, "expect-unsatisfied");
    const auto unmet = expectations(f, "expect-unmet");
    // Exactly one kind of failure is announced.
    REQUIRE(step.size() <= 1);
    REQUIRE(step.empty() != unmet.empty());
    const Run r = run_t2r(validate_args(plan));
    INFO(r.output);
    CHECK(r.exit_code == 1);
    if (step.size() == 1) {
      REQUIRE(!unsatisfied.empty());
      const std::string number = step[0].substr(0, step[0].find(' '));
      const std::string action = step[0].substr(step[0].find(' ') + 1);
      // The verifier's sentence names every false precondition, in the schema's order, and nothing else.
      const std::string head =
          "Plan failed to execute: step " + number + ", " + action + ", is not executable: " + not_hold(unsatisfied);
      REQUIRE(r.output.rfind(head, 0) == 0);
      CHECK((r.output.compare(head.size(), 12, " (it needs: ") == 0 || r.output.compare(head.size(), 2, ".\n") == 0));
      CHECK(count_lines_starting(r.output, "Plan failed to execute: ") == 1);
    } else {
      CHECK(unsatisfied.empty());
      CHECK(r.output.rfind("Goal not satisfied after " + std::to_string(f.steps) + " steps: " + not_hold(unmet) + ".\n",
                           0) == 0);
    }
  }
}

TEST_CASE("kitchen: a plan naming an object the task lacks is bad input", "[cli][kitchen]") {
  const t2r_test::TempDir dir("kitchen_cli");
  const fs::path plan = dir.write("unknown_object.plan", "(goto fridge)\n(open fridge)\n(pick letuce fridge)\n");
  const Run r =
      run_t2r("validate " + quoted(k_domain) + " " + quoted(k_tasks / "wash_lettuce.task") + " " + quoted(plan));
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find(":3:7: error[E304]: unknown object 'letuce'") != std::string::npos);
  CHECK(r.output.find("did you mean 'Lettuce'?") != std::string::npos);
}

TEST_CASE("kitchen: the checked-in PDDL files are what the tool generates", "[cli][kitchen]") {
  {
    const Run r = run_t2r("domain convert " + quoted(k_domain) + " --to pddl");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output == read_file(k_root / "tasks/domains/kitchen.pddl"));
  }
  for (const auto& task : files_ending(".task")) {
    INFO(task.filename().string());
    fs::path pddl = task;
    pddl.replace_extension(".pddl");
    REQUIRE(fs::exists(pddl));
    const Run r = run_t2r("domain convert " + quoted(task) + " --domain " + quoted(k_domain) + " --to pddl");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output == read_file(pddl));
  }
}

TEST_CASE("kitchen: domain check reports no errors or warnings for the domain and every task", "[cli][kitchen]") {
  std::string tasks;
  for (const auto& task : files_ending(".task")) tasks += " --task " + quoted(task);
  for (const fs::path& domain : {k_domain, k_root / "tasks/domains/kitchen.pddl"}) {
    INFO(domain.string());
    const Run r = run_t2r("domain check " + quoted(domain) + tasks + " --werror");
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(r.output.find("0 error(s), 0 warning(s)") != std::string::npos);
  }
}

TEST_CASE("kitchen: the PDDL rendering gives the same verdicts as the native files", "[cli][kitchen]") {
  const fs::path pddl_domain = k_root / "tasks/domains/kitchen.pddl";
  for (const auto& plan : files_ending(".plan")) {
    INFO(plan.filename().string());
    fs::path pddl_task = task_of(plan);
    pddl_task.replace_extension(".pddl");
    const Run native = run_t2r(validate_args(plan));
    const Run pddl = run_t2r("validate " + quoted(pddl_domain) + " " + quoted(pddl_task) + " " + quoted(plan));
    INFO(native.output);
    INFO(pddl.output);
    CHECK(native.exit_code == pddl.exit_code);
    // PDDL names are lower case; the verdict lines are otherwise the same.
    auto first_line_lower = [](const std::string& s) {
      std::string l = s.substr(0, s.find('\n'));
      std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      return l;
    };
    CHECK(first_line_lower(native.output) == first_line_lower(pddl.output));
  }
}

TEST_CASE("kitchen: every shipped <task>.plan is optimal (A* with LM-cut and with h_max agree on its length)",
          "[cli][kitchen]") {
  for (const auto& task : files_ending(".task")) {
    INFO(task.filename().string());
    fs::path plan = task;
    plan.replace_extension(".plan");
    const std::size_t steps = read_plan_file(plan).steps;
    for (const char* h : {"lmcut", "hmax"}) {
      INFO(h);
      const Run r =
          run_t2r("plan " + quoted(k_domain) + " " + quoted(task) + " --search astar --heuristic " + std::string(h));
      INFO(r.output);
      CHECK(r.exit_code == 0);
      CHECK(r.output.find("Plan length: " + std::to_string(steps) + " step(s).") != std::string::npos);
      CHECK(r.output.find("; cost = " + std::to_string(steps) + " (unit cost)") != std::string::npos);
    }
  }
}
