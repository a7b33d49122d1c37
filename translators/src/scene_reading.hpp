// Private to the scene reader (scene_json.cpp and the files named below): what its parts share.
//
// Overview: `read_scene` parses the file with the JSON reader (json_source.hpp), words a syntax error as nlohmann's
// parser did (`syntax_error`, scene_json_syntax.cpp), judges the tree with `read_scene_value` (scene_reader.cpp) and
// then the whole scene's geometry with `check_geometry` (scene_geometry_check.cpp, the one place Boost.Geometry is
// included). Every finding goes through a `Context`, which turns a JSON pointer into the message's prefix and the
// value's range in the file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "json_source.hpp"
#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/scene.hpp"
#include "t2r/domain/source.hpp"

namespace t2r::translators::scene_reading {

// Collects the diagnostics of one scene, each placed at the value its JSON pointer names. The tree is the one read
// from `file` (then it must outlive the Context), or, given none, parsed from the file at the first diagnostic.
class Context {
 public:
  Context(domain::SourceFilePtr file, domain::Diagnostics& diags, const json::Value* root = nullptr);

  domain::SourceRange range(const std::string& pointer);
  domain::Diagnostic& error(const std::string& code, const std::string& pointer, const std::string& message);
  domain::Diagnostic& warning(const std::string& code, const std::string& pointer, const std::string& message);

 private:
  domain::SourceFilePtr m_file;
  domain::Diagnostics& m_diags;
  const json::Value* m_root;
  std::optional<json::Document> m_doc;  // when the Context parses the file itself
  json::PointerIndex m_index;           // locates the diagnostics' pointers in the document
};

// Judges the tree as a scene, into `s`: the kinds of values, the keys, ranges of numbers, each polygon on its own.
void read_scene_value(const json::Value& root, domain::Scene& s, Context& cx);

// E602 for a polygon of at least 3 points that is not simple or has no area (E612 when Boost.Geometry cannot tell).
void check_polygon(const domain::Polygon2& polygon, const std::string& pointer, const std::string& what, Context& cx);

// The checks that need the whole scene: names unique, objects inside rooms, the robot clear at its start.
void check_geometry(const domain::Scene& s, Context& cx);

// A JSON error as nlohmann's parser words it after "parse error at line L, column C: " (or its whole text for a
// number too large for a double), and the byte it points at.
struct SyntaxMessage {
  std::uint32_t at = 0;
  std::string message;
};
// For a document with a syntax error or a number beyond the range of a double; none when there is neither, and none
// for nesting too deep (E550, which the caller reports) unless such a number comes before it.
std::optional<SyntaxMessage> syntax_error(const json::Document& doc, std::string_view text);

}  // namespace t2r::translators::scene_reading
