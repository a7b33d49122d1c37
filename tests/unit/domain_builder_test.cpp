#include <catch2/catch.hpp>

#include "t2r/domain/domain.hpp"
#include "t2r/domain/task.hpp"
#include "t2r_test/models.hpp"

using namespace t2r::domain;
using t2r_test::atom;
using t2r_test::v;

TEST_CASE("groups form a DAG and subtyping is transitive") {
  DomainBuilder b("k");
  TypeId fruit = b.add_type("Fruit");
  TypeId pickable = b.add_type("Pickable");
  TypeId sliceable = b.add_type("Sliceable");
  TypeId apple = b.add_type("Apple");
  b.add_parent(apple, fruit);
  b.add_parent(apple, sliceable);
  b.add_parent(fruit, pickable);
  auto d = std::move(b).build();
  REQUIRE(d.ok());
  const Domain& dom = *d.value();
  CHECK(dom.is_subtype(apple, pickable));
  CHECK(dom.is_subtype(apple, sliceable));
  CHECK_FALSE(dom.is_subtype(fruit, apple));
  CHECK(dom.is_subtype(pickable, Domain::object_type()));
  CHECK(dom.categories() == std::vector<TypeId>{apple});
  CHECK(dom.groups_of(apple) == std::vector<TypeId>{fruit, pickable, sliceable});
  CHECK(dom.find_type("APPLE") == apple);
}

TEST_CASE("a group that contains itself is an error") {
  DomainBuilder b("k");
  TypeId a = b.add_type("A");
  TypeId c = b.add_type("C");
  b.add_parent(a, c);
  b.add_parent(c, a);
  auto d = std::move(b).build();
  REQUIRE_FALSE(d.ok());
  REQUIRE(d.diagnostics().size() == 1);
  CHECK(d.diagnostics().items()[0].code == "E202");
  CHECK(d.diagnostics().items()[0].message == "group 'A' contains itself");
}

TEST_CASE("seal_types: the hierarchy is complete before build, and a cycle is reported once") {
  DomainBuilder b("k");
  TypeId fruit = b.add_type("Fruit");
  TypeId apple = b.add_type("Apple");
  TypeId knife = b.add_type("Knife");
  b.add_parent(apple, fruit);
  REQUIRE(b.seal_types());
  CHECK(b.partial().is_subtype(apple, fruit));
  CHECK(b.partial().is_subtype(knife, Domain::object_type()));
  CHECK_FALSE(b.partial().is_subtype(knife, fruit));
  CHECK(b.partial().categories() == std::vector<TypeId>{apple, knife});
  auto d = std::move(b).build();
  REQUIRE(d.ok());
  CHECK(d.value()->categories() == std::vector<TypeId>{apple, knife});  // not listed twice

  DomainBuilder c("k");
  TypeId a = c.add_type("A");
  TypeId g = c.add_type("G");
  c.add_parent(a, g);
  c.add_parent(g, a);
  CHECK_FALSE(c.seal_types());
  REQUIRE(c.diagnostics().size() == 1);
  CHECK(c.diagnostics().items()[0].code == "E202");
  auto e = std::move(c).build();
  REQUIRE_FALSE(e.ok());
  CHECK(e.diagnostics().size() == 1);
}

TEST_CASE("duplicate names differ only in case are rejected") {
  DomainBuilder b("k");
  b.add_type("Apple");
  CHECK_FALSE(b.add_type("apple").valid());
  auto d = std::move(b).build();
  REQUIRE_FALSE(d.ok());
  CHECK(d.diagnostics().items()[0].code == "E201");
}

TEST_CASE("schema literals are checked for arity and type") {
  DomainBuilder b("k");
  TypeId room = b.add_type("Room");
  TypeId ball = b.add_type("Ball");
  PredicateId at = b.add_predicate({"at", {{"b", ball}, {"r", room}}});
  b.add_schema(Schema{"bad", {{"r", room}}, {{atom(at, {v(0)})}}, {}});
  b.add_schema(Schema{"worse", {{"r", room}}, {{atom(at, {v(0), v(0)})}}, {}});
  auto d = std::move(b).build();
  REQUIRE_FALSE(d.ok());
  REQUIRE(d.diagnostics().size() == 2);
  CHECK(d.diagnostics().items()[0].code == "E205");
  CHECK(d.diagnostics().items()[1].code == "E206");
  CHECK(d.diagnostics().items()[1].message == "operation 'worse': argument 1 of 'at' must be Ball, but 'r' is Room");
}

TEST_CASE("operation declarations answer which operations a group allows") {
  DomainBuilder b("k");
  TypeId fruit = b.add_type("Fruit");
  TypeId apple = b.add_type("Apple");
  TypeId mug = b.add_type("Mug");
  b.add_parent(apple, fruit);
  SchemaId slice = b.add_schema(Schema{"Slice", {{"x", fruit}}, {}, {}});
  b.add_declaration(OperationDeclaration{fruit, {slice}});
  auto d = std::move(b).build();
  REQUIRE(d.ok());
  CHECK(d.value()->operation_declared_for(slice, apple));
  CHECK_FALSE(d.value()->operation_declared_for(slice, mug));
  CHECK(d.value()->declared_operations(apple) == std::vector<SchemaId>{slice});
}

TEST_CASE("task atoms are type-checked and duplicates merged") {
  DomainPtr d = t2r_test::gripper_domain();
  TaskBuilder b(d, "t");
  ObjectId a = b.add_object("A", d->find_type("Room"));
  ObjectId ball = b.add_object("Ball1", d->find_type("Ball"));
  b.add_init({d->find_predicate("at-robby"), {a}});
  b.add_init({d->find_predicate("at-robby"), {a}});
  b.add_init({d->find_predicate("at"), {ball, a}});
  SECTION("valid") {
    auto t = std::move(b).build();
    REQUIRE(t.ok());
    CHECK(t.value()->init().size() == 2);
    CHECK(t.value()->to_string(t.value()->init()[1]) == "at(Ball1, A)");
  }
  SECTION("wrong type") {
    b.add_init({d->find_predicate("at"), {a, a}});
    auto t = std::move(b).build();
    REQUIRE_FALSE(t.ok());
    CHECK(t.diagnostics().items()[0].code == "E206");
    CHECK(t.diagnostics().items()[0].message == "argument 1 of 'at' must be Ball, but 'A' is Room");
  }
  SECTION("duplicate object") {
    CHECK_FALSE(b.add_object("ball1", d->find_type("Ball")).valid());
    auto t = std::move(b).build();
    REQUIRE_FALSE(t.ok());
    CHECK(t.diagnostics().items()[0].code == "E201");
  }
}
