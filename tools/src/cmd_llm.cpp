// `t2r llm`: the LLM tools. `t2r llm ping` checks an endpoint: it lists the server's models and, given a model,
// sends a short completion and prints the reply and the latency.
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/llm/backend_config.hpp"
#include "t2r/llm/ollama_backend.hpp"
#include "t2r/llm/openai_backend.hpp"
#include "t2r/llm/oracle_backend.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/llm_subcommands.hpp"
#include "t2r/tools/output.hpp"

namespace t2r::tools {

std::vector<LlmSubcommand>& llm_subcommands() {
  static std::vector<LlmSubcommand> all;
  return all;
}

}  // namespace t2r::tools

namespace {

using namespace t2r;
using tools::Args;

std::string ms(std::chrono::microseconds us) {
  return fmt::format("{:.1f} ms", static_cast<double>(us.count()) / 1000.0);
}

void print_llm_help() {
  auto subs = tools::llm_subcommands();
  std::sort(subs.begin(), subs.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::cout << "usage: t2r llm <subcommand> [arguments]\n\nsubcommands:\n";
  for (const auto& s : subs)
    std::cout << "  " << s.name << std::string(s.name.size() < 14 ? 14 - s.name.size() : 1, ' ') << s.summary << "\n";
  std::cout << "\n" << llm::backend_flags_help();
}

int run_llm(const Args& args) {
  if (args.argv.empty() || args.argv[0] == "--help" || args.argv[0] == "-h" || args.argv[0] == "help") {
    print_llm_help();
    return args.argv.empty() ? tools::exit_usage : tools::exit_ok;
  }
  const std::string& name = args.argv[0];
  for (const auto& s : tools::llm_subcommands()) {
    if (s.name != name) continue;
    return s.run(Args{args.program + " " + name, {args.argv.begin() + 1, args.argv.end()}});
  }
  std::vector<std::string> names;
  for (const auto& s : tools::llm_subcommands()) names.push_back(s.name);
  std::sort(names.begin(), names.end());
  std::cerr << args.program << ": " << domain::unknown_choice("subcommand", name, names) << " (run `t2r llm --help`)\n";
  return tools::exit_usage;
}

const tools::Registration reg_llm{
    {"llm", "LLM endpoints and replies: ping, prompt, answer, parse, serve-oracle", run_llm}};

void print_ping_help(const std::string& program) {
  std::cout << "usage: " << program << " [LLM options] [--prompt TEXT] [--repeat N]\n\n"
            << "Checks an endpoint: lists its models (GET /models or /api/tags) and, with --model, sends a short\n"
            << "completion and prints the reply and its latency (with --repeat N: the median, min and max of N).\n"
            << "Exit codes: 0 the endpoint answered, 2 usage error, 3 the endpoint failed.\n\n"
            << "  --prompt TEXT         the user message (default: \"Reply with the single word: pong\")\n"
            << "  --repeat N            send the completion N times (default 1)\n\n"
            << llm::backend_flags_help();
}

int run_ping(const Args& args) {
  if (tools::wants_help(args)) {
    print_ping_help(args.program);
    return tools::exit_ok;
  }
  std::vector<std::string> rest = args.argv;
  auto config = llm::parse_backend_flags(rest);
  if (!config) {
    tools::report(config.diagnostics());
    return tools::exit_usage;
  }
  tools::ParsedFlags f;
  tools::FlagSpec spec{{"--prompt", true}, {"--repeat", true}};
  Args remaining{args.program, rest};
  if (!tools::parse_flags(remaining, spec, f, std::cerr)) return tools::exit_usage;
  if (!f.positional.empty()) {
    std::cerr << args.program << ": unexpected argument '" << f.positional.front() << "'\n";
    return tools::exit_usage;
  }
  auto repeat = tools::number_flag(remaining, f, "--repeat", 1, 1, 100000, std::cerr);
  if (!repeat) return tools::exit_usage;
  std::string prompt = f.get("--prompt", "Reply with the single word: pong");

  if (config->kind == llm::BackendKind::Oracle || config->kind == llm::BackendKind::Replay) {
    auto backend = llm::make_backend(*config, llm::make_oracle_backend);
    if (tools::report(backend.diagnostics())) return tools::exit_usage;
    std::cout << "backend: " << (*backend)->describe() << "\n"
              << (config->kind == llm::BackendKind::Oracle ? "the oracle backend is offline: there is no endpoint\n"
                                                           : "the replay backend answers from disk: there is no "
                                                             "endpoint\n");
    return tools::exit_ok;
  }

  auto endpoint = llm::endpoint_options(*config);
  tools::report(endpoint.diagnostics());
  std::shared_ptr<llm::LlmBackend> backend;
  llm::ModelList models;
  if (config->kind == llm::BackendKind::OpenAi) {
    auto b = std::make_shared<llm::OpenAiBackend>(*endpoint, config->defaults(), config->token_field);
    models = b->list_models();
    backend = b;
  } else {
    auto b = std::make_shared<llm::OllamaBackend>(*endpoint, config->defaults());
    models = b->list_models();
    backend = b;
  }
  std::cout << "backend: " << backend->describe() << "\n";
  if (models.ok()) {
    std::string list;
    for (std::size_t i = 0; i < models.models.size(); ++i) list += (i ? ", " : "") + models.models[i];
    std::cout << fmt::format("models ({}, {}): {}\n", models.models.size(), ms(models.latency),
                             list.empty() ? "(none)" : list);
  } else if (config->model.empty()) {
    std::cerr << args.program << ": error[" << models.code << "]: " << models.error << "\n";
    return tools::exit_external;
  } else {
    // Some servers have no model list; the completion below is what counts.
    std::cout << "models: not listed (" << models.code << ": " << models.error << ")\n";
  }
  if (config->model.empty()) {
    std::cout << "no --model given: no completion sent\n";
    return tools::exit_ok;
  }

  llm::ChatRequest req;
  req.messages = {{"user", prompt}};
  if (!req.max_tokens && !config->max_tokens) req.max_tokens = 16;
  std::vector<std::chrono::microseconds> latencies;
  llm::ChatResult last;
  for (int i = 0; i < static_cast<int>(*repeat); ++i) {
    last = backend->complete(req);
    if (!last.ok() && last.status != llm::ChatStatus::Truncated) {
      std::cerr << args.program << ": error[" << last.code << "]: " << last.error << "\n";
      return tools::exit_external;
    }
    latencies.push_back(last.latency);
  }
  std::cout << fmt::format("reply: \"{}\" (finish_reason {}; tokens {} prompt + {} completion; {}; model {})\n",
                           last.content, last.finish_reason.empty() ? "-" : last.finish_reason, last.usage.prompt,
                           last.usage.completion, ms(last.latency), last.model.empty() ? "-" : last.model);
  if (last.status == llm::ChatStatus::Truncated) std::cout << "note: " << last.error << "\n";
  if (latencies.size() > 1) {
    std::sort(latencies.begin(), latencies.end());
    std::size_t n = latencies.size();
    auto median = n % 2 ? latencies[n / 2] : (latencies[n / 2 - 1] + latencies[n / 2]) / 2;
    std::cout << fmt::format("latency over {} requests: median {}, min {}, max {}\n", n, ms(median),
                             ms(latencies.front()), ms(latencies.back()));
  }
  return tools::exit_ok;
}

const tools::LlmSubcommandRegistration reg_ping{"ping", "check an endpoint: list its models, send a short completion",
                                                run_ping};

}  // namespace
