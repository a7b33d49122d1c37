#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"
#include "plan_reading.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::translators {

using domain::Diagnostics;
using domain::Domain;
using domain::Expected;
using domain::ObjectId;
using domain::SchemaId;
using domain::Task;
using domain::TypeId;

namespace {

std::string ordinal(std::size_t n) {
  const char* suffix = "th";
  if (n % 100 < 11 || n % 100 > 13) {
    if (n % 10 == 1) suffix = "st";
    if (n % 10 == 2) suffix = "nd";
    if (n % 10 == 3) suffix = "rd";
  }
  return fmt::format("{}{}", n, suffix);
}

std::string signature(const Domain& d, const domain::Schema& s) {
  std::vector<std::string> ps;
  for (const auto& p : s.params) ps.push_back(fmt::format("{}: {}", p.name, d.type(p.type).name));
  return fmt::format("{}({})", s.name, fmt::join(ps, ", "));
}

// "Mug (Tableware, Pickable)": the object's category and its groups, which is what the operation declarations name.
std::string type_and_groups(const Domain& d, TypeId t) {
  std::vector<std::string> gs;
  for (TypeId g : d.groups_of(t)) gs.push_back(d.type(g).name);
  if (gs.empty()) return d.type(t).name;
  return fmt::format("{} ({})", d.type(t).name, fmt::join(gs, ", "));
}

std::vector<std::string> declared_groups(const Domain& d, SchemaId op) {
  std::vector<std::string> out;
  for (const auto& decl : d.declarations()) {
    for (SchemaId s : decl.operations) {
      if (s == op) out.push_back(d.type(decl.group).name);
    }
  }
  return out;
}

}  // namespace

namespace plan_reading {

bool StepResolver::resolve(const PlanStepText& st, PlanStep& out) {
  const Domain& d = m_task.domain();
  Diagnostics& ds = m_ds;
  bool ok = true;
  SchemaId sid = d.find_schema(st.operation);
  if (!sid.valid()) {
    if (m_schema_names.empty()) m_schema_names = d.schema_names();
    auto& diag = ds.error("E303", fmt::format("unknown operation '{}'", st.operation), st.op_range);
    std::string hint = domain::did_you_mean(domain::suggest(st.operation, m_schema_names));
    if (!hint.empty()) diag.note(hint);
    ok = false;
  }
  std::vector<ObjectId>& args = out.args;
  args.clear();
  for (std::size_t i = 0; i < st.args.size(); ++i) {
    ObjectId o = m_task.find_object(st.args[i]);
    if (!o.valid()) {
      if (m_object_names.empty()) m_object_names = m_task.object_names();
      auto& diag = ds.error("E304", fmt::format("unknown object '{}': the task has no such object", st.args[i]),
                            i < st.arg_ranges.size() ? st.arg_ranges[i] : st.range);
      std::string hint = domain::did_you_mean(domain::suggest(st.args[i], m_object_names));
      if (!hint.empty()) diag.note(hint);
      ok = false;
    }
    args.push_back(o);
  }
  if (sid.valid()) {
    const auto& schema = d.schema(sid);
    if (schema.params.size() != st.args.size()) {
      ds.error("E305",
               fmt::format("'{}' takes {} argument{}, {} given", schema.name, schema.params.size(),
                           schema.params.size() == 1 ? "" : "s", st.args.size()),
               st.range)
          .note(fmt::format("the operation is {}", signature(d, schema)));
      ok = false;
    } else {
      // An operation applied to an object its group does not declare it for is the verifier's finding (E403), not
      // the reader's: a plan that resolves is judged by engine::verify_plan alone.
      for (std::size_t i = 0; i < args.size(); ++i) {
        if (!args[i].valid()) continue;
        const auto& param = schema.params[i];
        if (m_task.is_of_type(args[i], param.type)) continue;
        const auto& obj = m_task.object(args[i]);
        auto& diag =
            ds.error("E306",
                     fmt::format("{}'s {} parameter {} is {}; {} is {}", schema.name, ordinal(i + 1), param.name,
                                 d.type(param.type).name, obj.name, type_and_groups(d, obj.type)),
                     i < st.arg_ranges.size() ? st.arg_ranges[i] : st.range);
        if (i == 0 && !d.operation_declared_for(sid, obj.type)) {
          diag.note(fmt::format("'{}' is also not declared for {}: the domain declares it for {}", schema.name,
                                obj.name, fmt::join(declared_groups(d, sid), ", ")));
        }
        ok = false;
      }
    }
  }
  out.schema = sid;
  out.range = st.range;
  return ok;
}

}  // namespace plan_reading

Expected<Plan> resolve_plan(const PlanText& text, const Task& task) {
  Diagnostics ds;
  Plan plan;
  plan_reading::StepResolver resolver(task, ds);
  for (const auto& st : text.steps) {
    PlanStep step;
    if (resolver.resolve(st, step)) plan.steps.push_back(std::move(step));
  }
  if (ds.has_errors()) return ds;
  return Expected<Plan>(std::move(plan), std::move(ds));
}

}  // namespace t2r::translators
