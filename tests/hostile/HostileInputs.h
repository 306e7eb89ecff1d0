#pragma once
// Generators of hostile inputs, shared by the hostile-input tests and bench/HostileBench.cpp: JSON shapes
// that break naive parsers (depth, width, long or repeated keys, bad bytes), and maps at and beyond the
// complexity limits of world/MapLimits.h. Every generator is deterministic.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/world/MapLimits.h"

namespace eurosim::test::hostile {

using OJson = nlohmann::ordered_json;

/// One hostile text and what it is.
struct Input {
  std::string name;
  std::string text;
};

/// `[[[ ... ]]]`, `depth` levels.
inline std::string nested_arrays(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

/// `{"a":{"a": ... 1 ...}}`, `depth` levels.
inline std::string nested_objects(std::size_t depth) {
  std::string s;
  for (std::size_t i = 0; i < depth; ++i) s += "{\"a\":";
  return s + "1" + std::string(depth, '}');
}

/// `[ITEM,ITEM,...]` of about `bytes` bytes.
inline std::string repeated(const std::string& item, std::size_t bytes, const char* open = "[", const char* close = "]") {
  std::string s = open;
  while (s.size() + item.size() + 2 < bytes) {
    if (s.size() > 1) s += ',';
    s += item;
  }
  return s + close;
}

/// `{"k0":0,"k1":0,...}` of about `bytes` bytes.
inline std::string many_keys(std::size_t bytes) {
  std::string s = "{";
  for (std::size_t i = 0; s.size() + 16 < bytes; ++i) s += (i ? ",\"k" : "\"k") + std::to_string(i) + "\":0";
  return s + "}";
}

/// A key of about `bytes` bytes holding an object in which one short key repeats, filling the rest: every
/// repeat is reported with a path that starts with the long key.
inline std::string long_key_with_repeats(std::size_t bytes) {
  std::string s = "{\"" + std::string(bytes / 2, 'k') + "\":{";
  while (s.size() + 10 < bytes) s += s.back() == '{' ? "\"a\":0" : ",\"a\":0";
  return s + "}}";
}

/// Every text of about `bytes` bytes that a JSON reader must reject or accept in linear time and memory.
inline std::vector<Input> json_shapes(std::size_t bytes) {
  const std::size_t depth = bytes / 2;
  return {
      {"nested arrays", nested_arrays(depth)},
      {"nested objects", nested_objects(bytes / 6)},
      {"unclosed arrays", std::string(bytes, '[')},
      {"wide numbers", repeated("0", bytes)},
      {"wide empty arrays", repeated("[]", bytes)},
      {"wide empty objects", repeated("{}", bytes)},
      {"wide strings", repeated("\"\"", bytes)},
      {"wide bad UTF-8 strings", repeated("\"\xff\xfe\"", bytes)},
      {"wide control escapes", repeated("\"\\u0000\\u001b[31m\"", bytes)},
      {"many keys", many_keys(bytes)},
      {"one repeated key", repeated("\"a\":0", bytes, "{", "}")},
      {"long key", "{\"" + std::string(bytes - 8, 'k') + "\":1}"},
      {"long string", "[\"" + std::string(bytes - 8, 's') + "\"]"},
      {"long key with repeats inside", long_key_with_repeats(bytes)},
      {"byte order mark", "\xEF\xBB\xBF" + repeated("0", bytes - 3)},
      {"overflowing numbers", repeated("1e400", bytes)},
  };
}

// ---- maps -----------------------------------------------------------------------------------------------

inline OJson rect(double x0, double y0, double x1, double y1) {
  return {{"type", "rect"}, {"x_min_mm", x0}, {"y_min_mm", y0}, {"x_max_mm", x1}, {"y_max_mm", y1}};
}

/// A regular polygon of `n` points: simple whatever n is.
inline OJson regular_polygon(double cx, double cy, double r, std::size_t n) {
  OJson pts = OJson::array();
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * static_cast<double>(i) / static_cast<double>(n);
    char x[32];
    char y[32];
    std::snprintf(x, sizeof x, "%.3f", cx + r * std::cos(a));
    std::snprintf(y, sizeof y, "%.3f", cy + r * std::sin(a));
    pts.push_back({std::stod(x), std::stod(y)});
  }
  return {{"type", "polygon"}, {"points_mm", pts}};
}

/// A comb: `teeth` thin vertical teeth across almost the whole height of a `w` x `h` field on a base strip,
/// as one simple polygon of 3 + 4 * teeth points. Its bounds are the field: a naive rasteriser tests every
/// cell against every edge.
inline OJson comb_polygon(double w, double h, std::size_t teeth) {
  const double pitch = (w - 2.0) / static_cast<double>(teeth);
  const double base = 50.0;
  OJson pts = OJson::array({{1.0, 1.0}, {w - 1.0, 1.0}, {w - 1.0, base}});
  for (std::size_t k = teeth; k-- > 0;) {
    const double left = 1.0 + pitch * static_cast<double>(k);
    const double right = left + pitch / 2.0;
    pts.push_back({right, base});
    pts.push_back({right, h - 1.0});
    pts.push_back({left, h - 1.0});
    pts.push_back({left, base});
  }
  return {{"type", "polygon"}, {"points_mm", pts}};
}

inline OJson field_header(double w, double h, const char* name) {
  return {{"format", "eurosim-map"}, {"version", 1}, {"name", name}, {"kind", "field"}, {"rules", "eurobot2015"},
          {"field", {{"width_mm", w}, {"height_mm", h}}}, {"obstacles", OJson::array()}, {"zones", OJson::array()},
          {"elements", OJson::array()}, {"robots", OJson::array()}};
}

inline OJson robot(const std::string& id, const char* team, double x, double y) {
  return {{"id", id}, {"team", team}, {"start", {{"x_mm", x}, {"y_mm", y}, {"theta_rad", 0}}}, {"radius_mm", 150}};
}

inline OJson stand(const std::string& id, double x, double y) {
  return {{"id", id}, {"type", "stand"}, {"team", "common"}, {"x_mm", x}, {"y_mm", y}};
}

/// An id of exactly kMaxIdBytes bytes ending in `tag`.
inline std::string long_id(const std::string& tag) { return std::string(kMaxIdBytes - tag.size(), 'x') + tag; }

/// The largest valid field map: a 100 m x 100 m field at every complexity limit at once — 1,000 elements,
/// 256 obstacles and 64 zones of 16 shapes with polygons of 256 points (4,096 in all, spread over the
/// field and in zones forbidden to the opponent's team), 4 robots and an opponent patrolling 1,000
/// waypoints, ids of kMaxIdBytes bytes.
inline std::string largest_valid_field_map() {
  const double w = kMaxFieldMm;
  const double h = kMaxFieldMm;
  OJson m = field_header(w, h, "largest");
  // Obstacles: 8 polygons of 256 points and 248 small rectangles, all in the top half (y > 60 m).
  for (std::size_t i = 0; i < kMaxMapObstacles; ++i) {
    const double x = 2000.0 + 6000.0 * static_cast<double>(i % 16);
    const double y = 62000.0 + 2400.0 * static_cast<double>(i / 16);
    OJson shape = i < 8 ? regular_polygon(x, y, 1000.0, kMaxPolygonPoints) : rect(x - 500, y - 500, x + 500, y + 500);
    m["obstacles"].push_back({{"id", long_id("o" + std::to_string(i))}, {"shape", shape}});
  }
  // Zones: 64 of 16 rectangles in a band at y 40..58 m, the first 8 with a 256-point polygon each, forbidden to
  // green (the opponent), so our robots' rasters skip them and the opponent's includes them.
  for (std::size_t z = 0; z < kMaxMapZones; ++z) {
    OJson shapes = OJson::array();
    for (std::size_t k = 0; k < kMaxZoneShapes; ++k) {
      const double x = 1000.0 + 1500.0 * static_cast<double>(z) + 80.0 * static_cast<double>(k);
      const double y = 40000.0 + 1000.0 * static_cast<double>(k);
      shapes.push_back(z < 8 && k == 0 ? regular_polygon(x + 600, y + 600, 500.0, kMaxPolygonPoints)
                                       : rect(x, y, x + 70, y + 900));
    }
    m["zones"].push_back({{"id", long_id("z" + std::to_string(z))}, {"team", "yellow"}, {"roles", {"building_area"}},
                          {"forbidden_to", "green"}, {"shapes", shapes}});
  }
  // Elements: 1,000 stands on a 200 mm grid near our robots.
  for (std::size_t i = 0; i < kMaxMapElements; ++i) {
    m["elements"].push_back(stand(long_id("e" + std::to_string(i)), 2000.0 + 200.0 * static_cast<double>(i % 50),
                                  2000.0 + 200.0 * static_cast<double>(i / 50)));
  }
  for (std::size_t i = 0; i < kMaxMapRobots; ++i) {
    m["robots"].push_back(robot(long_id("r" + std::to_string(i)), "yellow", 1000.0, 1000.0 + 2000.0 * static_cast<double>(i)));
  }
  OJson opponent = robot(long_id("opp"), "green", 30000.0, 30000.0);
  opponent["behaviour"] = "patrol";
  opponent["waypoints_mm"] = OJson::array();
  for (std::size_t i = 0; i < kMaxWaypoints; ++i) {
    opponent["waypoints_mm"].push_back({20000.0 + 10.0 * static_cast<double>(i), 30000.0});
  }
  m["opponent"] = opponent;
  return m.dump(1);
}

/// A field map of `n` stands all on one spot (every one overlaps every other).
inline std::string stacked_elements_map(std::size_t n) {
  OJson m = field_header(3000, 2000, "stacked");
  for (std::size_t i = 0; i < n; ++i) m["elements"].push_back(stand("s" + std::to_string(i), 1500, 1000));
  m["robots"].push_back(robot("r", "yellow", 300, 1000));
  return m.dump();
}

/// A 10 m x 10 m field (10 mm raster cells) with 16 comb obstacles of 256 points across all of it, an element
/// in every comb, and every robot: the most raster work within the limits. Invalid (elements in obstacles,
/// robots in them), but every check runs.
inline std::string comb_obstacles_map() {
  OJson m = field_header(10000, 10000, "combs");
  for (std::size_t i = 0; i < kMaxMapPolygonPoints / kMaxPolygonPoints; ++i) {
    m["obstacles"].push_back({{"id", "comb" + std::to_string(i)}, {"shape", comb_polygon(10000, 10000, (kMaxPolygonPoints - 3) / 4)}});
  }
  for (std::size_t i = 0; i < kMaxMapElements; ++i) {
    m["elements"].push_back(stand("s" + std::to_string(i), 100.0 + 9.8 * static_cast<double>(i), 5000.0));
  }
  for (std::size_t i = 0; i < kMaxMapRobots; ++i) m["robots"].push_back(robot("r" + std::to_string(i), "yellow", 5000, 5000));
  m["opponent"] = robot("opp", "green", 7000, 7000);
  return m.dump();
}

/// A polygon obstacle of `points` points (over the limit when points > kMaxPolygonPoints).
inline std::string big_polygon_map(std::size_t points) {
  OJson m = field_header(3000, 2000, "polygon");
  m["obstacles"].push_back({{"id", "p"}, {"shape", regular_polygon(1500, 1000, 900, points)}});
  m["robots"].push_back(robot("r", "yellow", 300, 1000));
  return m.dump();
}

}  // namespace eurosim::test::hostile
