// `t2r llm ping` end to end against the loopback server: exit codes 0 / 2 / 3 and what it prints.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include <catch2/catch.hpp>

#include "t2r_test/llm_server.hpp"

namespace {

struct Run {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Run run_t2r(const std::string& args) {
  const std::string cmd = std::string("\"") + T2R_BINARY + "\" " + args + " 2>&1";
  Run r;
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

TEST_CASE("t2r llm ping lists the models of an OpenAI-compatible server") {
  auto& server = t2r_test::LlmTestServer::shared();
  Run r = run_t2r("llm ping --llm openai --base-url " + server.openai_base());
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, StartsWith("backend: openai model=(none) temperature=0 top_p=1 seed=none base_url=" +
                                  server.openai_base() + "\nmodels (2, "));
  CHECK_THAT(r.output, Contains("): test-model, other-model\nno --model given: no completion sent\n"));
}

TEST_CASE("t2r llm ping sends a completion and reports the latency") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  Run r = run_t2r("llm ping --llm openai --base-url " + server.openai_base() +
                  " --model test-model --seed 9 --prompt '[[reply=pong]]' --repeat 5");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("reply: \"pong\" (finish_reason stop; tokens 1 prompt + 1 completion; "));
  CHECK_THAT(r.output, Contains("latency over 5 requests: median "));
  auto sent = server.requests();
  REQUIRE(sent.size() == 6);  // the model list and five completions
  CHECK(sent[1]["body"]["seed"] == 9);
  CHECK(sent[1]["body"]["max_tokens"] == 16);

  r = run_t2r("llm ping --llm ollama --base-url " + server.ollama_base() + " --model llama3.1:8b");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("models (1, "));
  CHECK_THAT(r.output, Contains("reply: \"echo: Reply with the single word: pong\" (finish_reason stop;"));
}

TEST_CASE("t2r llm ping exits 3 when the endpoint fails, with the reason") {
  auto& server = t2r_test::LlmTestServer::shared();
  Run r = run_t2r("llm ping --llm openai --retries 0 --base-url http://127.0.0.1:" +
                  std::to_string(t2r_test::closed_port()) + "/v1");
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.output, Contains("t2r llm ping: error[E701]: cannot reach the openai server at http://127.0.0.1:"));

  r = run_t2r("llm ping --llm openai --base-url " + server.openai_base() + " --model missing-model");
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.output, Contains("t2r llm ping: error[E704]: "));
  CHECK_THAT(r.output, Contains("model 'missing-model' or path not found at base URL " + server.openai_base()));
}

TEST_CASE("t2r llm ping never prints the key, even when the server echoes it") {
  auto& server = t2r_test::LlmTestServer::shared();
  Run r = run_t2r("llm ping --llm openai --api-key-env T2R_PING_KEY --base-url " + server.openai_base() +
                  " --model test-model --prompt '[[status=401;echo_auth]]'");
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.output, Contains("check the API key variable T2R_PING_KEY (it is not set or empty)"));
  // The variable is set only for the child, through the shell.
  const std::string cmd_prefix = "T2R_PING_KEY=sk-ping-SECRET-77 ";
  const std::string cmd = cmd_prefix + "\"" + T2R_BINARY + "\" llm ping --llm openai --api-key-env T2R_PING_KEY " +
                          "--base-url " + server.openai_base() +
                          " --model test-model --prompt '[[status=401;echo_auth]]' 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  int status = ::pclose(p);
  CHECK(WEXITSTATUS(status) == 3);
  CHECK_THAT(out, Contains("received Authorization: Bearer [redacted]"));
  CHECK_THAT(out, Contains("(it is set, but the server does not accept its value)"));
  CHECK(out.find("sk-ping-SECRET-77") == std::string::npos);
}

TEST_CASE("t2r llm: usage errors exit 2") {
  Run r = run_t2r("llm");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("ping          check an endpoint"));
  r = run_t2r("llm pong");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("t2r llm: unknown subcommand 'pong': expected one of answer, parse, ping, prompt, "
                                "serve-oracle; did you mean 'ping'? (run `t2r llm --help`)\n"));
  r = run_t2r("llm ping --llm openai --temperature hot");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("error[E713]: invalid value 'hot' for --temperature: expected a number >= 0 and <= 2"));
  r = run_t2r("llm ping --llm openai --base-url http://127.0.0.1:1/v1 extra");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("unexpected argument 'extra'"));
  r = run_t2r("llm ping --help");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("--api-key-env NAME"));
}
