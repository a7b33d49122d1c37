#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r_test/models.hpp"

using namespace t2r::engine;

namespace {

struct Gripper {
  t2r::domain::TaskPtr task = t2r_test::gripper_task(2);
  GroundedTask g = ground(task).value();
  SchemaId pick = task->domain().find_schema("pick");
  SchemaId drop = task->domain().find_schema("drop");
  SchemaId move = task->domain().find_schema("move");
  ObjectId a = task->find_object("A"), b = task->find_object("B");
  ObjectId left = task->find_object("Left"), right = task->find_object("Right");
  ObjectId b1 = task->find_object("Ball1"), b2 = task->find_object("Ball2");
};

}  // namespace

TEST_CASE("an optimal gripper plan is valid") {
  Gripper w;
  std::vector<ActionCall> plan{{w.pick, {w.b1, w.a, w.left}},
                               {w.pick, {w.b2, w.a, w.right}},
                               {w.move, {w.a, w.b}},
                               {w.drop, {w.b1, w.b, w.left}},
                               {w.drop, {w.b2, w.b, w.right}}};
  ValidationOptions opt;
  opt.trace = true;
  auto r = validate_plan(w.g, w.g.initial_state(), plan, opt);
  CHECK(r.verdict == PlanVerdict::Valid);
  CHECK(r.executed == 5);
  CHECK(r.cost == 5);
  REQUIRE(r.trace.size() == 5);
  CHECK(r.trace[2].action == "move(A, B)");
  REQUIRE(r.trace[2].added.size() == 1);
  CHECK(w.g.atom_name(r.trace[2].added[0]) == "at-robby(B)");
  CHECK(w.g.atom_name(r.trace[2].deleted[0]) == "at-robby(A)");
}

TEST_CASE("the first failing step lists every unsatisfied precondition") {
  Gripper w;
  // Dropping in B before moving there, with a gripper that holds nothing.
  std::vector<ActionCall> plan{{w.pick, {w.b1, w.a, w.left}}, {w.drop, {w.b1, w.b, w.right}}};
  auto r = validate_plan(w.g, w.g.initial_state(), plan);
  REQUIRE(r.verdict == PlanVerdict::StepFailed);
  CHECK(r.failure.step == 1);
  CHECK(r.failure.action == "drop(Ball1, B, Right)");
  CHECK(r.failure.unsatisfied == std::vector<std::string>{"carry(Ball1, Right)", "at-robby(B)"});
  REQUIRE(r.failure.repair.size() == 2);
  CHECK_FALSE(r.failure.repair[0].negated);
  CHECK(r.executed == 1);
}

TEST_CASE("a pruned action is explained too") {
  Gripper w;
  // move(A, A) violates from != to, which grounding evaluated statically.
  std::vector<ActionCall> plan{{w.move, {w.a, w.a}}};
  REQUIRE_FALSE(w.g.find_action(w.move, {w.a, w.a}).valid());
  auto r = validate_plan(w.g, w.g.initial_state(), plan);
  REQUIRE(r.verdict == PlanVerdict::StepFailed);
  CHECK(r.failure.unsatisfied == std::vector<std::string>{"A != A"});
}

TEST_CASE("a plan that runs but misses the goal lists every unmet goal") {
  Gripper w;
  std::vector<ActionCall> plan{{w.pick, {w.b1, w.a, w.left}}, {w.move, {w.a, w.b}}};
  auto r = validate_plan(w.g, w.g.initial_state(), plan);
  REQUIRE(r.verdict == PlanVerdict::GoalNotSatisfied);
  CHECK(r.unmet_goals == std::vector<std::string>{"at(Ball1, B)", "at(Ball2, B)"});
  CHECK(r.executed == 2);
}

TEST_CASE("an empty plan on an unsolved task misses the goal") {
  Gripper w;
  auto r = validate_plan(w.g, w.g.initial_state(), std::vector<ActionCall>{});
  CHECK(r.verdict == PlanVerdict::GoalNotSatisfied);
  CHECK(r.unmet_goals.size() == 2);
}

TEST_CASE("the extra step check can fail or stay undecided") {
  Gripper w;
  std::vector<ActionCall> plan{{w.move, {w.a, w.b}}};
  ValidationOptions opt;
  opt.check = [](const State&, ActionId) {
    return StepCheckResult{StepCheckResult::Status::Failed, "no collision-free base path from A to B: Door1 is closed"};
  };
  auto r = validate_plan(w.g, w.g.initial_state(), plan, opt);
  REQUIRE(r.verdict == PlanVerdict::StepFailed);
  CHECK(r.failure.check_reason == "no collision-free base path from A to B: Door1 is closed");
  CHECK(r.failure.unsatisfied.empty());

  opt.check = [](const State&, ActionId) { return StepCheckResult{StepCheckResult::Status::Unknown, "budget"}; };
  auto u = validate_plan(w.g, w.g.initial_state(), plan, opt);
  CHECK(u.verdict == PlanVerdict::GoalNotSatisfied);
  CHECK(u.unknown_checks == 1);
  opt.unknown_is_failure = true;
  auto f = validate_plan(w.g, w.g.initial_state(), plan, opt);
  CHECK(f.verdict == PlanVerdict::StepFailed);
  CHECK(f.failure.check_unknown);
}

TEST_CASE("unsatisfied_text names at most ten literals and counts the rest") {
  CHECK(unsatisfied_text({"closed(Fridge)"}) == "closed(Fridge) does not hold");
  CHECK(unsatisfied_text({"near(Fridge)", "handempty"}) == "near(Fridge), handempty do not hold");
  std::vector<std::string> many;
  for (int i = 0; i < 10; ++i) many.push_back("at(b" + std::to_string(i) + ")");
  CHECK(unsatisfied_text(many) ==
        "at(b0), at(b1), at(b2), at(b3), at(b4), at(b5), at(b6), at(b7), at(b8), at(b9) do not hold");
  for (int i = 10; i < 1000; ++i) many.push_back("at(b" + std::to_string(i) + ")");
  CHECK(unsatisfied_text(many) ==
        "at(b0), at(b1), at(b2), at(b3), at(b4), at(b5), at(b6), at(b7), at(b8), at(b9) and 990 more do not hold");
}
