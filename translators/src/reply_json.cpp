// JSON plans in replies: `["Pick(Apple, Table)", ...]`, `[{"action": "Pick", "args": ["Apple", "Table"]}]`,
// `[["pick", "apple", "table"]]`, or an object holding such an array ("final_plan", "plan", ...). The JSON is read by
// the JSON reader (json_source.hpp); the names in it go through the same text reader as the rest of the reply.
#include "json_source.hpp"
#include "reply_reading.hpp"

namespace t2r::translators::reply_reading {

namespace {

using json::Value;

// The first member named by one of `keys` (in their order), keys compared in their normal form.
const Value* member(const Value& obj, std::initializer_list<std::string_view> keys) {
  const std::size_t n = std::min(obj.keys.size(), obj.items.size());
  for (std::string_view k : keys) {
    for (std::size_t i = 0; i < n; ++i) {
      if (norm(obj.keys[i].name) == k) return &obj.items[i];
    }
  }
  return nullptr;
}

// The text between a string's quotes, as written in the reply.
u32 content_begin(const Value& s) { return s.begin + 1; }
u32 content_end(const Value& s) { return s.end - 1; }

// The operation and argument values of a step written as an array or object; empty when it names no operation.
std::vector<const Value*> step_names(const Value& item) {
  std::vector<const Value*> names;
  if (item.is_array()) {
    for (const auto& x : item.items) names.push_back(&x);
    return names;
  }
  const Value* op = member(item, {"action", "operation", "name", "op", "skill"});
  if (!op) return names;
  names.push_back(op);
  if (const Value* args = member(item, {"args", "arguments", "objects", "params", "parameters"})) {
    if (args->is_array()) {
      for (const auto& x : args->items) names.push_back(&x);
    } else {
      names.push_back(args);
    }
  } else {
    for (const Value& x : item.items) {
      if (&x != op && x.is_string()) names.push_back(&x);
    }
  }
  return names;
}

// {"action": "Pick", "args": ["Apple", "Table"]} or ["pick", "apple", "table"]
void structured_step(const Reader& r, const Value& item, PlanText& out) {
  std::vector<const Value*> names = step_names(item);
  if (names.empty() || !names[0]->is_string()) return;
  // Rebuild the step through the text reader so names are normalised the same way.
  PlanText one;
  r.segment(content_begin(*names[0]), content_end(*names[0]), one, nullptr);
  PlanStepText st;
  if (!one.steps.empty() && one.steps[0].args.empty()) {
    st = one.steps[0];
  } else {
    st.operation = names[0]->text;
    st.op_range = r.range(content_begin(*names[0]), content_end(*names[0]));
  }
  for (std::size_t i = 1; i < names.size(); ++i) {
    if (!names[i]->is_string()) continue;
    PlanStepText tmp;
    r.arg_group(content_begin(*names[i]), content_end(*names[i]), tmp);
    for (std::size_t k = 0; k < tmp.args.size(); ++k) {
      st.args.push_back(tmp.args[k]);
      st.arg_ranges.push_back(tmp.arg_ranges[k]);
    }
  }
  st.range = r.range(item.begin, item.end);
  out.steps.push_back(std::move(st));
}

bool plan_of(const Reader& r, const Value& v, Candidate& out, std::vector<PlanText>* intermediate) {
  const Value* arr = &v;
  if (v.is_object()) {
    if (intermediate) {
      if (const Value* steps = member(v, {"steps", "reasoning"}); steps && steps->is_array()) {
        for (const auto& s : steps->items) {
          if (!s.is_object()) continue;
          Candidate c;
          if (const Value* p = member(s, {"plan", "adjustedplan", "planadjustment"}); p && plan_of(r, *p, c, nullptr))
            intermediate->push_back(std::move(c.plan));
        }
      }
    }
    arr = member(v, {"finalplan", "newplan", "plan", "actions", "answer"});
    if (!arr) return false;
  }
  if (!arr->is_array()) return false;
  out.plan.file = r.file();
  out.range = r.range(arr->begin, arr->end);
  for (const auto& item : arr->items) {
    if (item.is_string())
      r.segment(content_begin(item), content_end(item), out.plan, &out.warnings);
    else if (item.is_object() || item.is_array())
      structured_step(r, item, out.plan);
  }
  return true;
}

}  // namespace

bool json_plan(const Reader& r, u32 b, u32 e, Candidate& out, std::vector<PlanText>* intermediate) {
  json::Document doc = json::parse(r.text(), b, e, json::Rest::Ignored);
  return !doc.error && plan_of(r, *doc.root, out, intermediate);
}

}  // namespace t2r::translators::reply_reading
