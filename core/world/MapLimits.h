#pragma once
/// How complex a map may be. The loader enforces these before it validates, so that validation — overlaps,
/// obstacles, the reachability raster — takes bounded time and memory on any file (docs/formats.md, "Input
/// policy"); each limit is far beyond a Eurobot table (the 2015 field: 39 elements, 1 obstacle, 13 zones,
/// polygons of 25 points).
#include <cstddef>

namespace eurosim {

inline constexpr double kMaxFieldMm = 100'000.0;          ///< field width and height: 100 m [Units: mm]
inline constexpr std::size_t kMaxMapElements = 1000;      ///< game elements of a field map
inline constexpr std::size_t kMaxMapObstacles = 256;      ///< obstacles of a field map
inline constexpr std::size_t kMaxMapZones = 64;           ///< zones of a field map
inline constexpr std::size_t kMaxZoneShapes = 16;         ///< shapes of one zone
inline constexpr std::size_t kMaxMapRobots = 4;           ///< our robots
inline constexpr std::size_t kMaxPolygonPoints = 256;     ///< points of one polygon
inline constexpr std::size_t kMaxMapPolygonPoints = 4096; ///< points of all polygons of a map together
inline constexpr std::size_t kMaxWaypoints = 1000;        ///< opponent patrol waypoints
inline constexpr std::size_t kMaxIdBytes = 128;           ///< ids (elements, obstacles, zones, robots) [Units: bytes]
/// The reachability check rasterises the field at 10 mm, coarser when that would take more cells than this.
inline constexpr std::size_t kMaxReachabilityCells = 1'000'000;

}  // namespace eurosim
