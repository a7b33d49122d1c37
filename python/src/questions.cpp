#include "questions.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>

#include <fmt/format.h>

#include "t2r/engine/episode/interference.hpp"
#include "t2r/engine/episode/memory.hpp"
#include "t2r/engine/episode/method.hpp"
#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/llm/offline_prompt.hpp"
#include "t2r/llm/planners.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/motion_flags.hpp"
#include "t2r/tools/plan_check.hpp"
#include "t2r/tools/plan_search.hpp"
#include "t2r/tools/start_state.hpp"
#include "t2r/tools/verdict_output.hpp"
#include "t2r/translators/native_parser.hpp"
#include "t2r/translators/pddl.hpp"

namespace t2r::python {

namespace {

using tools::Answer;
using tools::exit_ok;
using tools::exit_usage;

domain::Expected<domain::SourceFilePtr> read(const Source& s) {
  if (s.is_path) return translators::read_source(s.value);
  return domain::make_source(s.name, s.value);
}

// The name a source has in an answer: its path, as the command line prints it, or the caller's name of the text.
std::string label(const Source& s) { return s.is_path ? s.value : s.name; }

tools::StartSource start_source(const Source& s) {
  tools::StartSource out;
  out.label = label(s);
  auto src = read(s);
  out.read = src.diagnostics();
  if (src) out.file = src.value();
  return out;
}

// The start arguments as read_start_flags reads the flags: files first, then what is in them.
bool read_start(const Problem& p, const StartArgs& in, tools::StartFlags& out, Answer& answer) {
  tools::StartSources sources;
  if (in.state) sources.state = start_source(*in.state);
  if (in.prefix) sources.prefix = start_source(*in.prefix);
  sources.interferences = in.interferences;
  domain::Diagnostics ds;
  const bool ok = tools::read_start(sources, *p.loaded.task, out, ds);
  return !answer.report(ds) && ok;
}

// The motion arguments as the flags they stand for, so that the command's checks (and messages) apply.
tools::ParsedFlags motion_flags(const MotionArgs& m) {
  tools::ParsedFlags f;
  if (m.off) f.values["--no-motion"] = {""};
  if (!m.scene.empty()) f.values["--scene"] = {m.scene};
  if (m.budget_ms) f.values["--motion-budget-ms"] = {fmt::format("{}", *m.budget_ms)};
  return f;
}

void set_number(tools::ParsedFlags& f, const std::string& name, const std::optional<double>& v) {
  if (v) f.values[name] = {fmt::format("{}", *v)};
}

Reply done(const Answer& answer, nlohmann::json doc, int rc) { return {rc, answer.document(std::move(doc), rc)}; }

// A plan given as a path is read as `t2r validate` reads it; as text, the same steps on that text.
domain::Expected<translators::Plan> load_plan(const Source& s, const domain::Task& task,
                                              translators::PlanFormat format) {
  if (s.is_path) return translators::load_plan(s.value, task, format);
  auto text = translators::read_plan_text(domain::make_source(s.name, s.value), format);
  if (!text) return std::move(text.diagnostics());
  return translators::resolve_plan(text.value(), task);
}

nlohmann::json state_json(const engine::GroundedTask& g, const engine::State& s) {
  nlohmann::json atoms = nlohmann::json::array();
  for (auto a : s.true_atoms()) atoms.push_back(g.atom_name(a));
  return atoms;
}

// An LLM backend whose every reply is the user's, keeping what it was asked.
class Replying : public llm::LlmBackend {
 public:
  explicit Replying(std::string reply) : m_reply(std::move(reply)) {}
  llm::ChatResult complete(const llm::ChatRequest& request) override {
    requests.push_back(request);
    llm::ChatResult r;
    r.content = m_reply;
    return r;
  }
  std::string describe() const override { return "the caller's reply"; }
  std::vector<llm::ChatRequest> requests;

 private:
  std::string m_reply;
};

}  // namespace

Loaded load_files(const std::string& domain_path, const std::string& problem_path) {
  auto loaded = translators::load_problem(domain_path, problem_path);
  if (!loaded) return {nullptr, tools::diagnostics_json(loaded.diagnostics())};
  auto p = std::make_shared<Problem>(Problem{loaded.value(), loaded.diagnostics(), domain_path, problem_path});
  return {p, tools::diagnostics_json(p->diagnostics)};
}

Loaded load_texts(const Source& domain_text, const Source& problem_text) {
  // As translators::load_problem does for files, with the language detected the same way.
  auto dsrc = read(domain_text);
  if (!dsrc) return {nullptr, tools::diagnostics_json(dsrc.diagnostics())};
  auto d = translators::detect_language(*dsrc.value()) == translators::Language::Pddl
               ? translators::parse_pddl_domain(dsrc.value())
               : translators::parse_native_domain(dsrc.value());
  if (!d) return {nullptr, tools::diagnostics_json(d.diagnostics())};
  domain::Diagnostics ds = d.diagnostics();
  auto psrc = read(problem_text);
  if (!psrc) {
    ds.append(psrc.diagnostics());
    return {nullptr, tools::diagnostics_json(ds)};
  }
  auto t = translators::detect_language(*psrc.value()) == translators::Language::Pddl
               ? translators::parse_pddl_problem(psrc.value(), d.value())
               : translators::parse_native_task(psrc.value(), d.value());
  ds.append(t.diagnostics());
  if (!t) return {nullptr, tools::diagnostics_json(ds)};
  auto p = std::make_shared<Problem>(Problem{{d.value(), t.value()},
                                             ds,
                                             domain_text.is_path ? domain_text.value : "",
                                             problem_text.is_path ? problem_text.value : ""});
  return {p, tools::diagnostics_json(ds)};
}

nlohmann::json describe(const Problem& p) {
  const domain::Task& task = *p.loaded.task;
  nlohmann::json objects = nlohmann::json::array(), init = nlohmann::json::array(), goal = nlohmann::json::array();
  for (const auto& o : task.objects()) objects.push_back(o.name);
  for (const auto& a : task.init()) init.push_back(task.to_string(a));
  for (const auto& l : task.goal()) goal.push_back(task.to_string(l));
  nlohmann::json changes = nlohmann::json::array();
  for (const auto& i : task.interferences()) {
    const bool at = i.trigger == domain::Interference::Trigger::AtStep;
    nlohmann::json condition = nlohmann::json::array();
    for (const auto& l : i.condition) condition.push_back(task.to_string(l));
    changes.push_back({{"name", i.name},
                       {"sentence", i.sentence},
                       {"label", engine::to_string(i.label)},
                       {"at_step", at ? nlohmann::json(i.step) : nlohmann::json(nullptr)},
                       {"when", at ? nlohmann::json(nullptr) : condition}});
  }
  auto path = [](const std::string& s) { return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s); };
  return {{"domain", task.domain().name()},
          {"task", task.name()},
          {"directive", task.directive()},
          {"objects", objects},
          {"init", init},
          {"goal", goal},
          {"interferences", changes},
          {"domain_file", path(p.domain_path)},
          {"problem_file", path(p.problem_path)},
          {"diagnostics", tools::diagnostics_json(p.diagnostics)}};
}

namespace {

// `t2r validate`; with `state`, the document also gets the state where the steps stopped.
Reply validate_plan(const Problem& p, const Source& plan, const std::string& format, const StartArgs& start,
                    bool allow_undeclared, bool verbose, const MotionArgs& motion, bool state) {
  const tools::Args args{"t2r validate", {}};
  Answer answer = Answer::silent(args.program);
  nlohmann::json doc = tools::no_verification_json();
  doc["motion"] = nullptr;
  doc["start"] = nullptr;
  auto plan_format = tools::parse_plan_format(format);
  if (!plan_format) {
    answer.usage() << args.program << ": " << domain::unknown_choice("plan format", format, tools::plan_format_names())
                   << "\n";
    return done(answer, doc, exit_usage);
  }
  answer.report(p.diagnostics);
  const auto& task = p.loaded.task;
  auto steps = load_plan(plan, *task, *plan_format);
  if (answer.report(steps.diagnostics())) return done(answer, doc, exit_usage);
  tools::StartFlags flags;
  if (!read_start(p, start, flags, answer)) return done(answer, doc, exit_usage);
  tools::CheckSetup setup;
  const tools::ParsedFlags mf = motion_flags(motion);
  auto choose = [&] { return tools::motion_choice(args, mf, answer.usage()); };
  const translators::CompactPlan compact = translators::compact_plan(*steps);
  if (!tools::prepare_check(task, std::move(flags), p.domain_path, choose, allow_undeclared, verbose, answer, setup,
                            doc, &compact))
    return done(answer, doc, exit_usage);
  engine::Verification v = tools::check_plan(setup, compact, answer);
  nlohmann::json out = tools::validate_json(setup, v, compact);
  if (state) out["state"] = state_json(*setup.g, v.validation.final_state);
  return done(answer, std::move(out), v.valid() ? exit_ok : tools::exit_no);
}

}  // namespace

Reply validate(const Problem& p, const Source& plan, const std::string& format, const StartArgs& start,
               bool allow_undeclared, bool verbose, const MotionArgs& motion) {
  return validate_plan(p, plan, format, start, allow_undeclared, verbose, motion, false);
}

namespace {

// `t2r llm parse` up to the judgement: the reply read, the start prepared. False: `doc` is the answer already.
bool prepare_reply(const Problem& p, const Source& reply, const StartArgs& start, bool allow_undeclared,
                   const MotionArgs& motion, const tools::Args& args, Answer& answer, nlohmann::json& doc,
                   domain::SourceFilePtr& reply_file, tools::CheckSetup& setup) {
  doc = tools::parse_document(label(reply));
  answer.report(p.diagnostics);
  auto file = read(reply);
  if (answer.report(file.diagnostics())) return false;
  reply_file = file.value();
  tools::StartFlags flags;
  if (!read_start(p, start, flags, answer)) return false;
  const tools::ParsedFlags mf = motion_flags(motion);
  auto choose = [&] { return tools::motion_choice(args, mf, answer.usage()); };
  if (!tools::prepare_check(p.loaded.task, std::move(flags), p.domain_path, choose, allow_undeclared, false, answer,
                            setup, doc))
    return false;
  doc["start"] = tools::start_json(setup.flags, setup.start);
  return true;
}

}  // namespace

Reply parse_reply(const Problem& p, const Source& reply, const StartArgs& start, bool allow_undeclared,
                  const MotionArgs& motion) {
  const tools::Args args{"t2r llm parse", {}};
  Answer answer = Answer::silent(args.program);
  nlohmann::json doc;
  domain::SourceFilePtr file;
  tools::CheckSetup setup;
  if (!prepare_reply(p, reply, start, allow_undeclared, motion, args, answer, doc, file, setup))
    return done(answer, doc, exit_usage);
  const int rc = tools::judge_reply(*setup.g, setup.verify, setup.start, setup.motion->scene_path, file, answer, doc);
  return done(answer, doc, rc);
}

Reply feedback(const Problem& p, const Source& reply, const StartArgs& start, bool allow_undeclared,
               const MotionArgs& motion, const std::string& prompts_dir) {
  const tools::Args args{"t2r llm parse", {}};
  Answer answer = Answer::silent(args.program);
  nlohmann::json doc;
  domain::SourceFilePtr file;
  tools::CheckSetup setup;
  if (!prepare_reply(p, reply, start, allow_undeclared, motion, args, answer, doc, file, setup))
    return done(answer, doc, exit_usage);
  // The method's own check with one repair round: what it sends the second time is the feedback.
  auto backend = std::make_shared<Replying>(file->text());
  llm::LlmMethodOptions o;
  o.repair_rounds = 1;
  o.prompts_dir = prompts_dir;
  o.require_declared = !allow_undeclared;
  o.world_check = setup.verify.validation.check;
  auto method = llm::make_llm_method("text2reaction", backend, o);
  if (!method) {
    answer.report(method.diagnostics());
    return done(answer, {{"accepted", false}, {"message", nullptr}, {"note", nullptr}}, exit_usage);
  }
  engine::Memory memory;
  std::vector<engine::ExecutedStep> history;
  engine::EpisodeView view{*setup.g, setup.start.state, history, memory};
  engine::Proposal proposal = (*method)->react(view, engine::Event{});
  const bool accepted = backend->requests.size() < 2;
  nlohmann::json out{
      {"accepted", accepted},
      {"message", accepted ? nlohmann::json(nullptr) : nlohmann::json(backend->requests[1].messages.back().content)},
      {"note", proposal.note}};
  return done(answer, out, accepted ? exit_ok : tools::exit_no);
}

Reply offline_prompt(const Problem& p, const std::string& prompts_dir) {
  Answer answer = Answer::silent("t2r llm prompt");
  nlohmann::json doc{{"messages", nlohmann::json::array()}};
  auto lib = llm::PromptLibrary::load(prompts_dir);
  if (answer.report(lib.diagnostics())) return done(answer, doc, exit_usage);
  answer.report(p.diagnostics);
  engine::GroundingOptions gopt;
  gopt.may_change = p.loaded.task->interference_atoms();
  auto g = engine::ground(p.loaded.task, gopt);
  if (answer.report(g.diagnostics())) return done(answer, doc, exit_usage);
  for (const auto& m : llm::build_offline_request(*lib, g.value()).messages)
    doc["messages"].push_back({{"role", m.role}, {"content", m.content}});
  return done(answer, doc, exit_ok);
}

Reply plan(const Problem& p, const SearchArgs& search, const StartArgs& start, const MotionArgs& motion) {
  const auto t0 = std::chrono::steady_clock::now();
  const tools::Args args{"t2r plan", {}};
  Answer answer = Answer::silent(args.program);
  tools::ParsedFlags f = motion_flags(motion);
  if (!search.search.empty()) f.values["--search"] = {search.search};
  if (!search.heuristics.empty()) {
    std::string list;
    for (const auto& h : search.heuristics) list += (list.empty() ? "" : ",") + h;
    f.values["--heuristic"] = {list};
  }
  set_number(f, "--weight", search.weight);
  set_number(f, "--time-limit", search.time_limit);
  set_number(f, "--node-limit", search.node_limit);
  set_number(f, "--memory-limit", search.memory_limit);
  if (!search.symmetry) f.values["--no-symmetry"] = {""};
  if (!search.stubborn_sets) f.values["--no-stubborn-sets"] = {""};
  if (!search.incremental) f.values["--no-incremental"] = {""};
  engine::search::SearchOptions opt;
  if (!tools::search_options(args, f, opt, answer.usage()))
    return done(answer, tools::plan_error_json(opt), exit_usage);
  answer.report(p.diagnostics);
  tools::StartFlags flags;
  if (!read_start(p, start, flags, answer)) return done(answer, tools::plan_error_json(opt), exit_usage);
  tools::Outcome out;
  nlohmann::json doc;
  std::ostringstream messages;  // the command's stderr lines; the document says the same
  auto choose = [&] { return tools::motion_choice(args, f, answer.usage()); };
  const int rc = tools::plan_search(p.loaded.task, flags, p.domain_path, choose, opt, t0, args.program, answer,
                                    messages, out, doc);
  return done(answer, doc, rc);
}

Reply simulate(const Problem& p, const Source& steps, const StartArgs& start, const MotionArgs& motion) {
  // Executing is the simulator's business: whether the domain declares an operation for its group is not.
  return validate_plan(p, steps, "auto", start, true, true, motion, true);
}

Reply classify_change(const Problem& p, const std::string& name, const std::optional<Source>& plan,
                      const StartArgs& start, double time_limit) {
  const tools::Args args{"t2r classify", {}};
  Answer answer = Answer::silent(args.program);
  nlohmann::json doc = {{"change", name}, {"label", nullptr}};
  answer.report(p.diagnostics);
  // The change is picked by name as --interferences picks it (E411 for a name the task does not have); it does not
  // fire along the prefix: it happens where the start is.
  StartArgs with = start;
  with.interferences = std::vector<std::string>{name};
  tools::StartFlags flags;
  if (!read_start(p, with, flags, answer)) return done(answer, doc, exit_usage);
  const domain::Interference change = flags.interferences.front();
  flags.interferences.clear();
  tools::CheckSetup setup;
  auto choose = [] { return std::optional<tools::MotionChoice>(tools::MotionChoice{true, "", 50}); };
  if (!tools::prepare_check(p.loaded.task, std::move(flags), "", choose, true, false, answer, setup, doc))
    return done(answer, doc, exit_usage);
  const engine::GroundedTask& g = *setup.g;
  engine::search::SearchOptions opt;
  opt.time_limit_seconds = time_limit;
  std::vector<engine::ActionCall> remaining;
  if (plan) {
    auto steps = load_plan(*plan, g.task(), translators::PlanFormat::Auto);
    if (answer.report(steps.diagnostics())) return done(answer, doc, exit_usage);
    for (const auto& s : steps->steps) remaining.push_back({s.schema, s.args});
  } else {
    auto r = engine::search::plan_from(g, setup.start.state, opt);
    for (auto a : r.plan) remaining.push_back({g.action(a).schema, g.action(a).args});
  }
  const engine::State& before = setup.start.state;
  engine::State after = before;
  engine::apply_interference(g, change, after);
  auto cost_to_go = [&](const engine::State& s) -> std::optional<std::uint64_t> {
    auto r = engine::search::plan_from(g, s, opt);
    if (!r.solved() || !r.optimal) return std::nullopt;
    return r.cost;
  };
  const engine::ChangeImpact impact = engine::classify_change(g, before, after, remaining, cost_to_go);
  nlohmann::json calls = nlohmann::json::array();
  for (const auto& c : remaining) calls.push_back(engine::call_name(g, c));
  auto cost = [](const std::optional<std::uint64_t>& c) { return c ? nlohmann::json(*c) : nlohmann::json(nullptr); };
  doc = {{"change", name},
         {"text", engine::describe_change(g, change)},
         {"label", engine::to_string(impact.label)},
         {"task_label", engine::to_string(change.label)},
         {"cost_before", cost(impact.cost_before)},
         {"cost_after", cost(impact.cost_after)},
         {"plan_still_valid", impact.plan_still_valid},
         {"plan", calls},
         {"state_after", state_json(g, after)},
         {"start", tools::start_json(setup.flags, setup.start)}};
  return done(answer, doc, exit_ok);
}

}  // namespace t2r::python
