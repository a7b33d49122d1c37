#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"
#include "t2r/llm/offline_prompt.hpp"
#include "t2r/llm/prior_methods.hpp"
#include "t2r/llm/prompt_context.hpp"
#include "t2r/llm/prompt_template.hpp"
#include "t2r/llm/replanning_prompt.hpp"
#include "t2r/translators/constraint_statement.hpp"
#include "t2r/translators/plan.hpp"
#include "t2r/translators/reply_parser.hpp"

namespace t2r::llm {

using engine::ActionCall;
using engine::GroundedTask;
using engine::State;

const char* to_string(PromptPurpose p) {
  switch (p) {
    case PromptPurpose::OffPlanner: return "off-planner";
    case PromptPurpose::OnPlanner: return "on-planner";
    case PromptPurpose::NextAction: return "next action";
    case PromptPurpose::Program: return "plan program";
    case PromptPurpose::AssertCheck: return "assert";
    case PromptPurpose::TotPropose: return "tot propose";
    case PromptPurpose::TotVote: return "tot vote";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------- templates

const std::vector<std::string>& PromptLibrary::template_names() {
  static const std::vector<std::string> names = {"problem_statement",
                                                 "output_three_hop",
                                                 "output_one_step",
                                                 "output_answer_only",
                                                 "output_no_consequence",
                                                 "output_no_adjust",
                                                 "output_no_cause_consequence",
                                                 "constraint_header",
                                                 "constraint_rule",
                                                 "demos_header",
                                                 "replanning_query",
                                                 "repair",
                                                 "offline_planner",
                                                 "innermono",
                                                 "innermono_scene",
                                                 "progprompt",
                                                 "progprompt_assert",
                                                 "cape",
                                                 "cape_errors",
                                                 "cape_error",
                                                 "tot_propose",
                                                 "tot_vote",
                                                 "step_failed",
                                                 "plan_finished"};
  return names;
}

std::string default_prompts_dir() {
  if (const char* env = std::getenv("T2R_PROMPTS_DIR"); env && *env) return env;
  return T2R_DEFAULT_PROMPTS_DIR;
}

namespace {

bool read_file(const std::filesystem::path& p, std::string& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

std::string trim_end(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

domain::Expected<PromptLibrary> PromptLibrary::load(const std::string& dir_arg) {
  PromptLibrary lib;
  lib.m_dir = dir_arg.empty() ? default_prompts_dir() : dir_arg;
  domain::Diagnostics ds;
  std::filesystem::path dir(lib.m_dir);
  for (const auto& name : template_names()) {
    std::string text;
    auto path = dir / (name + ".txt");
    if (!read_file(path, text)) {
      ds.error("E720", fmt::format("prompt template '{}' cannot be read", path.string()))
          .note("set --prompts DIR or T2R_PROMPTS_DIR to a directory holding the templates (tasks/prompts/)");
      continue;
    }
    lib.m_templates.emplace(name, trim_end(std::move(text)));
  }
  std::error_code ec;
  std::vector<std::filesystem::path> demo_files;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "demos", ec)) {
    if (entry.path().extension() == ".txt") demo_files.push_back(entry.path());
  }
  std::sort(demo_files.begin(), demo_files.end());
  for (const auto& p : demo_files) {
    std::string text;
    if (!read_file(p, text)) {
      ds.error("E720", fmt::format("case demonstration '{}' cannot be read", p.string()));
      continue;
    }
    lib.m_demos.push_back({p.stem().string(), trim_end(std::move(text))});
  }
  if (ds.has_errors()) return ds;
  return lib;
}

const std::string& PromptLibrary::get(std::string_view name) const {
  auto it = m_templates.find(name);
  static const std::string empty;
  return it == m_templates.end() ? empty : it->second;
}

std::string fill(std::string_view tmpl, const Values& values) {
  std::string out;
  out.reserve(tmpl.size() + 256);
  std::size_t i = 0;
  while (i < tmpl.size()) {
    std::size_t open = tmpl.find("{{", i);
    if (open == std::string_view::npos) {
      out.append(tmpl.substr(i));
      break;
    }
    std::size_t close = tmpl.find("}}", open + 2);
    if (close == std::string_view::npos) {
      out.append(tmpl.substr(i));
      break;
    }
    out.append(tmpl.substr(i, open - i));
    std::string_view key = tmpl.substr(open + 2, close - open - 2);
    auto it = std::find_if(values.begin(), values.end(), [&](const auto& kv) { return kv.first == key; });
    if (it == values.end()) {
      out.append(tmpl.substr(open, close + 2 - open));
    } else {
      out.append(it->second);
    }
    i = close + 2;
  }
  return out;
}

std::vector<std::string> unfilled_placeholders(std::string_view tmpl, const Values& values) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while ((i = tmpl.find("{{", i)) != std::string_view::npos) {
    std::size_t close = tmpl.find("}}", i + 2);
    if (close == std::string_view::npos) break;
    std::string key(tmpl.substr(i + 2, close - i - 2));
    if (std::none_of(values.begin(), values.end(), [&](const auto& kv) { return kv.first == key; })) out.push_back(key);
    i = close + 2;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------- re-planning

namespace {

struct VariantName {
  Variant v;
  const char* name;
};
constexpr VariantName variant_table[] = {
    {Variant::Full, "full"},
    {Variant::NoProblem, "no-problem"},
    {Variant::NoConstraint, "no-constraint"},
    {Variant::NoDemos, "no-demos"},
    {Variant::OneStep, "one-step"},
    {Variant::AnswerOnly, "answer-only"},
    {Variant::NoConsequence, "no-consequence"},
    {Variant::NoAdjust, "no-adjust"},
    {Variant::NoCauseConsequence, "no-cause-consequence"},
};

const char* format_template(ReplyFormat f) {
  switch (f) {
    case ReplyFormat::OneStep: return "output_one_step";
    case ReplyFormat::AnswerOnly: return "output_answer_only";
    case ReplyFormat::NoConsequence: return "output_no_consequence";
    case ReplyFormat::NoAdjust: return "output_no_adjust";
    case ReplyFormat::NoCauseConsequence: return "output_no_cause_consequence";
    default: return "output_three_hop";
  }
}

bool starts(std::string_view line, std::string_view p) { return line.substr(0, p.size()) == p; }

std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> out;
  std::size_t b = 0;
  while (b <= text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string_view::npos) e = text.size();
    out.emplace_back(text.substr(b, e - b));
    b = e + 1;
  }
  return out;
}

}  // namespace

std::optional<Variant> parse_variant(std::string_view name) {
  if (name == "text2reaction" || name == "ours") return Variant::Full;
  for (const auto& v : variant_table) {
    if (name == v.name) return v.v;
  }
  return std::nullopt;
}

const char* to_string(Variant v) {
  for (const auto& e : variant_table) {
    if (e.v == v) return e.name;
  }
  return "?";
}

const std::vector<std::string>& variant_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& v : variant_table) n.emplace_back(v.name);
    return n;
  }();
  return names;
}

ReplyFormat reply_format(Variant v) {
  switch (v) {
    case Variant::OneStep: return ReplyFormat::OneStep;
    case Variant::AnswerOnly: return ReplyFormat::AnswerOnly;
    case Variant::NoConsequence: return ReplyFormat::NoConsequence;
    case Variant::NoAdjust: return ReplyFormat::NoAdjust;
    case Variant::NoCauseConsequence: return ReplyFormat::NoCauseConsequence;
    default: return ReplyFormat::ThreeHop;
  }
}

std::string render_actions(const GroundedTask& task, const std::vector<ActionCall>& calls) {
  if (calls.empty()) return "(none)";
  std::string s;
  for (std::size_t i = 0; i < calls.size(); ++i) {
    if (i) s += ", ";
    s += engine::call_name(task, calls[i]);
  }
  return s;
}

std::string render_process(const GroundedTask& task, const std::vector<engine::ExecutedStep>& steps,
                           const std::vector<std::pair<std::size_t, std::string>>& changes) {
  std::vector<std::string> items;
  std::size_t c = 0;
  auto changes_before = [&](std::size_t i) {
    for (; c < changes.size() && changes[c].first <= i; ++c) items.push_back("[change: " + changes[c].second + "]");
  };
  for (std::size_t i = 0; i < steps.size(); ++i) {
    changes_before(i);
    std::string s = engine::call_name(task, steps[i].call);
    if (!steps[i].succeeded) s += steps[i].reason.empty() ? " (failed)" : " (failed: " + steps[i].reason + ")";
    items.push_back(std::move(s));
  }
  changes_before(steps.size());
  return items.empty() ? "(none)" : fmt::format("{}", fmt::join(items, ", "));
}

std::string failure_feedback(const PromptLibrary& lib, const GroundedTask& task, const engine::ExecutedStep& step) {
  return fill(lib.get("step_failed"), {{"action", engine::call_name(task, step.call)}, {"reason", step.reason}});
}

std::string render_demonstration(std::string_view demo, ReplyFormat format) {
  std::vector<std::string> lines = lines_of(demo);
  std::vector<std::string> out;
  std::size_t last_step = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (starts(lines[i], "Step ")) last_step = i;
  }
  std::vector<std::string> causes, consequences;
  std::string final_line;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    bool step = starts(l, "Step "), cause = starts(l, "Cause:"), cons = starts(l, "Consequence:"),
         plan = starts(l, "Plan:"), fin = starts(l, "Final Plan:");
    bool reasoning = step || cause || cons || plan;
    switch (format) {
      case ReplyFormat::NoConsequence:
        if (!cons) out.push_back(l);
        break;
      case ReplyFormat::NoCauseConsequence:
        if (!cause && !cons) out.push_back(l);
        break;
      case ReplyFormat::NoAdjust:
        if (!(plan && i < last_step)) out.push_back(l);
        break;
      case ReplyFormat::AnswerOnly:
        if (!reasoning) out.push_back(l);
        break;
      case ReplyFormat::OneStep:
        if (cause) causes.push_back(l.substr(7));
        if (cons) consequences.push_back(l.substr(13));
        if (fin) final_line = l;
        if (!reasoning && !fin) out.push_back(l);
        break;
      default: out.push_back(l); break;
    }
  }
  if (format == ReplyFormat::OneStep) {
    out.push_back("Step 1:");
    out.push_back("Cause: " + fmt::format("{}", fmt::join(causes, " ")));
    out.push_back("Consequence: " + fmt::format("{}", fmt::join(consequences, " ")));
    if (!final_line.empty()) {
      out.push_back("Plan: " + final_line.substr(12));
      out.push_back(final_line);
    }
  }
  return fmt::format("{}", fmt::join(out, "\n"));
}

namespace {

std::string constraint_text(const GroundedTask& task) {
  return translators::render_constraint_statement(task.domain(), &task.task());
}

}  // namespace

ChatRequest build_replanning_request(const PromptLibrary& lib, const ReplanningInput& in, Variant variant) {
  ReplyFormat format = reply_format(variant);
  std::string system;
  if (variant != Variant::NoProblem) system = lib.get("problem_statement") + "\n\n";
  // Without C the format must not point the model at a Constraint Statement it does not get.
  std::string rule = variant == Variant::NoConstraint ? "" : lib.get("constraint_rule") + " ";
  system += fill(lib.get(format_template(format)), {{"constraint_rule", rule}});
  std::string user;
  if (variant != Variant::NoConstraint) {
    user += fill(lib.get("constraint_header"), {{"constraint_statement", trim_end(constraint_text(in.task))}});
    user += "\n\n";
  }
  if (variant != Variant::NoDemos && !lib.demos().empty()) {
    std::string demos;
    for (std::size_t i = 0; i < lib.demos().size(); ++i) {
      demos += fmt::format("\nExample {}:\n{}\n", i + 1, render_demonstration(lib.demos()[i].text, format));
    }
    user += fill(lib.get("demos_header"), {{"demonstrations", demos}});
    user += "\n\n";
  }
  user += fill(lib.get("replanning_query"), {{"task", in.task.task().directive()},
                                             {"process", render_process(in.task, in.history, in.earlier_changes)},
                                             {"change", in.change_text.empty() ? "(none)" : in.change_text},
                                             {"plan", render_actions(in.task, in.plan)}});
  ChatRequest req;
  req.messages = {{"system", std::move(system)}, {"user", std::move(user)}};
  return req;
}

ChatRequest build_repair_request(const PromptLibrary& lib, const ChatRequest& previous, const std::string& reply,
                                 const std::string& verdict) {
  ChatRequest req = previous;
  req.messages.push_back({"assistant", reply});
  req.messages.push_back({"user", fill(lib.get("repair"), {{"verdict", verdict}})});
  return req;
}

std::string render_messages(const ChatRequest& request) {
  std::string s;
  for (std::size_t i = 0; i < request.messages.size(); ++i) {
    if (i) s += "\n\n";
    s += "[" + request.messages[i].role + "]\n" + request.messages[i].content;
  }
  return s;
}

// ---------------------------------------------------------------------------------------------- off-planner

std::string function_name(const std::string& directive) {
  std::string s;
  for (char c : directive) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      s.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    } else if (!s.empty() && s.back() != '_') {
      s.push_back('_');
    }
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "task_" + s;
  return s;
}

namespace {

Values program_values(const GroundedTask& task) {
  const auto& t = task.task();
  std::vector<std::string> ops, objects, typed, init;
  for (const auto& s : task.domain().schemas()) {
    std::string n = s.name;
    for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    ops.push_back(n);
  }
  for (const auto& o : t.objects()) {
    objects.push_back("'" + o.name + "'");
    typed.push_back(fmt::format("{} ({})", o.name, task.domain().type(o.type).name));
  }
  for (const auto& a : t.init()) init.push_back(t.to_string(a));
  std::string directive = t.directive().empty() ? t.name() : t.directive();
  return {{"operations", fmt::format("{}", fmt::join(ops, ", "))},
          {"objects", fmt::format("{}", fmt::join(objects, ", "))},
          {"typed_objects", fmt::format("{}", fmt::join(typed, ", "))},
          {"initial_state", fmt::format("{}", fmt::join(init, ", "))},
          {"task", directive},
          {"function", function_name(directive)}};
}

}  // namespace

ChatRequest build_offline_request(const PromptLibrary& lib, const GroundedTask& task) {
  ChatRequest req;
  req.messages = {{"user", fill(lib.get("offline_planner"), program_values(task))}};
  return req;
}

// ---------------------------------------------------------------------------------------------- prior methods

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
  req.messages = {{"user", fill(lib.get("progprompt"), program_values(task))}};
  return req;
}

ChatRequest build_assert_request(const PromptLibrary& lib, const GroundedTask& task, const State& state,
                                 const std::string& condition_text) {
  ChatRequest req;
  req.messages = {{"user", fill(lib.get("progprompt_assert"),
                                {{"scene", describe_scene(task, state)}, {"condition", condition_text}})}};
  return req;
}

namespace {

std::string strip(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (std::isspace(static_cast<unsigned char>(s[b])) || s[b] == '\'' || s[b] == '"')) ++b;
  while (e > b && (std::isspace(static_cast<unsigned char>(s[e - 1])) || s[e - 1] == '\'' || s[e - 1] == '"')) --e;
  return std::string(s.substr(b, e - b));
}

// `not closed(Fridge)`, `handempty`, `'fridge' is 'closed'`; false when a name is unknown.
bool parse_literal(std::string_view text, const domain::Task& task, domain::GroundLiteral& out, std::string& why) {
  std::string t = strip(text);
  bool negated = false;
  if (domain::to_lower(t).rfind("not ", 0) == 0) {
    negated = true;
    t = strip(t.substr(4));
  }
  std::string pred;
  std::vector<std::string> args;
  std::size_t is = domain::to_lower(t).find(" is ");
  std::size_t paren = t.find('(');
  if (paren == std::string::npos && is != std::string::npos) {
    args.push_back(strip(t.substr(0, is)));
    pred = strip(t.substr(is + 4));
    if (domain::to_lower(pred).rfind("not ", 0) == 0) {
      negated = !negated;
      pred = strip(pred.substr(4));
    }
  } else if (paren != std::string::npos) {
    pred = strip(t.substr(0, paren));
    std::size_t close = t.rfind(')');
    std::string inner = t.substr(paren + 1, close == std::string::npos ? std::string::npos : close - paren - 1);
    std::stringstream ss(inner);
    for (std::string a; std::getline(ss, a, ',');) {
      if (!strip(a).empty()) args.push_back(strip(a));
    }
  } else {
    pred = t;
  }
  domain::PredicateId p = task.domain().find_predicate(pred);
  if (!p.valid()) {
    why = fmt::format("unknown predicate '{}'", pred);
    return false;
  }
  out.negated = negated;
  out.atom.predicate = p;
  out.atom.args.clear();
  for (const auto& a : args) {
    domain::ObjectId o = task.find_object(a);
    if (!o.valid()) {
      why = fmt::format("unknown object '{}'", a);
      return false;
    }
    out.atom.args.push_back(o);
  }
  if (out.atom.args.size() != task.domain().predicate(p).params.size()) {
    why = fmt::format("'{}' takes {} arguments", task.domain().predicate(p).name,
                      task.domain().predicate(p).params.size());
    return false;
  }
  return true;
}

}  // namespace

bool parse_ground_literal(std::string_view text, const domain::Task& task, domain::GroundLiteral& out,
                          std::string& why) {
  return parse_literal(text, task, out, why);
}

domain::Expected<Program> parse_program(const domain::SourceFilePtr& reply, const domain::Task& task) {
  Program prog;
  domain::Diagnostics ds;
  const std::string& text = reply->text();
  std::size_t b = 0;
  while (b <= text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    std::size_t s = b;
    while (s < e && std::isspace(static_cast<unsigned char>(text[s]))) ++s;
    std::string_view line(text.data() + s, e - s);
    auto here = [&](std::size_t from, std::size_t to) {
      return domain::SourceRange{reply, static_cast<std::uint32_t>(from), static_cast<std::uint32_t>(to)};
    };
    std::string low = domain::to_lower(std::string(line));
    bool skip = line.empty() || line[0] == '#' || low.rfind("def ", 0) == 0 || low.rfind("```", 0) == 0 ||
                low.rfind("from ", 0) == 0 || low.rfind("import ", 0) == 0 || low.rfind("objects", 0) == 0;
    if (!skip && low.rfind("assert", 0) == 0) {
      std::size_t open = line.find('('), close = line.rfind(')');
      ProgramStatement st;
      st.kind = ProgramStatement::Kind::Assert;
      st.text = std::string(line);
      st.range = here(s, e);
      bool ok = open != std::string_view::npos && close != std::string_view::npos && close > open;
      std::string why = "expected assert(<fact>)";
      if (ok) {
        std::string inner(line.substr(open + 1, close - open - 1));
        std::size_t pos = 0;
        while (ok) {
          std::size_t and_pos = domain::to_lower(inner).find(" and ", pos);
          std::string part = inner.substr(pos, and_pos == std::string::npos ? std::string::npos : and_pos - pos);
          domain::GroundLiteral lit;
          ok = parse_literal(part, task, lit, why);
          if (ok) st.condition.push_back(std::move(lit));
          if (and_pos == std::string::npos) break;
          pos = and_pos + 5;
        }
      }
      if (ok) {
        prog.statements.push_back(std::move(st));
      } else {
        ds.warning("W320", fmt::format("skipped '{}': {}", line, why), here(s, e));
      }
    } else if (!skip && low.rfind("else", 0) == 0) {
      std::size_t colon = line.find(':');
      std::size_t from = s + (colon == std::string_view::npos ? 4 : colon + 1);
      translators::PlanText pt =
          translators::read_reply_steps(reply, static_cast<std::uint32_t>(from), static_cast<std::uint32_t>(e), task);
      domain::Diagnostics step_ds;
      translators::Plan p = translators::resolve_plan_partially(pt, task, step_ds);
      if (!prog.statements.empty() && prog.statements.back().kind == ProgramStatement::Kind::Assert &&
          !p.steps.empty()) {
        prog.statements.back().has_recovery = true;
        prog.statements.back().action = {p.steps[0].schema, p.steps[0].args};
      } else {
        ds.warning("W320", fmt::format("skipped '{}': not a recovery step of an assert", line), here(s, e));
      }
    } else if (!skip) {
      translators::PlanText pt =
          translators::read_reply_steps(reply, static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(e), task);
      for (const auto& step : pt.steps) {
        translators::PlanText one{reply, {step}};
        auto p = translators::resolve_plan(one, task);
        if (!p) {
          auto& w = ds.warning("W320", fmt::format("skipped '{}': it cannot be executed", line), here(s, e));
          for (const auto& d : p.diagnostics()) w.note(d.message, d.range);
          continue;
        }
        ProgramStatement st;
        st.kind = ProgramStatement::Kind::Action;
        st.action = {p->steps[0].schema, p->steps[0].args};
        st.text = std::string(line);
        st.range = step.range;
        prog.statements.push_back(std::move(st));
      }
    }
    b = e + 1;
  }
  if (prog.statements.empty()) {
    ds.error("E320", "the reply holds no plan program: no action or assert line",
             domain::SourceRange{reply, 0, static_cast<std::uint32_t>(std::min<std::size_t>(text.size(), 80))});
    return ds;
  }
  return domain::Expected<Program>(std::move(prog), std::move(ds));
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
