// The printer: golden output, parse∘print identity on the model, print∘parse∘print fixed point.
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "t2r/translators/native_parser.hpp"
#include "t2r/translators/native_printer.hpp"
#include "t2r_test/model_equal.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/native_fixtures.hpp"

using namespace t2r::domain;
using namespace t2r::translators;

namespace {

DomainPtr reparse(const Domain& d) {
  std::string text = print_native_domain(d);
  auto r = parse_native_domain(make_source("printed.t2r", text));
  INFO(text);
  INFO(render(r.diagnostics()));
  REQUIRE(r.ok());
  return r.value();
}

TaskPtr reparse(const Task& t, const DomainPtr& d) {
  std::string text = print_native_task(t);
  auto r = parse_native_task(make_source("printed.task", text), d);
  INFO(text);
  INFO(render(r.diagnostics()));
  REQUIRE(r.ok());
  return r.value();
}

}  // namespace

TEST_CASE("a small domain prints as pinned") {
  auto d = t2r_test::parse_domain_text(
               "domain d\nG = {A, B}\nH = {G, C}\ncategory R\nconstant R1: R\nH(Op)\npredicate p(x: H)\n"
               "predicate q\noperation Op(x: G, y: C)\n  requires p(x), not q, x != y\n  effects q, not p(x)\n"
               "           forall z: G when p(z): not p(z)\n  cost 3\n")
               .value();
  CHECK(print_native_domain(*d) ==
        "domain d\n"
        "\n"
        "G = {A, B}\n"
        "H = {G, C}\n"
        "category R\n"
        "\n"
        "constant R1: R\n"
        "\n"
        "H(Op)\n"
        "\n"
        "predicate p(x: H)\n"
        "predicate q\n"
        "\n"
        "operation Op(x: G, y: C)\n"
        "  requires p(x), not q, x != y\n"
        "  effects  q, not p(x)\n"
        "           forall z: G when p(z): not p(z)\n"
        "  cost 3\n");
}

TEST_CASE("the kitchen fixture round-trips through the printer") {
  auto d = t2r_test::kitchen();
  auto again = reparse(*d);
  CHECK(t2r_test::domain_difference(*d, *again) == "");
  CHECK(print_native_domain(*again) == print_native_domain(*d));

  auto t = t2r_test::parse_task_text(t2r_test::wash_lettuce_task, d).value();
  auto t2 = reparse(*t, again);
  CHECK(t2r_test::task_difference(*t, *t2) == "");
  CHECK(print_native_task(*t2) == print_native_task(*t));
}

TEST_CASE("the shipped kitchen domain and its tasks round-trip") {
  std::string dir = std::string(T2R_SOURCE_DIR) + "/tasks/";
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  auto d = parse_native_domain(make_source("kitchen.t2r", read(dir + "domains/kitchen.t2r")));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  auto again = reparse(*d.value());
  CHECK(t2r_test::domain_difference(*d.value(), *again) == "");
  CHECK(print_native_domain(*again) == print_native_domain(*d.value()));
  auto t = parse_native_task(make_source("wash_lettuce.task", read(dir + "kitchen/wash_lettuce.task")), d.value());
  INFO(render(t.diagnostics()));
  REQUIRE(t.ok());
  auto t2 = reparse(*t.value(), again);
  CHECK(t2r_test::task_difference(*t.value(), *t2) == "");
}

TEST_CASE("a model built in code round-trips (names with '-', explicit object categories)") {
  auto task = t2r_test::gripper_task(3);
  auto d = reparse(task->domain());
  CHECK(t2r_test::domain_difference(task->domain(), *d) == "");
  auto t = reparse(*task, d);
  CHECK(t2r_test::task_difference(*task, *t) == "");
  CHECK(print_native_task(*task) ==
        "task gripper-3\n"
        "domain gripper\n"
        "objects\n"
        "  A: Room, B: Room, Left: Gripper, Right: Gripper, Ball1: Ball, Ball2: Ball, Ball3: Ball\n"
        "init\n"
        "  at-robby(A)\n"
        "  free(Left)\n"
        "  free(Right)\n"
        "  at(Ball1, A)\n"
        "  at(Ball2, A)\n"
        "  at(Ball3, A)\n"
        "goal\n"
        "  at(Ball1, B)\n"
        "  at(Ball2, B)\n"
        "  at(Ball3, B)\n");
}

TEST_CASE("printing is a fixed point even when groups are named before their own line") {
  // Ids in file order of first mention would put C before B; the printer must not depend on that.
  auto d = t2r_test::parse_domain_text("domain d\nA = {C}\nB = {Z}\nC = {Y}\ncategory Q\n").value();
  std::string once = print_native_domain(*d);
  auto again = reparse(*d);
  CHECK(print_native_domain(*again) == once);
  CHECK(t2r_test::domain_difference(*d, *again) == "");
}

TEST_CASE("strings and keyword-named predicates survive printing") {
  auto d = t2r_test::parse_domain_text("domain d\npredicate goal\npredicate effects\n").value();
  auto t = t2r_test::parse_task_text(
               "task t\ndirective \"Say \\\"hi\\\"\\n\\\\ twice\"\ninit\n  goal()\ngoal\n  goal(), effects()\n"
               "interference i\n  when goal()\n  says \"a \\\"b\\\"\"\n  type none-impactful\n  effects not goal()\n",
               d)
               .value();
  CHECK(t->directive() == "Say \"hi\"\n\\ twice");
  std::string text = print_native_task(*t);
  CHECK(text ==
        "task t\n"
        "domain d\n"
        "directive \"Say \\\"hi\\\"\\n\\\\ twice\"\n"
        "init\n"
        "  goal()\n"
        "goal\n"
        "  goal()\n"
        "  effects()\n"
        "interference i\n"
        "  when goal()\n"
        "  says \"a \\\"b\\\"\"\n"
        "  type none-impactful\n"
        "  effects not goal()\n");
  auto t2 = reparse(*t, d);
  CHECK(t2r_test::task_difference(*t, *t2) == "");
  CHECK(quote_native_string("a\"b\\c\nd") == "\"a\\\"b\\\\c\\nd\"");
}

TEST_CASE("the equality check notices differences") {
  auto a = t2r_test::parse_domain_text("domain d\nG = {A, B}\npredicate p(x: G)\n").value();
  auto b = t2r_test::parse_domain_text("domain d\nG = {A}\ncategory B\npredicate p(x: G)\n").value();
  auto c = t2r_test::parse_domain_text("domain d\nG = {A, B}\npredicate p(y: G)\n").value();
  CHECK(t2r_test::domain_difference(*a, *b) == "type 'G' has different members");
  CHECK(t2r_test::domain_difference(*a, *c) == "predicate 0 differs: 'p' vs 'p'");
  CHECK(t2r_test::domain_difference(*a, *a) == "");
}
