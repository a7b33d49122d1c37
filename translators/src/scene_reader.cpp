// The scene reader proper: walks the tree the JSON reader made of a scene file (json_source.hpp) and fills a
// domain::Scene, one diagnostic per bad value, each at the value's JSON pointer. docs/motion.md documents the format.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "scene_reading.hpp"
#include "t2r/domain/names.hpp"

namespace t2r::translators::scene_reading {

namespace {

using domain::Point2;
using domain::Polygon2;
using domain::Pose2;
using domain::Scene;
using json::Value;

const char* type_word(const Value& j) {
  switch (j.kind) {
    case Value::Kind::Null: return "null";
    case Value::Kind::Object: return "an object";
    case Value::Kind::Array: return "an array";
    case Value::Kind::String: return "a string";
    case Value::Kind::Bool: return "a boolean";
    case Value::Kind::Number: return "a number";
  }
  return "a value";
}

// A number's value as nlohmann's DOM gave it: an integer is converted from its integer value, so "-0" is 0, not -0.
double value_of(const Value& number) {
  const double v = number.number();
  if (v == 0 && number.text.find_first_of(".eE") == std::string::npos) return 0.0;
  return v;
}

class SceneReader {
 public:
  SceneReader(Context& cx) : m_cx(cx) {}

  void read(const Value& root, Scene& s) {
    if (!root.is_object()) {
      m_cx.error("E601", "", fmt::format("a scene is a JSON object, not {}", type_word(root)));
      return;
    }
    keys(root, "", {"scene", "description", "rooms", "obstacles", "doors", "objects", "robot", "bindings"});
    if (const Value* v = root.find("scene")) str(*v, "/scene", s.name);
    if (const Value* v = root.find("description")) {
      std::string ignored;
      str(*v, "/description", ignored);
    }
    if (const Value* rooms = array_member(root, "", "rooms", true)) {
      if (rooms->items.empty()) m_cx.error("E601", "/rooms", "a scene needs at least one room");
      for (std::size_t i = 0; i < rooms->items.size(); ++i) room(rooms->items[i], fmt::format("/rooms/{}", i), s);
    }
    if (const Value* obs = array_member(root, "", "obstacles", false)) {
      for (std::size_t i = 0; i < obs->items.size(); ++i) obstacle(obs->items[i], fmt::format("/obstacles/{}", i), s);
    }
    if (const Value* doors = array_member(root, "", "doors", false)) {
      for (std::size_t i = 0; i < doors->items.size(); ++i) door(doors->items[i], fmt::format("/doors/{}", i), s);
      if (s.doors.size() > 64) m_cx.error("E510", "/doors", "a scene may have at most 64 doors");
    }
    if (const Value* objs = array_member(root, "", "objects", false)) {
      for (std::size_t i = 0; i < objs->items.size(); ++i)
        scene_object(objs->items[i], fmt::format("/objects/{}", i), s);
    }
    if (const Value* v = root.find("robot"))
      robot(*v, "/robot", s.robot);
    else
      m_cx.error("E601", "", "the scene has no \"robot\"");
    if (const Value* v = root.find("bindings")) bindings(*v, "/bindings", s);
  }

 private:
  void room(const Value& j, const std::string& p, Scene& s) {
    domain::SceneRoom r;
    r.where = p;
    if (!object(j, p, {"name", "polygon"})) return;
    name(j, p, r.name, "room");
    polygon(j, p, r.polygon, "room " + quote(r.name));
    s.rooms.push_back(std::move(r));
  }

  void obstacle(const Value& j, const std::string& p, Scene& s) {
    domain::SceneObstacle o;
    o.where = p;
    if (!object(j, p, {"name", "polygon", "blocks"})) return;
    name(j, p, o.name, "obstacle");
    polygon(j, p, o.polygon, "obstacle " + quote(o.name));
    if (const Value* b = array_member(j, p, "blocks", false)) {
      o.blocks_base = o.blocks_arm = false;
      for (std::size_t k = 0; k < b->items.size(); ++k) {
        std::string what;
        std::string bp = fmt::format("{}/blocks/{}", p, k);
        if (!str(b->items[k], bp, what)) continue;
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

  void door(const Value& j, const std::string& p, Scene& s) {
    domain::SceneDoor d;
    d.where = p;
    if (!object(j, p, {"name", "polygon", "open_when"})) return;
    name(j, p, d.name, "door");
    polygon(j, p, d.polygon, "door " + quote(d.name));
    door_literal(j, p, d);
    s.doors.push_back(std::move(d));
  }

  void scene_object(const Value& j, const std::string& p, Scene& s) {
    domain::SceneObject o;
    o.where = p;
    if (!object(j, p, {"name", "position", "interaction", "surface"})) return;
    name(j, p, o.name, "object");
    if (const Value* v = j.find("position"))
      point(*v, p + "/position", o.position);
    else
      m_cx.error("E601", p, fmt::format("object {} has no \"position\"", quote(o.name)));
    if (const Value* v = j.find("interaction")) interactions(*v, p + "/interaction", o);
    if (const Value* v = j.find("surface")) boolean(*v, p + "/surface", o.surface);
    s.objects.push_back(std::move(o));
  }

  static std::string quote(const std::string& n) { return n.empty() ? "(unnamed)" : "'" + n + "'"; }

  void keys(const Value& j, const std::string& p, const std::vector<std::string>& allowed) {
    // Each key once and in byte order, as nlohmann's DOM held them.
    std::set<std::string> names;
    for (const auto& k : j.keys) names.insert(k.name);
    for (const std::string& key : names) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      auto& w =
          m_cx.warning("W601", p + "/" + json::pointer_token(key), fmt::format("unknown key \"{}\" is ignored", key));
      std::string dym = domain::did_you_mean(domain::suggest(key, allowed));
      if (!dym.empty()) w.note(dym);
    }
  }

  bool object(const Value& j, const std::string& p, const std::vector<std::string>& allowed) {
    if (!j.is_object()) {
      m_cx.error("E601", p, fmt::format("expected an object, found {}", type_word(j)));
      return false;
    }
    keys(j, p, allowed);
    return true;
  }

  const Value* array_member(const Value& j, const std::string& p, const char* key, bool required) {
    if (!j.find(key)) {
      if (required) m_cx.error("E601", p, fmt::format("missing \"{}\"", key));
      return nullptr;
    }
    const Value& a = *j.find(key);
    if (!a.is_array()) {
      m_cx.error("E601", p + "/" + key, fmt::format("\"{}\" must be an array, found {}", key, type_word(a)));
      return nullptr;
    }
    return &a;
  }

  bool str(const Value& j, const std::string& p, std::string& out) {
    if (!j.is_string()) {
      m_cx.error("E601", p, fmt::format("expected a string, found {}", type_word(j)));
      return false;
    }
    out = j.text;
    return true;
  }

  bool boolean(const Value& j, const std::string& p, bool& out) {
    if (!j.is_bool()) {
      m_cx.error("E601", p, fmt::format("expected true or false, found {}", type_word(j)));
      return false;
    }
    out = j.boolean;
    return true;
  }

  // Every number of a scene is a coordinate, a length or an angle, so one range covers them all.
  bool number(const Value& j, const std::string& p, double& out) {
    if (!j.is_number() || !std::isfinite(j.number())) {
      m_cx.error("E601", p, fmt::format("expected a finite number, found {}", type_word(j)));
      return false;
    }
    const double v = value_of(j);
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

  void name(const Value& j, const std::string& p, std::string& out, const char* what) {
    if (!j.find("name")) {
      m_cx.error("E601", p, fmt::format("the {} has no \"name\"", what));
      return;
    }
    if (str(*j.find("name"), p + "/name", out) && out.empty())
      m_cx.error("E601", p + "/name", "a name cannot be empty");
  }

  bool numbers(const Value& j, const std::string& p, std::size_t n, std::vector<double>& out, const char* what) {
    if (!j.is_array() || j.items.size() != n) {
      m_cx.error("E601", p, fmt::format("{} is an array of {} numbers", what, n));
      return false;
    }
    out.assign(n, 0.0);
    bool ok = true;
    for (std::size_t i = 0; i < n; ++i) ok = number(j.items[i], fmt::format("{}/{}", p, i), out[i]) && ok;
    return ok;
  }

  bool point(const Value& j, const std::string& p, Point2& out) {
    std::vector<double> v;
    if (!numbers(j, p, 2, v, "a point")) return false;
    out = {v[0], v[1]};
    return true;
  }

  bool pose(const Value& j, const std::string& p, Pose2& out) {
    std::vector<double> v;
    if (!numbers(j, p, 3, v, "a pose [x, y, theta]")) return false;
    out = {v[0], v[1], v[2]};
    return true;
  }

  // "interaction": one entry or a list of entries, each a pose [x, y, theta] or {"pose": [x, y, theta], "reach": [x,
  // y]}. A list is told from a single pose by its first element, which is a number only in a pose.
  void interactions(const Value& j, const std::string& p, domain::SceneObject& o) {
    const bool list = j.is_array() && (j.items.empty() || j.items[0].is_array() || j.items[0].is_object());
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
    if (j.items.empty()) {
      m_cx.error("E610", p, fmt::format("object {} has an empty list of interaction poses", quote(o.name)))
          .note("give at least one pose [x, y, theta], or leave out \"interaction\" if the robot never goes to it");
      return;
    }
    for (std::size_t k = 0; k < j.items.size(); ++k) interaction(j.items[k], fmt::format("{}/{}", p, k), o);
  }

  void interaction(const Value& j, const std::string& p, domain::SceneObject& o) {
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
    if (!j.find("pose")) {
      m_cx.error("E601", p, fmt::format("an interaction of {} has no \"pose\" [x, y, theta]", quote(o.name)));
      ok = false;
    } else {
      ip.where = p + "/pose";
      ok = pose(*j.find("pose"), ip.where, ip.pose);
    }
    if (j.find("reach")) {
      Point2 r;
      if (point(*j.find("reach"), p + "/reach", r))
        ip.reach = r;
      else
        ok = false;
    }
    if (ok) o.interactions.push_back(std::move(ip));
  }

  void polygon(const Value& j, const std::string& p, Polygon2& out, const std::string& what) {
    if (!j.find("polygon")) {
      m_cx.error("E601", p, fmt::format("{} has no \"polygon\"", what));
      return;
    }
    polygon_value(*j.find("polygon"), p + "/polygon", out, what);
  }

  void polygon_value(const Value& j, const std::string& p, Polygon2& out, const std::string& what) {
    if (!j.is_array()) {
      m_cx.error("E601", p, fmt::format("a polygon is an array of [x, y] points, found {}", type_word(j)));
      return;
    }
    bool ok = true;
    for (std::size_t i = 0; i < j.items.size(); ++i) {
      Point2 q;
      if (point(j.items[i], fmt::format("{}/{}", p, i), q))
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
    check_polygon(out, p, what, m_cx);
  }

  void door_literal(const Value& j, const std::string& p, domain::SceneDoor& d) {
    if (!j.find("open_when")) {
      m_cx.error("E605", p,
                 fmt::format("door {} is not tied to a predicate: add \"open_when\": \"open({})\" (or \"not "
                             "closed({})\")",
                             quote(d.name), d.name, d.name));
      return;
    }
    std::string text;
    if (!str(*j.find("open_when"), p + "/open_when", text)) return;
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

  void robot(const Value& j, const std::string& p, domain::RobotModel& r) {
    r.where = p;
    if (!object(j, p, {"kind", "footprint", "start", "arm"})) return;
    std::string kind = "mobile";
    if (const Value* v = j.find("kind"); v && str(*v, p + "/kind", kind)) {
      if (kind == "mobile")
        r.kind = domain::RobotModel::Kind::Mobile;
      else if (kind == "fixed")
        r.kind = domain::RobotModel::Kind::Fixed;
      else
        m_cx.error("E601", p + "/kind", fmt::format("the robot's kind is \"mobile\" or \"fixed\", not \"{}\"", kind));
    }
    if (!j.find("footprint")) {
      m_cx.error("E601", p, "the robot has no \"footprint\" ({\"circle\": radius} or {\"polygon\": [...]})");
    } else {
      const Value& f = *j.find("footprint");
      std::string fp = p + "/footprint";
      if (object(f, fp, {"circle", "polygon"})) {
        if (f.find("circle")) {
          r.shape = domain::RobotModel::Shape::Circle;
          if (number(*f.find("circle"), fp + "/circle", r.radius) && r.radius <= 0)
            m_cx.error("E601", fp + "/circle", "the footprint's radius must be positive");
        } else if (f.find("polygon")) {
          r.shape = domain::RobotModel::Shape::Polygon;
          polygon_value(*f.find("polygon"), fp + "/polygon", r.footprint, "the robot's footprint");
        } else {
          m_cx.error("E601", fp, "the footprint is {\"circle\": radius} or {\"polygon\": [...]}");
        }
      }
    }
    if (!j.find("start"))
      m_cx.error("E601", p, "the robot has no \"start\" pose [x, y, theta]");
    else
      pose(*j.find("start"), p + "/start", r.start);
    if (j.find("arm")) {
      r.has_arm = true;
      arm(*j.find("arm"), p + "/arm", r.arm);
    }
  }

  void arm(const Value& j, const std::string& p, domain::ArmModel& a) {
    if (!object(j, p, {"mount", "links", "limits", "rest", "link_width"})) return;
    if (const Value* v = j.find("mount")) point(*v, p + "/mount", a.mount);
    if (const Value* v = j.find("link_width"); v && number(*v, p + "/link_width", a.link_width) && a.link_width < 0)
      m_cx.error("E609", p + "/link_width", "the link width cannot be negative");
    const Value* links = array_member(j, p, "links", true);
    if (!links) return;
    if (links->items.empty() || links->items.size() > 6) {
      m_cx.error("E609", p + "/links", "a planar arm has 1 to 6 links");
      return;
    }
    a.links.assign(links->items.size(), 0.0);
    for (std::size_t i = 0; i < links->items.size(); ++i) {
      std::string lp = fmt::format("{}/links/{}", p, i);
      if (number(links->items[i], lp, a.links[i]) && a.links[i] <= 0)
        m_cx.error("E609", lp, "a link length must be positive");
    }
    const std::size_t n = a.links.size();
    a.limits.assign(n, {-std::numbers::pi, std::numbers::pi});
    if (const Value* lim = array_member(j, p, "limits", false)) {
      if (lim->items.size() != n) {
        m_cx.error("E609", p + "/limits",
                   fmt::format("the arm has {} links but {} joint limits", n, lim->items.size()));
      } else {
        for (std::size_t i = 0; i < n; ++i) {
          std::vector<double> v;
          std::string lp = fmt::format("{}/limits/{}", p, i);
          if (!numbers(lim->items[i], lp, 2, v, "a joint limit [low, high]")) continue;
          if (v[0] >= v[1]) m_cx.error("E609", lp, "a joint limit's low end must be below its high end");
          a.limits[i] = {v[0], v[1]};
        }
      }
    }
    a.rest.assign(n, 0.0);
    if (j.find("rest")) {
      std::vector<double> v;
      if (numbers(*j.find("rest"), p + "/rest", n, v, fmt::format("the rest configuration ({} links)", n).c_str())) {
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

  void bindings(const Value& j, const std::string& p, Scene& s) {
    auto& b = s.bindings;
    b.where = p;
    if (!object(j, p, {"robot_at", "placed_in", "navigation", "arm"})) return;
    if (const Value* v = j.find("robot_at")) str(*v, p + "/robot_at", b.robot_at);
    if (const Value* v = j.find("placed_in")) str(*v, p + "/placed_in", b.placed_in);
    for (const char* key : {"navigation", "arm"}) {
      const Value* ops = array_member(j, p, key, false);
      if (!ops) continue;
      auto& list = std::string(key) == "navigation" ? b.navigation : b.arm;
      for (std::size_t i = 0; i < ops->items.size(); ++i) {
        std::string op = fmt::format("{}/{}/{}", p, key, i);
        domain::OperationBinding ob;
        ob.where = op;
        if (!object(ops->items[i], op, {"operation", "argument"})) continue;
        if (!ops->items[i].find("operation"))
          m_cx.error("E601", op, "missing \"operation\"");
        else
          str(*ops->items[i].find("operation"), op + "/operation", ob.operation);
        if (ops->items[i].find("argument")) {
          const Value& a = *ops->items[i].find("argument");
          if (!a.unsigned_integer())
            m_cx.error("E601", op + "/argument", "the argument is a 0-based index (0, 1, ...)");
          else
            ob.argument = *a.unsigned_integer();
        }
        list.push_back(std::move(ob));
      }
    }
    if (s.robot.kind == domain::RobotModel::Kind::Fixed && !b.navigation.empty())
      m_cx.error("E607", p + "/navigation", "a fixed robot cannot navigate; remove the navigation bindings");
  }

  Context& m_cx;
};

}  // namespace

void read_scene_value(const json::Value& root, Scene& s, Context& cx) { SceneReader(cx).read(root, s); }

}  // namespace t2r::translators::scene_reading
