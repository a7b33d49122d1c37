// Suites: the shipped suites load, errors in suite files are reported with codes and positions, and the reduced
// model of the baselines hides what the suite says it hides.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "t2r/bench/methods.hpp"
#include "t2r/bench/model_view.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/domain/diagnostic.hpp"

namespace {

const std::string k_root = T2R_SOURCE_DIR;

std::string first_code(const t2r::domain::Diagnostics& ds) { return ds.empty() ? "" : ds.items().front().code; }

}  // namespace

TEST_CASE("alfred20 has 20 tasks over the 7 ALFRED types, one variant per interference type each", "[bench][suite]") {
  auto suite = t2r::bench::load_suite(k_root + "/tasks/suites/alfred20.json");
  INFO(t2r::domain::render(suite.diagnostics()));
  REQUIRE(suite.ok());
  CHECK(suite->name == "alfred20");
  REQUIRE(suite->variants.size() == 60);
  std::map<std::string, int> per_type;
  std::map<std::string, std::set<std::string>> types_of_group;
  std::set<std::string> examples;
  for (const auto& v : suite->variants) {
    ++per_type[v.type];
    types_of_group[v.group].insert(v.type);
    CHECK(v.interferences.size() == 1);
    if (v.example) examples.insert(v.group);
  }
  CHECK(per_type["none-impactful"] == 20);
  CHECK(per_type["facilitative"] == 20);
  CHECK(per_type["obstructive"] == 20);
  CHECK(types_of_group.size() == 20);
  for (const auto& [g, ts] : types_of_group) CHECK(ts.size() == 3);
  CHECK(examples == std::set<std::string>{"bowl_pencil", "wash_lettuce", "heat_apple_slice"});
  const auto* v = suite->find("wash_lettuce.obstructive");
  REQUIRE(v != nullptr);
  CHECK(v->interferences == std::vector<std::string>{"make_lettuce_dirty_again"});
  CHECK(v->task->directive() == "Put washed lettuce in the refrigerator.");
}

TEST_CASE("a variant keeps only its selected interferences", "[bench][suite]") {
  auto suite = t2r::bench::load_suite(k_root + "/tasks/suites/alfred20.json");
  REQUIRE(suite.ok());
  const auto* v = suite->find("bowl_pencil.facilitative");
  REQUIRE(v != nullptr);
  CHECK(v->task->interferences().size() == 3);
  auto p = t2r::bench::prepare_variant(*suite, *v);
  REQUIRE(p.ok());
  REQUIRE((*p)->world_task->interferences().size() == 1);
  CHECK((*p)->world_task->interferences()[0].name == "move_bowl_to_tv_stand");
  CHECK((*p)->world_task->objects().size() == v->task->objects().size());
}

TEST_CASE("suite JSON syntax errors carry E160 and the line and column", "[bench][suite]") {
  auto s = t2r::bench::parse_suite("bad.json", "{\n  \"suite\": \"x\",\n  \"variants\": [,]\n}\n");
  REQUIRE_FALSE(s.ok());
  REQUIRE(first_code(s.diagnostics()) == "E160");
  auto text = t2r::domain::render(s.diagnostics());
  CHECK(text.find("bad.json:3:16: error[E160]: suite is not valid JSON") != std::string::npos);
}

TEST_CASE("suite schema errors: missing fields, unknown interferences with suggestions, duplicates", "[bench][suite]") {
  const std::string dir = k_root + "/tasks/suites/";
  SECTION("missing variants, and a variant without a domain") {
    auto s = t2r::bench::parse_suite(dir + "x.json", "{\"suite\": \"x\"}");
    REQUIRE_FALSE(s.ok());
    CHECK(t2r::domain::render(s.diagnostics()).find("error[E260]: the suite needs a \"variants\" list") !=
          std::string::npos);
    auto d = t2r::bench::parse_suite(
        dir + "x.json", R"({"suite": "x", "variants": [{"id": "a", "task": "../alfred20/wash_lettuce.task"}]})");
    REQUIRE_FALSE(d.ok());
    CHECK(d.diagnostics().items().front().message == "variant 'a' has no \"domain\" and the suite names none");
  }
  SECTION("unknown interference name") {
    auto s = t2r::bench::parse_suite(dir + "x.json",
                                     R"({"suite": "x", "domain": "../domains/kitchen.t2r", "variants": [
  {"id": "a", "task": "../alfred20/wash_lettuce.task", "interferences": ["open_fridg"]}]})");
    REQUIRE_FALSE(s.ok());
    REQUIRE(first_code(s.diagnostics()) == "E262");
    const auto& d = s.diagnostics().items().front();
    CHECK(d.message == "variant 'a': task 'wash_lettuce' has no interference 'open_fridg'");
    REQUIRE(d.notes.size() == 1);
    CHECK(d.notes[0].message == "did you mean 'open_fridge'?");
    CHECK(t2r::domain::location_string(d.range) == dir + "x.json:2:74");
  }
  SECTION("duplicate id, unknown type and table") {
    auto s = t2r::bench::parse_suite(
        dir + "x.json",
        R"({"suite": "x", "domain": "../domains/kitchen.t2r", "tables": ["by-typ"], "variants": [
  {"id": "a", "task": "../alfred20/wash_lettuce.task", "interferences": ["open_fridge"], "type": "obstructiv"},
  {"id": "a", "task": "../alfred20/wash_lettuce.task"}]})");
    REQUIRE_FALSE(s.ok());
    std::multiset<std::string> codes;
    for (const auto& d : s.diagnostics()) codes.insert(d.code);
    CHECK(codes.count("E263") == 1);
    CHECK(codes.count("E264") == 2);
    auto text = t2r::domain::render(s.diagnostics());
    CHECK(text.find("unknown table kind 'by-typ'") != std::string::npos);
    CHECK(text.find("did you mean 'obstructive'?") != std::string::npos);
  }
  SECTION("a task file that does not exist") {
    auto s = t2r::bench::parse_suite(
        dir + "x.json",
        R"({"suite": "x", "domain": "../domains/kitchen.t2r", "variants": [{"id": "a", "task": "nope.task"}]})");
    REQUIRE_FALSE(s.ok());
    CHECK(first_code(s.diagnostics()) == "E261");
    CHECK(s.diagnostics().items().front().message == "cannot read task file '" + dir + "nope.task'");
  }
}

TEST_CASE("find_suite_file resolves names and paths", "[bench][suite]") {
  auto p = t2r::bench::find_suite_file("alfred20", {k_root});
  REQUIRE(p.has_value());
  CHECK(p->find("tasks/suites/alfred20.json") != std::string::npos);
  CHECK_FALSE(t2r::bench::find_suite_file("no_such_suite", {k_root}).has_value());
}

TEST_CASE("the registry knows the symbolic methods and rejects unknown names with a suggestion", "[bench][methods]") {
  CHECK(t2r::bench::find_method("strips") != nullptr);
  CHECK(t2r::bench::find_method("strips-full") != nullptr);
  CHECK(t2r::bench::find_method("learned") != nullptr);
  auto list = t2r::bench::parse_method_list("strips, strips-full,strips");
  REQUIRE(list.ok());
  CHECK(list->size() == 2);
  auto bad = t2r::bench::parse_method_list("strip");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.diagnostics().items().front().code == "E266");
  // The valid choices and the nearest ones, in one message (domain::unknown_choice, as every enumerated flag).
  CHECK(bad.diagnostics().items().front().message ==
        "unknown method 'strip': expected one of text2reaction, no-problem, no-constraint, no-demos, one-step, "
        "answer-only, no-consequence, no-adjust, no-cause-consequence, ours-no-online, ours-err-offline, innermono, "
        "progprompt, cape, tot, strips, strips-full, learned; did you mean 'strips' or 'strips-full'?");
  // Far from every name: the list alone.
  auto far = t2r::bench::parse_method_list("bogus");
  REQUIRE_FALSE(far.ok());
  CHECK(far.diagnostics().items().front().message.rfind("unknown method 'bogus': expected one of text2reaction, ", 0) ==
        0);
  CHECK(far.diagnostics().items().front().message.find("did you mean") == std::string::npos);
}

TEST_CASE("realworld has 10 rounds of 2-3 interferences for each of Place1-3 and Walk-Place, with scenes",
          "[bench][suite]") {
  auto suite = t2r::bench::load_suite(k_root + "/tasks/suites/realworld.json");
  INFO(t2r::domain::render(suite.diagnostics()));
  REQUIRE(suite.ok());
  REQUIRE(suite->variants.size() == 40);
  std::map<std::string, int> rounds, training;
  std::map<std::string, std::set<std::vector<std::string>>> combinations;
  int with_unseen = 0;
  for (const auto& v : suite->variants) {
    INFO(v.id);
    ++rounds[v.group];
    combinations[v.group].insert(v.interferences);
    CHECK(v.interferences.size() >= 2);
    CHECK(v.interferences.size() <= 3);
    bool unseen = false;
    for (const auto& i : v.task->interferences())
      if (i.unseen && std::find(v.interferences.begin(), v.interferences.end(), i.name) != v.interferences.end())
        unseen = true;
    if (unseen) {
      ++with_unseen;
      // What the unseen change brings in is hidden from the baselines.
      CHECK_FALSE((v.hidden_objects.empty() && v.hidden_predicates.empty()));
    }
    if (v.training) {
      ++training[v.group];
      CHECK_FALSE(unseen);
    }
    // Every round runs in its task's scene, so its episodes make motion checks.
    REQUIRE(v.scene != nullptr);
    CHECK(v.scene_path.find("tasks/scenes/") != std::string::npos);
  }
  CHECK(rounds == std::map<std::string, int>{{"Place1", 10}, {"Place2", 10}, {"Place3", 10}, {"Walk-Place", 10}});
  for (const auto& [g, c] : combinations) CHECK(c.size() == 10);  // ten different rounds
  CHECK(training == std::map<std::string, int>{{"Place1", 1}, {"Place2", 1}, {"Place3", 1}, {"Walk-Place", 1}});
  CHECK(with_unseen >= 20);
  CHECK(with_unseen < 40);
  auto tables = suite->tables;
  CHECK(std::find(tables.begin(), tables.end(), t2r::bench::TableKind::PerTask) != tables.end());
}

TEST_CASE("a variant's scene that does not fit its task is E261 with the scene's own diagnostics", "[bench][suite]") {
  auto s = t2r::bench::parse_suite(k_root + "/tasks/suites/scene_test.json", R"({
  "suite": "s", "domain": "../domains/walkplace.t2r",
  "variants": [{"id": "w", "task": "../realworld/walk_place.task", "scene": "../scenes/tabletop.json"}]})");
  REQUIRE_FALSE(s.ok());
  CHECK(first_code(s.diagnostics()) == "E261");
  CHECK(s.diagnostics().items().front().message.find("variant 'w': the scene '") == 0);
  bool scene_code = false;
  for (const auto& d : s.diagnostics()) scene_code = scene_code || d.code.rfind("E6", 0) == 0;
  CHECK(scene_code);
}
