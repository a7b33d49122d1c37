#include "t2r/llm/mistakes_backend.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "t2r/domain/names.hpp"
#include "t2r/llm/error_codes.hpp"
#include "t2r/llm/oracle_knowledge.hpp"
#include "t2r/llm/oracle_reading.hpp"

namespace t2r::llm {

namespace fs = std::filesystem;

const char* to_string(MistakeKind k) {
  switch (k) {
    case MistakeKind::UnknownObject: return "unknown_object";
    case MistakeKind::UndeclaredOperation: return "undeclared_operation";
    case MistakeKind::DroppedStep: return "dropped_step";
    case MistakeKind::SwappedSteps: return "swapped_steps";
    case MistakeKind::IgnoredChange: return "ignored_change";
    case MistakeKind::BrokenFormat: return "broken_format";
  }
  return "?";
}

domain::Expected<MistakesProfile> load_mistakes_profile(const std::string& name_or_path) {
  domain::Diagnostics ds;
  fs::path path = name_or_path;
  std::error_code ec;
  if (!fs::exists(path, ec)) path = fs::path(default_tasks_dir()) / "mistakes" / (name_or_path + ".json");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ds.error(codes::bad_mistakes,
             fmt::format("mistakes profile '{}' cannot be read (tried {})", name_or_path, path.string()))
        .note("the shipped profiles are in tasks/mistakes/: mild, harsh");
    return ds;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  auto j = nlohmann::json::parse(ss.str(), nullptr, false);
  auto bad = [&](const std::string& why) {
    ds.error(codes::bad_mistakes, fmt::format("{}: not a mistakes profile: {}", path.string(), why));
    return ds;
  };
  if (j.is_discarded() || !j.is_object()) return bad("the file is not a JSON object");
  if (!j.contains("rates") || !j["rates"].is_object()) return bad("it has no \"rates\" object");
  MistakesProfile p;
  p.path = path.string();
  p.name = j.value("profile", path.stem().string());
  for (const auto& [key, value] : j["rates"].items()) {
    std::size_t k = 0;
    while (k < mistake_kinds && key != to_string(static_cast<MistakeKind>(k))) ++k;
    if (k == mistake_kinds) return bad(fmt::format("unknown kind of mistake \"{}\"", key));
    if (!value.is_number() || value.get<double>() < 0 || value.get<double>() > 1)
      return bad(fmt::format("the rate of \"{}\" is not a number from 0 to 1", key));
    p.rates[k] = value.get<double>();
  }
  return p;
}

namespace {

// splitmix64: a small generator whose stream is the same on every platform.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : m_state(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(next() % n) : 0; }

 private:
  std::uint64_t m_state;
};

std::uint64_t fnv(std::string_view s, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

// A call as written, "Pick(Apple, CounterTop)" or "pick('Apple', 'CounterTop')".
struct Call {
  std::string op;
  std::vector<std::string> args;  // as written, quotes included
  bool ok = false;
};
Call read_call(const std::string& text) {
  Call c;
  std::size_t open = text.find('('), close = text.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return c;
  c.op = trim(text.substr(0, open));
  std::stringstream ss(text.substr(open + 1, close - open - 1));
  for (std::string a; std::getline(ss, a, ',');)
    if (!trim(a).empty()) c.args.push_back(trim(a));
  c.ok = !c.op.empty();
  return c;
}
std::string write_call(const Call& c) {
  std::string s = c.op + "(";
  for (std::size_t i = 0; i < c.args.size(); ++i) s += (i ? ", " : "") + c.args[i];
  return s + ")";
}

// Where the reply's plan is: the Final Plan line, a program's call lines, or a one-action answer.
struct PlanSite {
  enum class Kind { None, FinalPlan, Program, Action } kind = Kind::None;
  std::vector<std::string> lines;
  std::size_t final_line = 0;              // FinalPlan: its line
  std::vector<std::size_t> program_lines;  // Program: the call lines
  std::vector<std::string> steps;          // the steps as written
  std::string indent = "    ";
};

PlanSite find_plan(const std::string& reply) {
  PlanSite s;
  s.lines = lines_of(reply);
  for (std::size_t i = s.lines.size(); i-- > 0;) {
    if (s.lines[i].rfind("Final Plan:", 0) == 0) {
      s.kind = PlanSite::Kind::FinalPlan;
      s.final_line = i;
      s.steps = split_items(s.lines[i].substr(11));
      return s;
    }
  }
  bool program = false;
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    std::string t = trim(s.lines[i]);
    if (t.rfind("def ", 0) == 0) program = true;
    if (!program || t.empty() || t[0] == '#' || t.rfind("def ", 0) == 0 || t.rfind("assert", 0) == 0 ||
        t.rfind("else", 0) == 0 || !read_call(t).ok)
      continue;
    s.program_lines.push_back(i);
    s.steps.push_back(t);
  }
  if (program) {
    s.kind = PlanSite::Kind::Program;
    return s;
  }
  std::string t = trim(reply);
  if (read_call(t).ok && t.find('\n') == std::string::npos) {
    s.kind = PlanSite::Kind::Action;
    s.steps = {t};
  }
  return s;
}

// The operations the prompt declares, each with its declaration line ("Pickable(Pick, Put)").
std::vector<std::pair<std::string, std::size_t>> declared_operations(const std::string& prompt) {
  std::vector<std::pair<std::string, std::size_t>> out;
  auto ls = lines_of(prompt);
  bool in_ops = false;
  for (std::size_t i = 0; i < ls.size(); ++i) {
    std::string t = trim(ls[i]);
    if (t == "Operation declarations:") {
      in_ops = true;
      continue;
    }
    if (in_ops) {
      Call c = read_call(t);
      if (!c.ok) {
        in_ops = false;
        continue;
      }
      for (const auto& op : c.args) out.emplace_back(op, i);
    }
    if (t.rfind("from actions import ", 0) == 0) {
      std::stringstream ss(t.substr(20));
      std::size_t k = 0;
      for (std::string op; std::getline(ss, op, ',');) out.emplace_back(trim(op), 100000 + k++);
    }
  }
  return out;
}

bool same_name(const std::string& a, const std::string& b) { return domain::to_lower(a) == domain::to_lower(b); }

// The draws of one reply: each kind draws once, in a fixed order, whether or not it can be made, so that the draws of
// one kind do not depend on another's.
class ReplyDraws {
 public:
  ReplyDraws(std::uint64_t seed, const MistakesProfile& profile, MistakeCounts& counts)
      : m_draws(seed), m_profile(profile), m_counts(counts) {}
  // Whether mistake `k` is made in this reply (`possible`: it can be).
  bool make(MistakeKind k, bool possible) {
    double u = m_draws.uniform();
    std::size_t i = static_cast<std::size_t>(k);
    if (!possible) return false;
    ++m_counts.possible[i];
    if (u >= m_profile.rates[i]) return false;
    ++m_counts.made[i];
    return true;
  }
  std::size_t below(std::size_t n) { return m_draws.below(n); }

 private:
  Draws m_draws;
  const MistakesProfile& m_profile;
  MistakeCounts& m_counts;
};

// An argument of one of `with_args` (steps with arguments) replaced by an object no task has.
void invent_object(std::vector<std::string>& steps, const std::vector<std::size_t>& with_args, ReplyDraws& draws) {
  static const char* invented[] = {"Colander", "Blender", "Thermos", "Wok"};
  std::size_t i = with_args[draws.below(with_args.size())];
  Call c = read_call(steps[i]);
  std::string& arg = c.args[draws.below(c.args.size())];
  std::string name = invented[draws.below(4)];
  bool quoted = !arg.empty() && (arg.front() == '\'' || arg.front() == '"');
  arg = quoted ? std::string(1, arg.front()) + name + arg.front() : name;
  steps[i] = write_call(c);
}

// The operation of one of `calls` replaced by another the prompt declares, on another declaration line; false when
// there is none.
bool swap_operation(std::vector<std::string>& steps, const std::vector<std::size_t>& calls,
                    const std::vector<std::pair<std::string, std::size_t>>& ops, ReplyDraws& draws) {
  std::size_t i = calls[draws.below(calls.size())];
  Call c = read_call(steps[i]);
  std::size_t own_line = static_cast<std::size_t>(-1);
  for (const auto& [op, line] : ops)
    if (same_name(op, c.op)) own_line = line;
  std::vector<std::string> others;
  for (const auto& [op, line] : ops)
    if (line != own_line && !same_name(op, c.op)) others.push_back(op);
  if (others.empty()) return false;
  c.op = others[draws.below(others.size())];
  steps[i] = write_call(c);
  return true;
}

// The answer stopped before its plan: reasoning without a plan line, a program without its body, no action.
std::string broken_reply(const PlanSite& site) {
  std::string out;
  for (std::size_t i = 0; i < site.lines.size(); ++i) {
    const std::string& l = site.lines[i];
    if (site.kind == PlanSite::Kind::FinalPlan && (l.rfind("Final Plan:", 0) == 0 || l.rfind("Plan:", 0) == 0))
      continue;
    if (site.kind == PlanSite::Kind::Program && trim(l).rfind("def ", 0) != 0) continue;
    out += l + "\n";
  }
  if (site.kind == PlanSite::Kind::Action || site.kind == PlanSite::Kind::None || trim(out).empty())
    out = "Let me think about what the robot should do next.\n";
  return out;
}

// The reply with its plan's steps replaced by `steps`, written where and as the plan was.
std::string rewritten_reply(PlanSite site, const std::vector<std::string>& steps, const std::string& reply) {
  std::string out;
  switch (site.kind) {
    case PlanSite::Kind::FinalPlan: {
      std::string line;
      for (std::size_t i = 0; i < steps.size(); ++i) line += (i ? ", " : "") + steps[i];
      site.lines[site.final_line] = "Final Plan: " + (steps.empty() ? std::string("[]") : line);
      for (const auto& l : site.lines) out += l + "\n";
      break;
    }
    case PlanSite::Kind::Program: {
      // The call lines are replaced in order; what was dropped leaves its line out.
      std::size_t next = 0;
      for (std::size_t i = 0; i < site.lines.size(); ++i) {
        bool call_line = std::find(site.program_lines.begin(), site.program_lines.end(), i) != site.program_lines.end();
        if (!call_line) {
          out += site.lines[i] + "\n";
          continue;
        }
        if (next < steps.size()) out += site.indent + steps[next++] + "\n";
      }
      break;
    }
    case PlanSite::Kind::Action: out = steps.empty() ? reply : steps.front(); break;
    case PlanSite::Kind::None: out = reply; break;
  }
  if (!out.empty() && reply.back() != '\n' && out.back() == '\n') out.pop_back();
  return out;
}

}  // namespace

MistakesBackend::MistakesBackend(std::shared_ptr<LlmBackend> inner, MistakesProfile profile, std::uint64_t seed)
    : m_inner(std::move(inner)), m_profile(std::move(profile)), m_seed(seed) {}

std::string MistakesBackend::describe() const {
  return fmt::format("oracle+mistakes({}, seed {}) over {}", m_profile.name, m_seed, m_inner->describe());
}

CacheScope MistakesBackend::cache_scope() const {
  CacheScope s = m_inner->cache_scope();
  s.kind += fmt::format("+mistakes({},{})", m_profile.name, m_seed);
  return s;
}

MistakeCounts MistakesBackend::counts() const {
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_counts;
}

ChatResult MistakesBackend::complete(const ChatRequest& request) {
  ChatResult r = m_inner->complete(request);
  if (!r.ok()) return r;
  MistakeCounts c;
  r.content = distort(request, r.content, c);
  std::lock_guard<std::mutex> lock(m_mutex);
  ++m_counts.replies;
  for (std::size_t k = 0; k < mistake_kinds; ++k) {
    m_counts.possible[k] += c.possible[k];
    m_counts.made[k] += c.made[k];
  }
  return r;
}

std::string MistakesBackend::distort(const ChatRequest& request, const std::string& reply,
                                     MistakeCounts& counts) const {
  std::string prompt;
  for (const auto& m : request.messages) prompt += m.role + "\n" + m.content + "\n";
  ReplyDraws draws(fnv(prompt, m_seed * 0x9E3779B97F4A7C15ull + 1469598103934665603ull), m_profile, counts);
  PlanSite site = find_plan(reply);
  std::vector<std::string> steps = site.steps;
  bool changed = false;
  // Ignored change: the Original Plan comes back as the final plan.
  PromptReading reading = read_prompt(request.messages);
  bool change_told = reading.purpose == PromptPurpose::OnPlanner && reading.original_plan && !reading.change.empty() &&
                     reading.change != "(none)";
  std::vector<std::string> original = change_told ? split_items(*reading.original_plan) : std::vector<std::string>{};
  if (draws.make(MistakeKind::IgnoredChange,
                 change_told && site.kind == PlanSite::Kind::FinalPlan && original != steps)) {
    steps = original;
    changed = true;
  }
  bool several = site.kind != PlanSite::Kind::Action;
  if (draws.make(MistakeKind::DroppedStep, several && !steps.empty())) {
    steps.erase(steps.begin() + static_cast<std::ptrdiff_t>(draws.below(steps.size())));
    changed = true;
  }
  if (draws.make(MistakeKind::SwappedSteps, several && steps.size() >= 2)) {
    std::size_t i = draws.below(steps.size() - 1);
    if (steps[i] != steps[i + 1]) {
      std::swap(steps[i], steps[i + 1]);
      changed = true;
    }
  }
  std::vector<std::size_t> with_args;
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (read_call(steps[i]).ok && !read_call(steps[i]).args.empty()) with_args.push_back(i);
  if (draws.make(MistakeKind::UnknownObject, !with_args.empty())) {
    invent_object(steps, with_args, draws);
    changed = true;
  }
  auto ops = declared_operations(prompt);
  std::vector<std::size_t> calls;
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (read_call(steps[i]).ok) calls.push_back(i);
  if (draws.make(MistakeKind::UndeclaredOperation, !calls.empty() && ops.size() >= 2))
    changed = swap_operation(steps, calls, ops, draws) || changed;
  if (draws.make(MistakeKind::BrokenFormat, site.kind != PlanSite::Kind::None || !trim(reply).empty()))
    return broken_reply(site);
  if (!changed) return reply;
  return rewritten_reply(std::move(site), steps, reply);
}

}  // namespace t2r::llm
