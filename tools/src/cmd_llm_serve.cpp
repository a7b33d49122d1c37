// `t2r llm serve-oracle`: the offline oracle backend served over loopback HTTP as an OpenAI-compatible endpoint
// (llm/include/t2r/llm/oracle_server.hpp), so that `--llm openai --base-url http://127.0.0.1:PORT/v1 --model oracle`
// and any other OpenAI or Ollama client get the answers `--llm oracle` gives in-process.
#include <signal.h>

#include <atomic>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "t2r/llm/oracle_backend.hpp"
#include "t2r/llm/oracle_server.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/llm_subcommands.hpp"
#include "t2r/tools/output.hpp"

namespace t2r::tools {
namespace {

const char* const serve_usage =
    "usage: {} [--port P] [--host H] [--max-requests N]\n\n"
    "Serves the offline oracle backend over HTTP on this machine as an OpenAI-compatible endpoint with the one\n"
    "model \"oracle\": `--llm openai --base-url http://127.0.0.1:PORT/v1 --model oracle` (or any OpenAI or Ollama\n"
    "client) then gets the answers `--llm oracle` gives in-process. Prints `PORT <n>` on the first line of standard\n"
    "output and serves until Ctrl-C (SIGINT) or SIGTERM; requests being answered are finished first.\n"
    "Endpoints: POST /v1/chat/completions, GET /v1/models, POST /api/chat (Ollama, stream false), GET /api/tags,\n"
    "GET /health.\n\n"
    "  --port P              the port to listen on (default 0: a free one, printed)\n"
    "  --host H              a loopback address: 127.0.0.1 (default), another 127.x.y.z, ::1 or localhost; the\n"
    "                        server never listens on an address other machines can reach\n"
    "  --max-requests N      stop after N chat requests (default 0: no limit)\n\n"
    "Exit codes: 0 stopped by a signal or after --max-requests, 2 usage error (a bad flag, a host that is not\n"
    "loopback, a port that cannot be bound: E714).\n";

// The server that SIGINT and SIGTERM stop; OracleServer::stop() is async-signal-safe.
std::atomic<llm::OracleServer*> serving{nullptr};

void on_stop_signal(int) {
  if (llm::OracleServer* s = serving.load()) s->stop();
}

// A whole-number flag in [lo, hi], or nullopt after a usage message.
std::optional<double> count_flag(const Args& args, const ParsedFlags& f, const std::string& name, double hi) {
  auto v = number_flag(args, f, name, 0, 0, hi, std::cerr);
  if (v && std::floor(*v) != *v) {
    std::cerr << args.program << ": option '" << name << "' needs a whole number, got '" << f.get(name) << "'\n";
    return std::nullopt;
  }
  return v;
}

int run_serve_oracle(const Args& args) {
  if (wants_help(args)) {
    std::cout << fmt::format(fmt::runtime(serve_usage), args.program);
    return exit_ok;
  }
  FlagSpec spec{{"--port", true}, {"--host", true}, {"--max-requests", true}};
  ParsedFlags f;
  if (!parse_flags(args, spec, f, std::cerr)) return exit_usage;
  if (!f.positional.empty()) {
    std::cerr << args.program << ": unexpected argument '" << f.positional.front() << "'; see `" << args.program
              << " --help`\n";
    return exit_usage;
  }
  auto port = count_flag(args, f, "--port", 65535);
  auto max_requests = count_flag(args, f, "--max-requests", 1e15);
  if (!port || !max_requests) return exit_usage;

  llm::ServeOptions options;
  options.host = f.get("--host", options.host);
  options.port = static_cast<int>(*port);
  options.max_requests = static_cast<std::int64_t>(*max_requests);
  auto server = llm::OracleServer::listen(std::make_shared<llm::OracleBackend>(llm::OracleOptions{}), options);
  if (report(server.diagnostics())) return exit_usage;
  llm::OracleServer& s = **server;

  // The handlers are in place before the port is printed: a client may signal as soon as it has read it.
  serving.store(&s);
  struct sigaction stop_action {};
  stop_action.sa_handler = on_stop_signal;
  sigemptyset(&stop_action.sa_mask);
  stop_action.sa_flags = SA_RESTART;
  struct sigaction old_int {
  }, old_term{};
  ::sigaction(SIGINT, &stop_action, &old_int);
  ::sigaction(SIGTERM, &stop_action, &old_term);

  std::cout << "PORT " << s.port() << std::endl;
  std::cerr << "serving the oracle backend on " << s.base_url() << " (Ctrl-C to stop)" << std::endl;
  s.serve();

  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  serving.store(nullptr);
  std::int64_t n = s.chat_requests();
  std::cerr << fmt::format("stopped after {} chat request{}\n", n, n == 1 ? "" : "s");
  return exit_ok;
}

const LlmSubcommandRegistration reg_serve{"serve-oracle", "serve the oracle backend over loopback HTTP (OpenAI API)",
                                          run_serve_oracle};

}  // namespace
}  // namespace t2r::tools
