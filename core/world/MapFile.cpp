#include "core/world/MapFile.h"

#include <cmath>

#include "core/common/JsonReader.h"
#include "core/common/Text.h"
#include "core/world/MapLimits.h"
#include "core/world/MapValidation.h"

namespace eurosim {
namespace {

// Names of enum values as they appear in files, in enum order.
const std::vector<std::string> kTeamNames = {"yellow", "green", "common"};
const std::vector<std::string> kPlayingTeamNames = {"yellow", "green"};
const std::vector<std::string> kKindNames = {"field", "grid"};
const std::vector<std::string> kRuleNames = {"eurobot2015", "thesis-grid"};
const std::vector<std::string> kElementNames = {"stand",           "cup",          "bulb",  "popcorn",
                                                "popcorn_machine", "clapperboard", "carpet"};
const std::vector<std::string> kRoleNames = {"starting_area", "cinema", "building_area",
                                             "basket",        "stairway", "forbidden"};
const std::vector<std::string> kBehaviourNames = {"static", "patrol"};

constexpr double kMaxSpeed = 1e6;

/// Reads the parts of a map file into a Map; structural problems go to the reader's diagnostics.
class MapParser {
 public:
  explicit MapParser(JsonReader& r) : r_(r) {}

  std::optional<Map> parse(const Json& root) {
    if (!r_.object(root, "", {"format", "version", "name", "description", "kind", "rules", "field", "obstacles",
                              "zones", "elements", "robots", "opponent", "grid", "start_cell", "boxes", "stands",
                              "time_limit_updates", "carried_boxes"})) {
      return std::nullopt;
    }
    if (!r_.header(root, kMapFormat, kMapVersion, "map")) return std::nullopt;
    Map map;
    if (const Json* name = r_.required(root, "", "name")) map.name = name_string(*name, "name").value_or("");
    if (const Json* d = JsonReader::optional(root, "description")) {
      if (auto s = r_.string(*d, "description", true)) map.description = *s;
    }
    const Json* kind = r_.required(root, "", "kind");
    if (kind == nullptr) return std::nullopt;
    const auto k = r_.choice(*kind, "kind", kKindNames);
    if (!k) return std::nullopt;
    map.kind = static_cast<MapKind>(*k);
    const RuleSet default_rules = map.kind == MapKind::Field ? RuleSet::Eurobot2015 : RuleSet::ThesisGrid;
    map.rules = default_rules;
    if (const Json* rules = JsonReader::optional(root, "rules")) {
      if (auto rs = r_.choice(*rules, "rules", kRuleNames)) map.rules = static_cast<RuleSet>(*rs);
    }
    if (map.rules != default_rules) {
      r_.error("rules", std::string("rule set \"") + to_string(map.rules) + "\" does not apply to a " +
                            to_string(map.kind) + " map (expected \"" + to_string(default_rules) + "\")");
    }
    if (map.kind == MapKind::Field) {
      forbid(root, {"grid", "start_cell", "boxes", "stands", "time_limit_updates", "carried_boxes"}, "field");
      field_map(root, map);
    } else {
      forbid(root, {"field", "obstacles", "zones", "elements", "robots"}, "grid");
      grid_map(root, map);
    }
    return map;
  }

 private:
  void forbid(const Json& root, std::initializer_list<const char*> keys, const char* kind) {
    for (const char* k : keys) {
      if (JsonReader::optional(root, k) != nullptr) {
        r_.error(k, std::string("not allowed in a ") + kind + " map");
      }
    }
  }

  // ---- Field maps ------------------------------------------------------------------------------------------

  void field_map(const Json& root, Map& map) {
    if (const Json* f = r_.required(root, "", "field")) {
      if (r_.object(*f, "field", {"width_mm", "height_mm"})) {
        if (auto w = r_.required_number(*f, "field", "width_mm", 1.0, kMaxFieldMm)) map.field.width_mm = *w;
        if (auto h = r_.required_number(*f, "field", "height_mm", 1.0, kMaxFieldMm)) map.field.height_mm = *h;
      }
    }
    width_ = map.field.width_mm;
    height_ = map.field.height_mm;
    each(root, "obstacles", kMaxMapObstacles, [&](const Json& j, const std::string& p) { map.obstacles.push_back(obstacle(j, p)); });
    each(root, "zones", kMaxMapZones, [&](const Json& j, const std::string& p) { map.zones.push_back(zone(j, p)); });
    each(root, "elements", kMaxMapElements, [&](const Json& j, const std::string& p) { map.elements.push_back(element(j, p)); });
    each(root, "robots", kMaxMapRobots, [&](const Json& j, const std::string& p) { map.robots.push_back(robot(j, p)); });
    if (const Json* o = JsonReader::optional(root, "opponent")) map.opponent = opponent(*o, "opponent");
  }

  template <typename F>
  void each(const Json& root, const char* key, std::size_t limit, F&& f) {
    const Json* list = r_.required(root, "", key);
    if (list == nullptr || !r_.array(*list, key) || !within(*list, key, limit, "items")) return;
    for (std::size_t i = 0; i < list->size(); ++i) f((*list)[i], index_path(key, i));
  }

  /// True when `list` has at most `limit` items (MapLimits.h); otherwise reports it, and it is not read.
  bool within(const Json& list, const std::string& path, std::size_t limit, const char* what) {
    if (list.size() <= limit) return true;
    r_.error(path, std::to_string(list.size()) + " " + what + " is over the limit of " + std::to_string(limit));
    return false;
  }

  /// A name that ends up in messages, tables and file names: 1 to kMaxIdBytes bytes, no control characters.
  std::optional<std::string> name_string(const Json& j, const std::string& path) {
    std::optional<std::string> s = r_.string(j, path);
    if (s && (s->size() > kMaxIdBytes || has_control_character(*s))) {
      r_.error(path, "expected at most " + std::to_string(kMaxIdBytes) + " bytes without control characters, got " +
                         describe_json(j));
      return std::nullopt;
    }
    return s;
  }

  std::string id(const Json& j, const std::string& path) {
    const Json* v = r_.required(j, path, "id");
    return v ? name_string(*v, join_path(path, "id")).value_or("") : std::string();
  }

  Team team(const Json& j, const std::string& path, const std::vector<std::string>& names) {
    const Json* t = r_.required(j, path, "team");
    if (t == nullptr) return Team::Common;
    auto i = r_.choice(*t, join_path(path, "team"), names);
    return i ? static_cast<Team>(*i) : Team::Common;
  }

  double x(const Json& j, const std::string& path, const char* key) {
    return r_.required_number(j, path, key, 0.0, width_).value_or(0.0);
  }
  double y(const Json& j, const std::string& path, const char* key) {
    return r_.required_number(j, path, key, 0.0, height_).value_or(0.0);
  }

  std::optional<Vec2> point(const Json& j, const std::string& path) {
    if (!j.is_array() || j.size() != 2) {
      r_.error(path, "expected a point [x_mm, y_mm], got " + describe_json(j));
      return std::nullopt;
    }
    auto px = r_.number(j[0], index_path(path, 0), 0.0, width_);
    auto py = r_.number(j[1], index_path(path, 1), 0.0, height_);
    if (!px || !py) return std::nullopt;
    return Vec2{*px, *py};
  }

  Shape shape(const Json& j, const std::string& path) {
    if (!j.is_object()) {
      r_.error(path, "expected a shape object, got " + describe_json(j));
      return Rect{};
    }
    const Json* type = r_.required(j, path, "type");
    if (type == nullptr) return Rect{};
    const auto t = r_.choice(*type, join_path(path, "type"), {"rect", "disc", "polygon"});
    if (!t) return Rect{};
    if (*t == 0) {
      r_.object(j, path, {"type", "x_min_mm", "y_min_mm", "x_max_mm", "y_max_mm"});
      Rect rect{{x(j, path, "x_min_mm"), y(j, path, "y_min_mm")}, {x(j, path, "x_max_mm"), y(j, path, "y_max_mm")}};
      if (rect.min.x >= rect.max.x) r_.error(join_path(path, "x_max_mm"), "expected x_max_mm > x_min_mm");
      if (rect.min.y >= rect.max.y) r_.error(join_path(path, "y_max_mm"), "expected y_max_mm > y_min_mm");
      return rect;
    }
    if (*t == 1) {
      r_.object(j, path, {"type", "x_mm", "y_mm", "radius_mm"});
      Disc disc{{x(j, path, "x_mm"), y(j, path, "y_mm")}, 1.0};
      if (auto rad = r_.required_number(j, path, "radius_mm", 1e-3, kMaxFieldMm)) disc.radius = *rad;
      return disc;
    }
    r_.object(j, path, {"type", "points_mm"});
    Polygon poly;
    const Json* pts = r_.required(j, path, "points_mm");
    const std::string pts_path = join_path(path, "points_mm");
    if (pts != nullptr && r_.array(*pts, pts_path, 3) && within(*pts, pts_path, kMaxPolygonPoints, "points") &&
        total_points(pts->size(), pts_path)) {
      for (std::size_t i = 0; i < pts->size(); ++i) {
        if (auto p = point((*pts)[i], index_path(pts_path, i))) poly.points.push_back(*p);
      }
      if (poly.points.size() == pts->size() && self_intersects(poly)) {
        r_.error(pts_path, "polygon edges cross each other or repeat a vertex (expected a simple polygon)");
      }
    }
    if (poly.points.size() < 3) poly.points = {{0, 0}, {1, 0}, {0, 1}};
    return poly;
  }

  /// Counts a polygon's points towards kMaxMapPolygonPoints; false (reported) when the map goes over it.
  bool total_points(std::size_t n, const std::string& path) {
    polygon_points_ += n;
    if (polygon_points_ <= kMaxMapPolygonPoints) return true;
    r_.error(path, "the map's polygons have more than " + std::to_string(kMaxMapPolygonPoints) + " points in all");
    return false;
  }

  Obstacle obstacle(const Json& j, const std::string& path) {
    Obstacle o;
    if (!r_.object(j, path, {"id", "shape"})) return o;
    o.name = id(j, path);
    if (const Json* s = r_.required(j, path, "shape")) o.shape = shape(*s, join_path(path, "shape"));
    return o;
  }

  Zone zone(const Json& j, const std::string& path) {
    Zone z;
    if (!r_.object(j, path, {"id", "team", "roles", "forbidden_to", "shapes"})) return z;
    z.name = id(j, path);
    z.team = team(j, path, kTeamNames);
    const Json* roles = r_.required(j, path, "roles");
    const std::string roles_path = join_path(path, "roles");
    if (roles != nullptr && r_.array(*roles, roles_path, 1)) {
      for (std::size_t i = 0; i < roles->size(); ++i) {
        auto role = r_.choice((*roles)[i], index_path(roles_path, i), kRoleNames);
        if (!role) continue;
        const auto zr = static_cast<ZoneRole>(*role);
        if (z.has_role(zr)) r_.error(index_path(roles_path, i), "role listed twice");
        z.roles.push_back(zr);
      }
    }
    if (const Json* f = JsonReader::optional(j, "forbidden_to")) {
      if (auto t = r_.choice(*f, join_path(path, "forbidden_to"), kPlayingTeamNames)) {
        z.forbidden_to = static_cast<Team>(*t);
      }
    }
    const Json* shapes = r_.required(j, path, "shapes");
    const std::string shapes_path = join_path(path, "shapes");
    if (shapes != nullptr && r_.array(*shapes, shapes_path, 1) && within(*shapes, shapes_path, kMaxZoneShapes, "shapes")) {
      for (std::size_t i = 0; i < shapes->size(); ++i) z.shapes.push_back(shape((*shapes)[i], index_path(shapes_path, i)));
    }
    return z;
  }

  Element element(const Json& j, const std::string& path) {
    Element e;
    if (!r_.object(j, path, {"id", "type", "team", "x_mm", "y_mm", "popcorn", "held_by"})) return e;
    e.name = id(j, path);
    if (const Json* t = r_.required(j, path, "type")) {
      if (auto ti = r_.choice(*t, join_path(path, "type"), kElementNames)) e.type = static_cast<ElementType>(*ti);
    }
    e.team = team(j, path, kTeamNames);
    e.position_mm = {x(j, path, "x_mm"), y(j, path, "y_mm")};
    if (const Json* p = JsonReader::optional(j, "popcorn")) {
      e.popcorn = r_.integer(*p, join_path(path, "popcorn"), 0, 40).value_or(0);
    }
    if (const Json* h = JsonReader::optional(j, "held_by")) {
      e.held_by = name_string(*h, join_path(path, "held_by")).value_or("");
    }
    return e;
  }

  Pose pose(const Json& j, const std::string& path) {
    Pose p;
    if (!r_.object(j, path, {"x_mm", "y_mm", "theta_rad"})) return p;
    p.position_mm = {x(j, path, "x_mm"), y(j, path, "y_mm")};
    p.theta_rad = r_.required_number(j, path, "theta_rad", -2.0 * M_PI, 2.0 * M_PI).value_or(0.0);
    return p;
  }

  double positive(const Json& j, const std::string& path, const char* key, double fallback, double hi) {
    const Json* v = JsonReader::optional(j, key);
    return v ? r_.number(*v, join_path(path, key), 1e-6, hi).value_or(fallback) : fallback;
  }

  RobotSpec robot(const Json& j, const std::string& path) {
    RobotSpec rs;
    if (!r_.object(j, path, {"id", "team", "start", "radius_mm", "max_speed_mm_s", "max_accel_mm_s2",
                             "max_turn_rad_s", "max_turn_accel_rad_s2", "capabilities"})) {
      return rs;
    }
    rs.name = id(j, path);
    rs.team = team(j, path, kPlayingTeamNames);
    if (const Json* s = r_.required(j, path, "start")) rs.start = pose(*s, join_path(path, "start"));
    if (auto rad = r_.required_number(j, path, "radius_mm", 1.0, 1000.0)) rs.radius_mm = *rad;
    rs.max_speed_mm_s = positive(j, path, "max_speed_mm_s", rs.max_speed_mm_s, kMaxSpeed);
    rs.max_accel_mm_s2 = positive(j, path, "max_accel_mm_s2", rs.max_accel_mm_s2, kMaxSpeed);
    rs.max_turn_rad_s = positive(j, path, "max_turn_rad_s", rs.max_turn_rad_s, 1000.0);
    rs.max_turn_accel_rad_s2 = positive(j, path, "max_turn_accel_rad_s2", rs.max_turn_accel_rad_s2, 1000.0);
    if (const Json* c = JsonReader::optional(j, "capabilities")) rs.capabilities = capabilities(*c, join_path(path, "capabilities"));
    return rs;
  }

  RobotCapabilities capabilities(const Json& j, const std::string& path) {
    RobotCapabilities c;
    if (!r_.object(j, path, {"stand_capacity", "bulb", "cups", "popcorn", "cup_capacity_popcorn", "clapper_arm",
                             "carpets", "climb"})) {
      return c;
    }
    const auto integer = [&](const char* key, int lo, int hi, int& out) {
      if (const Json* v = JsonReader::optional(j, key)) out = r_.integer(*v, join_path(path, key), lo, hi).value_or(out);
    };
    const auto flag = [&](const char* key, bool& out) {
      if (const Json* v = JsonReader::optional(j, key)) out = r_.boolean(*v, join_path(path, key)).value_or(out);
    };
    integer("stand_capacity", 1, 8, c.stand_capacity);
    flag("bulb", c.bulb);
    integer("cups", 0, 1, c.cups);
    flag("popcorn", c.popcorn);
    integer("cup_capacity_popcorn", 1, 40, c.cup_capacity_popcorn);
    flag("clapper_arm", c.clapper_arm);
    integer("carpets", 0, 4, c.carpets);
    flag("climb", c.climb);
    return c;
  }

  OpponentSpec opponent(const Json& j, const std::string& path) {
    OpponentSpec o;
    if (!r_.object(j, path, {"id", "team", "start", "radius_mm", "speed_mm_s", "behaviour", "waypoints_mm"})) {
      return o;
    }
    o.name = id(j, path);
    o.team = team(j, path, kPlayingTeamNames);
    if (const Json* s = r_.required(j, path, "start")) o.start = pose(*s, join_path(path, "start"));
    if (auto rad = r_.required_number(j, path, "radius_mm", 1.0, 1000.0)) o.radius_mm = *rad;
    o.speed_mm_s = positive(j, path, "speed_mm_s", o.speed_mm_s, kMaxSpeed);
    if (const Json* b = JsonReader::optional(j, "behaviour")) {
      if (auto bi = r_.choice(*b, join_path(path, "behaviour"), kBehaviourNames)) {
        o.behaviour = static_cast<OpponentBehaviour>(*bi);
      }
    }
    if (const Json* w = JsonReader::optional(j, "waypoints_mm")) {
      const std::string wp = join_path(path, "waypoints_mm");
      if (r_.array(*w, wp) && within(*w, wp, kMaxWaypoints, "waypoints")) {
        for (std::size_t i = 0; i < w->size(); ++i) {
          if (auto p = point((*w)[i], index_path(wp, i))) o.waypoints_mm.push_back(*p);
        }
      }
    }
    if (o.behaviour == OpponentBehaviour::Patrol && o.waypoints_mm.empty()) {
      r_.error(join_path(path, "waypoints_mm"), "a patrolling opponent needs at least one waypoint");
    }
    return o;
  }

  // ---- Grid maps -------------------------------------------------------------------------------------------

  void grid_map(const Json& root, Map& map) {
    GridSpec& g = map.grid;
    if (const Json* gj = r_.required(root, "", "grid")) {
      if (r_.object(*gj, "grid", {"width_cells", "height_cells", "capacity", "blocked"})) {
        g.width_cells = r_.required_integer(*gj, "grid", "width_cells", 1, 1000).value_or(0);
        g.height_cells = r_.required_integer(*gj, "grid", "height_cells", 1, 1000).value_or(0);
        if (const Json* c = JsonReader::optional(*gj, "capacity")) {
          g.capacity = r_.integer(*c, "grid.capacity", 1, 100).value_or(g.capacity);
        }
        if (const Json* b = JsonReader::optional(*gj, "blocked")) g.blocked = cells(*b, "grid.blocked", g);
      }
    }
    if (g.width_cells == 0 || g.height_cells == 0) return;  // cells cannot be range-checked without a size
    if (const Json* s = r_.required(root, "", "start_cell")) {
      if (auto c = cell(*s, "start_cell", g)) g.start = *c;
    }
    if (const Json* b = r_.required(root, "", "boxes")) g.boxes = cells(*b, "boxes", g);
    if (const Json* s = r_.required(root, "", "stands")) g.stands = cells(*s, "stands", g);
    if (const Json* t = JsonReader::optional(root, "time_limit_updates")) {
      if (auto v = r_.integer(*t, "time_limit_updates", 1, 1000000)) g.time_limit_updates = *v;
    }
    if (const Json* c = JsonReader::optional(root, "carried_boxes")) {
      g.carried_boxes = r_.integer(*c, "carried_boxes", 0, g.capacity).value_or(0);
    }
    if (const Json* o = JsonReader::optional(root, "opponent")) {
      if (r_.object(*o, "opponent", {"cell", "threat_distance_cells"})) {
        GridOpponent opp;
        if (const Json* c = r_.required(*o, "opponent", "cell")) {
          if (auto oc = cell(*c, "opponent.cell", g)) opp.cell = *oc;
        }
        opp.threat_distance_cells =
            r_.required_integer(*o, "opponent", "threat_distance_cells", 0, 1000).value_or(1);
        g.opponent = opp;
      }
    }
  }

  std::optional<Cell> cell(const Json& j, const std::string& path, const GridSpec& g) {
    if (!j.is_array() || j.size() != 2) {
      r_.error(path, "expected a cell [x, y], got " + describe_json(j));
      return std::nullopt;
    }
    auto cx = r_.integer(j[0], index_path(path, 0), 0, g.width_cells - 1);
    auto cy = r_.integer(j[1], index_path(path, 1), 0, g.height_cells - 1);
    if (!cx || !cy) return std::nullopt;
    return Cell{*cx, *cy};
  }

  std::vector<Cell> cells(const Json& j, const std::string& path, const GridSpec& g) {
    std::vector<Cell> out;
    if (!r_.array(j, path)) return out;
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (auto c = cell(j[i], index_path(path, i), g)) out.push_back(*c);
    }
    return out;
  }

  JsonReader& r_;
  double width_ = kMaxFieldMm;
  double height_ = kMaxFieldMm;
  std::size_t polygon_points_ = 0;
};

// ---- Serialisation -------------------------------------------------------------------------------------------

/// Integral values are written as integers so that hand-written files survive a round trip unchanged.
Json num(double v) {
  if (std::floor(v) == v && std::abs(v) < 1e15) return static_cast<long long>(v);
  return v;
}

Json point_json(Vec2 p) { return Json::array({num(p.x), num(p.y)}); }
Json cell_json(Cell c) { return Json::array({c.x, c.y}); }

Json shape_json(const Shape& s) {
  Json j = Json::object();
  if (const auto* r = std::get_if<Rect>(&s)) {
    j["type"] = "rect";
    j["x_min_mm"] = num(r->min.x);
    j["y_min_mm"] = num(r->min.y);
    j["x_max_mm"] = num(r->max.x);
    j["y_max_mm"] = num(r->max.y);
  } else if (const auto* d = std::get_if<Disc>(&s)) {
    j["type"] = "disc";
    j["x_mm"] = num(d->center.x);
    j["y_mm"] = num(d->center.y);
    j["radius_mm"] = num(d->radius);
  } else {
    j["type"] = "polygon";
    Json pts = Json::array();
    for (const Vec2& p : std::get<Polygon>(s).points) pts.push_back(point_json(p));
    j["points_mm"] = pts;
  }
  return j;
}

Json pose_json(const Pose& p) {
  return Json{{"x_mm", num(p.position_mm.x)}, {"y_mm", num(p.position_mm.y)}, {"theta_rad", num(p.theta_rad)}};
}

using OrderedJson = nlohmann::ordered_json;

/// Converts to an insertion-ordered document with a fixed key order (the order below is the canonical one).
OrderedJson ordered(const Json& j, const std::vector<std::string>& order);

OrderedJson ordered_value(const Json& j) {
  static const std::vector<std::string> kOrder = {
      "format", "version", "name", "description", "kind", "rules", "field", "grid", "width_mm", "height_mm",
      "width_cells", "height_cells", "capacity", "blocked", "start_cell", "boxes", "stands", "time_limit_updates",
      "carried_boxes", "obstacles", "zones", "elements", "robots", "opponent", "id", "type", "team", "roles",
      "forbidden_to", "shapes", "shape", "x_min_mm", "y_min_mm", "x_max_mm", "y_max_mm", "x_mm", "y_mm",
      "theta_rad", "radius_mm", "points_mm", "popcorn", "held_by", "start", "cell", "threat_distance_cells",
      "max_speed_mm_s", "max_accel_mm_s2", "max_turn_rad_s", "max_turn_accel_rad_s2", "capabilities",
      "stand_capacity", "bulb", "cups", "popcorn", "cup_capacity_popcorn", "clapper_arm", "carpets", "climb",
      "speed_mm_s", "behaviour", "waypoints_mm"};
  if (j.is_object()) return ordered(j, kOrder);
  if (j.is_array()) {
    OrderedJson a = OrderedJson::array();
    for (const Json& v : j) a.push_back(ordered_value(v));
    return a;
  }
  return OrderedJson::parse(j.dump());
}

OrderedJson ordered(const Json& j, const std::vector<std::string>& order) {
  OrderedJson o = OrderedJson::object();
  for (const std::string& key : order) {
    auto it = j.find(key);
    if (it != j.end()) o[key] = ordered_value(*it);
  }
  // Keys missing from the canonical order still get written (alphabetically, after the known ones).
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!o.contains(it.key())) o[it.key()] = ordered_value(it.value());
  }
  return o;
}

Json field_json(const Map& m) {
  Json j;
  j["field"] = {{"width_mm", num(m.field.width_mm)}, {"height_mm", num(m.field.height_mm)}};
  j["obstacles"] = Json::array();
  for (const Obstacle& o : m.obstacles) j["obstacles"].push_back({{"id", o.name}, {"shape", shape_json(o.shape)}});
  j["zones"] = Json::array();
  for (const Zone& z : m.zones) {
    Json zj{{"id", z.name}, {"team", to_string(z.team)}, {"roles", Json::array()}, {"shapes", Json::array()}};
    for (ZoneRole r : z.roles) zj["roles"].push_back(to_string(r));
    if (z.forbidden_to) zj["forbidden_to"] = to_string(*z.forbidden_to);
    for (const Shape& s : z.shapes) zj["shapes"].push_back(shape_json(s));
    j["zones"].push_back(zj);
  }
  j["elements"] = Json::array();
  for (const Element& e : m.elements) {
    Json ej{{"id", e.name}, {"type", to_string(e.type)}, {"team", to_string(e.team)},
            {"x_mm", num(e.position_mm.x)}, {"y_mm", num(e.position_mm.y)}};
    if (e.popcorn != 0) ej["popcorn"] = e.popcorn;
    if (!e.held_by.empty()) ej["held_by"] = e.held_by;
    j["elements"].push_back(ej);
  }
  j["robots"] = Json::array();
  for (const RobotSpec& r : m.robots) {
    Json rj{{"id", r.name}, {"team", to_string(r.team)}, {"start", pose_json(r.start)},
            {"radius_mm", num(r.radius_mm)}, {"max_speed_mm_s", num(r.max_speed_mm_s)},
            {"max_accel_mm_s2", num(r.max_accel_mm_s2)}, {"max_turn_rad_s", num(r.max_turn_rad_s)},
            {"max_turn_accel_rad_s2", num(r.max_turn_accel_rad_s2)}};
    // Default capabilities are left out, so that maps written before capabilities existed stay as they were.
    if (!(r.capabilities == RobotCapabilities{})) {
      const RobotCapabilities& c = r.capabilities;
      rj["capabilities"] = {{"stand_capacity", c.stand_capacity}, {"bulb", c.bulb}, {"cups", c.cups},
                            {"popcorn", c.popcorn}, {"cup_capacity_popcorn", c.cup_capacity_popcorn},
                            {"clapper_arm", c.clapper_arm}, {"carpets", c.carpets}, {"climb", c.climb}};
    }
    j["robots"].push_back(rj);
  }
  if (m.opponent) {
    const OpponentSpec& o = *m.opponent;
    Json oj{{"id", o.name}, {"team", to_string(o.team)}, {"start", pose_json(o.start)},
            {"radius_mm", num(o.radius_mm)}, {"speed_mm_s", num(o.speed_mm_s)}, {"behaviour", to_string(o.behaviour)}};
    if (!o.waypoints_mm.empty()) {
      oj["waypoints_mm"] = Json::array();
      for (const Vec2& p : o.waypoints_mm) oj["waypoints_mm"].push_back(point_json(p));
    }
    j["opponent"] = oj;
  }
  return j;
}

Json grid_json(const Map& m) {
  const GridSpec& g = m.grid;
  Json j;
  Json cells = Json::array();
  for (Cell c : g.blocked) cells.push_back(cell_json(c));
  j["grid"] = {{"width_cells", g.width_cells}, {"height_cells", g.height_cells}, {"capacity", g.capacity},
               {"blocked", cells}};
  j["start_cell"] = cell_json(g.start);
  j["boxes"] = Json::array();
  for (Cell c : g.boxes) j["boxes"].push_back(cell_json(c));
  j["stands"] = Json::array();
  for (Cell c : g.stands) j["stands"].push_back(cell_json(c));
  if (g.time_limit_updates) j["time_limit_updates"] = *g.time_limit_updates;
  if (g.carried_boxes != 0) j["carried_boxes"] = g.carried_boxes;
  if (g.opponent) {
    j["opponent"] = {{"cell", cell_json(g.opponent->cell)}, {"threat_distance_cells", g.opponent->threat_distance_cells}};
  }
  return j;
}

/// Writes arrays of numbers (points, cells) on one line; everything else indented by two spaces.
void write_pretty(const OrderedJson& j, std::string& out, int indent) {
  const auto is_flat = [](const OrderedJson& a) {
    if (!a.is_array() || a.empty()) return a.is_array();
    for (const auto& v : a) {
      if (!v.is_number()) return false;
    }
    return true;
  };
  const std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
  const std::string inner(static_cast<std::size_t>(indent + 1) * 2, ' ');
  if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    std::size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      out += inner + OrderedJson(it.key()).dump() + ": ";
      write_pretty(it.value(), out, indent + 1);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += pad + "}";
  } else if (j.is_array() && !is_flat(j)) {
    out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out += inner;
      write_pretty(j[i], out, indent + 1);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += pad + "]";
  } else if (j.is_array()) {
    out += "[";
    for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump();
    out += "]";
  } else {
    out += j.dump();
  }
}

}  // namespace

MapLoadResult parse_map(const std::string& text) {
  MapLoadResult result;
  std::optional<Json> root = parse_json_strict(text, result.problems);
  if (!root) return result;
  JsonReader reader(result.problems);
  std::optional<Map> map = MapParser(reader).parse(*root);
  // Semantic checks only make sense on a structurally sound map: a missing coordinate would otherwise
  // produce follow-up errors about a phantom element at (0, 0).
  if (map && result.problems.empty()) validate_map(*map, result.problems);
  if (map && result.problems.empty()) result.map = std::move(map);
  return result;
}

MapLoadResult load_map_file(const std::string& path) {
  MapLoadResult failed;
  const std::optional<std::string> text = read_input_file(path, failed.problems, kMaxMapFileBytes);
  return text ? parse_map(*text) : failed;
}

std::string serialize_map(const Map& map) {
  Json j{{"format", kMapFormat}, {"version", kMapVersion}, {"name", map.name}, {"kind", to_string(map.kind)},
         {"rules", to_string(map.rules)}};
  if (!map.description.empty()) j["description"] = map.description;
  j.update(map.kind == MapKind::Field ? field_json(map) : grid_json(map));
  std::string out;
  write_pretty(ordered_value(j), out, 0);
  out += "\n";
  return out;
}

WriteResult save_map_file(const std::string& path, const Map& map) {
  return write_file_atomically(path, serialize_map(map));
}

}  // namespace eurosim
