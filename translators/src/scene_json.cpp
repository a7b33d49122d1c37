#include "t2r/translators/scene_json.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <string_view>
#include <unordered_map>

#include <fmt/format.h>
// Boost.Geometry's envelope and buffer code trips GCC's -Wmaybe-uninitialized inside the library when inlined here.
#pragma GCC diagnostic push
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/geometry.hpp>
#pragma GCC diagnostic pop
#include <nlohmann/json.hpp>

#include "t2r/domain/names.hpp"

namespace t2r::translators {

using domain::Diagnostic;
using domain::Diagnostics;
using domain::Point2;
using domain::Polygon2;
using domain::Pose2;
using domain::Scene;
using domain::SourceFilePtr;
using domain::SourceRange;
using json = nlohmann::json;

namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;
using BMulti = bg::model::multi_polygon<BPolygon>;
using BSegment = bg::model::segment<BPoint>;

BPolygon to_bpolygon(const Polygon2& ring) {
  BPolygon p;
  for (const auto& q : ring) bg::append(p.outer(), BPoint(q.x, q.y));
  if (!ring.empty()) bg::append(p.outer(), BPoint(ring.front().x, ring.front().y));
  bg::correct(p);
  return p;
}

// Deeper nesting than any scene needs is refused before a DOM is built: the text is scanned without recursion
// everywhere, but a limit keeps every later walk short too. Numbers are held to domain::max_scene_magnitude.
constexpr int max_depth = 64;

// Scanning JSON text that nlohmann has accepted: none of these recurse or need to check the syntax.
bool is_ws(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

std::size_t skip_ws(const std::string& t, std::size_t i) {
  while (i < t.size() && is_ws(t[i])) ++i;
  return i;
}

// `i` at the opening quote; returns the index just past the closing one.
std::size_t skip_string(const std::string& t, std::size_t i) {
  ++i;
  while (i < t.size() && t[i] != '"') i += t[i] == '\\' ? 2 : 1;
  return std::min(i + 1, t.size());
}

// `i` at the first character of a value; returns the index just past it.
std::size_t skip_value(const std::string& t, std::size_t i) {
  if (i >= t.size()) return t.size();
  if (t[i] == '"') return skip_string(t, i);
  if (t[i] == '{' || t[i] == '[') {
    std::size_t depth = 0;
    while (i < t.size()) {
      const char c = t[i];
      if (c == '"') {
        i = skip_string(t, i);
        continue;
      }
      if (c == '{' || c == '[') ++depth;
      if ((c == '}' || c == ']') && --depth == 0) return i + 1;
      ++i;
    }
    return t.size();
  }
  while (i < t.size() && std::string_view(",}] \n\r\t").find(t[i]) == std::string_view::npos) ++i;
  return i;
}

// The decoded text of the string [b, e) (quotes included).
std::string string_value(const std::string& t, std::size_t b, std::size_t e) {
  if (e < b + 2) return {};
  std::string raw = t.substr(b + 1, e - b - 2);
  if (raw.find('\\') == std::string::npos) return raw;
  json j = json::parse(t.begin() + static_cast<std::ptrdiff_t>(b), t.begin() + static_cast<std::ptrdiff_t>(e), nullptr,
                       false);
  return j.is_string() ? j.get<std::string>() : raw;
}

// A JSON pointer token (RFC 6901): '~' and '/' in a key are written "~0" and "~1".
std::string pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string unescape_token(const std::string& token) {
  std::string out;
  for (std::size_t i = 0; i < token.size(); ++i) {
    if (token[i] == '~' && i + 1 < token.size() && (token[i + 1] == '0' || token[i + 1] == '1')) {
      out += token[++i] == '0' ? '~' : '/';
    } else {
      out += token[i];
    }
  }
  return out;
}

using Span = std::pair<std::size_t, std::size_t>;  // [begin, end) of a value in the text

// Finds the text of the value a JSON pointer names, so that semantic errors get a line and a column. Each container
// is indexed once, when a pointer first goes through it, so locating all the diagnostics of a file costs about one
// pass over it rather than one pass per diagnostic. Of keys that appear twice, the last counts, as in nlohmann's DOM.
class Locator {
 public:
  explicit Locator(const std::string& text) : m_t(text) {
    std::size_t b = skip_ws(m_t, 0);
    m_root = {b, skip_value(m_t, b)};
  }

  std::optional<Span> find(const std::string& pointer) {
    Span at = m_root;
    std::size_t start = 0;
    while (start < pointer.size()) {
      std::size_t slash = pointer.find('/', start + 1);
      std::string token =
          unescape_token(pointer.substr(start + 1, slash == std::string::npos ? std::string::npos : slash - start - 1));
      start = slash == std::string::npos ? pointer.size() : slash;
      if (at.first >= m_t.size() || (m_t[at.first] != '{' && m_t[at.first] != '[')) return std::nullopt;
      const Members& m = members(at);
      if (m_t[at.first] == '{') {
        auto it = m.keys.find(token);
        if (it == m.keys.end()) return std::nullopt;
        at = it->second;
      } else {
        if (token.empty() || token.size() > 18 ||
            !std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; }))
          return std::nullopt;
        const std::size_t index = std::stoull(token);
        if (index >= m.elements.size()) return std::nullopt;
        at = m.elements[index];
      }
    }
    return at;
  }

 private:
  struct Members {
    std::vector<Span> elements;                  // of an array
    std::unordered_map<std::string, Span> keys;  // of an object: the value of each key
  };

  const Members& members(Span container) {
    auto it = m_index.find(container.first);
    if (it != m_index.end()) return it->second;
    Members m;
    const bool object = m_t[container.first] == '{';
    const char close = object ? '}' : ']';
    std::size_t i = skip_ws(m_t, container.first + 1);
    while (i < container.second && m_t[i] != close) {
      std::string key;
      if (object) {
        const std::size_t ke = skip_string(m_t, i);
        key = string_value(m_t, i, ke);
        i = skip_ws(m_t, skip_ws(m_t, ke) + 1);  // past ':'
      }
      const Span value{i, skip_value(m_t, i)};
      if (object)
        m.keys[key] = value;
      else
        m.elements.push_back(value);
      i = skip_ws(m_t, value.second);
      if (i < container.second && m_t[i] == ',') i = skip_ws(m_t, i + 1);
    }
    return m_index.emplace(container.first, std::move(m)).first->second;
  }

  const std::string& m_t;
  Span m_root;
  std::unordered_map<std::size_t, Members> m_index;  // by the container's first byte
};

// The byte that opens the first array or object nested deeper than `limit`, in text that is valid up to there.
std::size_t too_deep_at(const std::string& t, int limit) {
  int depth = 0;
  for (std::size_t i = 0; i < t.size();) {
    const char c = t[i];
    if (c == '"') {
      i = skip_string(t, i);
      continue;
    }
    if ((c == '{' || c == '[') && ++depth > limit) return i;
    if (c == '}' || c == ']') --depth;
    ++i;
  }
  return t.size();
}

// Every key that appears a second time in the same object, with the pointer to its member and both positions.
struct DuplicateKey {
  std::string pointer;
  std::string key;
  Span first, again;  // the key strings, quotes included
};

std::vector<DuplicateKey> duplicate_keys(const std::string& t) {
  struct Frame {
    bool object = false;
    bool expect_key = true;  // object: the next string is a key
    std::size_t index = 0;   // array: the element being read
    std::string key;         // object: the member being read
    std::unordered_map<std::string, Span> seen;
  };
  std::vector<DuplicateKey> out;
  std::vector<Frame> stack;
  auto pointer = [&] {
    std::string p;
    for (const auto& f : stack) p += "/" + (f.object ? pointer_token(f.key) : std::to_string(f.index));
    return p;
  };
  for (std::size_t i = 0; i < t.size();) {
    const char c = t[i];
    if (c == '{' || c == '[') {
      Frame f;
      f.object = c == '{';
      stack.push_back(std::move(f));
      ++i;
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
      ++i;
    } else if (c == ',') {
      if (!stack.empty()) {
        if (stack.back().object)
          stack.back().expect_key = true;
        else
          ++stack.back().index;
      }
      ++i;
    } else if (c == '"') {
      const std::size_t e = skip_string(t, i);
      if (!stack.empty() && stack.back().object && stack.back().expect_key) {
        Frame& f = stack.back();
        f.expect_key = false;
        f.key = string_value(t, i, e);
        auto [it, fresh] = f.seen.emplace(f.key, Span{i, e});
        if (!fresh) out.push_back({pointer(), f.key, it->second, Span{i, e}});
      }
      i = e;
    } else {
      ++i;
    }
  }
  return out;
}

// Keeps positions and the pointer of the value being read.
class Context {
 public:
  Context(SourceFilePtr file, Diagnostics& diags) : m_file(std::move(file)), m_diags(diags) {}

  SourceRange range(const std::string& pointer) {
    if (!m_file) return {};
    if (!m_locator) m_locator.emplace(m_file->text());
    auto r = m_locator->find(pointer);
    if (!r) return SourceRange{m_file, 0, 0};
    return SourceRange{m_file, static_cast<std::uint32_t>(r->first), static_cast<std::uint32_t>(r->second)};
  }
  Diagnostic& error(const std::string& code, const std::string& pointer, const std::string& message) {
    return m_diags.error(code, fmt::format("{}: {}", pointer.empty() ? "/" : pointer, message), range(pointer));
  }
  Diagnostic& warning(const std::string& code, const std::string& pointer, const std::string& message) {
    return m_diags.warning(code, fmt::format("{}: {}", pointer.empty() ? "/" : pointer, message), range(pointer));
  }
  Diagnostics& diags() { return m_diags; }

 private:
  SourceFilePtr m_file;
  Diagnostics& m_diags;
  std::optional<Locator> m_locator;
};

const char* type_word(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "a value";
  }
}

// Boost.Geometry throws when it cannot compute with some input (an overflow in its integer rescaling, a turn it
// cannot classify). Numbers in range should never get there; if one does, it is the scene's problem, told as such.
void geometry_failed(Context& cx, const std::string& pointer, const std::string& what, const std::exception& e) {
  cx.error("E612", pointer, fmt::format("Boost.Geometry cannot compute with {}: {}", what, e.what()))
      .note("simplify the shape, or move it closer to the origin");
}

class SceneReader {
 public:
  SceneReader(Context& cx) : m_cx(cx) {}

  void read(const json& root, Scene& s) {
    if (!root.is_object()) {
      m_cx.error("E601", "", fmt::format("a scene is a JSON object, not {}", type_word(root)));
      return;
    }
    keys(root, "", {"scene", "description", "rooms", "obstacles", "doors", "objects", "robot", "bindings"});
    if (root.contains("scene")) str(root["scene"], "/scene", s.name);
    if (root.contains("description")) {
      std::string ignored;
      str(root["description"], "/description", ignored);
    }
    const json* rooms = array_member(root, "", "rooms", true);
    if (rooms) {
      if (rooms->empty()) m_cx.error("E601", "/rooms", "a scene needs at least one room");
      for (std::size_t i = 0; i < rooms->size(); ++i) {
        std::string p = fmt::format("/rooms/{}", i);
        domain::SceneRoom r;
        r.where = p;
        if (!object(rooms->at(i), p, {"name", "polygon"})) continue;
        name(rooms->at(i), p, r.name, "room");
        polygon(rooms->at(i), p, r.polygon, "room " + quote(r.name));
        s.rooms.push_back(std::move(r));
      }
    }
    if (const json* obs = array_member(root, "", "obstacles", false)) {
      for (std::size_t i = 0; i < obs->size(); ++i) {
        std::string p = fmt::format("/obstacles/{}", i);
        domain::SceneObstacle o;
        o.where = p;
        if (!object(obs->at(i), p, {"name", "polygon", "blocks"})) continue;
        name(obs->at(i), p, o.name, "obstacle");
        polygon(obs->at(i), p, o.polygon, "obstacle " + quote(o.name));
        if (const json* b = array_member(obs->at(i), p, "blocks", false)) {
          o.blocks_base = o.blocks_arm = false;
          for (std::size_t k = 0; k < b->size(); ++k) {
            std::string what;
            std::string bp = fmt::format("{}/blocks/{}", p, k);
            if (!str(b->at(k), bp, what)) continue;
            if (what == "base")
              o.blocks_base = true;
            else if (what == "arm")
              o.blocks_arm = true;
            else
              m_cx.error("E601", bp, fmt::format("'blocks' lists \"base\" and/or \"arm\", not \"{}\"", what));
          }
        }
        s.obstacles.push_back(std::move(o));
      }
    }
    if (const json* doors = array_member(root, "", "doors", false)) {
      for (std::size_t i = 0; i < doors->size(); ++i) {
        std::string p = fmt::format("/doors/{}", i);
        domain::SceneDoor d;
        d.where = p;
        if (!object(doors->at(i), p, {"name", "polygon", "open_when"})) continue;
        name(doors->at(i), p, d.name, "door");
        polygon(doors->at(i), p, d.polygon, "door " + quote(d.name));
        door_literal(doors->at(i), p, d);
        s.doors.push_back(std::move(d));
      }
      if (s.doors.size() > 64) m_cx.error("E510", "/doors", "a scene may have at most 64 doors");
    }
    if (const json* objs = array_member(root, "", "objects", false)) {
      for (std::size_t i = 0; i < objs->size(); ++i) {
        std::string p = fmt::format("/objects/{}", i);
        domain::SceneObject o;
        o.where = p;
        if (!object(objs->at(i), p, {"name", "position", "interaction", "surface"})) continue;
        const json& j = objs->at(i);
        name(j, p, o.name, "object");
        if (!j.contains("position"))
          m_cx.error("E601", p, fmt::format("object {} has no \"position\"", quote(o.name)));
        else
          point(j["position"], p + "/position", o.position);
        if (j.contains("interaction")) interactions(j["interaction"], p + "/interaction", o);
        if (j.contains("surface")) boolean(j["surface"], p + "/surface", o.surface);
        s.objects.push_back(std::move(o));
      }
    }
    if (!root.contains("robot"))
      m_cx.error("E601", "", "the scene has no \"robot\"");
    else
      robot(root["robot"], "/robot", s.robot);
    if (root.contains("bindings")) bindings(root["bindings"], "/bindings", s);
  }

 private:
  static std::string quote(const std::string& n) { return n.empty() ? "(unnamed)" : "'" + n + "'"; }

  void keys(const json& j, const std::string& p, const std::vector<std::string>& allowed) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end()) continue;
      auto& w = m_cx.warning("W601", p + "/" + pointer_token(it.key()),
                             fmt::format("unknown key \"{}\" is ignored", it.key()));
      std::string dym = domain::did_you_mean(domain::suggest(it.key(), allowed));
      if (!dym.empty()) w.note(dym);
    }
  }

  bool object(const json& j, const std::string& p, const std::vector<std::string>& allowed) {
    if (!j.is_object()) {
      m_cx.error("E601", p, fmt::format("expected an object, found {}", type_word(j)));
      return false;
    }
    keys(j, p, allowed);
    return true;
  }

  const json* array_member(const json& j, const std::string& p, const char* key, bool required) {
    if (!j.contains(key)) {
      if (required) m_cx.error("E601", p, fmt::format("missing \"{}\"", key));
      return nullptr;
    }
    const json& a = j[key];
    if (!a.is_array()) {
      m_cx.error("E601", p + "/" + key, fmt::format("\"{}\" must be an array, found {}", key, type_word(a)));
      return nullptr;
    }
    return &a;
  }

  bool str(const json& j, const std::string& p, std::string& out) {
    if (!j.is_string()) {
      m_cx.error("E601", p, fmt::format("expected a string, found {}", type_word(j)));
      return false;
    }
    out = j.get<std::string>();
    return true;
  }

  bool boolean(const json& j, const std::string& p, bool& out) {
    if (!j.is_boolean()) {
      m_cx.error("E601", p, fmt::format("expected true or false, found {}", type_word(j)));
      return false;
    }
    out = j.get<bool>();
    return true;
  }

  // Every number of a scene is a coordinate, a length or an angle, so one range covers them all.
  bool number(const json& j, const std::string& p, double& out) {
    if (!j.is_number() || !std::isfinite(j.get<double>())) {
      m_cx.error("E601", p, fmt::format("expected a finite number, found {}", type_word(j)));
      return false;
    }
    const double v = j.get<double>();
    if (!domain::in_scene_range(v)) {
      m_cx.error("E511", p,
                 fmt::format("{:g} is out of range: a scene's coordinates, lengths and angles lie within ±{:.0f}", v,
                             domain::max_scene_magnitude))
          .note("coordinates and lengths are metres, angles radians");
      return false;
    }
    out = v;
    return true;
  }

  void name(const json& j, const std::string& p, std::string& out, const char* what) {
    if (!j.contains("name")) {
      m_cx.error("E601", p, fmt::format("the {} has no \"name\"", what));
      return;
    }
    if (str(j["name"], p + "/name", out) && out.empty()) m_cx.error("E601", p + "/name", "a name cannot be empty");
  }

  bool numbers(const json& j, const std::string& p, std::size_t n, std::vector<double>& out, const char* what) {
    if (!j.is_array() || j.size() != n) {
      m_cx.error("E601", p, fmt::format("{} is an array of {} numbers", what, n));
      return false;
    }
    out.assign(n, 0.0);
    bool ok = true;
    for (std::size_t i = 0; i < n; ++i) ok = number(j[i], fmt::format("{}/{}", p, i), out[i]) && ok;
    return ok;
  }

  bool point(const json& j, const std::string& p, Point2& out) {
    std::vector<double> v;
    if (!numbers(j, p, 2, v, "a point")) return false;
    out = {v[0], v[1]};
    return true;
  }

  bool pose(const json& j, const std::string& p, Pose2& out) {
    std::vector<double> v;
    if (!numbers(j, p, 3, v, "a pose [x, y, theta]")) return false;
    out = {v[0], v[1], v[2]};
    return true;
  }

  // "interaction": one entry or a list of entries, each a pose [x, y, theta] or {"pose": [x, y, theta], "reach": [x,
  // y]}. A list is told from a single pose by its first element, which is a number only in a pose.
  void interactions(const json& j, const std::string& p, domain::SceneObject& o) {
    const bool list = j.is_array() && (j.empty() || j[0].is_array() || j[0].is_object());
    if (!list) {
      if (!j.is_array() && !j.is_object()) {
        m_cx.error("E601", p,
                   fmt::format("the interaction of {} is a pose [x, y, theta], an object {{\"pose\": [x, y, theta], "
                               "\"reach\": [x, y]}} or a list of them, found {}",
                               quote(o.name), type_word(j)));
        return;
      }
      interaction(j, p, o);
      return;
    }
    if (j.empty()) {
      m_cx.error("E610", p, fmt::format("object {} has an empty list of interaction poses", quote(o.name)))
          .note("give at least one pose [x, y, theta], or leave out \"interaction\" if the robot never goes to it");
      return;
    }
    for (std::size_t k = 0; k < j.size(); ++k) interaction(j[k], fmt::format("{}/{}", p, k), o);
  }

  void interaction(const json& j, const std::string& p, domain::SceneObject& o) {
    domain::InteractionPose ip;
    ip.where = p;
    if (j.is_array()) {
      if (pose(j, p, ip.pose)) o.interactions.push_back(std::move(ip));
      return;
    }
    if (!j.is_object()) {
      m_cx.error("E601", p,
                 fmt::format("an interaction pose is [x, y, theta] or {{\"pose\": [x, y, theta], \"reach\": [x, y]}}, "
                             "found {}",
                             type_word(j)));
      return;
    }
    keys(j, p, {"pose", "reach"});
    bool ok = true;
    if (!j.contains("pose")) {
      m_cx.error("E601", p, fmt::format("an interaction of {} has no \"pose\" [x, y, theta]", quote(o.name)));
      ok = false;
    } else {
      ip.where = p + "/pose";
      ok = pose(j["pose"], ip.where, ip.pose);
    }
    if (j.contains("reach")) {
      Point2 r;
      if (point(j["reach"], p + "/reach", r))
        ip.reach = r;
      else
        ok = false;
    }
    if (ok) o.interactions.push_back(std::move(ip));
  }

  void polygon(const json& j, const std::string& p, Polygon2& out, const std::string& what) {
    if (!j.contains("polygon")) {
      m_cx.error("E601", p, fmt::format("{} has no \"polygon\"", what));
      return;
    }
    polygon_value(j["polygon"], p + "/polygon", out, what);
  }

  void polygon_value(const json& j, const std::string& p, Polygon2& out, const std::string& what) {
    if (!j.is_array()) {
      m_cx.error("E601", p, fmt::format("a polygon is an array of [x, y] points, found {}", type_word(j)));
      return;
    }
    bool ok = true;
    for (std::size_t i = 0; i < j.size(); ++i) {
      Point2 q;
      if (point(j[i], fmt::format("{}/{}", p, i), q))
        out.push_back(q);
      else
        ok = false;
    }
    if (!ok) return;
    if (out.size() >= 2 && out.front() == out.back()) out.pop_back();
    if (out.size() < 3) {
      m_cx.error("E602", p, fmt::format("the polygon of {} needs at least 3 distinct points", what));
      return;
    }
    try {
      check_polygon(out, p, what);
    } catch (const bg::exception& e) {
      geometry_failed(m_cx, p, fmt::format("the polygon of {}", what), e);
    } catch (const boost::numeric::bad_numeric_cast& e) {
      geometry_failed(m_cx, p, fmt::format("the polygon of {}", what), e);
    }
  }

  void check_polygon(const Polygon2& out, const std::string& p, const std::string& what) {
    BPolygon poly = to_bpolygon(out);
    bg::validity_failure_type failure;
    if (bg::intersects(poly)) {
      m_cx.error("E602", p, fmt::format("the polygon of {} intersects itself", what))
          .note("list the corners in order around the outline, without crossing edges");
    } else if (!bg::is_valid(poly, failure)) {
      std::string why = failure == bg::failure_self_intersections ? "intersects itself"
                        : failure == bg::failure_spikes           ? "has a spike (an edge that turns back on itself)"
                        : failure == bg::failure_few_points       ? "has too few distinct points"
                                                                  : "is not a simple polygon";
      m_cx.error("E602", p, fmt::format("the polygon of {} {}", what, why))
          .note("list the corners in order around the outline, without crossing edges");
    } else if (bg::area(poly) <= 1e-12) {
      m_cx.error("E602", p, fmt::format("the polygon of {} has no area", what));
    }
  }

  void door_literal(const json& j, const std::string& p, domain::SceneDoor& d) {
    if (!j.contains("open_when")) {
      m_cx.error("E605", p,
                 fmt::format("door {} is not tied to a predicate: add \"open_when\": \"open({})\" (or \"not "
                             "closed({})\")",
                             quote(d.name), d.name, d.name));
      return;
    }
    std::string text;
    if (!str(j["open_when"], p + "/open_when", text)) return;
    std::string t = text;
    auto trim = [](std::string s) {
      std::size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
      return b == std::string::npos ? std::string{} : s.substr(b, e - b + 1);
    };
    t = trim(t);
    if (t.rfind("not ", 0) == 0) {
      d.open_negated = true;
      t = trim(t.substr(4));
    }
    std::size_t open = t.find('('), close = t.rfind(')');
    bool ok = !t.empty();
    if (open == std::string::npos) {
      d.open_predicate = t;
    } else if (close == std::string::npos || close != t.size() - 1 || close < open) {
      ok = false;
    } else {
      d.open_predicate = trim(t.substr(0, open));
      std::string args = t.substr(open + 1, close - open - 1);
      std::size_t start = 0;
      while (ok && start <= args.size() && !trim(args).empty()) {
        std::size_t comma = args.find(',', start);
        std::string a = trim(args.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (a.empty()) ok = false;
        d.open_args.push_back(a);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    }
    auto word = [](const std::string& s) {
      return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
      });
    };
    ok = ok && word(d.open_predicate) &&
         std::all_of(d.open_args.begin(), d.open_args.end(), [&](const std::string& a) { return word(a); });
    if (!ok)
      m_cx.error("E605", p + "/open_when",
                 fmt::format("\"{}\" is not a literal; write it like \"open({})\" or \"not closed({})\"", text, d.name,
                             d.name));
  }

  void robot(const json& j, const std::string& p, domain::RobotModel& r) {
    r.where = p;
    if (!object(j, p, {"kind", "footprint", "start", "arm"})) return;
    std::string kind = "mobile";
    if (j.contains("kind") && str(j["kind"], p + "/kind", kind)) {
      if (kind == "mobile")
        r.kind = domain::RobotModel::Kind::Mobile;
      else if (kind == "fixed")
        r.kind = domain::RobotModel::Kind::Fixed;
      else
        m_cx.error("E601", p + "/kind", fmt::format("the robot's kind is \"mobile\" or \"fixed\", not \"{}\"", kind));
    }
    if (!j.contains("footprint")) {
      m_cx.error("E601", p, "the robot has no \"footprint\" ({\"circle\": radius} or {\"polygon\": [...]})");
    } else {
      const json& f = j["footprint"];
      std::string fp = p + "/footprint";
      if (object(f, fp, {"circle", "polygon"})) {
        if (f.contains("circle")) {
          r.shape = domain::RobotModel::Shape::Circle;
          if (number(f["circle"], fp + "/circle", r.radius) && r.radius <= 0)
            m_cx.error("E601", fp + "/circle", "the footprint's radius must be positive");
        } else if (f.contains("polygon")) {
          r.shape = domain::RobotModel::Shape::Polygon;
          polygon_value(f["polygon"], fp + "/polygon", r.footprint, "the robot's footprint");
        } else {
          m_cx.error("E601", fp, "the footprint is {\"circle\": radius} or {\"polygon\": [...]}");
        }
      }
    }
    if (!j.contains("start"))
      m_cx.error("E601", p, "the robot has no \"start\" pose [x, y, theta]");
    else
      pose(j["start"], p + "/start", r.start);
    if (j.contains("arm")) {
      r.has_arm = true;
      arm(j["arm"], p + "/arm", r.arm);
    }
  }

  void arm(const json& j, const std::string& p, domain::ArmModel& a) {
    if (!object(j, p, {"mount", "links", "limits", "rest", "link_width"})) return;
    if (j.contains("mount")) point(j["mount"], p + "/mount", a.mount);
    if (j.contains("link_width") && number(j["link_width"], p + "/link_width", a.link_width) && a.link_width < 0)
      m_cx.error("E609", p + "/link_width", "the link width cannot be negative");
    const json* links = array_member(j, p, "links", true);
    if (!links) return;
    if (links->empty() || links->size() > 6) {
      m_cx.error("E609", p + "/links", "a planar arm has 1 to 6 links");
      return;
    }
    a.links.assign(links->size(), 0.0);
    for (std::size_t i = 0; i < links->size(); ++i) {
      std::string lp = fmt::format("{}/links/{}", p, i);
      if (number(links->at(i), lp, a.links[i]) && a.links[i] <= 0)
        m_cx.error("E609", lp, "a link length must be positive");
    }
    const std::size_t n = a.links.size();
    a.limits.assign(n, {-std::numbers::pi, std::numbers::pi});
    if (const json* lim = array_member(j, p, "limits", false)) {
      if (lim->size() != n) {
        m_cx.error("E609", p + "/limits", fmt::format("the arm has {} links but {} joint limits", n, lim->size()));
      } else {
        for (std::size_t i = 0; i < n; ++i) {
          std::vector<double> v;
          std::string lp = fmt::format("{}/limits/{}", p, i);
          if (!numbers(lim->at(i), lp, 2, v, "a joint limit [low, high]")) continue;
          if (v[0] >= v[1]) m_cx.error("E609", lp, "a joint limit's low end must be below its high end");
          a.limits[i] = {v[0], v[1]};
        }
      }
    }
    a.rest.assign(n, 0.0);
    if (j.contains("rest")) {
      std::vector<double> v;
      if (numbers(j["rest"], p + "/rest", n, v, fmt::format("the rest configuration ({} links)", n).c_str())) {
        a.rest = v;
        for (std::size_t i = 0; i < n; ++i) {
          if (v[i] < a.limits[i].first || v[i] > a.limits[i].second)
            m_cx.error("E609", fmt::format("{}/rest/{}", p, i),
                       fmt::format("joint {} rests at {:g}, outside its limits [{:g}, {:g}]", i, v[i],
                                   a.limits[i].first, a.limits[i].second));
        }
      }
    }
  }

  void bindings(const json& j, const std::string& p, Scene& s) {
    auto& b = s.bindings;
    b.where = p;
    if (!object(j, p, {"robot_at", "placed_in", "navigation", "arm"})) return;
    if (j.contains("robot_at")) str(j["robot_at"], p + "/robot_at", b.robot_at);
    if (j.contains("placed_in")) str(j["placed_in"], p + "/placed_in", b.placed_in);
    for (const char* key : {"navigation", "arm"}) {
      const json* ops = array_member(j, p, key, false);
      if (!ops) continue;
      auto& list = std::string(key) == "navigation" ? b.navigation : b.arm;
      for (std::size_t i = 0; i < ops->size(); ++i) {
        std::string op = fmt::format("{}/{}/{}", p, key, i);
        domain::OperationBinding ob;
        ob.where = op;
        if (!object(ops->at(i), op, {"operation", "argument"})) continue;
        if (!ops->at(i).contains("operation"))
          m_cx.error("E601", op, "missing \"operation\"");
        else
          str(ops->at(i)["operation"], op + "/operation", ob.operation);
        if (ops->at(i).contains("argument")) {
          const json& a = ops->at(i)["argument"];
          if (!a.is_number_unsigned())
            m_cx.error("E601", op + "/argument", "the argument is a 0-based index (0, 1, ...)");
          else
            ob.argument = a.get<std::size_t>();
        }
        list.push_back(std::move(ob));
      }
    }
    if (s.robot.kind == domain::RobotModel::Kind::Fixed && !b.navigation.empty())
      m_cx.error("E607", p + "/navigation", "a fixed robot cannot navigate; remove the navigation bindings");
  }

  Context& m_cx;
};

// Checks that need the whole scene: names unique, objects inside rooms, the robot clear of obstacles at its start.
void check_geometry_of(const Scene& s, Context& cx) {
  std::set<std::string> names;
  auto unique = [&](const std::string& n, const std::string& where, const char* what) {
    if (n.empty()) return;
    if (!names.insert(std::string(what) + ":" + domain::to_lower(n)).second)
      cx.error("E608", where, fmt::format("a second {} named '{}'", what, n));
  };
  BMulti workspace;
  bool polygons_ok = true;
  auto add = [&](const Polygon2& poly) {
    BPolygon bp = to_bpolygon(poly);
    if (poly.size() < 3 || !bg::is_valid(bp)) {
      polygons_ok = false;
      return;
    }
    BMulti out;
    bg::union_(workspace, bp, out);
    workspace = out;
  };
  for (const auto& r : s.rooms) {
    unique(r.name, r.where, "room");
    add(r.polygon);
  }
  for (const auto& d : s.doors) {
    unique(d.name, d.where, "door");
    add(d.polygon);
  }
  for (const auto& o : s.obstacles) unique(o.name, o.where, "obstacle");
  for (const auto& o : s.objects) unique(o.name, o.where, "object");
  if (!polygons_ok || workspace.empty()) return;  // reported already

  auto room_list = [&] {
    std::string out;
    for (std::size_t i = 0; i < s.rooms.size() && i < 4; ++i) out += (i ? ", " : "") + s.rooms[i].name;
    return out;
  };
  for (const auto& o : s.objects) {
    if (!bg::covered_by(BPoint(o.position.x, o.position.y), workspace))
      cx.error("E603", o.where + "/position",
               fmt::format("object '{}' at ({:g}, {:g}) is outside every room ({})", o.name, o.position.x, o.position.y,
                           room_list()));
    for (const auto& ip : o.interactions) {
      if (!bg::covered_by(BPoint(ip.pose.x, ip.pose.y), workspace))
        cx.error("E603", ip.where,
                 fmt::format("the interaction pose of '{}' at ({:g}, {:g}) is outside every room", o.name, ip.pose.x,
                             ip.pose.y));
      // A reach point comes with an entry {"pose": ..., "reach": ...}, whose pose `where` names.
      const std::string entry = ip.where.substr(0, ip.where.rfind('/'));
      if (ip.reach && !bg::covered_by(BPoint(ip.reach->x, ip.reach->y), workspace))
        cx.error("E603", entry + "/reach",
                 fmt::format("the reach point of '{}' at ({:g}, {:g}) is outside every room", o.name, ip.reach->x,
                             ip.reach->y));
    }
  }

  const auto& robot = s.robot;
  const Pose2 start = robot.start;
  if (robot.kind == domain::RobotModel::Kind::Mobile) {
    BPolygon footprint;
    if (robot.shape == domain::RobotModel::Shape::Polygon) {
      const double c = std::cos(start.theta), sn = std::sin(start.theta);
      Polygon2 moved;
      for (const auto& q : robot.footprint)
        moved.push_back({start.x + c * q.x - sn * q.y, start.y + sn * q.x + c * q.y});
      footprint = to_bpolygon(moved);
    }
    auto hits = [&](const auto& shape) {
      if (robot.shape == domain::RobotModel::Shape::Circle)
        return bg::distance(BPoint(start.x, start.y), shape) < robot.radius;
      return bg::intersects(footprint, shape) && !bg::touches(footprint, shape);
    };
    bool inside = robot.shape == domain::RobotModel::Shape::Circle ? bg::covered_by(BPoint(start.x, start.y), workspace)
                                                                   : bg::covered_by(footprint, workspace);
    if (inside && robot.shape == domain::RobotModel::Shape::Circle) {
      for (const auto& poly : workspace) {
        bg::model::linestring<BPoint> edge(poly.outer().begin(), poly.outer().end());
        if (bg::covered_by(BPoint(start.x, start.y), poly) &&
            bg::distance(BPoint(start.x, start.y), edge) < robot.radius)
          inside = false;
        for (const auto& inner : poly.inners()) {
          bg::model::linestring<BPoint> hole(inner.begin(), inner.end());
          if (bg::distance(BPoint(start.x, start.y), hole) < robot.radius) inside = false;
        }
      }
    }
    if (!inside)
      cx.error("E606", robot.where + "/start",
               fmt::format("the robot starts in collision: its footprint at ({:g}, {:g}) overlaps the walls", start.x,
                           start.y));
    for (const auto& o : s.obstacles) {
      if (o.blocks_base && o.polygon.size() >= 3 && hits(to_bpolygon(o.polygon)))
        cx.error("E606", robot.where + "/start",
                 fmt::format("the robot starts in collision with obstacle '{}'", o.name))
            .note(fmt::format("the obstacle is {}", o.where));
    }
  }
  if (robot.has_arm && robot.arm.rest.size() == robot.arm.links.size()) {
    auto pts = domain::arm_points(robot.arm, start, robot.arm.rest);
    for (const auto& o : s.obstacles) {
      if (!o.blocks_arm || o.polygon.size() < 3) continue;
      BPolygon poly = to_bpolygon(o.polygon);
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        if (bg::distance(BSegment(BPoint(pts[i].x, pts[i].y), BPoint(pts[i + 1].x, pts[i + 1].y)), poly) <
            robot.arm.link_width / 2) {
          cx.error(
              "E606", robot.where + "/arm/rest",
              fmt::format("the robot starts in collision: link {} of the arm at rest hits obstacle '{}'", i, o.name));
          break;
        }
      }
    }
  }
}

void check_geometry(const Scene& s, Context& cx) {
  try {
    check_geometry_of(s, cx);
  } catch (const bg::exception& e) {
    geometry_failed(cx, "", "the scene's geometry", e);
  } catch (const boost::numeric::bad_numeric_cast& e) {
    geometry_failed(cx, "", "the scene's geometry", e);
  }
}

// nlohmann's SAX DOM builder, but a syntax error is recorded instead of thrown, and parsing stops at the first array
// or object nested deeper than max_depth (nlohmann's parser does not recurse, but much of what follows it would).
class QuietDomParser : public nlohmann::detail::json_sax_dom_parser<json> {
  using Base = nlohmann::detail::json_sax_dom_parser<json>;

 public:
  explicit QuietDomParser(json& j) : Base(j, false) {}
  bool parse_error(std::size_t position, const std::string& /*last_token*/, const nlohmann::detail::exception& ex) {
    failed = true;
    byte = position;
    message = ex.what();
    return false;
  }
  bool start_object(std::size_t n) { return deeper() && Base::start_object(n); }
  bool start_array(std::size_t n) { return deeper() && Base::start_array(n); }
  bool end_object() {
    --m_depth;
    return Base::end_object();
  }
  bool end_array() {
    --m_depth;
    return Base::end_array();
  }
  bool failed = false;
  bool too_deep = false;
  std::size_t byte = 0;
  std::string message;

 private:
  bool deeper() {
    if (++m_depth <= max_depth) return true;
    too_deep = true;
    return false;
  }
  int m_depth = 0;
};

}  // namespace

domain::Expected<Scene> read_scene(const SourceFilePtr& file) {
  Diagnostics diags;
  json root;
  QuietDomParser sax(root);
  // The SourceFile has dropped a byte order mark at the start, as for every reader; nlohmann's lexer would skip a
  // second one there too, so that one is refused here like a mark anywhere else.
  if (file->text().rfind("\xEF\xBB\xBF", 0) == 0) {
    diags.error("E160", "scene is not valid JSON: a second byte order mark", SourceRange{file, 0, 3});
    return diags;
  }
  json::sax_parse(file->text(), &sax);
  if (sax.too_deep) {
    auto at = static_cast<std::uint32_t>(too_deep_at(file->text(), max_depth));
    diags.error("E550", fmt::format("scene nests arrays and objects deeper than {} levels", max_depth),
                SourceRange{file, at, at + 1});
    return diags;
  }
  if (sax.failed) {
    // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while parsing ..." -> the tail.
    std::string msg = sax.message;
    std::size_t colon = msg.find(": ", msg.find("parse error"));
    if (colon != std::string::npos) msg = msg.substr(colon + 2);
    std::uint32_t at = sax.byte == 0 ? 0 : static_cast<std::uint32_t>(sax.byte - 1);
    at = std::min<std::uint32_t>(at, static_cast<std::uint32_t>(file->text().size()));
    diags.error("E160", "scene is not valid JSON: " + msg, SourceRange{file, at, at + 1});
    return diags;
  }
  for (const auto& d : duplicate_keys(file->text())) {
    auto range = [&](Span s) {
      return SourceRange{file, static_cast<std::uint32_t>(s.first), static_cast<std::uint32_t>(s.second)};
    };
    diags.error("E611", fmt::format("{}: the key \"{}\" appears twice in one object", d.pointer, d.key), range(d.again))
        .note("first here", range(d.first));
  }
  Scene scene;
  scene.file = file->name();
  Context cx(file, diags);
  SceneReader(cx).read(root, scene);
  if (!diags.has_errors()) check_geometry(scene, cx);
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
