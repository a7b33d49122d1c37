// The seeded model of LLM mistakes: deterministic for a seed and a prompt, rates as the profile says, each kind of
// mistake as the paper names it, and labelled as what it is.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <catch2/catch.hpp>

#include "t2r/llm/mistakes_backend.hpp"

namespace {

using namespace t2r::llm;

// Answers every request with the same three-hop answer.
class Fixed : public LlmBackend {
 public:
  explicit Fixed(std::string reply) : m_reply(std::move(reply)) {}
  ChatResult complete(const ChatRequest&) override {
    ChatResult r;
    r.content = m_reply;
    return r;
  }
  std::string describe() const override { return "oracle (fixed)"; }

 private:
  std::string m_reply;
};

const char* answer =
    "Step 1:\nCause: The fridge was closed.\nConsequence: Open it.\nPlan: Open(Fridge), Put(Apple, Fridge)\n"
    "Final Plan: GoTo(Fridge), Open(Fridge), Put(Apple, Fridge), Close(Fridge)";

ChatRequest replanning(int i) {
  ChatRequest r;
  r.messages = {{"system", "Output format: numbered steps, each with exactly these three lines"},
                {"user", "Operation declarations:\nPlace(GoTo)\nPickable(Pick, Put)\nOpenable(Open, Close)\n\n"
                         "Now re-plan for this case.\nTask: Put an apple in the fridge.\nProcess: GoTo(CounterTop)\n"
                         "Change: Someone closed the fridge " +
                             std::to_string(i) +
                             ".\nOriginal Plan: GoTo(Fridge), Put(Apple, Fridge), Close(Fridge)"}};
  return r;
}

MistakesProfile profile(double rate) {
  MistakesProfile p;
  p.name = "test";
  p.rates.fill(rate);
  return p;
}

}  // namespace

TEST_CASE("mistakes: the shipped profiles load; a bad one is E715") {
  auto mild = load_mistakes_profile("mild");
  REQUIRE(mild.ok());
  CHECK(mild->name == "mild");
  CHECK(mild->rates[static_cast<std::size_t>(MistakeKind::IgnoredChange)] == Approx(0.05));
  auto harsh = load_mistakes_profile("harsh");
  REQUIRE(harsh.ok());
  CHECK(harsh->rates[static_cast<std::size_t>(MistakeKind::IgnoredChange)] == Approx(0.2));
  auto missing = load_mistakes_profile("no-such-profile");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.diagnostics().items()[0].code == "E715");
}

TEST_CASE("mistakes: the same prompt and seed give the same reply; another seed differs somewhere") {
  auto inner = std::make_shared<Fixed>(answer);
  MistakesBackend a(inner, profile(0.3), 7), b(inner, profile(0.3), 7), c(inner, profile(0.3), 8);
  int differ = 0;
  for (int i = 0; i < 200; ++i) {
    auto ra = a.complete(replanning(i)).content;
    CHECK(ra == b.complete(replanning(i)).content);
    CHECK(ra == a.complete(replanning(i)).content);  // asked again: the same
    differ += ra != c.complete(replanning(i)).content;
  }
  CHECK(differ > 20);
  CHECK(a.describe() == "oracle+mistakes(test, seed 7) over oracle (fixed)");
}

TEST_CASE("mistakes: every kind is made at its profile's rate within sampling error") {
  auto inner = std::make_shared<Fixed>(answer);
  const double rate = 0.2;
  MistakesBackend m(inner, profile(rate), 11);
  const int n = 3000;
  for (int i = 0; i < n; ++i) m.complete(replanning(i));
  auto c = m.counts();
  CHECK(c.replies == n);
  for (std::size_t k = 0; k < mistake_kinds; ++k) {
    INFO(to_string(static_cast<MistakeKind>(k)));
    REQUIRE(c.possible[k] > 1000);
    double share = static_cast<double>(c.made[k]) / static_cast<double>(c.possible[k]);
    double sigma = std::sqrt(rate * (1 - rate) / static_cast<double>(c.possible[k]));
    CHECK(std::abs(share - rate) < 4 * sigma);
  }
}

TEST_CASE("mistakes: each kind changes the answer as the paper describes") {
  auto inner = std::make_shared<Fixed>(answer);
  MistakeCounts counts;
  auto only = [&](MistakeKind k) {
    MistakesProfile p = profile(0);
    p.rates[static_cast<std::size_t>(k)] = 1;
    return MistakesBackend(inner, p, 3).distort(replanning(1), answer, counts);
  };
  auto final_line = [](const std::string& reply) {
    auto at = reply.rfind("Final Plan:");
    return at == std::string::npos ? std::string() : reply.substr(at);
  };
  CHECK(final_line(only(MistakeKind::IgnoredChange)) == "Final Plan: GoTo(Fridge), Put(Apple, Fridge), Close(Fridge)");
  std::string dropped = final_line(only(MistakeKind::DroppedStep));
  CHECK(std::count(dropped.begin(), dropped.end(), ')') == 3);
  std::string swapped = final_line(only(MistakeKind::SwappedSteps));
  CHECK(swapped != final_line(answer));
  CHECK(swapped.size() == final_line(answer).size());
  std::string unknown = final_line(only(MistakeKind::UnknownObject));
  CHECK((unknown.find("Colander") != std::string::npos || unknown.find("Blender") != std::string::npos ||
         unknown.find("Thermos") != std::string::npos || unknown.find("Wok") != std::string::npos));
  std::string undeclared = final_line(only(MistakeKind::UndeclaredOperation));
  CHECK(undeclared != final_line(answer));
  std::string broken = only(MistakeKind::BrokenFormat);
  CHECK(broken.find("Final Plan:") == std::string::npos);
  CHECK(broken.find("Plan:") == std::string::npos);
  CHECK(broken.find("Cause: The fridge was closed.") != std::string::npos);
  // With every rate 0 the answer is the oracle's.
  CHECK(MistakesBackend(inner, profile(0), 3).distort(replanning(1), answer, counts) == answer);
}
