// Reading scene files: the JSON is read by the JSON reader (json_source.hpp) into a tree, which the scene reader
// (scene_reader.cpp) judges and the geometry checks (scene_geometry_check.cpp) then judge as a whole; a syntax error
// is worded as nlohmann's parser worded it (scene_json_syntax.cpp). Then the checks of a scene against a task.
#include "t2r/translators/scene_json.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "scene_reading.hpp"
#include "t2r/domain/names.hpp"

namespace t2r::translators {

using domain::Diagnostic;
using domain::Diagnostics;
using domain::Scene;
using domain::SourceFilePtr;
using domain::SourceRange;
using scene_reading::Context;

namespace scene_reading {

Context::Context(SourceFilePtr file, Diagnostics& diags, const json::Value* root)
    : m_file(std::move(file)), m_diags(diags), m_root(root) {}

SourceRange Context::range(const std::string& pointer) {
  if (!m_file) return {};
  if (!m_root) {
    m_doc = json::parse(m_file->text());
    if (!m_doc->root) return SourceRange{m_file, 0, 0};
    m_root = &*m_doc->root;
  }
  const json::Value* v = m_index.find(*m_root, pointer);
  if (!v) return SourceRange{m_file, 0, 0};
  return SourceRange{m_file, v->begin, v->end};
}

Diagnostic& Context::error(const std::string& code, const std::string& pointer, const std::string& message) {
  return m_diags.error(code, fmt::format("{}: {}", pointer.empty() ? "/" : pointer, message), range(pointer));
}

Diagnostic& Context::warning(const std::string& code, const std::string& pointer, const std::string& message) {
  return m_diags.warning(code, fmt::format("{}: {}", pointer.empty() ? "/" : pointer, message), range(pointer));
}

}  // namespace scene_reading

namespace {

// The file's JSON, or the diagnostics that end the reading: a syntax error (E160), nesting too deep (E550).
bool parsed(const SourceFilePtr& file, const json::Document& doc, Diagnostics& diags) {
  const std::string& text = file->text();
  if (auto e = scene_reading::syntax_error(doc, text)) {
    const std::uint32_t at = std::min<std::uint32_t>(e->at, static_cast<std::uint32_t>(text.size()));
    diags.error("E160", "scene is not valid JSON: " + e->message, SourceRange{file, at, at + 1});
    return false;
  }
  if (doc.error) {  // too deep: the one error syntax_error leaves to the caller
    const std::uint32_t at = doc.error->at;
    diags.error("E550", fmt::format("scene nests arrays and objects deeper than {} levels", json::max_depth),
                SourceRange{file, at, at + 1});
    return false;
  }
  return true;
}

}  // namespace

domain::Expected<Scene> read_scene(const SourceFilePtr& file) {
  Diagnostics diags;
  // The SourceFile has dropped a byte order mark at the start, as for every reader; nlohmann's lexer would skip a
  // second one there too, so that one is refused here like a mark anywhere else.
  if (file->text().rfind("\xEF\xBB\xBF", 0) == 0) {
    diags.error("E160", "scene is not valid JSON: a second byte order mark", SourceRange{file, 0, 3});
    return diags;
  }
  const json::Document doc = json::parse(file->text());
  if (!parsed(file, doc, diags)) return diags;
  for (const auto& d : json::duplicate_keys(*doc.root)) {
    diags
        .error("E611", fmt::format("{}: the key \"{}\" appears twice in one object", d.pointer, d.key),
               SourceRange{file, d.again.begin, d.again.end})
        .note("first here", SourceRange{file, d.first.begin, d.first.end});
  }
  Scene scene;
  scene.file = file->name();
  Context cx(file, diags, &*doc.root);
  scene_reading::read_scene_value(*doc.root, scene, cx);
  if (!diags.has_errors()) scene_reading::check_geometry(scene, cx);
  if (scene.name.empty()) scene.name = file->name();
  if (diags.has_errors()) return diags;
  return domain::Expected<Scene>(std::move(scene), std::move(diags));
}

domain::Diagnostics check_scene(const Scene& scene, const domain::Task& task, const SourceFilePtr& file) {
  Diagnostics diags;
  Context cx(file, diags);
  const auto& d = task.domain();
  auto unknown_object = [&](const std::string& n, const std::string& where, const std::string& what) {
    auto& e = cx.error("E604", where, fmt::format("{} '{}' is not an object of task '{}'", what, n, task.name()));
    std::string dym = domain::did_you_mean(domain::suggest(n, task.object_names()));
    if (!dym.empty()) e.note(dym);
  };
  auto unknown_predicate = [&](const std::string& n, const std::string& where) {
    auto& e = cx.error("E607", where, fmt::format("'{}' is not a predicate of domain '{}'", n, d.name()));
    std::string dym = domain::did_you_mean(domain::suggest(n, d.predicate_names()));
    if (!dym.empty()) e.note(dym);
  };
  for (const auto& o : scene.objects) {
    if (!task.find_object(o.name).valid()) unknown_object(o.name, o.where + "/name", "scene object");
  }
  for (const auto& door : scene.doors) {
    std::string where = door.where + "/open_when";
    auto p = d.find_predicate(door.open_predicate);
    if (!p.valid()) {
      unknown_predicate(door.open_predicate, where);
      continue;
    }
    if (d.predicate(p).params.size() != door.open_args.size()) {
      cx.error("E607", where,
               fmt::format("'{}' takes {} argument(s), the door's literal gives {}", door.open_predicate,
                           d.predicate(p).params.size(), door.open_args.size()));
      continue;
    }
    for (std::size_t i = 0; i < door.open_args.size(); ++i) {
      auto o = task.find_object(door.open_args[i]);
      if (!o.valid())
        unknown_object(door.open_args[i], where, "the door's literal names");
      else if (!task.is_of_type(o, d.predicate(p).params[i].type))
        cx.error("E607", where,
                 fmt::format("'{}' is not a {} as argument {} of '{}' requires", door.open_args[i],
                             d.type(d.predicate(p).params[i].type).name, i + 1, door.open_predicate));
    }
  }
  auto check_pred = [&](const std::string& n, std::size_t arity, const std::string& where) {
    if (n.empty()) return;
    auto p = d.find_predicate(n);
    if (!p.valid())
      unknown_predicate(n, where);
    else if (d.predicate(p).params.size() != arity)
      cx.error("E607", where,
               fmt::format("'{}' must take {} argument(s), it takes {}", n, arity, d.predicate(p).params.size()));
  };
  check_pred(scene.bindings.robot_at, 1, scene.bindings.where + "/robot_at");
  check_pred(scene.bindings.placed_in, 2, scene.bindings.where + "/placed_in");
  for (const auto* list : {&scene.bindings.navigation, &scene.bindings.arm}) {
    for (const auto& b : *list) {
      auto s = d.find_schema(b.operation);
      if (!s.valid()) {
        auto& e = cx.error("E607", b.where + "/operation",
                           fmt::format("'{}' is not an operation of domain '{}'", b.operation, d.name()));
        std::string dym = domain::did_you_mean(domain::suggest(b.operation, d.schema_names()));
        if (!dym.empty()) e.note(dym);
      } else if (b.argument >= d.schema(s).params.size()) {
        cx.error("E607", b.where + "/argument",
                 fmt::format("'{}' has {} parameter(s); argument {} does not exist (arguments count from 0)",
                             d.schema(s).name, d.schema(s).params.size(), b.argument));
      }
    }
  }
  if (scene.robot.kind == domain::RobotModel::Kind::Mobile && !scene.bindings.navigation.empty() &&
      scene.bindings.robot_at.empty())
    cx.warning("W602", scene.bindings.where,
               "no \"robot_at\" predicate: the base is always taken to be at its start pose");
  return diags;
}

}  // namespace t2r::translators
