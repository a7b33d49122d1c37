#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/translators/plan.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/pddl_helpers.hpp"

using namespace t2r::domain;
using t2r::translators::read_plan_text;
using t2r::translators::resolve_plan;
using t2r::translators::write_plan_paper;
using t2r::translators::write_plan_pddl;
using t2r_test::diagnostic_lines;

namespace {

// Fruit = {Apple}, Tableware = {Mug}, Pickable = {Fruit, Tableware}; Fruit(Slice), Pickable(Pick).
// Wash takes any Pickable but is declared for Tableware only.
TaskPtr kitchen() {
  using t2r_test::atom;
  using t2r_test::v;
  DomainBuilder b("kitchen");
  TypeId fruit = b.add_type("Fruit"), tableware = b.add_type("Tableware"), pickable = b.add_type("Pickable");
  TypeId apple = b.add_type("Apple"), mug = b.add_type("Mug"), place = b.add_type("Place");
  b.add_parent(apple, fruit);
  b.add_parent(mug, tableware);
  b.add_parent(fruit, pickable);
  b.add_parent(tableware, pickable);
  PredicateId holding = b.add_predicate({"holding", {{"x", pickable}}});
  SchemaId pick =
      b.add_schema({"Pick", {{"x", pickable}, {"r", place}}, {}, {Effect{{}, {}, {atom(holding, {v(0)})}}}});
  SchemaId slice = b.add_schema({"Slice", {{"x", fruit}}, {}, {}});
  SchemaId wash = b.add_schema({"Wash", {{"x", pickable}}, {}, {}, 3});
  b.add_declaration({pickable, {pick}});
  b.add_declaration({fruit, {slice}});
  b.add_declaration({tableware, {wash}});
  auto d = std::move(b).build();
  REQUIRE(d.ok());
  TaskBuilder tb(d.value(), "t");
  tb.add_object("Apple", apple);
  tb.add_object("Mug", mug);
  tb.add_object("Table", place);
  return std::move(tb).build().value();
}

}  // namespace

TEST_CASE("Plans resolve case-insensitively and are written in both notations") {
  TaskPtr t = kitchen();
  auto text = read_plan_text(make_source("plan", "(pick APPLE table)\n(slice apple)\n(wash mug)\n"));
  REQUIRE(text.ok());
  auto plan = resolve_plan(text.value(), *t);
  INFO(render(plan.diagnostics()));
  REQUIRE(plan.ok());
  CHECK(plan.diagnostics().empty());
  REQUIRE(plan.value().steps.size() == 3);
  CHECK(plan.value().steps[0].schema == t->domain().find_schema("Pick"));
  CHECK(plan.value().steps[0].args == std::vector<ObjectId>{t->find_object("Apple"), t->find_object("Table")});
  CHECK(location_string(plan.value().steps[1].range) == "plan:2:1");
  CHECK(write_plan_pddl(*t, plan.value()) ==
        "(pick apple table)\n(slice apple)\n(wash mug)\n; cost = 5 (general cost)\n");
  CHECK(write_plan_paper(*t, plan.value()) == "Pick(Apple, Table)\nSlice(Apple)\nWash(Mug)\n");

  auto g = t2r_test::gripper_task(2);
  auto gt = read_plan_text(make_source("p", "[\"Pick(Ball1, A, Left)\", \"Move(A, B)\"]"));
  REQUIRE(gt.ok());
  auto gp = resolve_plan(gt.value(), *g);
  REQUIRE(gp.ok());
  CHECK(write_plan_pddl(*g, gp.value()) == "(pick ball1 a left)\n(move a b)\n; cost = 2 (unit cost)\n");
}

TEST_CASE("Plan resolution reports every problem with its position") {
  TaskPtr t = kitchen();
  auto text = read_plan_text(make_source("plan",
                                         "Pik(Apple, Table)\nPick(Aple, Table)\nPick(Apple)\nSlice(Mug)\n"
                                         "Wash(Apple)\nSlice(Apple)\n"));
  REQUIRE(text.ok());
  auto plan = resolve_plan(text.value(), *t);
  REQUIRE(!plan.ok());
  const auto& ds = plan.diagnostics();
  auto lines = diagnostic_lines(ds);
  REQUIRE(lines.size() == 4);
  CHECK(lines[0] == "plan:1:1: E303: unknown operation 'Pik'");
  CHECK(ds.items()[0].notes[0].message == "did you mean 'Pick'?");
  CHECK(lines[1] == "plan:2:6: E304: unknown object 'Aple': the task has no such object");
  CHECK(ds.items()[1].notes[0].message == "did you mean 'Apple' or 'Table'?");
  CHECK(lines[2] == "plan:3:1: E305: 'Pick' takes 2 arguments, 1 given");
  CHECK(ds.items()[2].notes[0].message == "the operation is Pick(x: Pickable, r: Place)");
  CHECK(lines[3] == "plan:4:7: E306: Slice's 1st parameter x is Fruit; Mug is Mug (Tableware, Pickable)");
  CHECK(ds.items()[3].notes[0].message == "'Slice' is also not declared for Mug: the domain declares it for Fruit");
}

TEST_CASE("An operation its object's group does not declare resolves; the verifier alone rejects it (E403)") {
  TaskPtr t = kitchen();
  auto text = read_plan_text(make_source("plan", "[{\"action\": \"wash\", \"args\": [\"apple\"]}]"));
  REQUIRE(text.ok());
  auto plan = resolve_plan(text.value(), *t);
  REQUIRE(plan.ok());
  CHECK(plan.diagnostics().empty());  // one finding, worded once: the verifier's
  auto g = t2r::engine::ground(t);
  REQUIRE(g.ok());
  std::vector<t2r::engine::ActionCall> calls{{plan->steps[0].schema, plan->steps[0].args}};
  std::vector<SourceRange> ranges{plan->steps[0].range};
  auto v = t2r::engine::verify_plan(g.value(), g->initial_state(), calls, {}, &ranges);
  CHECK(v.verdict == t2r::engine::VerifyVerdict::Undeclared);
  auto lines = diagnostic_lines(v.diagnostics);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0] ==
        "plan:1:2: E403: step 1, Wash(Apple): 'Wash' is not declared for Apple, which is Apple (Fruit, Pickable)");
  CHECK(v.diagnostics.items()[0].notes[0].message == "the domain declares 'Wash' for Tableware");
  CHECK(v.text ==
        "Operation not allowed: step 1, Wash(Apple): 'Wash' is not declared for Apple, which is Apple (Fruit, "
        "Pickable) (the domain declares 'Wash' for Tableware).\nApart from that, the plan executes and reaches the "
        "goal.");
  // --allow-undeclared: the same plan is valid.
  t2r::engine::VerifyOptions relaxed;
  relaxed.require_declared = false;
  auto ok = t2r::engine::verify_plan(g.value(), g->initial_state(), calls, relaxed, &ranges);
  CHECK(ok.valid());
  CHECK(ok.diagnostics.empty());
  CHECK(ok.text == "Plan valid: 1 step, cost 3, the goal holds.");
}
