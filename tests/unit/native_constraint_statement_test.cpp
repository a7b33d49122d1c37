// The Constraint Statement text, pinned: it is what the LLM prompt contains.
#include <catch2/catch.hpp>

#include "t2r/translators/constraint_statement.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/native_fixtures.hpp"

using t2r::translators::render_constraint_statement;

TEST_CASE("the Constraint Statement of a small domain, in the paper's notation") {
  auto d = t2r_test::parse_domain_text(
               "domain d\nFruit = {Apple, Pear}\nPickable = {Fruit, Mug}\ncategory Robot\nPickable(Pick)\n"
               "Fruit(Slice, Pick)\noperation Pick(x: Pickable)\noperation Slice(x: Fruit)\n")
               .value();
  CHECK(render_constraint_statement(*d) ==
        "Object declarations:\n"
        "Fruit = {Apple, Pear}\n"
        "Pickable = {Fruit, Mug}\n"
        "\n"
        "Operation declarations:\n"
        "Pickable(Pick)\n"
        "Fruit(Slice, Pick)\n");
}

TEST_CASE("with a task, the scene's objects follow, all and per group") {
  auto d = t2r_test::kitchen();
  auto t = t2r_test::parse_task_text(t2r_test::wash_lettuce_task, d).value();
  CHECK(render_constraint_statement(*d, t.get()) ==
        "Object declarations:\n"
        "Fruit = {Apple, Tomato, Lettuce}\n"
        "Tableware = {Bowl, Plate}\n"
        "Utensil = {Knife}\n"
        "Pickable = {Fruit, Tableware, Utensil}\n"
        "Receptacle = {Fridge, SinkBasin, Bowl}\n"
        "Openable = {Fridge}\n"
        "\n"
        "Operation declarations:\n"
        "Pickable(Pick, Put)\n"
        "Fruit(Slice)\n"
        "Openable(Open, Close)\n"
        "\n"
        "Objects in the scene: Robot1, MainFridge, Lettuce, SinkBasin, Apple_2, Knife1\n"
        "Fruit: Lettuce, Apple_2\n"
        "Utensil: Knife1\n"
        "Pickable: Lettuce, Apple_2, Knife1\n"
        "Receptacle: MainFridge, SinkBasin\n"
        "Openable: MainFridge\n");
}

TEST_CASE("a domain without declarations gets them from its schemas' first parameters") {
  auto task = t2r_test::gripper_task(2);
  CHECK(render_constraint_statement(task->domain(), task.get()) ==
        "Operation declarations:\n"
        "Room(move)\n"
        "Ball(pick, drop)\n"
        "\n"
        "Objects in the scene: A, B, Left, Right, Ball1, Ball2\n");
}
