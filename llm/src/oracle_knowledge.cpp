#include "t2r/llm/oracle_knowledge.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "t2r/engine/grounding.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/program_reader.hpp"
#include "t2r/translators/reply_parser.hpp"
#include "t2r/translators/scene_json.hpp"

namespace t2r::llm {

namespace fs = std::filesystem;
using engine::ActionCall;
using engine::GroundedTask;
using engine::State;

std::string default_tasks_dir() {
  if (const char* env = std::getenv("T2R_TASKS_DIR"); env && *env) return env;
  return T2R_DEFAULT_TASKS_DIR;
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && (std::isspace(static_cast<unsigned char>(s.back())) || s.back() == '.')) s.remove_suffix(1);
  return s;
}

// The `domain NAME` line of a native task file.
std::optional<std::string> domain_name_of(const std::string& path) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string word, name;
    ls >> word;
    if (word == "domain" && (ls >> name)) return name;
  }
  return std::nullopt;
}

std::shared_ptr<const domain::Scene> scene_for(const fs::path& scene_path, const domain::Task& task) {
  std::error_code ec;
  if (!fs::exists(scene_path, ec)) return nullptr;
  auto src = translators::read_source(scene_path.string());
  if (!src) return nullptr;
  auto scene = translators::read_scene(src.value());
  if (!scene || translators::check_scene(scene.value(), task, src.value()).has_errors()) return nullptr;
  return std::make_shared<const domain::Scene>(std::move(scene.value()));
}

std::optional<KnownTask> load_known(const std::string& domain_path, const std::string& task_path,
                                    std::map<std::string, domain::DomainPtr>& domains) {
  auto it = domains.find(domain_path);
  if (it == domains.end()) {
    auto d = translators::load_domain(domain_path);
    it = domains.emplace(domain_path, d ? d.value() : nullptr).first;
  }
  if (!it->second) return std::nullopt;
  auto t = translators::load_task(task_path, it->second);
  if (!t) return std::nullopt;
  engine::GroundingOptions go;
  go.may_change = t.value()->interference_atoms();
  auto g = engine::ground(t.value(), go);
  if (!g) return std::nullopt;
  KnownTask k;
  k.path = task_path;
  k.task = t.value();
  k.grounded = std::make_shared<const GroundedTask>(std::move(g.value()));
  fs::path scenes = fs::path(domain_path).parent_path().parent_path() / "scenes";
  k.scene = scene_for(scenes / (k.task->domain().name() + ".json"), *k.task);
  return k;
}

// ------------------------------------------------------------------------------------------------ reading words

std::optional<ActionCall> read_call(std::string_view text, const GroundedTask& g) {
  auto parsed = translators::parse_reply(domain::make_source("step", "Final Plan: " + std::string(text)), g.task());
  if (!parsed || parsed->plan.steps.size() != 1) return std::nullopt;
  return ActionCall{parsed->plan.steps[0].schema, parsed->plan.steps[0].args};
}

std::vector<ActionCall> read_plan(std::string_view text, const GroundedTask& g) {
  std::vector<ActionCall> out;
  auto parsed = translators::parse_reply(domain::make_source("plan", std::string(text)), g.task());
  if (!parsed) return out;
  for (const auto& st : parsed->plan.steps) out.push_back({st.schema, st.args});
  return out;
}

std::optional<domain::GroundLiteral> read_literal(std::string_view text, const domain::Task& task) {
  domain::GroundLiteral l;
  std::string why;
  if (!translators::parse_ground_literal(trim(text), task, l, why)) return std::nullopt;
  return l;
}

// A CAPE error sentence read back through its template (`holding positive: I am not holding the {0}.`): the
// precondition that failed, as what is true now.
std::optional<domain::GroundLiteral> read_cape_error(std::string_view sentence, const std::string& templates,
                                                     const domain::Task& task) {
  std::string s(trim(sentence));
  std::istringstream lines(templates);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::istringstream head(line.substr(0, colon));
    std::string pred, polarity;
    head >> pred >> polarity;
    std::string pattern(trim(line.substr(colon + 1)));
    // Match the pattern's fixed pieces in order; each {i} / {literal} captures what lies between them.
    std::map<std::string, std::string> caps;
    std::size_t pi = 0, si = 0;
    bool ok = true;
    while (ok && pi < pattern.size()) {
      std::size_t open = pattern.find('{', pi);
      std::string fixed = pattern.substr(pi, open == std::string::npos ? std::string::npos : open - pi);
      if (s.compare(si, fixed.size(), fixed) != 0) {
        ok = false;
        break;
      }
      si += fixed.size();
      if (open == std::string::npos) {
        pi = pattern.size();
        break;
      }
      std::size_t close = pattern.find('}', open);
      std::string key = pattern.substr(open + 1, close - open - 1);
      pi = close + 1;
      std::size_t next = pattern.find('{', pi);
      std::string follow = pattern.substr(pi, next == std::string::npos ? std::string::npos : next - pi);
      std::size_t end = follow.empty() ? s.size() : s.find(follow, si);
      if (end == std::string::npos || end == si) {
        ok = false;
        break;
      }
      caps[key] = s.substr(si, end - si);
      si = end;
    }
    if (!ok || si != s.size()) continue;
    bool positive = polarity == "positive";
    if (auto lit = caps.find("literal"); lit != caps.end()) {
      auto l = read_literal(lit->second, task);
      if (!l) continue;
      if (positive) l->negated = !l->negated;  // "{literal} does not hold."
      return l;
    }
    std::string text = pred + "(";
    for (std::size_t i = 0; caps.count(std::to_string(i)); ++i) text += (i ? ", " : "") + caps[std::to_string(i)];
    auto l = read_literal(text + ")", task);
    if (!l) continue;
    l->negated = positive;  // a positive precondition that failed is false now
    return l;
  }
  return std::nullopt;
}

// What a failure reason says is true now: "A, B do(es) not hold" (each false), a motion reason ending in a fact
// ("...: Door1 is closed"), or a CAPE error sentence.
std::vector<domain::GroundLiteral> read_reason(std::string_view reason, const std::string& cape_templates,
                                               const domain::Task& task) {
  std::vector<domain::GroundLiteral> out;
  std::string_view r = trim(reason);
  for (std::string_view tail : {" does not hold", " do not hold"}) {
    std::size_t at = r.find(tail);
    if (at == std::string_view::npos) continue;
    std::string_view lits = r.substr(0, at);
    if (std::size_t colon = lits.rfind(": "); colon != std::string_view::npos) lits = lits.substr(colon + 2);
    for (const auto& item : split_items(lits)) {
      if (auto l = read_literal(item, task)) {
        l->negated = !l->negated;
        out.push_back(*l);
      }
    }
    return out;
  }
  if (auto l = read_cape_error(r, cape_templates, task)) return {*l};
  std::size_t colon = r.rfind(": ");
  if (auto l = read_literal(colon == std::string_view::npos ? r : r.substr(colon + 2), task)) out.push_back(*l);
  return out;
}

class Belief {
 public:
  Belief(const GroundedTask& g, State s) : m_g(g), m_state(std::move(s)) {}
  const State& state() const { return m_state; }

  void learn(const domain::GroundLiteral& l) {
    auto a = m_g.find_atom(l.atom);
    if (a.valid()) m_state.assign(a, !l.negated);
    m_g.evaluate_axioms(m_state);
  }
  // A step the robot carried out: its preconditions held (whatever the belief said), then its effects.
  void executed(const ActionCall& c) {
    auto id = m_g.find_action(c.schema, c.args, m_state);
    if (!id.valid()) return;
    const auto& a = m_g.action(id);
    for (auto p : a.pre_pos) m_state.set(p);
    for (auto p : a.pre_neg) m_state.assign(p, false);
    m_g.apply(a, m_state, m_state);
  }

 private:
  const GroundedTask& m_g;
  State m_state;
};

bool touches(const GroundedTask& g, const ActionCall& c, engine::AtomId atom) {
  auto id = g.find_action(c.schema, c.args);
  if (!id.valid()) return false;
  const auto& a = g.action(id);
  auto in = [atom](const std::vector<engine::AtomId>& v) { return std::binary_search(v.begin(), v.end(), atom); };
  if (in(a.add) || in(a.del)) return true;
  return std::any_of(a.conditional.begin(), a.conditional.end(),
                     [&](const auto& ce) { return in(ce.add) || in(ce.del); });
}

// A repair verdict about the oracle's own rejected plan: a literal false at step k (or at the end) whose atom no
// earlier step changes was false when the plan started, i.e. now.
void learn_from_verdict(const RepairRound& round, const GroundedTask& g, Belief& belief) {
  // The verdict numbers the steps of the plan as the verifier read it: the steps that name existing things.
  auto text = translators::extract_reply_plan(domain::make_source("reply", round.rejected_reply), g.task());
  if (!text) return;
  domain::Diagnostics unresolved;
  std::vector<ActionCall> plan;
  for (const auto& st : translators::resolve_plan_partially(text->plan, g.task(), unresolved).steps)
    plan.push_back({st.schema, st.args});
  std::istringstream lines(round.verdict);
  auto frame = [&](std::size_t before_step, const domain::GroundLiteral& now) {
    auto atom = g.find_atom(now.atom);
    if (!atom.valid()) return;
    for (std::size_t j = 0; j < before_step && j < plan.size(); ++j)
      if (touches(g, plan[j], atom)) return;
    belief.learn(now);
  };
  for (std::string line; std::getline(lines, line);) {
    std::size_t at = line.find("Plan failed to execute: step ");
    if (at != std::string::npos) {
      std::size_t k = std::strtoul(line.c_str() + at + 29, nullptr, 10);
      if (k == 0) continue;
      std::size_t needs = line.find("(it needs: ");
      if (needs != std::string::npos) {
        std::size_t close = needs + 1;
        for (int depth = 1; close < line.size() && depth > 0; ++close)
          depth += line[close] == '(' ? 1 : line[close] == ')' ? -1 : 0;
        std::string advice = line.substr(needs + 11, close - 1 - (needs + 11));
        std::size_t pos = 0;
        while ((pos = advice.find("set ", pos)) != std::string::npos) {
          std::size_t to = advice.find(" to ", pos);
          if (to == std::string::npos) break;
          std::size_t end = advice.find(", set ", to);
          std::string value(trim(advice.substr(to + 4, end == std::string::npos ? std::string::npos : end - to - 4)));
          if (auto l = read_literal(advice.substr(pos + 4, to - pos - 4), g.task())) {
            l->negated = value == "true";  // it needs to become `value`: it is the opposite now
            frame(k - 1, *l);
          }
          pos = to;
        }
        continue;
      }
      std::size_t carried = line.find("cannot be carried out: ");
      if (carried != std::string::npos)
        for (const auto& l : read_reason(line.substr(carried + 23), "", g.task())) frame(k - 1, l);
      continue;
    }
    at = line.find("Goal not satisfied after ");
    if (at != std::string::npos) {
      std::size_t colon = line.find(": ", at);
      if (colon == std::string::npos) continue;
      for (const auto& l : read_reason(line.substr(colon + 2), "", g.task())) frame(plan.size(), l);
    }
  }
}

// The interferences whose sentences the change text contains (in the order they appear), and the edits the text
// states outright ("X is now true."), applied to the belief; failure sentences are read as reasons.
// An interference of another task file read against the prompt's task `to`: its edits by name (each file numbers its
// objects in its own order); an edit naming an object or predicate `to` lacks is dropped, as the prompt cannot mean it.
domain::Interference in_task(const domain::Interference& i, const domain::Task& from, const domain::Task& to) {
  if (&from == &to) return i;
  domain::Interference out = i;
  out.edits.clear();
  for (const auto& e : i.edits) {
    domain::GroundLiteral l;
    l.negated = e.negated;
    l.atom.predicate = to.domain().find_predicate(from.domain().predicate(e.atom.predicate).name);
    bool known = l.atom.predicate.valid();
    for (const auto& a : e.atom.args) {
      l.atom.args.push_back(to.find_object(from.object(a).name));
      known = known && l.atom.args.back().valid();
    }
    if (known) out.edits.push_back(std::move(l));
  }
  return out;
}

std::vector<domain::Interference> read_change(std::string_view text, const std::vector<const KnownTask*>& sources,
                                              const std::string& cape_templates, const GroundedTask& g,
                                              Belief& belief) {
  std::vector<std::pair<std::size_t, domain::Interference>> found;
  std::string rest(text);
  for (const auto* k : sources) {
    for (const auto& i : k->task->interferences()) {
      if (i.sentence.empty()) continue;
      std::size_t at = rest.find(i.sentence);
      if (at == std::string::npos) continue;
      found.emplace_back(at, in_task(i, *k->task, g.task()));
      rest.replace(at, i.sentence.size(), std::string(i.sentence.size(), ' '));
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<domain::Interference> out;
  for (auto& [at, i] : found) {
    for (const auto& e : i.edits) belief.learn(e);
    out.push_back(std::move(i));
  }
  // What is left, sentence by sentence.
  std::size_t b = 0;
  while (b < rest.size()) {
    std::size_t e = rest.find(". ", b);
    std::string_view s = trim(std::string_view(rest).substr(b, e == std::string::npos ? std::string::npos : e - b));
    b = e == std::string::npos ? rest.size() : e + 2;
    if (s.empty() || s == "(none)") continue;
    bool stated = false;
    for (auto [suffix, negated] : {std::pair{" is now true", false}, std::pair{" is now false", true}}) {
      std::string_view sv(suffix);
      if (s.size() > sv.size() && s.substr(s.size() - sv.size()) == sv) {
        if (auto l = read_literal(s.substr(0, s.size() - sv.size()), g.task())) {
          l->negated = negated;
          belief.learn(*l);
          domain::Interference stated_change;
          stated_change.edits.push_back(*l);
          out.push_back(std::move(stated_change));
        }
        stated = true;
      }
    }
    if (stated) continue;
    std::size_t failed = s.find(" failed: ");
    if (failed != std::string_view::npos)
      for (const auto& l : read_reason(s.substr(failed + 9), cape_templates, g.task())) belief.learn(l);
  }
  return out;
}

// "(failed)" or "(failed: reason)" at the end of a step.
struct StepItem {
  std::string call;
  bool failed = false;
  std::string reason;
};
StepItem read_item(std::string_view item) {
  StepItem s;
  std::size_t at = item.rfind(" (failed");
  if (at == std::string_view::npos || item.back() != ')') {
    s.call = std::string(item);
    return s;
  }
  s.failed = true;
  s.call = std::string(item.substr(0, at));
  std::string_view tail = item.substr(at + 8, item.size() - at - 9);
  if (!tail.empty() && tail.front() == ':') s.reason = std::string(trim(tail.substr(1)));
  return s;
}

// The tasks the prompt may be about: those with its directive, narrowed to the ones whose objects it lists, then to
// the ones whose facts it states (several tasks share a directive). Empty when no task has the directive.
std::vector<const KnownTask*> tasks_meant(const std::vector<KnownTask>& tasks, const PromptReading& r) {
  std::vector<const KnownTask*> pick;
  for (const auto& t : tasks)
    if (!r.directive.empty() && t.task->directive() == r.directive) pick.push_back(&t);
  auto narrow = [&](auto fits) {
    std::vector<const KnownTask*> kept;
    for (const auto* t : pick)
      if (fits(*t)) kept.push_back(t);
    if (!kept.empty()) pick = std::move(kept);
  };
  if (!r.objects.empty()) {
    std::set<std::string> listed(r.objects.begin(), r.objects.end());
    narrow([&](const KnownTask& t) {
      std::set<std::string> names;
      for (const auto& o : t.task->objects()) names.insert(o.name);
      return names == listed;
    });
  }
  if (r.initial_facts) {
    narrow([&](const KnownTask& t) {
      std::set<std::string> facts;
      for (const auto& a : t.task->init()) facts.insert(t.task->to_string(a));
      auto items = split_items(*r.initial_facts);
      return facts == std::set<std::string>(items.begin(), items.end());
    });
  }
  return pick;
}

// The facts the prompt states, else the task's initial scene.
State stated_start(const PromptReading& r, const GroundedTask& g) {
  auto facts_of = [&](const std::string& text) {
    std::vector<domain::GroundAtom> atoms;
    for (const auto& item : split_items(text))
      if (auto l = read_literal(item, g.task()); l && !l->negated) atoms.push_back(l->atom);
    return g.state_from(atoms);
  };
  if (r.scene && (r.purpose == PromptPurpose::NextAction || r.purpose == PromptPurpose::AssertCheck))
    return facts_of(*r.scene);
  if (r.initial_facts) return facts_of(*r.initial_facts);
  return g.initial_state();
}

// The Process: executed steps happened, failed ones tell what did not hold, earlier changes where they happened.
void read_process(const std::string& process, const std::vector<const KnownTask*>& sources, const std::string& cape,
                  const GroundedTask& g, Belief& belief, std::vector<ActionCall>& history) {
  for (const auto& item : split_items(process)) {
    if (item.rfind("[change: ", 0) == 0 && item.back() == ']') {
      read_change(item.substr(9, item.size() - 10), sources, cape, g, belief);
      continue;
    }
    StepItem s = read_item(item);
    auto call = read_call(s.call, g);
    if (!call) continue;
    if (!s.failed) {
      belief.executed(*call);
      history.push_back(*call);
    } else {
      for (const auto& l : read_reason(s.reason, cape, g.task())) belief.learn(l);
    }
  }
}

// An assert prompt's question, "assert(a and b)" or "a and b", as its literals (those that can be read).
std::vector<domain::GroundLiteral> assert_question(std::string q, const GroundedTask& g) {
  std::vector<domain::GroundLiteral> out;
  if (q.rfind("assert(", 0) == 0 && q.back() == ')') q = q.substr(7, q.size() - 8);
  std::size_t pos = 0;
  while (true) {
    std::size_t and_pos = q.find(" and ", pos);
    if (auto l =
            read_literal(q.substr(pos, and_pos == std::string::npos ? std::string::npos : and_pos - pos), g.task()))
      out.push_back(*l);
    if (and_pos == std::string::npos) break;
    pos = and_pos + 5;
  }
  return out;
}

// Per predicate of g's domain: whether an interference of a known task of that domain edits it.
std::vector<bool> changed_by_people(const std::vector<KnownTask>& tasks, const GroundedTask& g) {
  std::vector<bool> out(g.domain().predicates().size(), false);
  for (const auto& t : tasks) {
    if (t.task->domain().name() != g.domain().name()) continue;
    for (const auto& i : t.task->interferences())
      for (const auto& e : i.edits) {
        auto p = g.domain().find_predicate(t.task->domain().predicate(e.atom.predicate).name);
        if (p.valid()) out[p.index()] = true;
      }
  }
  return out;
}

}  // namespace

domain::Expected<std::shared_ptr<const OracleKnowledge>> OracleKnowledge::load(
    const std::string& tasks_dir_arg, const std::vector<KnowledgeSource>& extra,
    const std::vector<domain::TaskPtr>& in_memory) {
  auto lib = PromptLibrary::load();
  if (!lib) return lib.diagnostics();
  auto k = std::make_shared<OracleKnowledge>();
  k->m_lib = std::move(lib.value());
  std::map<std::string, domain::DomainPtr> domains;
  std::set<std::string> seen;
  auto canonical = [](const std::string& p) {
    std::error_code ec;
    auto c = fs::weakly_canonical(p, ec);
    return ec ? p : c.string();
  };
  fs::path dir = tasks_dir_arg.empty() ? default_tasks_dir() : tasks_dir_arg;
  std::vector<std::string> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it->is_regular_file(ec) && it->path().extension() == ".task") files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) seen.insert(canonical(f));
  for (const auto& t : in_memory) {
    engine::GroundingOptions go;
    go.may_change = t->interference_atoms();
    auto g = engine::ground(t, go);
    if (!g) continue;
    KnownTask known;
    known.path = t->name();
    known.task = t;
    known.grounded = std::make_shared<const GroundedTask>(std::move(g.value()));
    k->m_tasks.push_back(std::move(known));
  }
  // A run's own tasks come first, unless they are shipped files: those keep their place, so that the same prompt
  // gets the same answer whichever suite is run.
  for (const auto& src : extra) {
    if (!seen.insert(canonical(src.task_path)).second) continue;
    if (auto t = load_known(src.domain_path, src.task_path, domains)) k->m_tasks.push_back(std::move(*t));
  }
  for (const auto& f : files) {
    auto name = domain_name_of(f);
    if (!name) continue;
    std::string domain_path = (dir / "domains" / (*name + ".t2r")).string();
    if (auto t = load_known(domain_path, f, domains)) k->m_tasks.push_back(std::move(*t));
  }
  return std::shared_ptr<const OracleKnowledge>(std::move(k));
}

Understanding OracleKnowledge::understand(const PromptReading& r) const {
  Understanding u;
  std::vector<const KnownTask*> pick = tasks_meant(m_tasks, r);
  if (pick.empty()) {
    u.problem = r.directive.empty() ? "the prompt names no task"
                                    : fmt::format("I do not know the task \"{}\" or its scene", r.directive);
    return u;
  }
  const KnownTask& k = *pick.front();
  const GroundedTask& g = *k.grounded;
  u.task = &k;
  PromptContext& c = u.context;
  c.purpose = r.purpose;
  c.format = r.format;
  c.task = &g;
  Belief belief(g, stated_start(r, g));
  const std::string& cape = m_lib.get("cape_errors");
  if (r.process) read_process(*r.process, pick, cape, g, belief, c.history);
  c.change_text = r.change == "(none)" ? std::string() : r.change;
  c.changes = read_change(c.change_text, pick, cape, g, belief);
  if (!r.error.empty())
    for (const auto& l : read_reason(r.error, cape, g.task())) belief.learn(l);
  for (const auto& round : r.repairs) learn_from_verdict(round, g, belief);
  if (r.original_plan) c.plan = read_plan("Final Plan: " + *r.original_plan, g);
  for (const auto& cand : r.candidates) c.candidates.push_back(read_plan(cand, g));
  if (r.purpose == PromptPurpose::AssertCheck) c.question = assert_question(r.question, g);
  c.changed_by_people = changed_by_people(m_tasks, g);
  c.depth = r.depth;
  c.candidate = r.candidate;
  c.state = belief.state();
  return u;
}

}  // namespace t2r::llm
