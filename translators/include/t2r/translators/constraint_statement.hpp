// The Constraint Statement C of the Re-planning Prompt L = (P, C, D), rendered from the model.
//
// Overview: the paper's two kinds of formulaic declarations, exactly as the LLM prompt contains them (and as
// `t2r domain show` prints them):
//
//   Object declarations:
//   Fruit = {Apple, Tomato, Lettuce}
//   Pickable = {Fruit, Tableware}
//
//   Operation declarations:
//   Pickable(Pick, Put)
//   Fruit(Slice)
//
// With a task, the scene's objects follow, all of them on one line and then per group (in the order of the groups
// above; a group is listed when at least one object belongs to it):
//
//   Objects in the scene: Apple, Lettuce, Fridge, Knife1
//   Fruit: Apple, Lettuce
//   Pickable: Apple, Lettuce, Knife1
//
// A domain without operation declarations (e.g. read from PDDL) gets them derived from its schemas: each operation is
// declared for the type of its first parameter, so the prompt still says what may be done to what.
#pragma once

#include <string>

#include "t2r/domain/domain.hpp"
#include "t2r/domain/task.hpp"

namespace t2r::translators {

std::string render_constraint_statement(const domain::Domain& domain, const domain::Task* task = nullptr);

}  // namespace t2r::translators
