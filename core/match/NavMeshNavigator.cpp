#include "match/NavMeshNavigator.h"

#include <algorithm>
#include <limits>

#include "nav/NavMesh.h"
#include "nav/PathQuery.h"

namespace eurosim::match {
namespace {

constexpr double kSnapRadiusMm = 250.0;  // a start or goal inside the margin moves this far to a free cell

class NavMeshNavigator final : public Navigator {
 public:
  NavMeshNavigator(const Map& map, double radius_mm, Team team)
      : mesh_(nav::nav_input_from_map(map, team, {}), make_config(radius_mm)), query_(mesh_, query_config()) {}
  explicit NavMeshNavigator(const nav::NavMesh& built) : mesh_(built), query_(mesh_, query_config()) {}

  static nav::PathQueryConfig query_config() {
    nav::PathQueryConfig c;
    c.snap_radius_mm = kSnapRadiusMm;
    c.method = nav::PathMethod::Corridor;  // bounded work per query, whatever the dynamic obstacles
    return c;
  }

  static nav::NavMeshConfig make_config(double radius_mm) {
    nav::NavMeshConfig c;
    c.robot_radius_mm = radius_mm;
    return c;
  }

  NavPath path(Vec2 from, Vec2 to) override {
    query_.find_path(from, to, result_);
    NavPath p;
    if (result_.status != nav::PathStatus::Found) return p;
    p.found = true;
    p.waypoints.assign(result_.waypoints.begin() + 1, result_.waypoints.end());
    p.length_mm = result_.length_mm;
    return p;
  }

  Vec2 nearest_free(Vec2 p) override {
    if (mesh_.locate(p) >= 0) return p;
    // The closest point of any free rectangle, moved 1 mm inside so that it is in a free cell for sure.
    Vec2 best = p;
    double best_d = std::numeric_limits<double>::infinity();
    for (const nav::NavRect& r : mesh_.rects()) {
      const Rect in{{r.mm.min.x + 1.0, r.mm.min.y + 1.0}, {r.mm.max.x - 1.0, r.mm.max.y - 1.0}};
      if (in.min.x > in.max.x || in.min.y > in.max.y) continue;
      const Vec2 c{std::clamp(p.x, in.min.x, in.max.x), std::clamp(p.y, in.min.y, in.max.y)};
      const double d = distance(c, p);
      if (d < best_d) {
        best_d = d;
        best = c;
      }
    }
    return best;
  }

  void set_opponent(std::optional<Disc> opponent) override {
    if (opponent_id_ >= 0 && opponent) {
      mesh_.move_dynamic_obstacle(opponent_id_, *opponent);
    } else if (opponent) {
      opponent_id_ = mesh_.add_dynamic_obstacle(*opponent);
    } else if (opponent_id_ >= 0) {
      mesh_.remove_dynamic_obstacle(opponent_id_);
      opponent_id_ = -1;
    }
  }

 private:
  nav::NavMesh mesh_;
  nav::PathQuery query_;
  nav::PathResult result_;
  int opponent_id_ = -1;
};

}  // namespace

std::unique_ptr<Navigator> make_navmesh_navigator(const Map& map, double radius_mm, Team team) {
  return std::make_unique<NavMeshNavigator>(map, radius_mm, team);
}

struct NavMeshNavigatorFactory::Cache {
  struct Entry {
    const Map* map;
    double radius_mm;
    Team team;
    nav::NavMesh mesh;
  };
  std::vector<Entry> entries;
};

NavMeshNavigatorFactory::NavMeshNavigatorFactory() : cache_(std::make_unique<Cache>()) {}
NavMeshNavigatorFactory::~NavMeshNavigatorFactory() = default;
NavMeshNavigatorFactory::NavMeshNavigatorFactory(NavMeshNavigatorFactory&&) noexcept = default;
NavMeshNavigatorFactory& NavMeshNavigatorFactory::operator=(NavMeshNavigatorFactory&&) noexcept = default;

std::unique_ptr<Navigator> NavMeshNavigatorFactory::operator()(const Map& map, double radius_mm, Team team) {
  for (const Cache::Entry& e : cache_->entries) {
    if (e.map == &map && e.radius_mm == radius_mm && e.team == team) return std::make_unique<NavMeshNavigator>(e.mesh);
  }
  cache_->entries.push_back(
      {&map, radius_mm, team, nav::NavMesh(nav::nav_input_from_map(map, team, {}), NavMeshNavigator::make_config(radius_mm))});
  return std::make_unique<NavMeshNavigator>(cache_->entries.back().mesh);
}

}  // namespace eurosim::match
