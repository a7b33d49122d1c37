// `t2r llm <subcommand>`: the LLM tools share one top-level command; each subcommand registers itself here.
//
// Overview: `t2r llm ping` lives in tools/src/cmd_llm.cpp; others (`t2r llm prompt`, `t2r llm parse`) are added from
// their own files the same way:
//
//   namespace {
//   int run_prompt(const t2r::tools::Args& args) { ... }  // args.program is "t2r llm prompt"
//   const t2r::tools::LlmSubcommandRegistration reg{"prompt", "print the messages that would be sent", run_prompt};
//   }
//
// The LLM flags every subcommand accepts are parsed by t2r::llm::parse_backend_flags (backend_config.hpp).
#pragma once

#include <string>
#include <vector>

#include "t2r/tools/command.hpp"

namespace t2r::tools {

struct LlmSubcommand {
  std::string name;
  std::string summary;
  int (*run)(const Args&);
};

std::vector<LlmSubcommand>& llm_subcommands();

inline void register_llm_subcommand(std::string name, int (*run)(const Args&), std::string summary = "") {
  llm_subcommands().push_back({std::move(name), std::move(summary), run});
}

struct LlmSubcommandRegistration {
  LlmSubcommandRegistration(std::string name, std::string summary, int (*run)(const Args&)) {
    register_llm_subcommand(std::move(name), run, std::move(summary));
  }
};

}  // namespace t2r::tools
