// Arbitrary bytes as a PDDL domain and as a problem of a fixed domain. Besides not crashing, whatever is accepted
// must survive the writer: the written PDDL is read again without errors and is a fixed point of write(read(.)).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "t2r/translators/pddl.hpp"

namespace {

const char* fixed_domain = R"((define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :equality :conditional-effects)
  (:types apple pear - fruit knife place)
  (:constants table - place)
  (:predicates (clean ?f - fruit) (holding ?x - object) (at ?x - object ?p - place))
  (:action pick :parameters (?x - object ?p - place) :precondition (and (at ?x ?p) (not (= ?p table)))
    :effect (and (holding ?x) (forall (?f - fruit) (when (clean ?f) (not (clean ?f))))))))";

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace t2r;
  std::string text(reinterpret_cast<const char*>(data), size);
  auto d = translators::parse_pddl_domain(domain::make_source("fuzz.pddl", text));
  if (d.ok()) {
    std::string once = translators::write_pddl_domain(*d.value());
    auto again = translators::parse_pddl_domain(domain::make_source("again.pddl", once));
    check(again.ok());
    check(translators::write_pddl_domain(*again.value()) == once);
  } else {
    check(d.diagnostics().has_errors());
    (void)domain::render(d.diagnostics());
  }
  static const domain::DomainPtr base =
      translators::parse_pddl_domain(domain::make_source("k.pddl", fixed_domain)).value();
  auto t = translators::parse_pddl_problem(domain::make_source("fuzz-problem.pddl", text), base);
  if (t.ok()) {
    std::string once = translators::write_pddl_problem(*t.value());
    auto again = translators::parse_pddl_problem(domain::make_source("again-problem.pddl", once), base);
    check(again.ok());
    check(translators::write_pddl_problem(*again.value()) == once);
  } else {
    (void)domain::render(t.diagnostics());
  }
  return 0;
}
