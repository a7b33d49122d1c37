// `t2r llm prompt`, `t2r llm answer` and `t2r llm parse`: what a method would send, what a backend answers, and how a
// reply is read and judged.
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "t2r/engine/episode/interference.hpp"
#include "t2r/engine/grounding.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/llm/backend_config.hpp"
#include "t2r/llm/next_action.hpp"
#include "t2r/llm/oracle_backend.hpp"
#include "t2r/llm/planners.hpp"
#include "t2r/llm/program_run.hpp"
#include "t2r/llm/replanning_prompt.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/llm_subcommands.hpp"
#include "t2r/tools/motion_flags.hpp"
#include "t2r/tools/output.hpp"
#include "t2r/tools/plan_check.hpp"
#include "t2r/tools/start_state.hpp"
#include "t2r/tools/verdict_output.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/program_reader.hpp"
#include "t2r/translators/reply_parser.hpp"
#include "t2r/translators/state_text.hpp"

namespace t2r::tools {
namespace {

const char* prompt_usage =
    "usage: {} [--method M] [--variant V] DOMAIN TASK [--at-step K] [--change NAME] [--prompts DIR]\n"
    "  Builds the situation (the task's optimal plan executed for K steps, then the interference NAME applied;\n"
    "  without --at-step the change happens when the task says: before its step, or when its condition first\n"
    "  holds) and {}.\n"
    "  --method M   {}\n"
    "  --variant V  the Re-planning Prompt's variant instead of the method's own: {}\n"
    "  The prompt is the one the method sends first in that situation: without --at-step and --change, at the start\n"
    "  of the episode (the Off-Planner's, or a prior method's own, which asks for a plan program or the next\n"
    "  action); Tree-of-Thought shows the Re-planning Prompt its proposals and votes extend.\n"
    "  Exit: 0 ok (answer: the reply's plan or next action is valid), 1 the verifier rejects it, 2 bad input or a\n"
    "  reply without a usable plan, 3 the endpoint failed.\n";

struct Situation {
  engine::State state;
  std::vector<engine::ActionCall> history, plan;
  std::string change_text;
  std::vector<domain::Interference> changes;
};

// Returns an exit code, or -1 on success.
int build_situation(const Args& args, const engine::GroundedTask& g, const ParsedFlags& f, Situation& out) {
  auto steps = number_flag(args, f, "--at-step", 0, 0, 1e6, std::cerr);
  if (!steps) return exit_usage;
  const domain::Interference* change = nullptr;
  if (f.has("--change")) {
    std::string name = f.get("--change");
    const auto& all = g.task().interferences();
    auto it = std::find_if(all.begin(), all.end(), [&](const auto& i) { return i.name == name; });
    if (it == all.end()) {
      std::vector<std::string> names;
      for (const auto& i : all) names.push_back(i.name);
      std::cerr << args.program << ": "
                << (names.empty() ? fmt::format("unknown interference '{}': task '{}' has none", name, g.task().name())
                                  : domain::unknown_choice("interference", name, names))
                << "\n";
      return exit_usage;
    }
    change = &*it;
  }
  engine::search::SearchOptions opt;
  opt.time_limit_seconds = 30;
  auto r = engine::search::find_plan(g, opt);
  if (!r.solved()) {
    std::cerr << args.program << ": the task has no plan: " << r.message(opt) << "\n";
    return exit_no;
  }
  for (auto a : r.plan) out.plan.push_back({g.action(a).schema, g.action(a).args});
  // Without --at-step, a change happens when the task says: before its step, or when its condition first holds
  // along the optimal plan.
  std::size_t k = static_cast<std::size_t>(*steps);
  if (change && !f.has("--at-step")) {
    if (change->trigger == domain::Interference::Trigger::AtStep) {
      k = change->step;
    } else {
      engine::State s = g.initial_state();
      auto holds = [&](const engine::State& st) {
        return std::all_of(change->condition.begin(), change->condition.end(),
                           [&](const auto& l) { return g.holds(l, st); });
      };
      for (k = 0; k < out.plan.size() && !holds(s); ++k)
        s = g.successor(s, g.find_action(out.plan[k].schema, out.plan[k].args, s));
      if (!holds(s)) {
        std::cerr << args.program << ": the condition of the interference '" << change->name
                  << "' never holds along the task's optimal plan; give --at-step K\n";
        return exit_usage;
      }
    }
  }
  k = std::min(k, out.plan.size());
  out.state = g.initial_state();
  for (std::size_t i = 0; i < k; ++i)
    out.state = g.successor(out.state, g.find_action(out.plan[i].schema, out.plan[i].args, out.state));
  out.history.assign(out.plan.begin(), out.plan.begin() + static_cast<std::ptrdiff_t>(k));
  out.plan.erase(out.plan.begin(), out.plan.begin() + static_cast<std::ptrdiff_t>(k));
  if (change) {
    engine::apply_interference(g, *change, out.state);
    out.change_text = engine::describe_change(g, *change);
    out.changes.push_back(*change);
  }
  return -1;
}

struct Built {
  llm::ChatRequest request;
  llm::ReplyKind reply = llm::ReplyKind::Plan;  // how the answer is judged
  engine::State state;                          // the state the prompt's answer is judged from
  std::string domain_path, task_path;
};

int build_request(const Args& args, const std::string& summary, Built& out, std::shared_ptr<engine::GroundedTask>& g,
                  std::vector<std::string> argv) {
  FlagSpec spec{{"--method", true}, {"--variant", true}, {"--at-step", true}, {"--change", true}, {"--prompts", true}};
  Args a{args.program, std::move(argv)};
  ParsedFlags f;
  if (!parse_flags(a, spec, f, std::cerr)) return exit_usage;
  if (f.positional.size() != 2) {
    std::cerr << fmt::format(fmt::runtime(prompt_usage), args.program, summary,
                             fmt::join(llm::llm_method_names(), ", "), fmt::join(llm::variant_names(), ", "));
    return exit_usage;
  }
  const std::string name = f.get("--method", llm::llm_methods().front().name);
  const llm::LlmMethodInfo* method = llm::find_llm_method(name);
  if (!method) {
    std::cerr << args.program << ": " << domain::unknown_choice("method", name, llm::llm_method_names()) << "\n";
    return exit_usage;
  }
  std::optional<llm::Variant> variant;
  if (f.has("--variant")) {
    auto v = llm::parse_variant(f.get("--variant"));
    if (!v) {
      std::cerr << args.program << ": " << domain::unknown_choice("variant", f.get("--variant"), llm::variant_names())
                << "\n";
      return exit_usage;
    }
    variant = v;
  }
  auto lib = llm::PromptLibrary::load(f.get("--prompts"));
  if (report(lib.diagnostics())) return exit_usage;
  auto problem = translators::load_problem(f.positional[0], f.positional[1]);
  if (report(problem.diagnostics())) return exit_usage;
  engine::GroundingOptions gopt;
  gopt.may_change = problem->task->interference_atoms();
  auto grounded = engine::ground(problem->task, gopt);
  if (report(grounded.diagnostics())) return exit_usage;
  g = std::make_shared<engine::GroundedTask>(std::move(grounded.value()));
  Situation s;
  if (int rc = build_situation(a, *g, f, s); rc >= 0) return rc;
  out.state = s.state;
  out.domain_path = f.positional[0];
  out.task_path = f.positional[1];
  std::vector<engine::ExecutedStep> history(s.history.begin(), s.history.end());
  llm::ReplanningInput situation{*g, s.state, history, s.plan, s.change_text, s.changes, {}};
  out.request = method->first_prompt(*lib, situation, variant);
  out.reply = method->reply;
  return -1;
}

int run_prompt(const Args& args) {
  if (wants_help(args)) {
    std::cout << fmt::format(fmt::runtime(prompt_usage), args.program, "prints the exact messages that would be sent",
                             fmt::join(llm::llm_method_names(), ", "), fmt::join(llm::variant_names(), ", "));
    return exit_ok;
  }
  Built b;
  std::shared_ptr<engine::GroundedTask> g;
  if (int rc = build_request(args, "prints the exact messages that would be sent", b, g, args.argv); rc >= 0) return rc;
  std::cout << llm::render_messages(b.request) << "\n";
  return exit_ok;
}

// How a reply's plan is verified: the verifier's options, where the plan starts, the scene of the motion checks.
struct Judging {
  engine::VerifyOptions verify;
  Start start;
  std::string scene_path;
};

// Prints the plan found in a reply and its verdict (text, or with --json into `doc`); returns the exit code.
int judge(const engine::GroundedTask& g, const Judging& how, const domain::SourceFilePtr& reply, Answer& answer,
          nlohmann::json& doc) {
  return judge_reply(g, how.verify, how.start, how.scene_path, reply, answer, doc);
}

// A next action (Inner Monologue, CAPE), read as the methods read it: is it executable now, or, when the model is
// done, does the goal hold?
int judge_next_action(const engine::GroundedTask& g, const engine::State& state, const std::string& reply) {
  llm::NextActionReply n = llm::read_next_action(reply, g.task());
  if (report(n.diagnostics)) return exit_usage;
  if (n.done()) {
    bool goal = g.is_goal(state);
    std::cout << (n.kind == llm::NextActionReply::Kind::SaysDone
                      ? "Next action: none (the reply says the task is done)\n"
                      : "Next action: none (the reply names no action: the method takes that as done)\n")
              << "Verdict: " << (goal ? "the goal holds: the task is done." : "the goal does not hold yet.") << "\n";
    return goal ? exit_ok : exit_no;
  }
  std::cout << "Next action: " << engine::call_name(g, n.action) << "\n";
  std::vector<domain::SourceRange> ranges{n.range};
  auto v = engine::verify_plan(g, state, {n.action}, {}, &ranges);
  if (v.verdict == engine::VerifyVerdict::GoalNotSatisfied) {
    std::cout << "Verdict: executable now; the goal does not hold after it yet.\n";
    return exit_ok;
  }
  report(v.diagnostics);
  std::cout << "Verdict: " << (v.valid() ? "executable now, and the goal holds after it." : v.text) << "\n";
  return v.valid() ? exit_ok : exit_no;
}

// A ProgPrompt program is parsed, never executed: it runs in the simulator as the method runs it (run_program), and
// the actions it then performs are verified from `state`.
int judge_program(const engine::GroundedTask& g, const engine::State& state, const domain::SourceFilePtr& reply) {
  auto prog = translators::parse_program(reply, g.task());
  if (report(prog.diagnostics())) return exit_usage;
  llm::ProgramRun run = llm::run_program(*prog, g, state);
  std::string unchecked;
  if (run.unchecked > 0)
    unchecked =
        fmt::format("; {} not checked: the method runs the guarded action right after an else: step", run.unchecked);
  std::cout << fmt::format(
      "Program: {} statement{}, {} assert{} ({} false, recovered by its else: step{}); it runs as {} action{}:\n",
      prog->statements.size(), prog->statements.size() == 1 ? "" : "s", run.asserts, run.asserts == 1 ? "" : "s",
      run.recoveries, unchecked, run.calls.size(), run.calls.size() == 1 ? "" : "s");
  for (std::size_t i = 0; i < run.calls.size(); ++i)
    std::cout << fmt::format("  {}. {}\n", i + 1, engine::call_name(g, run.calls[i]));
  auto v = engine::verify_plan(g, state, run.calls, {}, &run.ranges);
  report(v.diagnostics);
  std::cout << "Verdict: " << v.text << "\n";
  return v.valid() ? exit_ok : exit_no;
}

int run_answer(const Args& args) {
  const char* summary = "sends that prompt to the backend (--llm, default oracle), prints the reply and its verdict";
  if (wants_help(args)) {
    std::cout << fmt::format(fmt::runtime(prompt_usage), args.program, summary,
                             fmt::join(llm::llm_method_names(), ", "), fmt::join(llm::variant_names(), ", "))
              << llm::backend_flags_help();
    return exit_ok;
  }
  std::vector<std::string> rest = args.argv;
  auto config = llm::parse_backend_flags(rest);
  if (report(config.diagnostics())) return exit_usage;
  Built b;
  std::shared_ptr<engine::GroundedTask> g;
  if (int rc = build_request(args, summary, b, g, rest); rc >= 0) return rc;
  config->oracle_tasks.emplace_back(b.domain_path, b.task_path);  // the oracle knows the task it is asked about
  auto backend = llm::make_backend(*config, llm::make_oracle_backend);
  if (report(backend.diagnostics())) return exit_usage;
  auto r = (*backend)->complete(b.request);
  if (!r.ok()) {
    std::cerr << args.program << ": error[" << r.code << "]: " << r.error << "\n";
    return exit_external;
  }
  std::cout << "# backend: " << (*backend)->describe() << "\n" << r.content << "\n\n";
  if (b.reply == llm::ReplyKind::NextAction) return judge_next_action(*g, b.state, r.content);
  auto reply = domain::make_source("reply", r.content);
  if (b.reply == llm::ReplyKind::PlanProgram) return judge_program(*g, b.state, reply);
  Judging how;
  how.start.state = b.state;
  Answer answer(Args{args.program, {}});
  nlohmann::json doc = parse_document("reply");
  return judge(*g, how, reply, answer, doc);
}

int run_parse(const Args& args) {
  const char* usage =
      "usage: {} DOMAIN PROBLEM REPLY [--from-state FILE] [--prefix PLAN] [--interferences NAME[,NAME...]]\n"
      "       [--allow-undeclared] [--json] [--scene FILE] [--no-motion] [--motion-budget-ms N]\n"
      "  Finds the final plan in an LLM reply (REPLY is a file, - for standard input), resolves its names and\n"
      "  verifies it as `t2r validate` does, with the same flags and the same verdict.\n"
      "  --from-state FILE (or --state): the facts true in the state the plan starts from, in the paper's notation\n"
      "  (`near(Fridge)`, one or more per line, comma-separated, `#` comments); static facts (feeds, refuses) come\n"
      "  from the task; default: the task's initial state. --prefix PLAN: steps executed first.\n"
      "  --interferences N,M: the task's interferences applied while the steps run. --allow-undeclared: accept\n"
      "  operations the domain does not declare for their object's group (E403). --json: one JSON document\n"
      "  (docs/schemas/llm-parse.schema.json), also on errors. Motion checks as in `t2r validate`.\n"
      "  Exit: 0 valid, 1 rejected by the verifier, 2 no plan or unknown names.\n";
  if (wants_help(args)) {
    std::cout << fmt::format(fmt::runtime(usage), args.program);
    return exit_ok;
  }
  Answer answer(args);
  FlagSpec spec{{"--json", false}, {"--allow-undeclared", false}};
  for (const auto* more : {&start_flag_spec(), &interference_flag_spec(), &motion_flag_spec()})
    spec.insert(spec.end(), more->begin(), more->end());
  ParsedFlags f;
  nlohmann::json doc = parse_document("");
  if (!parse_flags(args, spec, f, answer.usage())) return answer.finish(doc, exit_usage);
  if (f.positional.size() != 3) {
    answer.usage() << args.program << ": expected DOMAIN PROBLEM REPLY\n"
                   << fmt::format(fmt::runtime(usage), args.program);
    return answer.finish(doc, exit_usage);
  }
  doc["reply"] = f.positional[2];
  auto problem = translators::load_problem(f.positional[0], f.positional[1]);
  if (answer.report(problem.diagnostics())) return answer.finish(doc, exit_usage);
  const auto& task = problem->task;
  auto reply = translators::read_source(f.positional[2]);
  if (answer.report(reply.diagnostics())) return answer.finish(doc, exit_usage);
  StartFlags start_flags;
  domain::Diagnostics ds;
  const bool started = read_start_flags(f, *task, start_flags, ds);
  if (answer.report(ds) || !started) return answer.finish(doc, exit_usage);
  CheckSetup setup;
  auto choose = [&] { return motion_choice(args, f, answer.usage()); };
  if (!prepare_check(task, std::move(start_flags), f.positional[0], choose, f.has("--allow-undeclared"), false, answer,
                     setup, doc))
    return answer.finish(doc, exit_usage);
  doc["start"] = start_json(setup.flags, setup.start);
  const int rc = judge_reply(*setup.g, setup.verify, setup.start, setup.motion->scene_path, *reply, answer, doc);
  return answer.finish(std::move(doc), rc);
}

const LlmSubcommandRegistration reg_prompt{"prompt", "print the exact messages a method would send", run_prompt};
const LlmSubcommandRegistration reg_answer{"answer", "send a method's prompt to the backend, judge the reply",
                                           run_answer};
const LlmSubcommandRegistration reg_parse{"parse", "extract the plan from an LLM reply and verify it", run_parse};

}  // namespace
}  // namespace t2r::tools
