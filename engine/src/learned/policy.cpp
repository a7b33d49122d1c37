#include "t2r/engine/learned/policy.hpp"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

namespace t2r::engine {

namespace {

bool contains(const std::vector<AtomId>& sorted, AtomId a) {
  return std::binary_search(sorted.begin(), sorted.end(), a);
}

}  // namespace

std::vector<std::string> LearnedPolicy::features(const GroundedTask& task, const State& s, ActionId id) {
  const GroundAction& a = task.action(id);
  const auto& d = task.domain();
  const auto& t = task.task();
  const std::string& op = d.schema(a.schema).name;
  std::vector<std::string> f;
  f.push_back("op:" + op);
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    ObjectId o = a.args[i];
    f.push_back(fmt::format("{}|a{}|cat:{}", op, i, d.type(t.object(o).type).name));
    // How the argument appears in the goal.
    for (const auto& g : t.goal()) {
      for (std::size_t j = 0; j < g.atom.args.size(); ++j) {
        if (g.atom.args[j] != o) continue;
        bool sat = task.holds(g, s);
        f.push_back(fmt::format("{}|a{}|goal:{}{}@{}|{}", op, i, g.negated ? "not-" : "",
                                d.predicate(g.atom.predicate).name, j, sat ? "sat" : "unsat"));
      }
    }
    // How the argument appears in the state (fluent atoms only: static facts are the same in every state).
    for (AtomId at : s.true_atoms()) {
      const GroundAtom& ga = task.atom(at);
      for (std::size_t j = 0; j < ga.args.size(); ++j) {
        if (ga.args[j] == o) f.push_back(fmt::format("{}|a{}|state:{}@{}", op, i, d.predicate(ga.predicate).name, j));
      }
    }
  }
  // What the effects do to the goal.
  auto effect_features = [&](const std::vector<AtomId>& add, const std::vector<AtomId>& del, const char* tag) {
    for (const auto& g : t.goal()) {
      AtomId ga = task.find_atom(g.atom);
      if (!ga.valid()) continue;
      bool sat = task.holds(g, s);
      bool makes_true = contains(add, ga), makes_false = contains(del, ga);
      const std::string& pn = d.predicate(g.atom.predicate).name;
      if (!sat && ((makes_true && !g.negated) || (makes_false && g.negated)))
        f.push_back(fmt::format("{}|{}achieves:{}", op, tag, pn));
      if (sat && ((makes_false && !g.negated) || (makes_true && g.negated)))
        f.push_back(fmt::format("{}|{}destroys:{}", op, tag, pn));
    }
  };
  effect_features(a.add, a.del, "");
  for (const auto& ce : a.conditional) {
    bool fires = std::all_of(ce.pre_pos.begin(), ce.pre_pos.end(), [&](AtomId x) { return s.test(x); }) &&
                 std::none_of(ce.pre_neg.begin(), ce.pre_neg.end(), [&](AtomId x) { return s.test(x); });
    if (fires) effect_features(ce.add, ce.del, "cond-");
  }
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  return f;
}

double LearnedPolicy::score(const GroundedTask& task, const State& s, ActionId a) const {
  double total = 0;
  for (const auto& name : features(task, s, a)) {
    auto it = m_weights.find(name);
    if (it != m_weights.end()) total += it->second;
  }
  return total;
}

ActionId LearnedPolicy::choose(const GroundedTask& task, const State& s, const std::vector<State>& avoid) const {
  ActionId best = ActionId::none();
  double best_score = 0;
  for (ActionId a : task.applicable_actions(s)) {
    State next = task.successor(s, a);
    if (std::find(avoid.begin(), avoid.end(), next) != avoid.end()) continue;
    double sc = score(task, s, a);
    if (!best.valid() || sc > best_score) {
      best = a;
      best_score = sc;
    }
  }
  return best;
}

std::vector<ActionId> LearnedPolicy::rollout(const GroundedTask& task, const State& start,
                                             std::size_t max_steps) const {
  std::vector<ActionId> plan;
  std::vector<State> visited{start};
  State s = start;
  while (plan.size() < max_steps && !task.is_goal(s)) {
    ActionId a = choose(task, s, visited);
    if (!a.valid()) break;
    plan.push_back(a);
    s = task.successor(s, a);
    visited.push_back(s);
  }
  return plan;
}

LearnedPolicy LearnedPolicy::train(const std::vector<Demonstration>& demos, const TrainingOptions& options,
                                   TrainingReport* report) {
  // Averaged perceptron: w accumulates updates, u accumulates updates weighted by the step counter c, and the
  // averaged weights are w - u / c.
  std::unordered_map<std::string, double> w, u;
  double c = 1;
  std::size_t examples = 0, mistakes = 0;
  struct Decision {
    const GroundedTask* task;
    State state;
    ActionId expert;
    std::vector<ActionId> candidates;
  };
  std::vector<Decision> decisions;
  for (const auto& demo : demos) {
    State s = demo.start;
    for (ActionId a : demo.actions) {
      if (!demo.task->is_applicable(a, s)) break;  // a demonstration is trusted only while it executes
      decisions.push_back({demo.task, s, a, demo.task->applicable_actions(s)});
      s = demo.task->successor(s, a);
    }
  }
  examples = decisions.size();
  auto current_score = [&](const std::vector<std::string>& f) {
    double total = 0;
    for (const auto& name : f) {
      auto it = w.find(name);
      if (it != w.end()) total += it->second;
    }
    return total;
  };
  for (std::size_t epoch = 0; epoch < options.epochs; ++epoch) {
    mistakes = 0;
    for (const auto& dec : decisions) {
      // The strongest rival of the expert's choice; update unless the expert wins by a margin of 1, so that
      // features of situations the expert avoids get negative weight too.
      std::vector<std::string> expert_f = features(*dec.task, dec.state, dec.expert);
      double expert_score = current_score(expert_f);
      ActionId rival = ActionId::none();
      double rival_score = 0;
      std::vector<std::string> rival_f;
      for (ActionId a : dec.candidates) {
        if (a == dec.expert) continue;
        auto f = features(*dec.task, dec.state, a);
        double sc = current_score(f);
        if (!rival.valid() || sc > rival_score) {
          rival = a;
          rival_score = sc;
          rival_f = std::move(f);
        }
      }
      if (rival.valid() && rival_score >= expert_score) ++mistakes;
      if (rival.valid() && expert_score - rival_score < 1.0) {
        for (const auto& name : expert_f) {
          w[name] += 1;
          u[name] += c;
        }
        for (const auto& name : rival_f) {
          w[name] -= 1;
          u[name] -= c;
        }
      }
      c += 1;
    }
  }
  std::map<std::string, double> averaged;
  for (const auto& [name, value] : w) {
    double avg = value - u[name] / c;
    if (avg != 0) averaged.emplace(name, avg);
  }
  if (report) *report = TrainingReport{examples, mistakes, averaged.size()};
  return LearnedPolicy(std::move(averaged));
}

}  // namespace t2r::engine
