// t2r validate DOMAIN PROBLEM PLAN: simulate a plan and explain the first failure, like VAL but clearer. The verdict
// is engine::verify_plan's, printed as `t2r llm parse` prints it (tools/verdict_output.hpp).
#include <iostream>

#include <nlohmann/json.hpp>

#include "t2r/engine/plan_verifier.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/motion_flags.hpp"
#include "t2r/tools/plan_check.hpp"
#include "t2r/tools/start_state.hpp"
#include "t2r/tools/verdict_output.hpp"
#include "t2r/translators/load.hpp"

namespace t2r::tools {
namespace {

constexpr const char* usage =
    "usage: t2r validate DOMAIN PROBLEM PLAN [--verbose] [--json] [--format auto|pddl|paper|json]\n"
    "                    [--from-state FILE] [--prefix PLAN] [--interferences NAME[,NAME...]] [--allow-undeclared]\n"
    "                    [--scene FILE] [--no-motion] [--motion-budget-ms N]\n"
    "\n"
    "Simulates PLAN from the initial state of PROBLEM. DOMAIN and PROBLEM are native (.t2r/.task) or PDDL files,\n"
    "detected by content. PLAN is in PDDL plan format `(pick apple table)`, the paper's notation `Pick(Apple, Table)`\n"
    "or a JSON list; a plan without steps is valid exactly when the goal holds where it starts.\n"
    "  -v, --verbose   print the state change of every step\n"
    "      --json      print the answer as one JSON document (docs/schemas/validate.schema.json), also on errors\n"
    "      --format F  the plan's format (default: detected)\n"
    "      --from-state FILE     start from the true atoms listed in FILE (`in(Lettuce, Fridge)` per line; static\n"
    "                            facts come from the task) instead of the initial state\n"
    "      --prefix PLAN         first execute PLAN (the steps already done), then validate PLAN from where it ends\n"
    "      --interferences N,M   apply the task's interferences N, M while the steps run, as an episode does: an\n"
    "                            `at step K` one before the K-th step (0-based, counting the prefix), a `when ...` "
    "one\n"
    "                            the first time its condition holds\n"
    "      --allow-undeclared    accept operations the domain does not declare for their object's group (E403)\n"
    "      --scene FILE          check motion feasibility of every step in this scene (default: scenes/<domain>.json\n"
    "                            beside the domain's folder, when it exists)\n"
    "      --no-motion           no motion checks\n"
    "      --motion-budget-ms N  time budget of one motion query (default 50)\n"
    "Exit codes: 0 valid, 1 invalid (an undeclared operation, a step fails or the goal is not reached), 2 bad input.\n";

int run_validate(const Args& args) {
  if (wants_help(args)) {
    std::cout << usage;
    return exit_ok;
  }
  Answer answer(args);
  nlohmann::json doc = no_verification_json();
  doc["motion"] = nullptr;
  doc["start"] = nullptr;
  FlagSpec spec{{"--verbose", false, "-v"}, {"--json", false}, {"--format", true}, {"--allow-undeclared", false}};
  for (const auto* more : {&start_flag_spec(), &interference_flag_spec(), &motion_flag_spec()})
    spec.insert(spec.end(), more->begin(), more->end());
  ParsedFlags f;
  if (!parse_flags(args, spec, f, answer.usage())) return answer.finish(doc, exit_usage);
  if (f.positional.size() != 3) {
    answer.usage() << args.program << ": expected DOMAIN PROBLEM PLAN\n" << usage;
    return answer.finish(doc, exit_usage);
  }
  const std::string fs = f.get("--format", "auto");
  auto format = parse_plan_format(fs);
  if (!format) {
    answer.usage() << args.program << ": " << domain::unknown_choice("plan format", fs, plan_format_names()) << "\n";
    return answer.finish(doc, exit_usage);
  }

  auto problem = translators::load_problem(f.positional[0], f.positional[1]);
  if (answer.report(problem.diagnostics())) return answer.finish(doc, exit_usage);
  const auto& task = problem->task;
  auto plan = translators::load_compact_plan(f.positional[2], *task, *format);
  if (answer.report(plan.diagnostics())) return answer.finish(doc, exit_usage);
  StartFlags start_flags;
  domain::Diagnostics ds;
  const bool started = read_start_flags(f, *task, start_flags, ds);
  if (answer.report(ds) || !started) return answer.finish(doc, exit_usage);

  CheckSetup setup;
  auto choose = [&] { return motion_choice(args, f, answer.usage()); };
  if (!prepare_check(task, std::move(start_flags), f.positional[0], choose, f.has("--allow-undeclared"),
                     f.has("--verbose"), answer, setup, doc, &*plan))
    return answer.finish(doc, exit_usage);
  engine::Verification v = check_plan(setup, *plan, answer);
  const int rc = v.valid() ? exit_ok : exit_no;
  if (!answer.json()) {
    std::cout << verification_text(*setup.g, v, plan->size(), setup.start, setup.motion->scene_path, "",
                                   f.has("--verbose"));
    return rc;
  }
  return answer.finish(validate_json(setup, v, *plan), rc);
}

const Registration reg{{"validate", "simulate a plan and explain why it fails", run_validate}};

}  // namespace
}  // namespace t2r::tools
