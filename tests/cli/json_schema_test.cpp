// The JSON documents of `t2r validate --json`, `t2r plan --json` and `t2r llm parse --json` match their schemas in
// docs/schemas/, for real outputs: answers and failures (bad flags, unreadable files, parse errors), whose exit code
// is the one without --json. The checker below knows the part of JSON Schema the schemas use: type, required,
// properties, additionalProperties (false), items and enum.
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "t2r_test/cli.hpp"
#include "t2r_test/temp_dir.hpp"

namespace {

using nlohmann::json;

bool has_type(const json& v, const std::string& t) {
  if (t == "object") return v.is_object();
  if (t == "array") return v.is_array();
  if (t == "string") return v.is_string();
  if (t == "integer") return v.is_number_integer();
  if (t == "number") return v.is_number();
  if (t == "boolean") return v.is_boolean();
  if (t == "null") return v.is_null();
  FAIL("the schema names an unknown type '" << t << "'");
  return false;
}

// Every way `v` breaks `schema`, as "path: reason".
void check(const json& schema, const json& v, const std::string& path, std::vector<std::string>& errors) {
  for (const auto& [key, _] : schema.items()) {
    static const std::vector<std::string> known = {"$schema",  "$id",  "title",      "description",          "type",
                                                   "required", "enum", "properties", "additionalProperties", "items"};
    if (std::find(known.begin(), known.end(), key) == known.end())
      errors.push_back(path + ": the schema uses '" + key + "', which the checker does not know");
  }
  if (schema.contains("type")) {
    std::vector<std::string> types;
    if (schema["type"].is_string())
      types.push_back(schema["type"]);
    else
      for (const auto& t : schema["type"]) types.push_back(t);
    bool ok = false;
    for (const auto& t : types) ok = ok || has_type(v, t);
    if (!ok) errors.push_back(path + ": " + v.dump() + " is not of type " + schema["type"].dump());
  }
  if (schema.contains("enum")) {
    bool found = false;
    for (const auto& e : schema["enum"]) found = found || e == v;
    if (!found) errors.push_back(path + ": " + v.dump() + " is not one of " + schema["enum"].dump());
  }
  if (v.is_object()) {
    if (schema.contains("required"))
      for (const auto& k : schema["required"])
        if (!v.contains(k.get<std::string>())) errors.push_back(path + ": missing key " + k.dump());
    const json props = schema.value("properties", json::object());
    for (const auto& [k, value] : v.items()) {
      if (props.contains(k))
        check(props[k], value, path + "/" + k, errors);
      else if (schema.contains("additionalProperties") && schema["additionalProperties"] == false)
        errors.push_back(path + ": undocumented key '" + k + "'");
    }
  }
  if (v.is_array() && schema.contains("items"))
    for (std::size_t i = 0; i < v.size(); ++i) check(schema["items"], v[i], path + "/" + std::to_string(i), errors);
}

std::vector<std::string> violations(const json& schema, const json& doc) {
  std::vector<std::string> errors;
  check(schema, doc, "", errors);
  return errors;
}

json schema(const std::string& name) {
  return json::parse(t2r_test::slurp(t2r_test::source_dir() / "docs/schemas" / (name + ".schema.json")));
}

// Runs the command with and without --json: one JSON document on stdout, valid for the schema, with the exit code
// of the plain run (also in the document's exit_code).
json checked_run(const json& s, const std::string& command, const std::string& args) {
  INFO(command + " " + args);
  auto plain = t2r_test::run_cli(command + " " + args);
  auto r = t2r_test::run_cli(command + " --json " + args);
  INFO(r.out << r.err);
  CHECK(r.exit_code == plain.exit_code);
  json doc = json::parse(r.out);  // throws (fails the test) unless stdout is exactly one document
  CHECK(doc["exit_code"] == plain.exit_code);
  std::string errors;
  for (const auto& e : violations(s, doc)) errors += e + "\n";
  CHECK(errors == "");
  return doc;
}

const std::string kitchen = "tasks/domains/kitchen.t2r tasks/kitchen/wash_lettuce.task ";
const std::string alfred = "tasks/domains/kitchen.t2r tasks/alfred20/wash_lettuce.task ";
const std::string walkplace = "tasks/domains/walkplace.t2r tasks/realworld/walk_place_door_closed.task ";

}  // namespace

TEST_CASE("json schema: the checker finds what breaks a schema", "[cli][json]") {
  const json s = json::parse(R"J({"type": "object", "required": ["a"], "additionalProperties": false,
    "properties": {"a": {"type": ["integer", "null"]}, "b": {"enum": ["x", "y"]},
                   "c": {"type": "array", "items": {"type": "string"}}}})J");
  CHECK(violations(s, json::parse(R"({"a": 1, "b": "x", "c": ["p"]})")).empty());
  CHECK(violations(s, json::parse(R"({"a": null})")).empty());
  CHECK(violations(s, json::parse(R"({"b": "x"})")) == std::vector<std::string>{": missing key \"a\""});
  CHECK(violations(s, json::parse(R"({"a": "1"})")) ==
        std::vector<std::string>{"/a: \"1\" is not of type [\"integer\",\"null\"]"});
  CHECK(violations(s, json::parse(R"({"a": 1.5})")).size() == 1);
  CHECK(violations(s, json::parse(R"({"a": 1, "b": "z"})")) ==
        std::vector<std::string>{"/b: \"z\" is not one of [\"x\",\"y\"]"});
  CHECK(violations(s, json::parse(R"({"a": 1, "c": ["p", 2]})")) ==
        std::vector<std::string>{"/c/1: 2 is not of type \"string\""});
  CHECK(violations(s, json::parse(R"({"a": 1, "d": 0})")) == std::vector<std::string>{": undocumented key 'd'"});
  CHECK(violations(json::parse(R"({"minimum": 3})"), 4).size() == 1);  // a keyword the checker cannot check
}

TEST_CASE("json schema: t2r validate --json, answers and failures", "[cli][json]") {
  static t2r_test::TempDir dir("json_schema");
  const json s = schema("validate");
  checked_run(s, "validate", kitchen + "tasks/kitchen/wash_lettuce.plan");
  checked_run(s, "validate --verbose", kitchen + "tasks/kitchen/wash_lettuce.plan");
  checked_run(s, "validate", kitchen + "tasks/kitchen/wash_lettuce.closed_fridge.bad.plan");
  checked_run(s, "validate", kitchen + "tasks/kitchen/wash_lettuce.unwashed.bad.plan");
  checked_run(s, "validate", kitchen + "tests/fixtures/validate/empty.plan");
  checked_run(s, "validate",
              "tests/fixtures/validate/wash.t2r tests/fixtures/validate/wash.task "
              "tests/fixtures/validate/wash_apple.plan");
  checked_run(s, "validate", walkplace + "tasks/realworld/walk_place_door_closed.door_shut.motion.plan");
  const json changed = checked_run(s, "validate",
                                   alfred +
                                       "tasks/alfred20/wash_lettuce.remaining.plan --prefix "
                                       "tasks/alfred20/wash_lettuce.executed.plan --interferences "
                                       "move_apple_into_fridge,make_lettuce_dirty_again");
  CHECK(changed["start"]["prefix_changes"].size() == 1);
  CHECK(changed["changes"].size() == 1);
  // Failures: the answer is the diagnostics.
  checked_run(s, "validate", kitchen + "tests/fixtures/validate/unknown_object.plan");
  checked_run(s, "validate", kitchen + t2r_test::quote(dir.write("bad.plan", "(goto fridge\n")));
  checked_run(s, "validate", "tasks/domains/nope.t2r tasks/kitchen/wash_lettuce.task x.plan");
  checked_run(s, "validate", kitchen + "tasks/kitchen/wash_lettuce.plan --format yaml");
  checked_run(s, "validate", kitchen + "tasks/kitchen/wash_lettuce.plan --interferences nope");
  checked_run(s, "validate", kitchen + "tasks/kitchen/wash_lettuce.plan --prefix tasks/kitchen/wash_lettuce.plan");
  checked_run(s, "validate --bogus", kitchen + "tasks/kitchen/wash_lettuce.plan");
  checked_run(s, "validate", "tasks/domains/kitchen.t2r");
}

TEST_CASE("json schema: t2r plan --json, answers and failures", "[cli][json]") {
  const json s = schema("plan");
  checked_run(s, "plan", kitchen);
  checked_run(s, "plan --search gbfs --heuristic ff,lmcount", kitchen);
  checked_run(s, "plan", walkplace);
  checked_run(s, "plan --prefix tasks/alfred20/wash_lettuce.executed.plan", alfred);
  checked_run(s, "plan --node-limit 2", kitchen);
  checked_run(s, "plan --search astr", kitchen);
  checked_run(s, "plan", "tasks/domains/kitchen.t2r tasks/kitchen/nope.task");
  checked_run(s, "plan --prefix tests/fixtures/validate/unknown_object.plan", kitchen);
  checked_run(s, "plan", "tasks/domains/kitchen.t2r");
}

TEST_CASE("json schema: t2r llm parse --json, answers and failures", "[cli][json]") {
  const json s = schema("llm-parse");
  const std::string replies = "tests/fixtures/replies/";
  for (const char* name : {"terse", "gpt_markdown", "json_fenced", "goal_missed", "unexecutable_order",
                           "hallucinated_object", "no_final_plan", "undefined_operation"}) {
    const json doc = checked_run(s, "llm parse", kitchen + replies + name + ".txt");
    if (std::string(name) == "no_final_plan") CHECK(doc["plan"].is_null());
  }
  checked_run(s, "llm parse",
              alfred +
                  "tasks/alfred20/wash_lettuce.dirty_again.replan.plan --prefix "
                  "tasks/alfred20/wash_lettuce.executed.plan --interferences make_lettuce_dirty_again");
  checked_run(s, "llm parse",
              "tests/fixtures/validate/wash.t2r tests/fixtures/validate/wash.task "
              "tests/fixtures/validate/wash_apple.plan");
  checked_run(s, "llm parse", walkplace + "tasks/realworld/walk_place_door_closed.door_shut.motion.plan");
  checked_run(s, "llm parse", kitchen + replies + "no_such_reply.txt");
  checked_run(s, "llm parse --bogus", kitchen + replies + "terse.txt");
  checked_run(s, "llm parse", kitchen);
}

TEST_CASE("json schema: validate and llm parse give the same verdict keys for the same plan", "[cli][json]") {
  const std::vector<std::string> shared = {"valid",  "verdict", "text",        "steps",   "executed",
                                           "cost",   "failure", "unmet_goals", "changes", "unknown_checks",
                                           "motion", "start",   "exit_code"};
  for (const std::string plan : {"tasks/kitchen/wash_lettuce.plan", "tasks/kitchen/wash_lettuce.not_near.bad.plan",
                                 "tasks/kitchen/wash_lettuce.unwashed.bad.plan"}) {
    INFO(plan);
    const json v = json::parse(t2r_test::run_cli("validate --json " + kitchen + plan).out);
    const json p = json::parse(t2r_test::run_cli("llm parse --json " + kitchen + plan).out);
    for (const auto& k : shared) {
      INFO(k);
      if (k == "failure" && v[k].is_object()) {
        // The location is the step's text, which each reader finds at the same line.
        CHECK(v[k]["location"].get<std::string>().substr(0, plan.size()) == plan);
        json a = v[k], b = p[k];
        a.erase("location");
        b.erase("location");
        CHECK(a == b);
        continue;
      }
      CHECK(v[k] == p[k]);
    }
  }
}
