#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::translators {

std::string write_plan_pddl(const domain::Task& task, const Plan& plan) {
  const auto& d = task.domain();
  std::string out;
  std::uint64_t cost = 0;
  for (const auto& st : plan.steps) {
    const auto& schema = d.schema(st.schema);
    out += '(';
    out += domain::to_lower(schema.name);
    for (auto o : st.args) {
      out += ' ';
      out += domain::to_lower(task.object(o).name);
    }
    out += ")\n";
    cost += task.action_cost(st.schema, st.args).value_or(0);  // undefined: the plan does not validate anyway
  }
  out += fmt::format("; cost = {} ({} cost)\n", cost, d.unit_cost() ? "unit" : "general");
  return out;
}

std::string write_plan_paper(const domain::Task& task, const Plan& plan) {
  const auto& d = task.domain();
  std::string out;
  for (const auto& st : plan.steps) {
    out += d.schema(st.schema).name;
    out += '(';
    for (std::size_t i = 0; i < st.args.size(); ++i) {
      if (i) out += ", ";
      out += task.object(st.args[i]).name;
    }
    out += ")\n";
  }
  return out;
}

}  // namespace t2r::translators
