// The LLM bridge's own cost per reply on a kitchen task: building the Re-planning Prompt, parsing a reply, verifying
// the plan, and the three together (docs/performance.md, "LLM bridge").
#include <fstream>
#include <sstream>
#include <string>

#include <benchmark/benchmark.h>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/llm/replanning_prompt.hpp"
#include "t2r/translators/native_parser.hpp"
#include "t2r/translators/reply_parser.hpp"

namespace {

using namespace t2r;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Fixture {
  domain::TaskPtr task;
  engine::GroundedTask grounded;
  llm::PromptLibrary lib;
  std::string reply;
  std::vector<engine::ActionCall> plan;
};

Fixture& fixture() {
  static Fixture f = [] {
    std::string src = T2R_SOURCE_DIR;
    auto d =
        translators::parse_native_domain(domain::make_source("kitchen.t2r", slurp(src + "/tasks/domains/kitchen.t2r")));
    auto t = translators::parse_native_task(
        domain::make_source("wash_lettuce.task", slurp(src + "/tasks/kitchen/wash_lettuce.task")), d.value());
    auto g = engine::ground(t.value());
    auto lib = llm::PromptLibrary::load();
    std::vector<engine::ActionCall> plan;
    auto r = engine::search::find_plan(g.value());
    for (auto a : r.plan) plan.push_back({g->action(a).schema, g->action(a).args});
    return Fixture{t.value(), std::move(g.value()), std::move(lib.value()),
                   slurp(src + "/tests/fixtures/replies/gpt_markdown.txt"), plan};
  }();
  return f;
}

void BM_BuildReplanningPrompt(benchmark::State& state) {
  auto& f = fixture();
  llm::ReplanningInput in{f.grounded, f.grounded.initial_state(), {}, f.plan, "Someone opened the fridge.", {}, {}};
  for (auto _ : state) {
    auto req = llm::build_replanning_request(f.lib, in, llm::Variant::Full);
    benchmark::DoNotOptimize(req);
  }
}
BENCHMARK(BM_BuildReplanningPrompt)->Unit(benchmark::kMicrosecond);

void BM_ParseReply(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) {
    auto r = translators::parse_reply(domain::make_source("reply", f.reply), *f.task);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ParseReply)->Unit(benchmark::kMicrosecond);

void BM_VerifyPlan(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) {
    auto v = engine::verify_plan(f.grounded, f.grounded.initial_state(), f.plan);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_VerifyPlan)->Unit(benchmark::kMicrosecond);

void BM_PromptParseVerify(benchmark::State& state) {
  auto& f = fixture();
  llm::ReplanningInput in{f.grounded, f.grounded.initial_state(), {}, f.plan, "Someone opened the fridge.", {}, {}};
  for (auto _ : state) {
    auto req = llm::build_replanning_request(f.lib, in, llm::Variant::Full);
    auto r = translators::parse_reply(domain::make_source("reply", f.reply), *f.task);
    std::vector<engine::ActionCall> calls;
    for (const auto& st : r->plan.steps) calls.push_back({st.schema, st.args});
    auto v = engine::verify_plan(f.grounded, f.grounded.initial_state(), calls);
    benchmark::DoNotOptimize(req);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_PromptParseVerify)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
