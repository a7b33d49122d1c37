// LLM client overhead against the loopback test server: what our layer adds on top of the HTTP exchange.
//
//   build/perf/llm_client_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// BM_RequestBody and BM_ParseReply are the client's own work per call (a kitchen-sized prompt and a three-hop reply);
// BM_RawExchange is one HTTP exchange with a prebuilt body (libcurl and the server only); BM_Complete is a whole
// OpenAiBackend::complete() of the same request. Complete minus RawExchange is the client's overhead.
#include <benchmark/benchmark.h>

#include <string>

#include "t2r/llm/openai_backend.hpp"
#include "t2r_test/llm_server.hpp"

namespace {

using namespace t2r::llm;

std::string kitchen_prompt() {
  std::string p =
      "Problem Statement: you are the On-Planner of a kitchen robot. After each change of the environment, analyse "
      "the cause, infer the consequence and adjust the plan, step by step, until the final plan.\n"
      "Constraint Statement:\nFruit = {Apple, Tomato, Lettuce, Potato}\nTableware = {Bowl, Plate, Mug}\n"
      "Pickable(Pick, Put)\nFruit(Slice)\nOpenable(Open, Close)\n";
  for (int i = 0; i < 8; ++i)
    p += "Case " + std::to_string(i + 1) +
         ": Task: put a washed lettuce in the fridge. Change: a person made the lettuce dirty. Step 1: Cause: the "
         "lettuce is dirty. Consequence: the goal clean(Lettuce) is false. Plan: Pick(Lettuce), Put(Lettuce, "
         "SinkBasin), ToggleOn(Faucet), ToggleOff(Faucet), Pick(Lettuce), Open(Fridge), Put(Lettuce, Fridge), "
         "Close(Fridge).\n";
  p += "Task: put a cold apple in the cabinet.\nProcess: Pick(Apple)\nChange: the fridge was closed.\n"
       "Original Plan: Put(Apple, Fridge), Close(Fridge), Open(Fridge), Pick(Apple), Close(Fridge), Open(Cabinet), "
       "Put(Apple, Cabinet), Close(Cabinet)\n";
  return p;
}

ChatRequest kitchen_request(const std::string& marker) {
  ChatRequest r;
  r.messages = {{"system", kitchen_prompt()}, {"user", "Answer in the three-hop format. " + marker}};
  r.max_tokens = 1024;
  return r;
}

void BM_RequestBody(benchmark::State& state) {
  ChatDefaults d;
  d.model = "test-model";
  ChatRequest r = resolve(kitchen_request(""), d);
  for (auto _ : state) benchmark::DoNotOptimize(openai_request_body(r, false));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(kitchen_prompt().size()));
}
BENCHMARK(BM_RequestBody);

void BM_ParseReply(benchmark::State& state) {
  std::string content;
  for (int i = 1; i <= 4; ++i)
    content += "Step " + std::to_string(i) +
               ":\\nCause: the fridge was closed by a person.\\nConsequence: Put(Apple, Fridge) is not executable."
               "\\nPlan: Open(Fridge), Put(Apple, Fridge), Close(Fridge)\\n";
  std::string body = R"({"id":"chatcmpl-1","object":"chat.completion","model":"m","system_fingerprint":"fp",)"
                     R"("choices":[{"index":0,"message":{"role":"assistant","content":")" +
                     content +
                     R"(","refusal":null},"finish_reason":"stop"}],)"
                     R"("usage":{"prompt_tokens":900,"completion_tokens":160,"total_tokens":1060}})";
  for (auto _ : state) benchmark::DoNotOptimize(parse_openai_reply(body));
}
BENCHMARK(BM_ParseReply);

t2r_test::LlmTestServer& server() {
  static t2r_test::LlmTestServer s;
  return s;
}

void BM_RawExchange(benchmark::State& state) {
  ChatDefaults d;
  d.model = "test-model";
  HttpClient client;
  HttpRequest req;
  req.url = server().openai_base() + "/chat/completions";
  req.headers = {"Content-Type: application/json", "Accept: application/json"};
  req.body = *openai_request_body(resolve(kitchen_request("[[reply=three_hop]]"), d), false);
  for (auto _ : state) {
    HttpResponse r = client.send(req);
    if (r.status != 200) state.SkipWithError("the test server did not answer 200");
  }
}
BENCHMARK(BM_RawExchange)->UseRealTime()->Unit(benchmark::kMicrosecond);

void BM_Complete(benchmark::State& state) {
  EndpointOptions e;
  e.base_url = server().openai_base();
  ChatDefaults d;
  d.model = "test-model";
  OpenAiBackend backend(e, d);
  ChatRequest req = kitchen_request("[[reply=three_hop]]");
  for (auto _ : state) {
    ChatResult r = backend.complete(req);
    if (!r.ok()) state.SkipWithError("complete() failed");
  }
}
BENCHMARK(BM_Complete)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
