#include "t2r/domain/task.hpp"

#include <algorithm>
#include <cstdint>

#include <fmt/format.h>

#include "t2r/domain/atom_index.hpp"
#include "t2r/domain/names.hpp"

namespace t2r::domain {

std::size_t GroundAtomHash::operator()(const GroundAtom& a) const noexcept {
  // Every step mixes all bits (a splitmix64 finaliser): the plain multiply-xor of before put the atoms of one predicate
  // into a few buckets, which made loading a 80,000-ball problem quadratic.
  auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  std::uint64_t h = mix(a.predicate.value + 0x9E3779B97F4A7C15ull);
  for (ObjectId o : a.args) h = mix(h ^ (o.value + 0x9E3779B97F4A7C15ull));
  return static_cast<std::size_t>(h);
}

std::vector<std::string> Task::object_names() const {
  std::vector<std::string> v;
  for (const auto& o : m_objects) v.push_back(o.name);
  return v;
}

std::vector<ObjectId> Task::objects_of(TypeId t) const {
  std::vector<ObjectId> v;
  for (std::size_t i = 0; i < m_objects.size(); ++i) {
    if (m_domain->is_subtype(m_objects[i].type, t)) v.push_back(ObjectId{static_cast<std::uint32_t>(i)});
  }
  return v;
}

std::string Task::to_string(const GroundAtom& a) const {
  std::string s = m_domain->predicate(a.predicate).name + "(";
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    if (i) s += ", ";
    s += m_objects[a.args[i].index()].name;
  }
  return s + ")";
}

std::string Task::to_string(const GroundLiteral& l) const { return (l.negated ? "not " : "") + to_string(l.atom); }

TaskBuilder::TaskBuilder(DomainPtr domain, std::string name, SourceFilePtr file) : m_task(std::make_shared<Task>()) {
  m_task->m_name = std::move(name);
  m_task->m_domain = std::move(domain);
  m_task->m_locations.file = std::move(file);
  for (const auto& c : m_task->m_domain->constants()) {
    m_task->m_object_names.insert(c.name, ObjectId{static_cast<std::uint32_t>(m_task->m_objects.size())});
    m_task->m_objects.push_back(Object{c.name, c.type});
    m_task->m_locations.objects.emplace_back();
  }
}

ObjectId TaskBuilder::add_object(std::string_view name, TypeId type, SourceRange where) {
  auto& t = *m_task;
  ObjectId id{static_cast<std::uint32_t>(t.m_objects.size())};
  if (!type.valid() || type.index() >= t.m_domain->types().size()) {
    m_diags.error("E203", fmt::format("object '{}' has an unknown type", name), where);
    return ObjectId::none();
  }
  if (!t.m_object_names.insert(name, id)) {
    ObjectId old = t.m_object_names.find(name);
    auto& d = m_diags.error("E201", fmt::format("duplicate object '{}'", name), where);
    if (t.m_locations.objects[old.index()].valid())
      d.note("first declared here", t.m_locations.objects[old.index()]);
    else
      d.note(fmt::format("'{}' is a constant of domain '{}'", name, t.m_domain->name()));
    return ObjectId::none();
  }
  t.m_objects.push_back(Object{std::string(name), type});
  t.m_locations.objects.push_back(std::move(where));
  return id;
}

bool TaskBuilder::check_atom(const GroundAtom& a, const SourceRange& where) {
  const Domain& d = *m_task->m_domain;
  if (!a.predicate.valid() || a.predicate.index() >= d.predicates().size()) {
    m_diags.error("E204", "unknown predicate", where);
    return false;
  }
  const Predicate& p = d.predicate(a.predicate);
  return check_args("predicate", p.name, p.params, a.args, where);
}

bool TaskBuilder::check_args(std::string_view kind, const std::string& name, const std::vector<Parameter>& params,
                             const std::vector<ObjectId>& args, const SourceRange& where) {
  const Domain& d = *m_task->m_domain;
  if (params.size() != args.size()) {
    m_diags.error("E205", fmt::format("{} '{}' takes {} argument(s), {} given", kind, name, params.size(), args.size()),
                  where);
    return false;
  }
  bool ok = true;
  for (std::size_t i = 0; i < args.size(); ++i) {
    ObjectId o = args[i];
    if (!o.valid() || o.index() >= m_task->m_objects.size()) {
      m_diags.error("E210", fmt::format("argument {} of '{}' is not an object of the task", i + 1, name), where);
      ok = false;
      continue;
    }
    const Object& obj = m_task->m_objects[o.index()];
    if (!d.is_subtype(obj.type, params[i].type)) {
      m_diags.error("E206",
                    fmt::format("argument {} of '{}' must be {}, but '{}' is {}", i + 1, name,
                                d.type(params[i].type).name, obj.name, d.type(obj.type).name),
                    where);
      ok = false;
    }
  }
  return ok;
}

void TaskBuilder::add_function_value(FunctionValue v, SourceRange where) {
  auto& t = *m_task;
  const Domain& d = *t.m_domain;
  if (!v.function.valid() || v.function.index() >= d.functions().size()) {
    m_diags.error("E204", "unknown function", where);
    return;
  }
  const Function& f = d.function(v.function);
  if (!check_args("function", f.name, f.params, v.args, where)) return;
  auto [it, fresh] = t.m_function_index.emplace(std::make_pair(v.function, v.args), v.value);
  if (!fresh) {
    if (it->second == v.value) return;
    std::string term = "(" + f.name;
    for (ObjectId o : v.args) term += " " + t.m_objects[o.index()].name;
    term += ")";
    auto& diag =
        m_diags.error("E201", fmt::format("'{}' is given two values, {} and {}", term, it->second, v.value), where);
    for (std::size_t i = 0; i < t.m_function_values.size(); ++i)
      if (t.m_function_values[i].function == v.function && t.m_function_values[i].args == v.args)
        diag.note("first given here", t.m_locations.function_values[i]);
    return;
  }
  t.m_function_values.push_back(std::move(v));
  t.m_locations.function_values.push_back(std::move(where));
}

std::optional<std::uint32_t> Task::function_value(FunctionId f, const std::vector<ObjectId>& args) const {
  auto it = m_function_index.find(std::make_pair(f, args));
  if (it == m_function_index.end()) return std::nullopt;
  return it->second;
}

std::optional<std::uint32_t> Task::action_cost(SchemaId schema, const std::vector<ObjectId>& args) const {
  const Schema& s = m_domain->schema(schema);
  if (!s.cost_function.valid()) return s.cost;
  std::vector<ObjectId> at;
  at.reserve(s.cost_args.size());
  // Constants are the task's first objects, with the same ids.
  for (const Term& term : s.cost_args) at.push_back(term.is_variable() ? args[term.index] : term.object());
  return function_value(s.cost_function, at);
}

void TaskBuilder::add_init(GroundAtom atom, SourceRange where) {
  if (!check_atom(atom, where)) return;
  m_task->m_init.push_back(std::move(atom));
  m_task->m_locations.init.push_back(std::move(where));
}

void TaskBuilder::add_goal(GroundLiteral literal, SourceRange where) {
  if (!check_atom(literal.atom, where)) return;
  m_task->m_goal.push_back(std::move(literal));
  m_task->m_locations.goal.push_back(std::move(where));
}

void TaskBuilder::add_interference(Interference i, SourceRange where) {
  bool ok = true;
  for (const auto& l : i.condition) ok = check_atom(l.atom, where) && ok;
  for (const auto& l : i.edits) ok = check_atom(l.atom, where) && ok;
  for (const auto& old : m_task->m_interferences) {
    if (!i.name.empty() && to_lower(old.name) == to_lower(i.name)) {
      m_diags.error("E201", fmt::format("duplicate interference '{}'", i.name), where);
      ok = false;
    }
  }
  if (i.edits.empty()) {
    m_diags.error("E212", fmt::format("interference '{}' changes nothing", i.name), where);
    ok = false;
  }
  if (!ok) return;
  m_task->m_interferences.push_back(std::move(i));
  m_task->m_locations.interferences.push_back(std::move(where));
}

std::vector<GroundAtom> Task::interference_atoms() const {
  std::vector<GroundAtom> out;
  for (const auto& i : m_interferences) {
    for (const auto& l : i.edits) out.push_back(l.atom);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

// For each i < n, the first index whose atom equals atom_at(i) (i itself when none before it does).
template <class AtomAt>
std::vector<std::uint32_t> first_occurrences(std::size_t n, AtomAt atom_at) {
  AtomIndex index;
  index.reserve(n);
  std::vector<std::uint32_t> first(n);
  for (std::size_t i = 0; i < n; ++i) first[i] = index.insert(static_cast<std::uint32_t>(i), atom_at);
  return first;
}

}  // namespace

Expected<TaskPtr> TaskBuilder::build() && {
  auto& t = *m_task;
  // Merge duplicate init atoms, keeping the first occurrence and its position.
  const auto first_init =
      first_occurrences(t.m_init.size(), [&](std::size_t i) -> const GroundAtom& { return t.m_init[i]; });
  std::size_t kept = 0;
  for (std::size_t i = 0; i < t.m_init.size(); ++i) {
    if (first_init[i] != i) continue;
    if (kept != i) {
      t.m_init[kept] = std::move(t.m_init[i]);
      t.m_locations.init[kept] = std::move(t.m_locations.init[i]);
    }
    ++kept;
  }
  t.m_init.resize(kept);
  t.m_locations.init.resize(kept);
  // A goal asking for an atom and its negation can never hold: that is a modelling error, not an unsolvable task.
  // Reported at the later literal; one pass over the goal (a goal of 750,000 literals loads in linear time).
  const auto first_goal =
      first_occurrences(t.m_goal.size(), [&](std::size_t j) -> const GroundAtom& { return t.m_goal[j].atom; });
  std::vector<unsigned char> polarities(t.m_goal.size(), 0);  // at the first index: bit 1 asked true, bit 2 false
  for (std::size_t j = 0; j < t.m_goal.size(); ++j) {
    unsigned char& seen_as = polarities[first_goal[j]];
    const unsigned char mine = t.m_goal[j].negated ? 2 : 1;
    if (seen_as & (3 ^ mine))
      m_diags.warning("W211", fmt::format("goal asks for both '{}' and its negation", t.to_string(t.m_goal[j].atom)),
                      t.m_locations.goal[j]);
    seen_as |= mine;
  }
  if (m_diags.has_errors()) return std::move(m_diags);
  TaskPtr out = std::move(m_task);
  return Expected<TaskPtr>(std::move(out), std::move(m_diags));
}

}  // namespace t2r::domain
