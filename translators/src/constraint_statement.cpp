#include "t2r/translators/constraint_statement.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace t2r::translators {

using domain::Domain;
using domain::TypeId;

std::string render_constraint_statement(const Domain& d, const domain::Task* task) {
  std::string out;
  std::vector<TypeId> groups;
  for (std::size_t i = 1; i < d.types().size(); ++i) {
    if (!d.types()[i].children.empty()) groups.push_back(TypeId{static_cast<std::uint32_t>(i)});
  }
  if (!groups.empty()) {
    out += "Object declarations:\n";
    for (TypeId g : groups) {
      std::vector<std::string> members;
      for (TypeId c : d.type(g).children) members.push_back(d.type(c).name);
      out += fmt::format("{} = {{{}}}\n", d.type(g).name, fmt::join(members, ", "));
    }
  }
  // (type, operations) lines: the declarations, or derived from the schemas' first parameters.
  std::vector<std::pair<TypeId, std::vector<std::string>>> lines;
  if (!d.declarations().empty()) {
    for (const auto& decl : d.declarations()) {
      std::vector<std::string> ops;
      for (auto s : decl.operations) ops.push_back(d.schema(s).name);
      lines.emplace_back(decl.group, std::move(ops));
    }
  } else {
    for (const auto& s : d.schemas()) {
      if (s.params.empty()) continue;
      TypeId t = s.params[0].type;
      auto it = std::find_if(lines.begin(), lines.end(), [&](const auto& l) { return l.first == t; });
      if (it == lines.end()) {
        lines.emplace_back(t, std::vector<std::string>{s.name});
      } else {
        it->second.push_back(s.name);
      }
    }
  }
  if (!lines.empty()) {
    if (!out.empty()) out += "\n";
    out += "Operation declarations:\n";
    for (const auto& [t, ops] : lines) out += fmt::format("{}({})\n", d.type(t).name, fmt::join(ops, ", "));
  }
  if (task != nullptr && !task->objects().empty()) {
    if (!out.empty()) out += "\n";
    out += fmt::format("Objects in the scene: {}\n", fmt::join(task->object_names(), ", "));
    for (TypeId g : groups) {
      std::vector<std::string> names;
      for (auto o : task->objects_of(g)) names.push_back(task->object(o).name);
      if (!names.empty()) out += fmt::format("{}: {}\n", d.type(g).name, fmt::join(names, ", "));
    }
  }
  return out;
}

}  // namespace t2r::translators
