#include "core/world/TeamFrame.h"

#include <algorithm>
#include <cmath>

namespace eurosim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kToleranceMm = 0.5;

bool near(Vec2 a, Vec2 b) { return std::abs(a.x - b.x) <= kToleranceMm && std::abs(a.y - b.y) <= kToleranceMm; }

bool same_shape(const Shape& a, const Shape& b) {
  if (a.index() != b.index()) return false;
  if (const auto* r = std::get_if<Rect>(&a)) {
    const Rect& s = std::get<Rect>(b);
    return near(r->min, s.min) && near(r->max, s.max);
  }
  if (const auto* d = std::get_if<Disc>(&a)) {
    const Disc& e = std::get<Disc>(b);
    return near(d->center, e.center) && std::abs(d->radius - e.radius) <= kToleranceMm;
  }
  const auto& p = std::get<Polygon>(a).points;
  const auto& q = std::get<Polygon>(b).points;
  if (p.size() != q.size()) return false;
  // The same closed outline, from any starting vertex.
  for (std::size_t shift = 0; shift < q.size(); ++shift) {
    bool all = true;
    for (std::size_t i = 0; i < p.size() && all; ++i) all = near(p[i], q[(i + shift) % q.size()]);
    if (all) return true;
  }
  return false;
}

/// Symmetric pairing: for i in order, the first not yet paired j (possibly i itself) that `images(i, j)`.
template <typename T, typename Pred>
std::vector<int> pair_up(const std::vector<T>& items, Pred images) {
  std::vector<int> m(items.size(), -1);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (m[i] >= 0) continue;
    for (std::size_t j = i; j < items.size(); ++j) {
      if (m[j] >= 0 || !images(items[i], items[j])) continue;
      m[i] = static_cast<int>(j);
      m[j] = static_cast<int>(i);
      break;
    }
  }
  return m;
}

bool swapped_team(std::optional<Team> a, std::optional<Team> b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || opposite(*a) == *b;
}

/// Every robot and the opponent change colour and side (starts and patrol routes mirrored).
void swap_robots(Map& map, const Mirror& mirror) {
  for (RobotSpec& r : map.robots) {
    r.team = opposite(r.team);
    r.start = mirror.pose(r.start);
  }
  if (!map.opponent) return;
  map.opponent->team = opposite(map.opponent->team);
  map.opponent->start = mirror.pose(map.opponent->start);
  for (Vec2& w : map.opponent->waypoints_mm) w = mirror.point(w);
}

}  // namespace

double mirror_heading(double theta_rad) {
  double t = kPi - theta_rad;
  while (t > kPi) t -= 2.0 * kPi;
  while (t <= -kPi) t += 2.0 * kPi;
  return t;
}

Pose Mirror::pose(const Pose& p) const { return {point(p.position_mm), mirror_heading(p.theta_rad)}; }

Shape Mirror::shape(const Shape& s) const {
  if (const auto* r = std::get_if<Rect>(&s)) return Rect{{width_mm - r->max.x, r->min.y}, {width_mm - r->min.x, r->max.y}};
  if (const auto* d = std::get_if<Disc>(&s)) return Disc{point(d->center), d->radius};
  Polygon out;
  const auto& pts = std::get<Polygon>(s).points;
  for (auto it = pts.rbegin(); it != pts.rend(); ++it) out.points.push_back(point(*it));
  return out;
}

std::vector<int> element_mirrors(const Map& map) {
  const Mirror mirror{map.field.width_mm};
  return pair_up(map.elements, [&](const Element& a, const Element& b) {
    return a.type == b.type && opposite(a.team) == b.team && a.popcorn == b.popcorn &&
           near(mirror.point(a.position_mm), b.position_mm);
  });
}

std::vector<int> zone_mirrors(const Map& map) {
  const Mirror mirror{map.field.width_mm};
  return pair_up(map.zones, [&](const Zone& a, const Zone& b) {
    if (opposite(a.team) != b.team || !swapped_team(a.forbidden_to, b.forbidden_to)) return false;
    std::vector<ZoneRole> ra = a.roles, rb = b.roles;
    std::sort(ra.begin(), ra.end());
    std::sort(rb.begin(), rb.end());
    if (ra != rb || a.shapes.size() != b.shapes.size()) return false;
    for (const Shape& s : a.shapes) {
      const Shape m = mirror.shape(s);
      if (std::none_of(b.shapes.begin(), b.shapes.end(), [&](const Shape& t) { return same_shape(m, t); })) return false;
    }
    return true;
  });
}

std::vector<std::string> unmirrored_parts(const Map& map) {
  std::vector<std::string> out;
  if (map.kind != MapKind::Field) return out;
  const std::vector<int> e = element_mirrors(map);
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (e[i] < 0) out.push_back("element " + map.elements[i].name);
  }
  const std::vector<int> z = zone_mirrors(map);
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (z[i] < 0) out.push_back("zone " + map.zones[i].name);
  }
  return out;
}

std::optional<Map> play_as(const Map& map, Team team, std::string& error) {
  if (map.kind != MapKind::Field || map.robots.empty() || map.robots[0].team == team) return map;
  const Mirror mirror{map.field.width_mm};
  Map out = map;
  swap_robots(out, mirror);
  // Held elements pass to their mirror images (each pair swaps holders).
  const std::vector<int> m = element_mirrors(map);
  for (std::size_t i = 0; i < map.elements.size(); ++i) {
    const std::string& holder = map.elements[i].held_by;
    if (m[i] < 0) {
      if (!holder.empty()) {
        error = "element " + map.elements[i].name + " (held by " + holder + ") has no mirror image on the " +
                to_string(team) + " side; a map played by both colours needs one";
        return std::nullopt;
      }
      continue;
    }
    out.elements[static_cast<std::size_t>(m[i])].held_by = holder;
  }
  return out;
}

OwnFrame own_frame(const Map& table) {
  OwnFrame f;
  f.mirror = Mirror{table.field.width_mm};
  f.mirrored = table.kind == MapKind::Field && !table.robots.empty() && table.robots[0].team == Team::Green;
  if (!f.mirrored) {
    f.map = table;
    return f;
  }
  const Mirror& mirror = f.mirror;
  Map& out = f.map;
  out = table;
  for (Obstacle& o : out.obstacles) o.shape = mirror.shape(o.shape);
  const std::vector<int> z = zone_mirrors(table);
  for (std::size_t i = 0; i < table.zones.size(); ++i) {
    // Place i holds the mirror image of the zone whose image sits at i (itself when it has none).
    Zone zone = table.zones[z[i] >= 0 ? static_cast<std::size_t>(z[i]) : i];
    zone.team = opposite(zone.team);
    if (zone.forbidden_to) zone.forbidden_to = opposite(*zone.forbidden_to);
    for (Shape& s : zone.shapes) s = mirror.shape(s);
    out.zones[i] = std::move(zone);
  }
  const std::vector<int> e = element_mirrors(table);
  for (std::size_t i = 0; i < table.elements.size(); ++i) {
    Element el = table.elements[e[i] >= 0 ? static_cast<std::size_t>(e[i]) : i];
    el.team = opposite(el.team);
    el.position_mm = mirror.point(el.position_mm);
    out.elements[i] = std::move(el);
  }
  swap_robots(out, mirror);
  return f;
}

void MirroredSink::polygon(const Polygon& poly, DrawRole role, Team team, bool filled) {
  table_.polygon(std::get<Polygon>(mirror_.shape(poly)), role, opposite(team), filled);
}
void MirroredSink::circle(Vec2 centre, double radius, DrawRole role, Team team, bool filled) {
  table_.circle(mirror_.point(centre), radius, role, opposite(team), filled);
}
void MirroredSink::segment(Vec2 a, Vec2 b, DrawRole role, Team team) {
  table_.segment(mirror_.point(a), mirror_.point(b), role, opposite(team));
}
void MirroredSink::text(Vec2 at, const std::string& s, DrawRole role) { table_.text(mirror_.point(at), s, role); }

Map mirrored_geometry(const Map& map, const Mirror& mirror) {
  Map out = map;
  for (Obstacle& o : out.obstacles) o.shape = mirror.shape(o.shape);
  for (Zone& z : out.zones) {
    z.team = opposite(z.team);
    if (z.forbidden_to) z.forbidden_to = opposite(*z.forbidden_to);
    for (Shape& s : z.shapes) s = mirror.shape(s);
  }
  for (Element& e : out.elements) {
    e.team = opposite(e.team);
    e.position_mm = mirror.point(e.position_mm);
  }
  swap_robots(out, mirror);
  return out;
}

std::optional<Team> parse_playing_team(const std::string& name) {
  if (name == "yellow") return Team::Yellow;
  if (name == "green") return Team::Green;
  return std::nullopt;
}

}  // namespace eurosim
