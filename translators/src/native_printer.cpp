#include "t2r/translators/native_printer.hpp"

#include <fmt/format.h>

#include "t2r/translators/native_parser.hpp"

namespace t2r::translators {

using domain::Domain;
using domain::Literal;
using domain::Parameter;
using domain::TypeId;

namespace {

std::string params_text(const Domain& d, const std::vector<Parameter>& ps) {
  std::string out;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (i) out += ", ";
    out += ps[i].name + ": " + d.type(ps[i].type).name;
  }
  return out;
}

std::string atom_text(const std::string& predicate, const std::vector<std::string>& args) {
  if (args.empty()) return is_line_keyword(predicate) ? predicate + "()" : predicate;
  return predicate + "(" + fmt::format("{}", fmt::join(args, ", ")) + ")";
}

std::string literal_text(const Domain& d, const Literal& l, const std::vector<Parameter>& vars) {
  std::vector<std::string> args;
  for (const auto& t : l.args) {
    if (t.is_variable())
      args.push_back(t.index < vars.size() ? vars[t.index].name : fmt::format("?{}", t.index));
    else
      args.push_back(d.constants()[t.index].name);
  }
  if (l.kind == Literal::Kind::Equality)
    return fmt::format("{} {} {}", args.size() > 0 ? args[0] : "?", l.negated ? "!=" : "=",
                       args.size() > 1 ? args[1] : "?");
  return (l.negated ? "not " : "") + atom_text(d.predicate(l.predicate).name, args);
}

std::string literals_text(const Domain& d, const std::vector<Literal>& ls, const std::vector<Parameter>& vars) {
  std::string out;
  for (std::size_t i = 0; i < ls.size(); ++i) {
    if (i) out += ", ";
    out += literal_text(d, ls[i], vars);
  }
  return out;
}

std::string ground_literal_text(const domain::Task& t, const domain::GroundLiteral& l) {
  std::vector<std::string> args;
  for (auto o : l.atom.args) args.push_back(t.object(o).name);
  return (l.negated ? "not " : "") + atom_text(t.domain().predicate(l.atom.predicate).name, args);
}

std::string ground_literals_text(const domain::Task& t, const std::vector<domain::GroundLiteral>& ls) {
  std::string out;
  for (std::size_t i = 0; i < ls.size(); ++i) {
    if (i) out += ", ";
    out += ground_literal_text(t, ls[i]);
  }
  return out;
}

}  // namespace

std::string quote_native_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string print_native_domain(const Domain& d) {
  std::string out = fmt::format("domain {}\n", d.name());
  // Groups (types with members) first, then categories outside every group; the parser numbers types in this order.
  std::string groups, categories;
  for (std::size_t i = 1; i < d.types().size(); ++i) {
    const auto& t = d.types()[i];
    if (!t.children.empty()) {
      std::vector<std::string> members;
      for (TypeId c : t.children) members.push_back(d.type(c).name);
      groups += fmt::format("{} = {{{}}}\n", t.name, fmt::join(members, ", "));
    } else if (t.parents.size() == 1 && t.parents[0] == Domain::object_type()) {
      categories += fmt::format("category {}\n", t.name);
    }
  }
  if (!groups.empty() || !categories.empty()) out += "\n" + groups + categories;
  if (!d.constants().empty()) {
    out += "\n";
    for (const auto& c : d.constants()) out += fmt::format("constant {}: {}\n", c.name, d.type(c.type).name);
  }
  if (!d.declarations().empty()) {
    out += "\n";
    for (const auto& decl : d.declarations()) {
      std::vector<std::string> ops;
      for (auto s : decl.operations) ops.push_back(d.schema(s).name);
      out += fmt::format("{}({})\n", d.type(decl.group).name, fmt::join(ops, ", "));
    }
  }
  if (!d.predicates().empty()) {
    out += "\n";
    for (const auto& p : d.predicates()) {
      out += "predicate " + p.name;
      if (!p.params.empty()) out += "(" + params_text(d, p.params) + ")";
      out += "\n";
    }
  }
  for (const auto& s : d.schemas()) {
    out += fmt::format("\noperation {}({})\n", s.name, params_text(d, s.params));
    if (!s.precondition.empty()) out += "  requires " + literals_text(d, s.precondition.literals, s.params) + "\n";
    bool first = true;
    for (const auto& e : s.effects) {
      if (e.literals.empty()) continue;
      std::vector<Parameter> vars = s.params;
      vars.insert(vars.end(), e.forall.begin(), e.forall.end());
      std::string item;
      if (!e.forall.empty()) item += "forall " + params_text(d, e.forall) + " ";
      if (!e.when.empty()) item += "when " + literals_text(d, e.when.literals, vars);
      if (e.conditional()) {
        while (!item.empty() && item.back() == ' ') item.pop_back();
        item += ": ";
      }
      item += literals_text(d, e.literals, vars);
      out += (first ? "  effects  " : "           ") + item + "\n";
      first = false;
    }
    if (s.cost != 1) out += fmt::format("  cost {}\n", s.cost);
  }
  return out;
}

std::string print_native_task(const domain::Task& t) {
  const Domain& d = t.domain();
  std::string out = fmt::format("task {}\ndomain {}\n", t.name(), d.name());
  if (!t.directive().empty()) out += "directive " + quote_native_string(t.directive()) + "\n";
  if (t.objects().size() > d.constants().size()) {
    out += "objects\n";
    std::string line;
    for (std::size_t i = d.constants().size(); i < t.objects().size(); ++i) {
      const auto& o = t.objects()[i];
      std::string item = d.find_type(implied_category(o.name)) == o.type ? o.name : o.name + ": " + d.type(o.type).name;
      if (!line.empty() && line.size() + item.size() + 2 > 100) {
        out += "  " + line + ",\n";
        line.clear();
      }
      line += (line.empty() ? "" : ", ") + item;
    }
    out += "  " + line + "\n";
  }
  if (!t.init().empty()) {
    out += "init\n";
    for (const auto& a : t.init()) out += "  " + ground_literal_text(t, {false, a}) + "\n";
  }
  if (!t.goal().empty()) {
    out += "goal\n";
    for (const auto& l : t.goal()) out += "  " + ground_literal_text(t, l) + "\n";
  }
  for (const auto& i : t.interferences()) {
    out += "interference " + i.name + "\n";
    if (i.trigger == domain::Interference::Trigger::AtStep)
      out += fmt::format("  at step {}\n", i.step);
    else
      out += "  when " + ground_literals_text(t, i.condition) + "\n";
    if (!i.sentence.empty()) out += "  says " + quote_native_string(i.sentence) + "\n";
    switch (i.label) {
      case domain::Interference::Label::Unlabelled: break;
      case domain::Interference::Label::NoneImpactful: out += "  type none-impactful\n"; break;
      case domain::Interference::Label::Facilitative: out += "  type facilitative\n"; break;
      case domain::Interference::Label::Obstructive: out += "  type obstructive\n"; break;
    }
    if (i.unseen) out += "  unseen\n";
    out += "  effects " + ground_literals_text(t, i.edits) + "\n";
  }
  return out;
}

}  // namespace t2r::translators
