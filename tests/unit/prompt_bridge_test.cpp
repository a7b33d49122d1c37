// Prompts, the oracle backend and the LLM methods: every template filled, every variant's prompt and answer format,
// the oracle's answers parsing and verifying on every shipped kitchen task, verified repair rounds, and episodes of
// every method.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r/engine/episode/executor.hpp"
#include "t2r/engine/episode/interference.hpp"
#include "t2r/engine/grounding.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/llm/offline_prompt.hpp"
#include "t2r/llm/oracle_backend.hpp"
#include "t2r/llm/next_action.hpp"
#include "t2r/llm/planners.hpp"
#include "t2r/llm/program_run.hpp"
#include "t2r/llm/prior_methods.hpp"
#include "t2r/llm/prompt_context.hpp"
#include "t2r/llm/replanning_prompt.hpp"
#include "t2r/translators/native_parser.hpp"
#include "t2r/translators/program_reader.hpp"
#include "t2r/translators/reply_parser.hpp"

namespace {

using namespace t2r;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string src = T2R_SOURCE_DIR;

// The oracle knows the shipped tasks; a task made in a test is made known to it too.
std::shared_ptr<llm::OracleBackend> oracle_knowing(const domain::TaskPtr& t) {
  llm::OracleOptions o;
  o.tasks = {t};
  return std::make_shared<llm::OracleBackend>(o);
}

domain::DomainPtr kitchen() {
  static domain::DomainPtr d = [] {
    auto r =
        translators::parse_native_domain(domain::make_source("kitchen.t2r", slurp(src + "/tasks/domains/kitchen.t2r")));
    REQUIRE(r.ok());
    return r.value();
  }();
  return d;
}

domain::TaskPtr task_from(const std::string& name, const std::string& text) {
  auto t = translators::parse_native_task(domain::make_source(name, text), kitchen());
  INFO(domain::render(t.diagnostics()));
  REQUIRE(t.ok());
  return t.value();
}

engine::GroundedTask ground(const domain::TaskPtr& t) {
  engine::GroundingOptions opt;
  opt.may_change = t->interference_atoms();
  auto g = engine::ground(t, opt);
  REQUIRE(g.ok());
  return std::move(g.value());
}

// wash_lettuce with the paper's obstructive change: the washed lettuce is made dirty again just before it is put
// back.
// Read lazily: a REQUIRE during static initialisation would abort the whole test binary.
const std::string& dirty_again() {
  static const std::string text = slurp(src + "/tasks/kitchen/wash_lettuce.task") + R"(
interference dirty_again
  at step 9
  says "Someone made the Lettuce dirty again."
  type obstructive
  effects dirty(Lettuce), not clean(Lettuce)
interference fridge_opened
  at step 1
  says "Someone opened the fridge."
  type facilitative
  effects not closed(Fridge)
)";
  return text;
}

const llm::PromptLibrary& lib() {
  static llm::PromptLibrary l = [] {
    auto r = llm::PromptLibrary::load();
    INFO(domain::render(r.diagnostics()));
    REQUIRE(r.ok());
    return std::move(r.value());
  }();
  return l;
}

std::vector<engine::ActionCall> optimal(const engine::GroundedTask& g, const engine::State& s) {
  auto r = engine::search::plan_from(g, s);
  REQUIRE(r.solved());
  std::vector<engine::ActionCall> out;
  for (auto a : r.plan) out.push_back({g.action(a).schema, g.action(a).args});
  return out;
}

// Parse an answer with the reply parser and verify it from the context's state.
engine::Verification parse_and_verify(const engine::GroundedTask& g, const engine::State& s, const std::string& reply) {
  auto parsed = translators::parse_reply(domain::make_source("oracle", reply), g.task());
  INFO(reply);
  INFO(domain::render(parsed.diagnostics()));
  REQUIRE(parsed.ok());
  std::vector<engine::ActionCall> calls;
  for (const auto& st : parsed->plan.steps) calls.push_back({st.schema, st.args});
  return engine::verify_plan(g, s, calls);
}

// A backend that answers from a script, for repair-round tests.
class Scripted : public llm::LlmBackend {
 public:
  explicit Scripted(std::vector<std::string> replies) : m_replies(std::move(replies)) {}
  llm::ChatResult complete(const llm::ChatRequest& req) override {
    requests.push_back(req);
    llm::ChatResult r;
    r.content = m_replies[std::min(m_next++, m_replies.size() - 1)];
    r.usage = {100, 20, 120};
    return r;
  }
  std::string describe() const override { return "scripted"; }
  std::vector<llm::ChatRequest> requests;

 private:
  std::vector<std::string> m_replies;
  std::size_t m_next = 0;
};

}  // namespace

TEST_CASE("prompts: every template loads and every placeholder is filled", "[prompt]") {
  auto t = task_from("dirty.task", dirty_again());
  auto g = ground(t);
  std::vector<llm::ChatRequest> reqs;
  llm::ReplanningInput in{g, g.initial_state(), {}, optimal(g, g.initial_state()), "Someone opened the fridge.", {}};
  for (const auto& name : llm::variant_names())
    reqs.push_back(build_replanning_request(lib(), in, *llm::parse_variant(name)));
  reqs.push_back(llm::build_offline_request(lib(), g));
  reqs.push_back(llm::build_progprompt_request(lib(), g));
  reqs.push_back(llm::build_innermono_request(lib(), g, {"Scene: x"}));
  reqs.push_back(llm::build_cape_request(lib(), g, {}, "My hands are full."));
  reqs.push_back(llm::build_assert_request(lib(), g, g.initial_state(), "handempty"));
  reqs.push_back(llm::build_tot_propose_request(lib(), reqs[0], {}, 1, 0));
  reqs.push_back(llm::build_tot_vote_request(lib(), reqs[0], {}, {"a", "b"}));
  reqs.push_back(llm::build_repair_request(lib(), reqs[0], "Final Plan: []", "Goal not satisfied."));
  for (const auto& r : reqs) {
    std::string text = llm::render_messages(r);
    INFO(text);
    CHECK(text.find("{{") == std::string::npos);
  }
}

TEST_CASE("prompts: the Re-planning Prompt has P, C, D and the query; the ablations drop their part", "[prompt]") {
  auto t = task_from("dirty.task", dirty_again());
  auto g = ground(t);
  auto plan = optimal(g, g.initial_state());
  llm::ReplanningInput in{g, g.initial_state(), {plan[0]}, {plan.begin() + 1, plan.end()}, "Someone opened the fridge.",
                          {}};
  auto full = llm::render_messages(build_replanning_request(lib(), in, llm::Variant::Full));
  CHECK(full.find("You are the task planner") != std::string::npos);
  CHECK(full.find("Constraint Statement") != std::string::npos);
  CHECK(full.find("Pickable(Pick, Put)") != std::string::npos);
  CHECK(full.find("Case Demonstrations") != std::string::npos);
  CHECK(full.find("Example 8:") != std::string::npos);
  CHECK(full.find("Task: Put washed lettuce in the refrigerator.\nProcess: GoTo(Fridge)\nChange: Someone opened the "
                  "fridge.\nOriginal Plan: Open(Fridge), Pick(Lettuce, Fridge)") != std::string::npos);
  auto no_p = llm::render_messages(build_replanning_request(lib(), in, llm::Variant::NoProblem));
  CHECK(no_p.find("You are the task planner") == std::string::npos);
  auto no_c = llm::render_messages(build_replanning_request(lib(), in, llm::Variant::NoConstraint));
  CHECK(no_c.find("Pickable(Pick, Put)") == std::string::npos);
  auto no_d = llm::render_messages(build_replanning_request(lib(), in, llm::Variant::NoDemos));
  CHECK(no_d.find("Example 1:") == std::string::npos);
  auto answer = llm::render_messages(build_replanning_request(lib(), in, llm::Variant::AnswerOnly));
  CHECK(answer.find("Cause:") == std::string::npos);  // neither the format nor the demonstrations show reasoning
  auto no_ci = llm::render_messages(build_replanning_request(lib(), in, llm::Variant::NoConsequence));
  CHECK(no_ci.find("Consequence:") == std::string::npos);
  CHECK(llm::parse_variant("text2reaction") == llm::Variant::Full);
  CHECK_FALSE(llm::parse_variant("no-such").has_value());
}

TEST_CASE("prompts: demonstrations are shown in each variant's format", "[prompt]") {
  std::string demo =
      "Task: T\nStep 1:\nCause: a\nConsequence: b\nPlan: X()\nStep 2:\nCause: c\nConsequence: d\nPlan: "
      "Y()\nFinal Plan: Y()";
  using F = llm::ReplyFormat;
  CHECK(llm::render_demonstration(demo, F::AnswerOnly) == "Task: T\nFinal Plan: Y()");
  CHECK(llm::render_demonstration(demo, F::NoAdjust) ==
        "Task: T\nStep 1:\nCause: a\nConsequence: b\nStep 2:\nCause: c\nConsequence: d\nPlan: Y()\nFinal Plan: Y()");
  CHECK(llm::render_demonstration(demo, F::NoCauseConsequence) ==
        "Task: T\nStep 1:\nPlan: X()\nStep 2:\nPlan: Y()\nFinal Plan: Y()");
  CHECK(llm::render_demonstration(demo, F::OneStep) ==
        "Task: T\nStep 1:\nCause: a c\nConsequence: b d\nPlan: Y()\nFinal Plan: Y()");
}

TEST_CASE("prompts: CAPE's causal error sentences", "[prompt]") {
  auto t = task_from("dirty.task", dirty_again());
  auto g = ground(t);
  const auto& d = *kitchen();
  auto obj = [&](const char* n) { return t->find_object(n); };
  engine::ActionCall pick{d.find_schema("Pick"), {obj("Lettuce"), obj("Fridge")}};
  std::vector<std::string> text;
  std::vector<domain::GroundLiteral> lits;
  engine::unsatisfied_preconditions(g, pick, g.initial_state(), text, lits);
  CHECK(llm::cape_error(lib(), g, pick, lits) == "I am not near the Fridge.");
  engine::ActionCall open{d.find_schema("Open"), {obj("Fridge")}};
  lits = {{false, {d.find_predicate("closed"), {obj("Fridge")}}}};
  CHECK(llm::cape_error(lib(), g, open, lits) == "The Fridge is already open.");
  lits = {{false, {d.find_predicate("handempty"), {}}}};
  CHECK(llm::cape_error(lib(), g, pick, lits) == "My hands are full.");
}

TEST_CASE("prompts: a ProgPrompt program is parsed, never executed", "[prompt]") {
  auto t = task_from("dirty.task", dirty_again());
  std::string program =
      "def put_washed_lettuce():\n    # 1: open\n    goto('Fridge')\n    assert(closed(Fridge))\n        else: "
      "goto('Fridge')\n    open('Fridge')\n    assert('fridge' is 'closed')\n    pick('Lettuce', 'Colander')\n"
      "    assert(not wet(Lettuce))\n";
  auto p = translators::parse_program(domain::make_source("prog", program), *t);
  REQUIRE(p.ok());
  REQUIRE(p->statements.size() == 4);
  CHECK(p->statements[0].kind == translators::ProgramStatement::Kind::Action);
  CHECK(p->statements[1].kind == translators::ProgramStatement::Kind::Assert);
  CHECK(p->statements[1].has_recovery);
  CHECK(p->statements[3].condition.size() == 1);  // 'fridge' is 'closed'
  std::size_t w320 = 0;
  for (const auto& d : p.diagnostics()) w320 += d.code == "W320";
  CHECK(w320 == 2);  // the unknown object Colander and the unknown predicate wet
  auto none = translators::parse_program(domain::make_source("prog", "I don't know."), *t);
  REQUIRE_FALSE(none.ok());
  CHECK(none.diagnostics().items()[0].code == "E320");
}

TEST_CASE("prompts: a ProgPrompt program runs as the method runs it (run_program)", "[prompt]") {
  auto t = task_from("dirty.task", dirty_again());
  auto g = ground(t);
  // The fridge starts closed: the first assert is false and its else: step opens it; the group's second assert is
  // then not asked. The assert after Pick is false without an else: step and changes nothing.
  std::string program =
      "def put_washed_lettuce():\n    goto('Fridge')\n    assert(not closed(Fridge))\n        else: open('Fridge')\n"
      "    assert(handempty)\n    pick('Lettuce', 'Fridge')\n    assert(closed(Fridge))\n    goto('SinkBasin')\n";
  auto p = translators::parse_program(domain::make_source("prog", program), *t);
  REQUIRE(p.ok());
  llm::ProgramRun run = llm::run_program(*p, g, g.initial_state());
  CHECK(run.asserts == 3);
  CHECK(run.checked == 2);
  CHECK(run.unchecked == 1);
  CHECK(run.recoveries == 1);
  std::vector<std::string> names;
  for (const auto& c : run.calls) names.push_back(engine::call_name(g, c));
  CHECK(names == std::vector<std::string>{"GoTo(Fridge)", "Open(Fridge)", "Pick(Lettuce, Fridge)", "GoTo(SinkBasin)"});
  REQUIRE(run.ranges.size() == run.calls.size());
  CHECK(run.ranges[1].begin == p->statements[1].range.begin);  // the else: step is placed at its assert
  auto v = engine::verify_plan(g, g.initial_state(), run.calls, {}, &run.ranges);
  CHECK(v.verdict == engine::VerifyVerdict::GoalNotSatisfied);

  // When the fridge is open already, the first assert holds, the second is asked too, and nothing is recovered.
  engine::State open = g.successor(g.initial_state(), g.find_action(t->domain().find_schema("Open"),
                                                                     {t->find_object("Fridge")}));
  llm::ProgramRun again = llm::run_program(*p, g, open);
  CHECK(again.checked == 3);
  CHECK(again.unchecked == 0);
  CHECK(again.recoveries == 0);
  CHECK(again.calls.size() == 3);
}

TEST_CASE("methods: a closed-loop reply is read as done, one action, or a problem (read_next_action)", "[method]") {
  auto t = task_from("dirty.task", dirty_again());
  using Kind = llm::NextActionReply::Kind;
  CHECK(llm::read_next_action("  **Done.** The lettuce is in the fridge.", *t).kind == Kind::SaysDone);
  auto n = llm::read_next_action("Next action: Open(Fridge), then GoTo(SinkBasin)", *t);
  REQUIRE(n.kind == Kind::Action);
  CHECK_FALSE(n.done());
  CHECK(n.action.args == std::vector<domain::ObjectId>{t->find_object("Fridge")});
  CHECK(n.range.begin == 13);
  auto bad = llm::read_next_action("Next action: Open(Freezer)", *t);
  CHECK(bad.kind == Kind::Unreadable);
  CHECK_FALSE(bad.done());
  CHECK(bad.problem.find("Freezer") != std::string::npos);
}

TEST_CASE("oracle: a request that is none of the project's prompts gets a reply saying so, not a plan", "[oracle]") {
  llm::OracleBackend oracle;
  llm::ChatRequest req;
  req.messages = {{"user", "Put the apple in the fridge."}};
  auto r = oracle.complete(req);
  REQUIRE(r.ok());
  CHECK(r.content == "I do not understand the request: it is none of the prompts I know.");
}

TEST_CASE("oracle: its answers parse and verify on every shipped kitchen and kitchen51 task, in every variant",
          "[oracle]") {
  llm::OracleBackend oracle;
  std::vector<std::string> tasks;
  for (const char* dir : {"/tasks/kitchen", "/tasks/kitchen51"}) {
    for (const auto& e : std::filesystem::directory_iterator(src + dir)) {
      if (e.path().extension() == ".task") tasks.push_back(e.path().string());
    }
  }
  std::sort(tasks.begin(), tasks.end());
  REQUIRE(tasks.size() >= 8 + 6);
  for (const auto& path : tasks) {
    INFO(path);
    auto t = task_from(path, slurp(path));
    auto g = ground(t);
    // Off-Planner: a full plan from the initial state.
    auto off = oracle.complete(llm::build_offline_request(lib(), g));
    REQUIRE(off.ok());
    CHECK(parse_and_verify(g, g.initial_state(), off.content).valid());
    // On-Planner after two steps of the optimal plan, each variant's format.
    auto plan = optimal(g, g.initial_state());
    engine::State s = g.initial_state();
    std::size_t k = std::min<std::size_t>(2, plan.size());
    for (std::size_t i = 0; i < k; ++i) s = g.successor(s, g.find_action(plan[i].schema, plan[i].args));
    llm::ReplanningInput in{g,
                            s,
                            {plan.begin(), plan.begin() + static_cast<std::ptrdiff_t>(k)},
                            {plan.begin() + static_cast<std::ptrdiff_t>(k), plan.end()},
                            "Nothing happened.",
                            {}};
    for (const auto& name : llm::variant_names()) {
      INFO(name);
      auto r = oracle.complete(build_replanning_request(lib(), in, *llm::parse_variant(name)));
      REQUIRE(r.ok());
      CHECK(parse_and_verify(g, s, r.content).valid());
    }
    // After each of the task's own changes that come at a step: the re-plan reaches the goal from the new state.
    for (const auto& inter : t->interferences()) {
      if (inter.trigger != domain::Interference::Trigger::AtStep) continue;
      INFO(inter.name);
      std::size_t at = std::min(inter.step, plan.size());
      engine::State changed = g.initial_state();
      for (std::size_t i = 0; i < at; ++i) changed = g.successor(changed, g.find_action(plan[i].schema, plan[i].args));
      engine::apply_interference(g, inter, changed);
      llm::ReplanningInput after{g,
                                 changed,
                                 {plan.begin(), plan.begin() + static_cast<std::ptrdiff_t>(at)},
                                 {plan.begin() + static_cast<std::ptrdiff_t>(at), plan.end()},
                                 inter.sentence,
                                 {inter}};
      auto r = oracle.complete(build_replanning_request(lib(), after, llm::Variant::Full));
      REQUIRE(r.ok());
      CHECK(parse_and_verify(g, changed, r.content).valid());
    }
  }
}

TEST_CASE("oracle: the three-hop answer names the cause, the consequence and the adjustment", "[oracle]") {
  auto t = task_from("dirty.task", dirty_again());
  auto g = ground(t);
  auto plan = optimal(g, g.initial_state());
  REQUIRE(plan.size() == 11);
  engine::State s = g.initial_state();
  for (std::size_t i = 0; i < 9; ++i) s = g.successor(s, g.find_action(plan[i].schema, plan[i].args));
  const auto& inter = t->interferences()[0];
  for (const auto& e : inter.edits) s.assign(g.find_atom(e.atom), !e.negated);
  llm::ReplanningInput in{g,      s, {plan.begin(), plan.begin() + 9}, {plan.begin() + 9, plan.end()}, inter.sentence,
                          {inter}};
  auto r = oracle_knowing(t)->complete(build_replanning_request(lib(), in, llm::Variant::Full));
  REQUIRE(r.ok());
  INFO(r.content);
  CHECK(r.content.find("Step 1:\nCause: Someone made the Lettuce dirty again (dirty(Lettuce) is now true, "
                       "clean(Lettuce) is now false). This undoes the goal clean(Lettuce) of the task.\n"
                       "Consequence: clean(Lettuce) must be achieved again before the task is complete.") == 0);
  CHECK(r.content.find("Step 2:\nCause: The Original Plan runs to its end but the goal is not reached: "
                       "clean(Lettuce) would not hold.") != std::string::npos);
  CHECK(r.content.find("Consequence: Add GoTo(SinkBasin), Put(Lettuce, SinkBasin), ToggleOn(Faucet), "
                       "Pick(Lettuce, SinkBasin), ToggleOff(Faucet), GoTo(Fridge).") != std::string::npos);
  auto v = parse_and_verify(g, s, r.content);
  CHECK(v.valid());
  CHECK(v.validation.steps == 8);
}

TEST_CASE("methods: text2reaction re-plans after each change and completes the task", "[method]") {
  auto t = task_from("dirty.task", dirty_again());
  auto g = ground(t);
  auto oracle = oracle_knowing(t);
  auto m = llm::make_llm_method("text2reaction", oracle, {});
  REQUIRE(m);
  engine::EpisodeOptions opt;
  opt.one_change_at_a_time = true;
  auto r = engine::run_episode(g, **m, opt);
  CHECK(r.success);
  CHECK(r.executable);
  CHECK(r.counters.llm_calls == 3);  // off-planner, two changes
  CHECK(r.counters.repair_rounds == 0);
  CHECK(r.actions == 9 + 9);  // 9 with the fridge already open; the lettuce is back in it when it gets dirty: 9 again
  CHECK((*m)->describe().find("oracle") != std::string::npos);
}

TEST_CASE("methods: every method runs an episode on the oracle", "[method]") {
  auto t = task_from("dirty.task", dirty_again());
  auto g = ground(t);
  auto oracle = oracle_knowing(t);
  std::uint64_t t2r_calls = 0, tot_calls = 0;
  for (const auto& name : llm::llm_method_names()) {
    INFO(name);
    auto m = llm::make_llm_method(name, oracle, {});
    REQUIRE(m);
    auto r = engine::run_episode(g, **m);
    CHECK_FALSE(r.external_error);
    if (name == "text2reaction") t2r_calls = r.counters.llm_calls;
    if (name == "tot") tot_calls = r.counters.llm_calls;
    // The prompts of these never mention the change (ProgPrompt's asserts cannot restore cleanliness in one step).
    bool blind = name == "ours-no-online" || name == "progprompt" || name == "cape";
    if (!blind) CHECK(r.success);
    if (blind) CHECK_FALSE(r.success);
  }
  // Off-Planner call plus two re-plans: ToT spends 16 calls per re-plan (3x3 proposals, 3 votes, 3 final, 1 vote).
  CHECK(t2r_calls == 3);
  CHECK(tot_calls == 1 + 2 * 16);
  auto unknown = llm::make_llm_method("text2reactoin", oracle, {});
  REQUIRE_FALSE(unknown);
  CHECK(domain::render(unknown.diagnostics()) ==
        "error[E716]: unknown LLM method 'text2reactoin': did you mean 'text2reaction'?\n");
  auto no_backend = llm::make_llm_method("text2reaction", nullptr, {});
  REQUIRE_FALSE(no_backend);
  CHECK(no_backend.diagnostics().items().front().code == "E712");
  llm::LlmMethodOptions bad_prompts;
  bad_prompts.prompts_dir = "/nonexistent/prompts";
  auto no_prompts = llm::make_llm_method("text2reaction", oracle, bad_prompts);
  REQUIRE_FALSE(no_prompts);
  CHECK(no_prompts.diagnostics().items().front().code == "E720");
}

TEST_CASE("methods: a rejected plan goes back with the verifier's verdict (repair rounds)", "[method]") {
  auto t = task_from("dirty.task", dirty_again());
  auto g = ground(t);
  std::string good = "Final Plan: " + llm::render_actions(g, optimal(g, g.initial_state()));
  std::string bad = "Final Plan: GoTo(Fridge), Open(Fridge), Pick(Lettuce, Colander)";
  auto scripted = std::make_shared<Scripted>(std::vector<std::string>{bad, good});
  auto m = llm::make_llm_method("text2reaction", scripted, {});
  REQUIRE(m);
  std::vector<engine::ExecutedStep> history;
  engine::Memory memory;
  engine::EpisodeView view{g, g.initial_state(), history, memory};
  auto p = (*m)->react(view, engine::Event{});
  CHECK(p.status == engine::Proposal::Status::NewPlan);
  CHECK(p.plan.size() == 11);
  CHECK(p.counters.llm_calls == 2);
  CHECK(p.counters.repair_rounds == 1);
  CHECK(p.counters.rejected_plans == 1);
  CHECK(p.counters.prompt_tokens == 200);
  REQUIRE(scripted->requests.size() == 2);
  const auto& repair = scripted->requests[1].messages;
  REQUIRE(repair.size() == 3);
  CHECK(repair[1].role == "assistant");
  CHECK(repair[2].content.find("unknown object 'Colander': the task has no such object.") != std::string::npos);
  REQUIRE(p.exchanges.size() == 2);
  CHECK(p.exchanges[1].purpose == "repair 1");

  // repair_rounds = 0: the paper's behaviour, the proposal is used as it is (minus what does not exist).
  auto once = std::make_shared<Scripted>(std::vector<std::string>{bad});
  llm::LlmMethodOptions o;
  o.repair_rounds = 0;
  auto m0 = llm::make_llm_method("text2reaction", once, o);
  REQUIRE(m0);
  auto p0 = (*m0)->react(view, engine::Event{});
  CHECK(p0.status == engine::Proposal::Status::NewPlan);
  CHECK(p0.plan.size() == 2);
  CHECK(p0.counters.llm_calls == 1);
  CHECK(p0.counters.rejected_plans == 1);
  CHECK(p0.note.rfind("executed unverified (--repair-rounds 0): ", 0) == 0);
}
