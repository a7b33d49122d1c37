#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/learned/policy.hpp"
#include "t2r_test/models.hpp"

using namespace t2r::engine;

namespace {

// The optimal gripper plan for an even number of balls: carry two at a time.
std::vector<ActionId> gripper_expert(const GroundedTask& g, std::size_t n) {
  const auto& d = g.domain();
  const auto& t = g.task();
  auto a = t.find_object("A"), b = t.find_object("B"), l = t.find_object("Left"), r = t.find_object("Right");
  std::vector<ActionId> plan;
  auto push = [&](const char* op, std::vector<t2r::domain::ObjectId> args) {
    plan.push_back(g.find_action(d.find_schema(op), args));
  };
  for (std::size_t i = 0; i < n; i += 2) {
    auto b1 = t.find_object(fmt::format("Ball{}", i + 1)), b2 = t.find_object(fmt::format("Ball{}", i + 2));
    push("pick", {b1, a, l});
    push("pick", {b2, a, r});
    push("move", {a, b});
    push("drop", {b1, b, l});
    push("drop", {b2, b, r});
    if (i + 2 < n) push("move", {b, a});
  }
  return plan;
}

struct Trained {
  std::vector<GroundedTask> tasks;
  std::vector<Demonstration> demos;
  LearnedPolicy policy;
  TrainingReport report;
  Trained() {
    for (std::size_t n : {2, 4}) tasks.push_back(ground(t2r_test::gripper_task(n)).value());
    for (std::size_t i = 0; i < tasks.size(); ++i)
      demos.push_back({&tasks[i], tasks[i].initial_state(), gripper_expert(tasks[i], 2 + 2 * i)});
    policy = LearnedPolicy::train(demos, {}, &report);
  }
};

}  // namespace

TEST_CASE("training is deterministic and fits the demonstrations") {
  Trained a, b;
  CHECK(a.policy.weights() == b.policy.weights());
  CHECK(a.report.examples == 5 + 11);
  CHECK(a.report.features > 0);
  for (const auto& t : a.tasks) {
    auto plan = a.policy.rollout(t, t.initial_state(), 50);
    State s = t.initial_state();
    for (ActionId x : plan) s = t.successor(s, x);
    CHECK(t.is_goal(s));
  }
}

TEST_CASE("the policy generalises to more objects of the kinds it saw") {
  Trained tr;
  auto big = ground(t2r_test::gripper_task(8)).value();
  auto plan = tr.policy.rollout(big, big.initial_state(), 200);
  State s = big.initial_state();
  for (ActionId x : plan) {
    REQUIRE(big.is_applicable(x, s));
    s = big.successor(s, x);
  }
  CHECK(big.is_goal(s));
  CHECK(plan.size() == 3 * 8 - 1);  // it even learned to carry two at a time
}

TEST_CASE("an untrained policy has no preference and cannot be relied on") {
  LearnedPolicy empty;
  auto t = ground(t2r_test::gripper_task(2)).value();
  CHECK(empty.score(t, t.initial_state(), ActionId{0}) == 0);
  auto plan = empty.rollout(t, t.initial_state(), 6);
  CHECK(plan.size() <= 6);
}
