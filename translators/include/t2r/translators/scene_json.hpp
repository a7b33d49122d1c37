// Reading scenes (tasks/scenes/*.json) and checking them against a task.
//
// Overview: `read_scene` parses the JSON and checks the geometry on its own: polygons simple (not self-intersecting),
// objects and each of their interaction poses inside some room, doors tied to a literal, a sane arm model, the robot
// not starting in collision. Every problem becomes a diagnostic with the element's JSON pointer in the message
// (`/doors/0`) and, where the value can be found in the text, its line and column. `check_scene` then checks the
// names against a task: scene objects the task does not know, door literals and bindings naming unknown predicates
// or operations. docs/motion.md documents the format and the codes (E160, E510, E511, E550, E601-E612).
//
// Limits, so that no input crashes or hangs the reader or what runs on its scene: arrays and objects nest at most 64
// levels (E550, found before a DOM is built; nothing here recurses on the text), every number lies within ±1e6
// (E511), a key appears once per object (E611). A UTF-8 byte order mark at the start is skipped (by SourceFile, as for
// every reader; positions are counted without it), a second one is E160.
//
//   auto file = t2r::translators::read_source("tasks/scenes/walkplace.json");
//   auto scene = t2r::translators::read_scene(file.value());
//   if (!scene) { std::cerr << render(scene.diagnostics()); return 2; }
//   auto diags = t2r::translators::check_scene(scene.value(), task);
#pragma once

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/scene.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/domain/task.hpp"

namespace t2r::translators {

domain::Expected<domain::Scene> read_scene(const domain::SourceFilePtr& file);

// The scene's names against the task. `file` (optional) is the scene's source, for line:column positions.
domain::Diagnostics check_scene(const domain::Scene& scene, const domain::Task& task,
                                const domain::SourceFilePtr& file = nullptr);

}  // namespace t2r::translators
