#include "t2r/llm/prior_methods.hpp"

#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "prompt_text.hpp"
#include "t2r/llm/replanning_prompt.hpp"

namespace t2r::llm {

using detail::constraint_text;
using detail::lines_of;
using detail::trim_end;
using engine::ActionCall;
using engine::GroundedTask;
using engine::State;

std::string describe_scene(const GroundedTask& task, const State& state) {
  std::vector<std::string> facts;
  for (auto a : state.true_atoms()) facts.push_back(task.atom_name(a));
  return facts.empty() ? "(nothing to report)" : fmt::format("{}", fmt::join(facts, ", "));
}

ChatRequest build_innermono_request(const PromptLibrary& lib, const GroundedTask& task,
                                    const std::vector<std::string>& dialogue) {
  ChatRequest req;
  std::string system = fill(lib.get("innermono"), {{"constraint_statement", trim_end(constraint_text(task))},
                                                   {"task", task.task().directive()}});
  req.messages = {{"system", std::move(system)}, {"user", fmt::format("{}", fmt::join(dialogue, "\n")) + "\nRobot:"}};
  return req;
}

ChatRequest build_cape_request(const PromptLibrary& lib, const GroundedTask& task,
                               const std::vector<engine::ExecutedStep>& history, const std::string& error) {
  ChatRequest req;
  std::string text =
      fill(lib.get("cape"), {{"constraint_statement", trim_end(constraint_text(task))},
                             {"task", task.task().directive()},
                             {"history", render_process(task, history)},
                             {"error", error.empty() ? "" : fill(lib.get("cape_error"), {{"error", error}})}});
  req.messages = {{"user", std::move(text)}};
  return req;
}

std::string cape_error(const PromptLibrary& lib, const GroundedTask& task, const ActionCall& step,
                       const std::vector<domain::GroundLiteral>& unsatisfied) {
  if (unsatisfied.empty()) return fmt::format("I cannot do {} here.", engine::call_name(task, step));
  const auto& l = unsatisfied.front();
  const auto& t = task.task();
  std::string pred = task.domain().predicate(l.atom.predicate).name;
  std::string polarity = l.negated ? "negative" : "positive";
  std::string fallback;
  for (const auto& line : lines_of(lib.get("cape_errors"))) {
    if (line.empty() || line[0] == '#') continue;
    std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::istringstream head(line.substr(0, colon));
    std::string p, pol;
    head >> p >> pol;
    if (pol != polarity) continue;
    std::string sentence = line.substr(colon + 1);
    while (!sentence.empty() && sentence.front() == ' ') sentence.erase(0, 1);
    if (p == "*" && fallback.empty()) fallback = sentence;
    if (p != pred) continue;
    Values vals;
    for (std::size_t i = 0; i < l.atom.args.size(); ++i)
      vals.emplace_back(std::to_string(i), t.object(l.atom.args[i]).name);
    std::string out = sentence;
    for (const auto& [k, v] : vals) {
      std::string key = "{" + k + "}";
      for (std::size_t pos; (pos = out.find(key)) != std::string::npos;) out.replace(pos, key.size(), v);
    }
    return out;
  }
  std::string out = fallback.empty() ? "{literal} does not hold." : fallback;
  std::size_t pos = out.find("{literal}");
  if (pos != std::string::npos) out.replace(pos, 9, t.to_string(domain::GroundLiteral{false, l.atom}));
  return out;
}

ChatRequest build_progprompt_request(const PromptLibrary& lib, const GroundedTask& task) {
  ChatRequest req;
  req.messages = {{"user", fill(lib.get("progprompt"), detail::program_values(task))}};
  return req;
}

ChatRequest build_assert_request(const PromptLibrary& lib, const GroundedTask& task, const State& state,
                                 const std::string& condition_text) {
  ChatRequest req;
  req.messages = {{"user", fill(lib.get("progprompt_assert"),
                                {{"scene", describe_scene(task, state)}, {"condition", condition_text}})}};
  return req;
}

ChatRequest build_tot_propose_request(const PromptLibrary& lib, const ChatRequest& replanning,
                                      const std::vector<std::string>& thoughts, std::size_t depth,
                                      std::size_t candidate) {
  ChatRequest req = replanning;
  std::string what = depth == 0 ? std::string("the Final Plan line") : fmt::format("Step {}", depth);
  req.messages.push_back(
      {"user", fill(lib.get("tot_propose"),
                    {{"thoughts", thoughts.empty() ? "(none yet)" : fmt::format("{}", fmt::join(thoughts, "\n"))},
                     {"candidate", std::to_string(candidate + 1)},
                     {"what", what}})});
  return req;
}

ChatRequest build_tot_vote_request(const PromptLibrary& lib, const ChatRequest& replanning,
                                   const std::vector<std::string>& thoughts,
                                   const std::vector<std::string>& candidates) {
  ChatRequest req = replanning;
  std::string list;
  for (std::size_t i = 0; i < candidates.size(); ++i) list += fmt::format("Candidate {}:\n{}\n", i + 1, candidates[i]);
  req.messages.push_back(
      {"user", fill(lib.get("tot_vote"),
                    {{"thoughts", thoughts.empty() ? "(none yet)" : fmt::format("{}", fmt::join(thoughts, "\n"))},
                     {"candidates", trim_end(list)}})});
  return req;
}

}  // namespace t2r::llm
