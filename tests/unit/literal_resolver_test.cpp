// The one check of "does the predicate or function exist, does the number of arguments fit, is each argument of the
// right type": the same three findings through every reader that makes it, each in the wording its users know.
#include <string>
#include <vector>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "t2r/translators/native_parser.hpp"
#include "t2r/translators/pddl.hpp"
#include "t2r/translators/state_text.hpp"

using namespace t2r::domain;
using namespace t2r::translators;

namespace {

// "line:col CODE message", then "  note: text (line:col)" for each note.
std::vector<std::string> lines(const Diagnostics& ds) {
  std::vector<std::string> out;
  for (const auto& d : ds) {
    const auto pos = d.range.file->line_col(d.range.begin);
    out.push_back(fmt::format("{}:{} {} {}", pos.line, pos.column, d.code, d.message));
    for (const auto& n : d.notes) {
      if (!n.range.valid()) {
        out.push_back("  note: " + n.message);
        continue;
      }
      const auto at = n.range.file->line_col(n.range.begin);
      out.push_back(fmt::format("  note: {} ({}:{})", n.message, at.line, at.column));
    }
  }
  return out;
}

using Lines = std::vector<std::string>;

const char* k_native_domain = R"(domain rooms
category Ball, Room
predicate at(b: Ball, r: Room)
predicate holding(b: Ball)
operation Pick(b: Ball, r: Room)
  requires att(b, r), holding(b, r), at(r, b)
  effects holding(b)
)";

const char* k_pddl_domain = R"((define (domain rooms)
  (:requirements :typing :action-costs)
  (:types ball room)
  (:predicates (at ?b - ball ?r - room) (holding ?b - ball))
  (:functions (total-cost) - number (len ?r - room) - number)
  (:action pick
    :parameters (?b - ball ?r - room)
    :precondition (and (at ?b ?r))
    :effect (and (holding ?b) (increase (total-cost) (len ?r)))))
)";

}  // namespace

TEST_CASE("native schemas: unknown predicate, arity and argument types") {
  auto d = parse_native_domain(make_source("d.t2r", k_native_domain));
  REQUIRE_FALSE(d.ok());
  CHECK(lines(d.diagnostics()) == Lines{"6:12 E204 unknown predicate 'att'", "  note: did you mean 'at'?",
                                        "6:23 E205 predicate 'holding' takes 1 argument(s), 2 given",
                                        "  note: 'holding' is declared here (4:11)",
                                        "6:41 E206 argument 1 of 'at' must be Ball, but 'r' is Room",
                                        "6:44 E206 argument 2 of 'at' must be Room, but 'b' is Ball"});
}

TEST_CASE("native tasks: unknown predicate, arity and argument types of ground atoms") {
  std::string fixed = k_native_domain;
  const std::string bad = "att(b, r), holding(b, r), at(r, b)";
  fixed.replace(fixed.find(bad), bad.size(), "at(b, r)");
  auto d = parse_native_domain(make_source("d.t2r", fixed));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  auto t = parse_native_task(make_source("t.task",
                                         "task t\ndomain rooms\nobjects Ball, Room\n"
                                         "init att(Ball, Room), holding(Ball, Room), at(Room, Ball)\n"
                                         "goal holding(Ball)\n"),
                             d.value());
  REQUIRE_FALSE(t.ok());
  CHECK(lines(t.diagnostics()) == Lines{"4:6 E204 unknown predicate 'att'", "  note: did you mean 'at'?",
                                        "4:23 E205 predicate 'holding' takes 1 argument(s), 2 given",
                                        "  note: 'holding' is declared here (4:11)",
                                        "4:47 E206 argument 1 of 'at' must be Ball, but 'Room' is Room",
                                        "4:53 E206 argument 2 of 'at' must be Room, but 'Ball' is Ball"});
}

TEST_CASE("PDDL schemas and cost functions: unknown names, arity and argument types") {
  std::string text = k_pddl_domain;
  text.replace(text.find("(and (at ?b ?r))"), 16, "(and (att ?b ?r) (holding ?b ?r) (at ?r ?b))");
  auto d = parse_pddl_domain(make_source("d.pddl", text));
  REQUIRE_FALSE(d.ok());
  CHECK(lines(d.diagnostics()) == Lines{"8:25 E204 unknown predicate 'att'", "  note: did you mean 'at'?",
                                        "8:36 E205 predicate 'holding' takes 1 argument(s), 2 given",
                                        "  note: declared here (4:42)",
                                        "8:56 E206 argument 1 of 'at' must be ball, but '?r' is room",
                                        "8:59 E206 argument 2 of 'at' must be room, but '?b' is ball"});

  for (auto [cost, expected] : std::vector<std::pair<std::string, Lines>>{
           {"(lenn ?r)", {"9:55 E204 unknown function 'lenn'", "  note: did you mean 'len'?"}},
           {"(len ?r ?b)", {"9:54 E205 function 'len' takes 1 argument(s), 2 given", "  note: declared here (5:38)"}},
           {"(len ?b)", {"9:59 E206 argument 1 of 'len' must be room, but '?b' is ball"}}}) {
    std::string t = k_pddl_domain;
    t.replace(t.find("(len ?r)"), 8, cost);
    auto bad = parse_pddl_domain(make_source("d.pddl", t));
    REQUIRE_FALSE(bad.ok());
    CHECK(lines(bad.diagnostics()) == expected);
  }
}

TEST_CASE("PDDL problems: ground atoms and function values") {
  auto d = parse_pddl_domain(make_source("d.pddl", k_pddl_domain));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  auto t = parse_pddl_problem(make_source("p.pddl", R"((define (problem p) (:domain rooms)
  (:objects b1 - ball kitchen - room)
  (:init (att b1 kitchen) (holding b1 kitchen) (at kitchen b1)
         (= (lenn kitchen) 1) (= (len kitchen b1) 3) (= (len b1) 2))
  (:goal (holding b1))))"),
                              d.value());
  REQUIRE_FALSE(t.ok());
  // The function values' arity and types are the builder's findings, reported after the reader's.
  CHECK(lines(t.diagnostics()) == Lines{"3:11 E204 unknown predicate 'att'", "  note: did you mean 'at'?",
                                        "3:27 E205 predicate 'holding' takes 1 argument(s), 2 given",
                                        "3:52 E206 argument 1 of 'at' must be ball, but 'kitchen' is room",
                                        "3:60 E206 argument 2 of 'at' must be room, but 'b1' is ball",
                                        "4:14 E204 unknown function 'lenn'", "  note: did you mean 'len'?",
                                        "4:31 E205 function 'len' takes 1 argument(s), 2 given",
                                        "4:54 E206 argument 1 of 'len' must be room, but 'b1' is ball"});
}

TEST_CASE("state text: the same findings under E240, E242 and E243") {
  auto d = parse_pddl_domain(make_source("d.pddl", k_pddl_domain));
  REQUIRE(d.ok());
  auto t = parse_pddl_problem(make_source("p.pddl",
                                          "(define (problem p) (:domain rooms)\n"
                                          "  (:objects b1 - ball kitchen - room)\n"
                                          "  (:init (at b1 kitchen)) (:goal (holding b1)))"),
                              d.value());
  REQUIRE(t.ok());
  auto s =
      read_state_atoms(make_source("s.txt", "att(b1, kitchen)\nholding(b1, kitchen)\n(at kitchen b1)\n"), *t.value());
  REQUIRE_FALSE(s.ok());
  CHECK(lines(s.diagnostics()) == Lines{"1:1 E240 unknown predicate 'att'", "  note: did you mean 'at'?",
                                        "2:1 E242 'holding' takes 1 argument(s), 2 given",
                                        "3:5 E243 argument 1 of 'at' must be a ball, but 'kitchen' is a room",
                                        "3:13 E243 argument 2 of 'at' must be a room, but 'b1' is a ball"});
}
