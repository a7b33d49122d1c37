#include <algorithm>
#include <unordered_map>

#include "plan_reading.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::translators {

namespace {

struct CallKey {
  domain::SchemaId schema;
  std::vector<domain::ObjectId> args;
  friend bool operator==(const CallKey&, const CallKey&) = default;
};

struct CallKeyHash {
  std::size_t operator()(const CallKey& k) const noexcept {
    std::size_t h = k.schema.value * 0x9E3779B97F4A7C15ull;
    for (domain::ObjectId o : k.args) h = (h ^ o.value) * 0x100000001B3ull + (h >> 29);
    return h;
  }
};

// Adds a step to the plan, its call indexed in `index`.
class Indexer {
 public:
  explicit Indexer(CompactPlan& plan) : m_plan(plan) {}
  void add(const PlanStep& step, std::uint32_t begin, std::uint32_t end) {
    m_key.schema = step.schema;
    m_key.args = step.args;
    auto [it, added] = m_index.try_emplace(m_key, static_cast<std::uint32_t>(m_plan.calls.size()));
    if (added) m_plan.calls.push_back(step);
    m_plan.steps.push_back(it->second);
    m_plan.begin.push_back(begin);
    m_plan.end.push_back(end);
  }

 private:
  CompactPlan& m_plan;
  std::unordered_map<CallKey, std::uint32_t, CallKeyHash> m_index;
  CallKey m_key;
};

}  // namespace

CompactPlan compact_plan(const Plan& plan) {
  CompactPlan out;
  Indexer indexer(out);
  for (const PlanStep& s : plan.steps) {
    if (!out.file) out.file = s.range.file;
    indexer.add(s, s.range.begin, s.range.end);
  }
  return out;
}

domain::Expected<CompactPlan> read_compact_plan(domain::SourceFilePtr file, const domain::Task& task,
                                                PlanFormat format) {
  domain::Diagnostics ds;
  plan_reading::Reporter rep(ds);
  plan_reading::StepResolver resolver(task, ds);
  CompactPlan plan;
  plan.file = file;
  // A step a line, as plans are usually written: the per-step vectors never grow by doubling past what they need.
  const auto lines = static_cast<std::size_t>(std::count(file->text().begin(), file->text().end(), '\n')) + 1;
  plan.steps.reserve(lines);
  plan.begin.reserve(lines);
  plan.end.reserve(lines);
  Indexer indexer(plan);
  PlanStep step;
  plan_reading::StepSink sink{[&](PlanStepText& text) {
    if (resolver.resolve(text, step)) indexer.add(step, text.range.begin, text.range.end);
  }};
  plan_reading::read_steps(file, format, rep, sink);
  if (ds.has_errors()) return ds;
  return domain::Expected<CompactPlan>(std::move(plan), std::move(ds));
}

}  // namespace t2r::translators
