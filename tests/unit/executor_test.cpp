#include <algorithm>
#include <catch2/catch.hpp>

#include "t2r/engine/episode/executor.hpp"
#include "t2r/engine/grounding.hpp"
#include "t2r_test/models.hpp"

using namespace t2r::engine;
using t2r::domain::GroundLiteral;
using t2r::domain::Interference;

namespace {

// Proposes a fixed plan at the start and keeps it whatever happens (like "ours w/o online").
class FixedPlan : public Method {
 public:
  explicit FixedPlan(std::vector<ActionCall> plan) : m_plan(std::move(plan)) {}
  std::string name() const override { return "fixed"; }
  Proposal react(const EpisodeView&, const Event& e) override {
    events.push_back(e.kind);
    if (e.kind == EventKind::Change) change_texts.push_back(e.change_text);
    if (e.kind != EventKind::Start) return {};
    Proposal p;
    p.status = Proposal::Status::NewPlan;
    p.plan = m_plan;
    p.counters.llm_calls = 1;
    return p;
  }
  std::vector<EventKind> events;
  std::vector<std::string> change_texts;

 private:
  std::vector<ActionCall> m_plan;
};

struct World {
  t2r::domain::TaskPtr task;
  GroundedTask g;
  std::vector<ActionCall> plan;

  explicit World(std::vector<Interference> interferences) {
    auto d = t2r_test::gripper_domain();
    t2r::domain::TaskBuilder b(d, "one-ball");
    auto a = b.add_object("A", d->find_type("Room"));
    auto bb = b.add_object("B", d->find_type("Room"));
    auto left = b.add_object("Left", d->find_type("Gripper"));
    auto ball = b.add_object("Ball1", d->find_type("Ball"));
    b.add_init({d->find_predicate("at-robby"), {a}});
    b.add_init({d->find_predicate("free"), {left}});
    b.add_init({d->find_predicate("at"), {ball, a}});
    b.add_goal({false, {d->find_predicate("at"), {ball, bb}}});
    for (auto& i : interferences) {
      for (auto& e : i.edits) {
        for (auto& o : e.atom.args) o = b.find_object(o == t2r::domain::ObjectId{0} ? "A" : "B");
      }
      b.add_interference(std::move(i));
    }
    task = std::move(b).build().value();
    GroundingOptions opt;
    opt.may_change = task->interference_atoms();
    g = ground(task, opt).value();
    auto& dom = task->domain();
    plan = {{dom.find_schema("pick"), {ball, a, left}},
            {dom.find_schema("move"), {a, bb}},
            {dom.find_schema("drop"), {ball, bb, left}}};
  }
};

// An interference that moves the robot (at-robby) from A to B after `step` actions.
Interference teleport(std::size_t step, const char* sentence) {
  auto d = t2r_test::gripper_domain();
  Interference i;
  i.name = "teleport";
  i.step = step;
  i.sentence = sentence;
  i.label = Interference::Label::Facilitative;
  // Object ids are placeholders (0 = A, 1 = B) patched by World.
  i.edits = {GroundLiteral{true, {d->find_predicate("at-robby"), {t2r::domain::ObjectId{0}}}},
             GroundLiteral{false, {d->find_predicate("at-robby"), {t2r::domain::ObjectId{1}}}}};
  return i;
}

}  // namespace

TEST_CASE("an episode without interferences executes the plan and reaches the goal") {
  World w({});
  FixedPlan m(w.plan);
  auto r = run_episode(w.g, m, {});
  CHECK(r.success);
  CHECK(r.executable);
  CHECK(r.actions == 3);
  CHECK(r.end_reason == "goal reached");
  CHECK(r.counters.llm_calls == 1);
  REQUIRE(r.plans.size() == 1);
  CHECK(r.plans[0].reason == "start");
}

TEST_CASE("an interference fires before its step, is described and classified") {
  World w({teleport(1, "Someone carried the robot to room B.")});
  FixedPlan m(w.plan);
  EpisodeOptions opt;
  // Cost to go in this tiny world: count the goal's distance by hand (robot in B with the ball: 1, else 2 or 3).
  opt.cost_to_go = [&](const State& s) -> std::optional<std::uint64_t> {
    const auto& d = w.task->domain();
    bool in_b = w.g.holds({d.find_predicate("at-robby"), {w.task->find_object("B")}}, s);
    bool carry = w.g.holds({d.find_predicate("carry"), {w.task->find_object("Ball1"), w.task->find_object("Left")}}, s);
    if (carry) return in_b ? 1 : 2;
    return 3;
  };
  auto r = run_episode(w.g, m, opt);
  REQUIRE(r.changes.size() == 1);
  CHECK(r.changes[0].at_step == 1);
  CHECK(r.changes[0].sentence == "Someone carried the robot to room B.");
  CHECK(r.changes[0].engine.label == Label::Facilitative);
  CHECK(r.changes[0].engine.cost_before == 2);
  CHECK(r.changes[0].engine.cost_after == 1);
  CHECK_FALSE(r.changes[0].engine.plan_still_valid);  // move(A, B) now fails: the robot is not in A
  REQUIRE(m.change_texts.size() == 1);
  // The fixed plan tries move(A, B), which fails, then drops the ball in B: success. The plan was executable when it
  // was generated; the world broke it later, which the paper's ER does not count against the method.
  CHECK(r.success);
  CHECK(r.executable);
  CHECK(r.inexecutable_plans == 0);
  CHECK(r.failed_actions == 1);
  CHECK(r.actions == 3);
}

TEST_CASE("ER judges each generated plan from the state it is generated in; a rejected plan ends the episode") {
  World w({});
  SECTION("a plan whose first step cannot run is not executable, and its failure is reported to the method") {
    std::vector<ActionCall> bad(w.plan.begin() + 1, w.plan.end());
    FixedPlan m(bad);
    auto r = run_episode(w.g, m, {});
    CHECK_FALSE(r.executable);
    CHECK(r.inexecutable_plans == 1);
    CHECK(std::find(m.events.begin(), m.events.end(), EventKind::StepFailed) != m.events.end());
  }
  SECTION("an empty plan while the goal does not hold is not executable") {
    FixedPlan m({});
    auto r = run_episode(w.g, m, {});
    CHECK_FALSE(r.executable);
    CHECK_FALSE(r.success);
  }
  SECTION("a plan handed to the method (judged = false) is not judged") {
    struct Handed : FixedPlan {
      using FixedPlan::FixedPlan;
      Proposal react(const EpisodeView& v, const Event& e) override {
        Proposal p = FixedPlan::react(v, e);
        p.judged = false;
        return p;
      }
    };
    Handed m(std::vector<ActionCall>(w.plan.begin() + 1, w.plan.end()));
    auto r = run_episode(w.g, m, {});
    CHECK(r.executable);
    CHECK(r.failed_actions >= 1);
  }
  SECTION("Rejected: nothing is executed, the episode fails and is not executable") {
    struct Rejecting : Method {
      std::string name() const override { return "rejecting"; }
      Proposal react(const EpisodeView&, const Event&) override {
        Proposal p;
        p.status = Proposal::Status::Rejected;
        p.note = "still rejected after 2 repair rounds: Goal not satisfied.";
        return p;
      }
    } m;
    auto r = run_episode(w.g, m, {});
    CHECK(r.actions == 0);
    CHECK_FALSE(r.success);
    CHECK_FALSE(r.executable);
    CHECK(r.end_reason == "rejected: still rejected after 2 repair rounds: Goal not satisfied.");
  }
}

TEST_CASE("the failure limit ends an episode whose steps keep failing") {
  World w({});
  struct Stubborn : Method {
    ActionCall step;
    std::string name() const override { return "stubborn"; }
    Proposal react(const EpisodeView&, const Event& e) override {
      if (e.kind != EventKind::Start && e.kind != EventKind::StepFailed) return {};
      Proposal p;
      p.status = Proposal::Status::NewPlan;
      p.plan = {step};
      return p;
    }
  } m;
  m.step = w.plan.back();  // not applicable at the start
  EpisodeOptions opt;
  opt.failure_limit = 4;
  auto r = run_episode(w.g, m, opt);
  CHECK(r.failed_actions == 4);
  CHECK(r.end_reason == "too many failed actions");
}

TEST_CASE("the step limit ends a runaway episode") {
  World w({});
  std::vector<ActionCall> loop;
  auto& d = w.task->domain();
  for (int i = 0; i < 50; ++i) {
    loop.push_back({d.find_schema("move"), {w.task->find_object("A"), w.task->find_object("B")}});
    loop.push_back({d.find_schema("move"), {w.task->find_object("B"), w.task->find_object("A")}});
  }
  FixedPlan m(loop);
  EpisodeOptions opt;
  opt.step_limit = 10;
  auto r = run_episode(w.g, m, opt);
  CHECK_FALSE(r.success);
  CHECK(r.actions == 10);
  CHECK(r.end_reason == "step limit");
}

TEST_CASE("an empty plan without the goal ends as plan exhausted") {
  World w({});
  FixedPlan m({});
  auto r = run_episode(w.g, m, {});
  CHECK_FALSE(r.success);
  CHECK(r.end_reason == "plan exhausted");
  CHECK(m.events == std::vector<EventKind>{EventKind::Start, EventKind::PlanExhausted});
}
