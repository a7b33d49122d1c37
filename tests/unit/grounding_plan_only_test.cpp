// GroundingOptions::only_actions (how `t2r validate` grounds): validating a plan over the grounding of just its
// actions gives the verdict, failure, unmet goals, fired changes and final state that the full grounding gives. The
// plans are the shipped good and bad plans and random ones: right-typed calls, most of them not applicable.
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/pddl.hpp"

using namespace t2r;
using engine::ActionCall;

namespace {

std::set<std::string> true_atoms(const engine::GroundedTask& g, const engine::State& s) {
  std::set<std::string> out;
  for (std::size_t i = 0; i < g.num_atoms(); ++i)
    if (s.test(engine::AtomId{static_cast<std::uint32_t>(i)}))
      out.insert(g.atom_name(engine::AtomId{static_cast<std::uint32_t>(i)}));
  return out;
}

// Both groundings validate `plan` alike.
void same_verdict(const domain::TaskPtr& task, const engine::GroundedTask& full, const std::vector<ActionCall>& plan) {
  engine::GroundingOptions only;
  only.may_change = task->interference_atoms();
  only.only_actions.emplace();
  for (const ActionCall& c : plan) only.only_actions->push_back({c.schema, c.args});
  auto part = engine::ground(task, only);
  REQUIRE(part.ok());
  engine::ValidationOptions vo;
  vo.interferences = task->interferences();
  const auto a = engine::validate_plan(full, full.initial_state(), plan, vo);
  const auto b = engine::validate_plan(*part, part->initial_state(), plan, vo);
  std::string shown;
  for (const ActionCall& c : plan) shown += engine::call_name(full, c) + " ";
  INFO(task->name() << ": " << shown);
  CHECK(a.verdict == b.verdict);
  CHECK(a.executed == b.executed);
  CHECK(a.cost == b.cost);
  CHECK(a.failure.step == b.failure.step);
  CHECK(a.failure.action == b.failure.action);
  CHECK(a.failure.unsatisfied == b.failure.unsatisfied);
  CHECK(a.unmet_goals == b.unmet_goals);
  REQUIRE(a.changes.size() == b.changes.size());
  for (std::size_t i = 0; i < a.changes.size(); ++i) CHECK(a.changes[i].text == b.changes[i].text);
  CHECK(true_atoms(full, a.final_state) == true_atoms(*part, b.final_state));
  CHECK(part->num_actions() <= plan.size());
}

// A call of a random schema with right-typed random arguments.
ActionCall random_call(const domain::Task& t, std::mt19937& rng) {
  const auto& schemas = t.domain().schemas();
  ActionCall c;
  c.schema = domain::SchemaId{static_cast<std::uint32_t>(rng() % schemas.size())};
  for (const auto& p : schemas[c.schema.index()].params) {
    const auto objects = t.objects_of(p.type);
    if (objects.empty()) return random_call(t, rng);
    c.args.push_back(objects[rng() % objects.size()]);
  }
  return c;
}

void check_task(const std::string& domain_path, const std::string& task_path, const std::vector<std::string>& plans) {
  const std::string root = T2R_SOURCE_DIR "/";
  auto loaded = translators::load_problem(root + domain_path, root + task_path);
  REQUIRE(loaded.ok());
  const domain::TaskPtr& task = loaded->task;
  engine::GroundingOptions all;
  all.may_change = task->interference_atoms();
  auto full = engine::ground(task, all);
  REQUIRE(full.ok());
  std::mt19937 rng(7);
  for (const std::string& p : plans) {
    auto plan = translators::load_plan(root + p, *task);
    REQUIRE(plan.ok());
    std::vector<ActionCall> calls;
    for (const auto& s : plan->steps) calls.push_back({s.schema, s.args});
    same_verdict(task, *full, calls);
    // The plan with one step replaced, and cut short.
    for (int round = 0; round < 20 && !calls.empty(); ++round) {
      auto changed = calls;
      changed[rng() % changed.size()] = random_call(*task, rng);
      same_verdict(task, *full, changed);
      changed.resize(rng() % changed.size());
      same_verdict(task, *full, changed);
    }
  }
  for (int round = 0; round < 200; ++round) {
    std::vector<ActionCall> calls(1 + rng() % 6);
    for (auto& c : calls) c = random_call(*task, rng);
    same_verdict(task, *full, calls);
  }
}

std::vector<std::string> plans_of(const std::string& task_path) {
  namespace fs = std::filesystem;
  const fs::path task = fs::path(T2R_SOURCE_DIR) / task_path;
  std::vector<std::string> out;
  const std::string stem = task.stem().string();
  for (const auto& e : fs::directory_iterator(task.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(stem + ".", 0) == 0 && e.path().extension() == ".plan")
      out.push_back((fs::path(task_path).parent_path() / name).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("grounding only a plan's actions validates it as the full grounding does: kitchen tasks",
          "[grounding][validate]") {
  for (const char* name : {"wash_lettuce", "heat_apple_slice", "cool_potato", "knife_drawer", "bowl_pencil"}) {
    const std::string task = std::string("tasks/kitchen/") + name + ".task";
    const auto plans = plans_of(task);
    REQUIRE(!plans.empty());
    check_task("tasks/domains/kitchen.t2r", task, plans);
  }
}

TEST_CASE("grounding only a plan's actions validates it as the full grounding does: PDDL families",
          "[grounding][validate]") {
  check_task("tasks/pddl/gripper/domain.pddl", "tasks/pddl/gripper/gripper-n004.pddl", {});
  check_task("tasks/pddl/blocksworld/domain.pddl", "tasks/pddl/blocksworld/random-n003.pddl", {});
  check_task("tasks/pddl/kitchen/domain.pddl", "tasks/pddl/kitchen/chill-n003.pddl", {});
}

TEST_CASE("a call that does not fit its schema is left out of a plan-only grounding", "[grounding][validate]") {
  const std::string root = T2R_SOURCE_DIR "/";
  auto loaded =
      translators::load_problem(root + "tasks/pddl/gripper/domain.pddl", root + "tasks/pddl/gripper/gripper-n004.pddl");
  REQUIRE(loaded.ok());
  const auto& t = *loaded->task;
  const domain::SchemaId move = t.domain().find_schema("move"), pick = t.domain().find_schema("pick");
  const domain::ObjectId rooma = t.find_object("rooma"), roomb = t.find_object("roomb"), ball1 = t.find_object("ball1"),
                         left = t.find_object("left");
  engine::GroundingOptions o;
  o.only_actions =
      std::vector<engine::ActionKey>{{move, {rooma, roomb}},      {move, {rooma, roomb}},  // twice: grounded once
                                     {move, {rooma, rooma}},  // (not (= ?from ?to)) fails: left out
                                     {move, {ball1, roomb}},  // a ball is not a room
                                     {pick, {ball1, rooma}},  // one argument short
                                     {pick, {ball1, rooma, left}}};
  auto g = engine::ground(loaded->task, o);
  REQUIRE(g.ok());
  CHECK(g->num_actions() == 2);
  CHECK(g->find_action(move, {rooma, roomb}).valid());
  CHECK(g->find_action(pick, {ball1, rooma, left}).valid());
  CHECK_FALSE(g->find_action(move, {rooma, rooma}).valid());
}

TEST_CASE("a plan-only grounding keeps what a conditional effect adds when another call makes its condition true",
          "[grounding][validate]") {
  // `light` is declared first, so its call is grounded before the one of `charge` that makes its condition true.
  auto d = translators::parse_pddl_domain(domain::make_source("d.pddl", R"((define (domain lamp)
    (:requirements :strips :conditional-effects)
    (:predicates (charged) (lit))
    (:action light :parameters () :precondition (and) :effect (when (charged) (lit)))
    (:action charge :parameters () :precondition (and) :effect (charged))))"));
  REQUIRE(d.ok());
  auto t = translators::parse_pddl_problem(
      domain::make_source("p.pddl", "(define (problem p) (:domain lamp) (:init) (:goal (lit)))"), d.value());
  REQUIRE(t.ok());
  const domain::SchemaId light = d.value()->find_schema("light"), charge = d.value()->find_schema("charge");
  const std::vector<ActionCall> plan{{charge, {}}, {light, {}}};
  auto full = engine::ground(t.value());
  REQUIRE(full.ok());
  same_verdict(t.value(), *full, plan);
  engine::GroundingOptions o;
  o.only_actions = std::vector<engine::ActionKey>{{charge, {}}, {light, {}}};
  auto part = engine::ground(t.value(), o);
  REQUIRE(part.ok());
  CHECK(engine::validate_plan(*part, part->initial_state(), plan).valid());
}
