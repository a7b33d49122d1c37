#include "t2r/domain/formula.hpp"

#include <algorithm>

namespace t2r::domain {

namespace {

using Alternatives = std::vector<Conjunction>;

bool literal_less(const GroundLiteral& a, const GroundLiteral& b) {
  if (a.atom != b.atom) return a.atom < b.atom;
  return a.negated < b.negated;
}

// x and y conjoined; false when they contradict (some atom and its negation).
bool conjoin(const Conjunction& x, const Conjunction& y, Conjunction& out) {
  out.clear();
  std::merge(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(out), literal_less);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  for (std::size_t i = 1; i < out.size(); ++i) {
    if (out[i].atom == out[i - 1].atom) return false;  // sorted: l and not l are neighbours
  }
  return true;
}

class Expander {
 public:
  Expander(std::vector<ObjectId>& b, const ObjectsOf& o, const Decide& d, std::size_t cap)
      : m_binding(b), m_objects(o), m_decide(d), m_cap(cap) {}

  bool overflow() const { return m_overflow; }

  Alternatives expand(const Formula& f) {
    switch (f.kind) {
      case Formula::Kind::Literal: return literal(f.literal);
      case Formula::Kind::And: return conjunction(f.parts.begin(), f.parts.end(), [&](const Formula& p) {
          return expand(p);
        });
      case Formula::Kind::Or: {
        Alternatives all;
        for (const Formula& p : f.parts) {
          if (!disjoin(all, expand(p))) break;
        }
        return all;
      }
      case Formula::Kind::Forall:
      case Formula::Kind::Exists: return quantified(f, 0);
    }
    return {};
  }

  Alternatives literal(const Literal& l) {
    if (l.kind == Literal::Kind::Equality) {
      const bool eq = value(l.args[0]) == value(l.args[1]);
      return eq != l.negated ? Alternatives{{}} : Alternatives{};
    }
    GroundLiteral g = ground_literal(l, m_binding);
    switch (m_decide(g)) {
      case Truth::True: return {{}};
      case Truth::False: return {};
      case Truth::Open: break;
    }
    return {{std::move(g)}};
  }

  // The conjunction of f(x) for x in [first, last), stopping as soon as it is false.
  template <class It, class F>
  Alternatives conjunction(It first, It last, F&& f) {
    Alternatives acc{{}};
    Conjunction scratch;
    for (It it = first; it != last && !acc.empty() && !m_overflow; ++it) {
      Alternatives next = f(*it);
      Alternatives out;
      for (const Conjunction& a : acc) {
        for (const Conjunction& b : next) {
          if (!conjoin(a, b, scratch)) continue;
          if (out.size() >= m_cap) {
            m_overflow = true;
            return {};
          }
          out.push_back(scratch);
        }
      }
      acc = dedupe(std::move(out));
    }
    return acc;
  }

  // Adds `more` to `all`; false once `all` is true (an empty conjunction) or too large: nothing more can change it.
  bool disjoin(Alternatives& all, Alternatives more) {
    if (m_overflow) return false;
    for (Conjunction& c : more) {
      if (c.empty()) {
        all = {{}};
        return false;
      }
      all.push_back(std::move(c));
    }
    all = dedupe(std::move(all));
    if (all.size() > m_cap) {
      m_overflow = true;
      return false;
    }
    return true;
  }

  // Variable `i` of the quantifier and those after it, each over the objects of its type.
  Alternatives quantified(const Formula& f, std::size_t i) {
    if (i == f.vars.size()) return expand(f.parts[0]);
    const std::vector<ObjectId>& objects = m_objects(f.vars[i].type);
    const std::size_t slot = m_binding.size();
    m_binding.push_back(ObjectId::none());
    Alternatives result;
    if (f.kind == Formula::Kind::Forall) {
      result = conjunction(objects.begin(), objects.end(), [&](ObjectId o) {
        m_binding[slot] = o;
        return quantified(f, i + 1);
      });
    } else {
      for (ObjectId o : objects) {
        m_binding[slot] = o;
        if (!disjoin(result, quantified(f, i + 1))) break;
      }
    }
    m_binding.resize(slot);
    return result;
  }

 private:
  ObjectId value(const Term& t) const { return t.is_variable() ? m_binding[t.index] : t.object(); }

  static Alternatives dedupe(Alternatives a) {
    std::sort(a.begin(), a.end(), [](const Conjunction& x, const Conjunction& y) {
      return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end(), literal_less);
    });
    a.erase(std::unique(a.begin(), a.end()), a.end());
    return a;
  }

  std::vector<ObjectId>& m_binding;
  const ObjectsOf& m_objects;
  const Decide& m_decide;
  std::size_t m_cap;
  bool m_overflow = false;
};

}  // namespace

GroundLiteral ground_literal(const Literal& l, const std::vector<ObjectId>& binding) {
  GroundLiteral g{l.negated, GroundAtom{l.predicate, {}}};
  g.atom.args.reserve(l.args.size());
  for (const Term& t : l.args) g.atom.args.push_back(t.is_variable() ? binding[t.index] : t.object());
  return g;
}

std::optional<std::vector<Conjunction>> alternatives(const Formula& f, std::vector<ObjectId>& binding,
                                                     const ObjectsOf& objects_of, const Decide& decide,
                                                     std::size_t cap) {
  Expander x(binding, objects_of, decide, cap);
  Alternatives a = x.expand(f);
  if (x.overflow()) return std::nullopt;
  return a;
}

std::optional<std::vector<Conjunction>> alternatives(const Condition& c, std::vector<ObjectId>& binding,
                                                     const ObjectsOf& objects_of, const Decide& decide,
                                                     std::size_t cap) {
  Formula all{Formula::Kind::And, {}, {}, {}};
  for (const Literal& l : c.literals) all.parts.push_back(Formula{Formula::Kind::Literal, l, {}, {}});
  all.parts.insert(all.parts.end(), c.formulas.begin(), c.formulas.end());
  return alternatives(all, binding, objects_of, decide, cap);
}

}  // namespace t2r::domain
