// MistakesBackend: a seeded model of LLM mistakes on top of another backend (normally the oracle).
//
// Overview: the oracle answers as well as its prompt allows; real models do not. This decorator takes the inner
// backend's reply and, with per-kind probabilities from a profile file (tasks/mistakes/*.json), makes the mistakes
// the Text2Reaction paper names: an object that does not exist, an operation not declared for the group, a dropped
// step, two steps swapped, an ignored change (the Original Plan returned as the final plan), a broken answer format.
// Each reply's draws come from a generator seeded with the seed and the prompt text, so the same prompt always gets
// the same mistakes, in any order, cached or not. It is never presented as an LLM: describe() says
// "oracle+mistakes(mild, seed 7)".
//
//   auto profile = load_mistakes_profile("mild");           // or a path to a profile file
//   auto b = std::make_shared<MistakesBackend>(oracle, *profile, 7);
//   ChatResult r = b->complete(request);                     // the oracle's answer, perhaps with mistakes
//   b->counts();                                             // how often each kind could be and was applied
//
// complete() is thread-safe if the inner backend's is.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/llm/backend.hpp"

namespace t2r::llm {

enum class MistakeKind { UnknownObject, UndeclaredOperation, DroppedStep, SwappedSteps, IgnoredChange, BrokenFormat };
inline constexpr std::size_t mistake_kinds = 6;
const char* to_string(MistakeKind k);  // "unknown_object", ... as in the profile files

struct MistakesProfile {
  std::string name;
  std::string path;
  std::array<double, mistake_kinds> rates{};  // per kind, the probability for each reply where it can be made
};

// A name ("mild": tasks/mistakes/mild.json in the source tree, or $T2R_TASKS_DIR/mistakes) or a path. E715 when it
// cannot be read or is not a profile (with the position of the bad member).
domain::Expected<MistakesProfile> load_mistakes_profile(const std::string& name_or_path);

struct MistakeCounts {
  std::array<std::uint64_t, mistake_kinds> possible{};  // replies where the kind could be made
  std::array<std::uint64_t, mistake_kinds> made{};
  std::uint64_t replies = 0;
};

class MistakesBackend : public LlmBackend {
 public:
  MistakesBackend(std::shared_ptr<LlmBackend> inner, MistakesProfile profile, std::uint64_t seed);

  ChatResult complete(const ChatRequest& request) override;
  std::string describe() const override;
  ChatRequest resolve(const ChatRequest& request) const override { return m_inner->resolve(request); }
  CacheScope cache_scope() const override;

  MistakeCounts counts() const;

  // The mistaken version of `reply` to `request` (what complete() returns as content), counting into `counts`.
  std::string distort(const ChatRequest& request, const std::string& reply, MistakeCounts& counts) const;

 private:
  std::shared_ptr<LlmBackend> m_inner;
  MistakesProfile m_profile;
  std::uint64_t m_seed;
  mutable std::mutex m_mutex;
  MistakeCounts m_counts;
};

}  // namespace t2r::llm
