// Test helpers for the PDDL and plan readers: fixture files and diagnostics as one-line strings.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"

namespace t2r_test {

inline t2r::domain::SourceFilePtr pddl_fixture(const std::string& name) {
  std::string path = std::string(T2R_SOURCE_DIR) + "/tests/fixtures/pddl/" + name;
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return t2r::domain::make_source(name, ss.str());
}

// A task whose grounding takes minutes however the parameters are ordered, and has no action: `a` needs a cycle of
// seven `edge` atoms, the edges form a complete bipartite graph with 20 nodes a side, and a bipartite graph has no
// odd cycle. Paths of six edges (40 * 20^6 of them) are found before each fails. {domain, problem}.
inline std::pair<std::string, std::string> slow_grounding_pddl() {
  std::string domain =
      "(define (domain slow) (:predicates (edge ?x ?y) (r ?x))\n"
      "  (:action a :parameters (?a ?b ?c ?d ?e ?f ?g)\n"
      "   :precondition (and (edge ?a ?b) (edge ?b ?c) (edge ?c ?d) (edge ?d ?e) (edge ?e ?f) (edge ?f ?g)"
      " (edge ?g ?a))\n"
      "   :effect (r ?a)))\n";
  std::string objects, init;
  for (int i = 0; i < 20; ++i) objects += fmt::format(" l{} r{}", i, i);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) init += fmt::format(" (edge l{} r{}) (edge r{} l{})", i, j, j, i);
  std::string problem =
      "(define (problem sp) (:domain slow) (:objects" + objects + ")\n (:init" + init + ")\n (:goal (r l0)))\n";
  return {domain, problem};
}

// "name:line:col: CODE: message" for each diagnostic, in order.
inline std::vector<std::string> diagnostic_lines(const t2r::domain::Diagnostics& ds) {
  std::vector<std::string> out;
  for (const auto& d : ds)
    out.push_back(fmt::format("{}: {}: {}", t2r::domain::location_string(d.range), d.code, d.message));
  return out;
}

inline std::string first_diagnostic(const t2r::domain::Diagnostics& ds) {
  auto v = diagnostic_lines(ds);
  return v.empty() ? std::string("(none)") : v.front();
}

}  // namespace t2r_test
