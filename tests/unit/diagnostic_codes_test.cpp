// Diagnostics that no other test reaches: each bad input below must produce exactly its documented code
// (docs/error-codes.md), with a position where there is one.
#include <chrono>
#include <string>

#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/pddl.hpp"
#include "t2r/translators/scene_json.hpp"
#include "t2r/translators/state_text.hpp"
#include "t2r_test/pddl_helpers.hpp"
#include "t2r_test/temp_dir.hpp"

namespace {

using namespace t2r;

const char* const gripper_domain = R"((define (domain gripper)
  (:requirements :strips :typing)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free ?g - gripper) (carry ?o - ball ?g - gripper))
  (:action move :parameters (?from ?to - room) :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?obj - ball ?room - room ?gripper - gripper)
    :precondition (and (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))))";

std::string gripper_problem(const std::string& goal) {
  return R"((define (problem p) (:domain gripper)
  (:objects rooma roomb - room ball1 ball2 - ball left right - gripper)
  (:init (at-robby rooma) (free left) (free right) (at ball1 rooma) (at ball2 rooma))
  (:goal )" +
         goal + "))";
}

domain::DomainPtr gripper() {
  return translators::parse_pddl_domain(domain::make_source("d.pddl", gripper_domain)).value();
}

domain::TaskPtr gripper_task(const std::string& goal = "(at ball1 roomb)") {
  return translators::parse_pddl_problem(domain::make_source("p.pddl", gripper_problem(goal)), gripper()).value();
}

// The codes of the diagnostics, in order, each with its 1-based line:column when it has a position.
std::string codes(const domain::Diagnostics& ds) {
  std::string out;
  for (const auto& d : ds) {
    if (!out.empty()) out += " ";
    out += d.code;
    if (d.range.valid()) {
      auto lc = d.range.file->line_col(d.range.begin);
      out += "@" + std::to_string(lc.line) + ":" + std::to_string(lc.column);
    }
  }
  return out;
}

std::string walkplace_scene_text() {
  auto f = translators::read_source(T2R_SOURCE_DIR "/tasks/scenes/walkplace.json");
  REQUIRE(f.ok());
  return f.value()->text();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("E002: a file with a NUL byte is not a text file", "[diagnostics]") {
  t2r_test::TempDir dir("codes");
  const std::string path = dir.write("bin.t2r", std::string("domain x\n\0\n", 11));
  auto d = translators::load_domain(path);
  REQUIRE_FALSE(d.ok());
  CHECK(codes(d.diagnostics()) == "E002@2:1");
}

TEST_CASE("W151 and W152: ignored t2r comments and costs without :action-costs", "[diagnostics]") {
  std::string text =
      replaced(gripper_domain, "(:types room ball gripper)", "(:types room ball gripper)\n  ; t2r:also ball");
  auto d = translators::parse_pddl_domain(domain::make_source("d.pddl", text));
  REQUIRE(d.ok());
  CHECK(codes(d.diagnostics()) == "W151@4:3");

  text = replaced(gripper_domain, "(not (at-robby ?from))))", "(not (at-robby ?from)) (increase (total-cost) 2)))");
  auto c = translators::parse_pddl_domain(domain::make_source("d.pddl", text));
  REQUIRE(c.ok());
  CHECK(codes(c.diagnostics()) == "W152@6:56");
}

TEST_CASE("W211: a goal asking for an atom and its negation", "[diagnostics]") {
  std::string text = replaced(gripper_domain, ":strips :typing", ":strips :typing :negative-preconditions");
  auto d = translators::parse_pddl_domain(domain::make_source("d.pddl", text));
  REQUIRE(d.ok());
  auto t = translators::parse_pddl_problem(
      domain::make_source("p.pddl", gripper_problem("(and (at ball1 roomb) (not (at ball1 roomb)))")), d.value());
  INFO(codes(t.diagnostics()));
  REQUIRE(t.ok());
  CHECK(codes(t.diagnostics()) == "W211@4:32");
}

TEST_CASE("E501: grounding stops at its action limit", "[diagnostics]") {
  engine::GroundingOptions o;
  o.max_actions = 3;
  auto g = engine::ground(gripper_task(), o);
  REQUIRE_FALSE(g.ok());
  CHECK(codes(g.diagnostics()) == "E501");
  CHECK(g.diagnostics().begin()->message.find("more than 3 actions") != std::string::npos);
  o.max_actions = 1000;
  CHECK(engine::ground(gripper_task(), o).ok());
}

namespace {
// 40 objects and a 5-parameter action: 10^8 bindings.
domain::TaskPtr wide_task(const std::string& precondition) {
  auto d =
      translators::parse_pddl_domain(domain::make_source("wide.pddl",
                                                         "(define (domain wide) (:predicates (q ?x ?y) (r ?x))\n"
                                                         "  (:action a :parameters (?a ?b ?c ?d ?e) :precondition " +
                                                             precondition + " :effect (r ?e)))"));
  REQUIRE(d.ok());
  std::string objects;
  for (int i = 0; i < 40; ++i) objects += " o" + std::to_string(i);
  auto t = translators::parse_pddl_problem(
      domain::make_source("wide-p.pddl", "(define (problem wp) (:domain wide) (:objects" + objects +
                                             ") (:init (q o1 o1)) (:goal (r o1)))"),
      d.value());
  REQUIRE(t.ok());
  return t.value();
}

domain::TaskPtr slow_grounding_task() {
  const auto [domain_text, problem_text] = t2r_test::slow_grounding_pddl();
  auto d = translators::parse_pddl_domain(domain::make_source("slow.pddl", domain_text));
  REQUIRE(d.ok());
  auto t = translators::parse_pddl_problem(domain::make_source("slow-p.pddl", problem_text), d.value());
  REQUIRE(t.ok());
  return t.value();
}
}  // namespace

TEST_CASE("grounding binds first the parameters the precondition constrains most") {
  // Bound in declaration order, ?e would come last and each of the 10^8 bindings would be tried; bound first, each
  // literal prunes once its other variable is bound. The same single action either way.
  const auto t0 = std::chrono::steady_clock::now();
  auto g = engine::ground(wide_task("(and (q ?a ?e) (q ?b ?e) (q ?c ?e) (q ?d ?e))"));
  REQUIRE(g.ok());
  CHECK(g.value().num_actions() == 1);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
}

TEST_CASE("E501 is found before any action is built, and names the schema", "[diagnostics]") {
  engine::GroundingOptions o;
  o.max_actions = 1'000;
  auto g = engine::ground(wide_task("(and)"), o);  // stops after 1,001 bindings, not 10^8
  REQUIRE_FALSE(g.ok());
  CHECK(codes(g.diagnostics()) == "E501");
  REQUIRE(g.diagnostics().begin()->notes.size() == 1);
  CHECK(g.diagnostics().begin()->notes[0].message == "counted while instantiating 'a' (5 parameter(s))");
}

TEST_CASE("E502 and E503: grounding stops at the caller's time and memory limits", "[diagnostics]") {
  engine::GroundingOptions o;
  o.deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  const auto t0 = std::chrono::steady_clock::now();
  auto g = engine::ground(slow_grounding_task(), o);
  REQUIRE_FALSE(g.ok());
  CHECK(codes(g.diagnostics()) == "E502");
  CHECK(g.diagnostics().begin()->message == "grounding task 'sp' did not finish within the time limit");
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20));

  engine::GroundingOptions m;
  m.memory_limit_bytes = 200;  // less than one action takes
  auto small = engine::ground(gripper_task(), m);
  REQUIRE_FALSE(small.ok());
  CHECK(codes(small.diagnostics()) == "E503");
  m.memory_limit_bytes = 1 << 20;
  CHECK(engine::ground(gripper_task(), m).ok());
}

TEST_CASE("E240 and E243: a state naming an unknown predicate or an argument of the wrong type", "[diagnostics]") {
  auto task = gripper_task();
  auto unknown =
      translators::read_state_atoms(domain::make_source("s.txt", "at-robby(rooma)\ncary(ball1, left)\n"), *task);
  REQUIRE_FALSE(unknown.ok());
  CHECK(codes(unknown.diagnostics()) == "E240@2:1");
  CHECK(unknown.diagnostics().begin()->notes.size() == 1);  // did you mean 'carry'?

  auto typed = translators::read_state_atoms(domain::make_source("s.txt", "(carry left ball1)\n"), *task);
  REQUIRE_FALSE(typed.ok());
  CHECK(codes(typed.diagnostics()).rfind("E243@1:", 0) == 0);

  auto fine = translators::read_state_atoms(domain::make_source("s.txt", "(carry ball1 left)\n"), *task);
  REQUIRE(fine.ok());
  CHECK(fine.value().size() == 1);
}

TEST_CASE("scene codes: E601, E608, E609, E610, E510, W602", "[diagnostics][scene]") {
  const std::string walkplace = walkplace_scene_text();
  auto read = [](const std::string& text) { return translators::read_scene(domain::make_source("s.json", text)); };

  SECTION("E601: a scene is a JSON object") {
    auto s = read("[1, 2]");
    REQUIRE_FALSE(s.ok());
    CHECK(codes(s.diagnostics()) == "E601@1:1");
  }
  SECTION("E608: two rooms share a name") {
    auto s = read(replaced(walkplace, R"({"name": "Hall",)", R"({"name": "Kitchen",)"));
    REQUIRE_FALSE(s.ok());
    CHECK(codes(s.diagnostics()).find("E608") != std::string::npos);
  }
  SECTION("E609: a planar arm has 1 to 6 links") {
    auto s = read(replaced(walkplace, R"("links": [0.5, 0.4])", R"("links": [])"));
    REQUIRE_FALSE(s.ok());
    CHECK(codes(s.diagnostics()).find("E609") != std::string::npos);
  }
  SECTION("E610: an empty list of interaction poses") {
    auto s = read(replaced(walkplace,
                           R"("interaction": [[4.2, 2.5, 0], {"pose": [6.0, 2.5, 3.1416], "reach": [5.25, 2.5]}])",
                           R"("interaction": [])"));
    REQUIRE_FALSE(s.ok());
    CHECK(codes(s.diagnostics()) == "E610@21:21");
  }
  SECTION("E510: at most 64 doors") {
    std::string doors;
    for (int i = 0; i < 65; ++i) {
      doors += (i ? ", " : "") + std::string(R"({"name": "D)") + std::to_string(i) +
               R"j(", "polygon": [[5, 2], [5.2, 2], [5.2, 3], [5, 3]], "open_when": "not closed(Door1)"})j";
    }
    const std::string door1 =
        R"j({"name": "Door1", "polygon": [[5, 2], [5.2, 2], [5.2, 3], [5, 3]], "open_when": "not closed(Door1)"})j";
    auto s = read(replaced(walkplace, door1, doors));
    REQUIRE_FALSE(s.ok());
    CHECK(codes(s.diagnostics()).find("E510") != std::string::npos);
  }
  SECTION("W602: navigation without robot_at") {
    auto s = read(replaced(walkplace, R"("robot_at": "near",)", ""));
    REQUIRE(s.ok());
    auto problem = translators::load_problem(T2R_SOURCE_DIR "/tasks/domains/walkplace.t2r",
                                             T2R_SOURCE_DIR "/tasks/realworld/walk_place.task");
    REQUIRE(problem.ok());
    CHECK(codes(translators::check_scene(s.value(), *problem.value().task)) == "W602");
  }
}
