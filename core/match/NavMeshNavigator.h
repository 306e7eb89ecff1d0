#pragma once
/// The match engine's Navigator on the NavMesh (core/nav): built once per robot radius and team, queried
/// with a reusable PathQuery. The stands, cups and bulbs lying on the table at the start are removable
/// obstacles, taken off the mesh when they leave their place; the opponent is a dynamic obstacle.
#include <memory>

#include "core/match/Navigator.h"
#include "core/world/Map.h"

namespace eurosim::match {

/// The game elements a robot drives around: stands, cups and bulbs on the table at the start (clapperboards
/// stand on the border, carpets start on the robots, popcorn machines are fixed obstacles anyway).
std::vector<ElementId> obstacle_elements(const Map& map);

/// Builds a navigator for a robot of `radius_mm` playing for `team` on `map` (matches the Match factory).
std::unique_ptr<Navigator> make_navmesh_navigator(const Map& map, double radius_mm, Team team);

/// A navigator factory that builds each (map, radius, team) mesh once and hands every match its own copy:
/// building rasterises the whole field, copying does not. One factory can serve thousands of matches; it is
/// not thread-safe (give each thread its own).
class NavMeshNavigatorFactory {
 public:
  NavMeshNavigatorFactory();
  ~NavMeshNavigatorFactory();
  NavMeshNavigatorFactory(NavMeshNavigatorFactory&&) noexcept;
  NavMeshNavigatorFactory& operator=(NavMeshNavigatorFactory&&) noexcept;
  std::unique_ptr<Navigator> operator()(const Map& map, double radius_mm, Team team);

 private:
  struct Cache;
  std::unique_ptr<Cache> cache_;
};

}  // namespace eurosim::match
