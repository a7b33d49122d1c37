// A small kitchen in the native language and helpers to look at diagnostics, for the native language tests.
#pragma once

#include <string>
#include <vector>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/translators/native_parser.hpp"

namespace t2r_test {

inline const char* const kitchen_native = R"(# A small kitchen
domain kitchen

Fruit      = {Apple, Tomato, Lettuce}
Tableware  = {Bowl, Plate}
Utensil    = {Knife}
Pickable   = {Fruit, Tableware, Utensil}
Receptacle = {Fridge, SinkBasin, Bowl}
Openable   = {Fridge}
category Robot
constant Robot1: Robot
constant MainFridge: Fridge

Pickable(Pick, Put)
Fruit(Slice)
Openable(Open, Close)

predicate holding(x: Pickable)
predicate handempty
predicate in(x: Pickable, r: Receptacle)
predicate near(r: Receptacle)
predicate open(r: Openable)
predicate clean(x: Pickable)
predicate dirty(x: Pickable)
predicate sliced(x: Fruit)
predicate cold(x: Pickable)

operation Pick(x: Pickable, r: Receptacle)
  requires near(r), in(x, r), handempty
  effects  holding(x), not in(x, r), not handempty
           when dirty(x): not clean(x)
  cost 2

operation Put(x: Pickable, r: Receptacle)
  requires holding(x) and near(r),
           x != r
  effects  in(x, r), handempty,
           not holding(x)

operation Open(r: Openable)
  requires near(r), not open(r)
  effects  open(r)

operation Close(r: Openable)
  requires near(r), open(r)
  effects  not open(r)
           forall x: Pickable when in(x, r) and r = MainFridge: cold(x)

operation Slice(x: Fruit, k: Utensil)
  requires holding(k), not sliced(x)
  effects  sliced(x)
)";

inline const char* const wash_lettuce_task = R"(task wash_lettuce
domain kitchen
directive "Put washed lettuce in the refrigerator."
objects
  Lettuce, SinkBasin
  Apple_2, Knife1: Knife
init
  in(Lettuce, MainFridge), handempty
  near(MainFridge)
goal
  in(Lettuce, MainFridge), clean(Lettuce), not open(MainFridge)
interference dirty_again
  at step 5
  says "Someone made the Lettuce dirty again."
  type obstructive
  unseen
  effects not clean(Lettuce), dirty(Lettuce)
interference fridge_opened
  when holding(Lettuce), near(MainFridge)
  says "A person opened the fridge."
  effects open(MainFridge)
)";

struct Finding {
  std::string code;
  std::string where;  // "line:col"
  std::string message;
  friend bool operator==(const Finding&, const Finding&) = default;
};

inline std::vector<Finding> findings(const t2r::domain::Diagnostics& ds) {
  std::vector<Finding> out;
  for (const auto& d : ds) {
    std::string where;
    if (d.range.valid()) {
      auto lc = d.range.file->line_col(d.range.begin);
      where = fmt::format("{}:{}", lc.line, lc.column);
    }
    out.push_back({d.code, where, d.message});
  }
  return out;
}

inline std::string notes_of(const t2r::domain::Diagnostic& d) {
  std::string out;
  for (const auto& n : d.notes) out += n.message + "\n";
  return out;
}

inline t2r::domain::Expected<t2r::domain::DomainPtr> parse_domain_text(const std::string& text) {
  return t2r::translators::parse_native_domain(t2r::domain::make_source("k.t2r", text));
}

inline t2r::domain::DomainPtr kitchen() { return parse_domain_text(kitchen_native).value(); }

inline t2r::domain::Expected<t2r::domain::TaskPtr> parse_task_text(const std::string& text,
                                                                   const t2r::domain::DomainPtr& d) {
  return t2r::translators::parse_native_task(t2r::domain::make_source("t.task", text), d);
}

}  // namespace t2r_test

namespace Catch {
template <>
struct StringMaker<t2r_test::Finding> {
  static std::string convert(const t2r_test::Finding& f) {
    return fmt::format("{{{} {} \"{}\"}}", f.code, f.where, f.message);
  }
};
}  // namespace Catch
