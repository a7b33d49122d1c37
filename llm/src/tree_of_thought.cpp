#include "text2reaction.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/llm/prior_methods.hpp"

namespace t2r::llm::detail {

using engine::EpisodeView;
using engine::Event;
using engine::EventKind;
using engine::Proposal;

namespace {

// Tree-of-Thought over the three-hop steps: b candidates per step, value votes, the best kept (breadth-first).
class TreeOfThought : public Text2Reaction {
 public:
  TreeOfThought(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib)
      : Text2Reaction(std::move(name), std::move(b), std::move(o), std::move(lib), Variant::Full, OfflinePlan::Llm,
                      true) {}

  Proposal react(const EpisodeView& view, const Event& event) override {
    if (event.kind == EventKind::Start || event.kind == EventKind::StepDone) return Text2Reaction::react(view, event);
    ChatRequest base = build_replanning_request(*m_lib, replanning_input(view, event), Variant::Full);
    Proposal p;
    std::vector<std::string> thoughts;
    std::string winner;
    for (std::size_t depth = 1; depth <= m_opt.tot_depth + 1; ++depth) {
      bool final_level = depth == m_opt.tot_depth + 1;
      std::vector<std::string> cands;
      for (std::size_t k = 0; k < std::max<std::size_t>(1, m_opt.tot_breadth); ++k) {
        ChatResult r = call(build_tot_propose_request(*m_lib, base, thoughts, final_level ? 0 : depth, k),
                            fmt::format("tot propose {}.{}", depth, k + 1), p);
        if (!r.ok()) {
          set_external_error(p, r);
          return p;
        }
        cands.push_back(r.content);
      }
      std::vector<std::size_t> votes(cands.size(), 0);
      for (std::size_t v = 0; v < m_opt.tot_votes; ++v) {
        ChatResult r =
            call(build_tot_vote_request(*m_lib, base, thoughts, cands), fmt::format("tot vote {}.{}", depth, v + 1), p);
        if (!r.ok()) continue;
        std::size_t pos = r.content.find_first_of("0123456789");
        if (pos == std::string::npos) continue;
        std::size_t n = static_cast<std::size_t>(std::stoul(r.content.substr(pos, 3)));
        if (n >= 1 && n <= votes.size()) ++votes[n - 1];
      }
      std::size_t best = static_cast<std::size_t>(std::max_element(votes.begin(), votes.end()) - votes.begin());
      if (final_level) {
        winner = cands[best];
      } else {
        thoughts.push_back(cands[best]);
      }
    }
    std::string reply = winner;
    ChatRequest req = base;
    if (!thoughts.empty())
      req.messages.push_back({"assistant", fmt::format("{}\n{}", fmt::join(thoughts, "\n"), winner)});
    for (std::size_t round = 0;; ++round) {
      Checked c = check_reply(reply, view, p);
      if (c.valid) {
        p.status = Proposal::Status::NewPlan;
        p.plan = std::move(c.plan);
        p.intermediate = std::move(c.intermediate);
        return p;
      }
      if (round >= m_opt.repair_rounds) {
        ++p.counters.rejected_plans;
        return unverified(std::move(c), Proposal::Status::KeepPlan, std::move(p));
      }
      ++p.counters.rejected_plans;
      ++p.counters.repair_rounds;
      req = build_repair_request(*m_lib, req, reply, c.verdict);
      ChatResult r = call(req, fmt::format("repair {}", round + 1), p);
      if (!r.ok()) {
        set_external_error(p, r);
        return p;
      }
      reply = r.content;
    }
  }
};

}  // namespace

MethodPtr make_tree_of_thought(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib) {
  return std::make_unique<TreeOfThought>(std::move(name), std::move(b), std::move(o), std::move(lib));
}

}  // namespace t2r::llm::detail
