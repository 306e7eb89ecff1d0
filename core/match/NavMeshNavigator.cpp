#include "core/match/NavMeshNavigator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <unordered_map>

#include "core/nav/NavMesh.h"
#include "core/nav/PathQuery.h"

namespace eurosim::match {
namespace {

constexpr double kSnapRadiusMm = 250.0;  // a start or goal inside the margin moves this far to a free cell
// The robot stops at every waypoint (rotate, then drive): a stop costs about what driving this much further
// does (accelerating and braking, v^2/a at 500 mm/s and 800 mm/s^2, and a small turn), so two waypoints are
// merged into one where the detour is shorter.
constexpr double kStopCostMm = 300.0;

/// Where the lines a->b and d->c (extended beyond b and c) meet, when they meet ahead of both.
std::optional<Vec2> meet_ahead(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const Vec2 u{b.x - a.x, b.y - a.y};
  const Vec2 w{c.x - d.x, c.y - d.y};
  const double den = u.x * w.y - u.y * w.x;
  if (std::abs(den) < 1e-9) return std::nullopt;
  const double t = ((d.x - a.x) * w.y - (d.y - a.y) * w.x) / den;  // a + t·u
  const double k = ((d.x - a.x) * u.y - (d.y - a.y) * u.x) / den;  // d + k·w
  if (t < 1.0 || k < 1.0) return std::nullopt;
  return Vec2{a.x + t * u.x, a.y + t * u.y};
}

std::uint64_t mix(std::uint64_t h, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  h ^= bits + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 31;
  return h * 0xbf58476d1ce4e5b9ULL;
}

}  // namespace

/// Paths already found, shared by the navigators of one factory: a path is a pure function of the mesh and
/// the query, and the mesh of a navigator is a pure function of its history (the factory's mesh, then the
/// obstacles removed and the opponent added or moved, in order), so a path found under the same history is
/// the same path. Matches that go the same way (a static opponent: every seed) find each leg once.
struct PathMemo {
  static constexpr std::size_t kMaxPaths = 200'000;  // then the memo starts afresh (about 50 MB at most)
  struct Key {
    std::uint64_t history, from_x, from_y, to_x, to_y;
    bool operator==(const Key& o) const {
      return history == o.history && from_x == o.from_x && from_y == o.from_y && to_x == o.to_x && to_y == o.to_y;
    }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.history;
      for (std::uint64_t v : {k.from_x, k.from_y, k.to_x, k.to_y}) h = (h ^ v) * 0x100000001b3ULL + (h >> 29);
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<Key, NavPath, Hash> paths;
};

namespace {

PathMemo::Key memo_key(std::uint64_t history, Vec2 from, Vec2 to) {
  PathMemo::Key k{history, 0, 0, 0, 0};
  std::memcpy(&k.from_x, &from.x, 8);
  std::memcpy(&k.from_y, &from.y, 8);
  std::memcpy(&k.to_x, &to.x, 8);
  std::memcpy(&k.to_y, &to.y, 8);
  return k;
}

class NavMeshNavigator final : public Navigator {
 public:
  NavMeshNavigator(const Map& map, double radius_mm, Team team)
      : NavMeshNavigator(map, build(map, radius_mm, team)) {}
  NavMeshNavigator(const Map& map, const nav::NavMesh& built, std::shared_ptr<PathMemo> memo = nullptr)
      : map_(map), elements_(obstacle_elements(map)), mesh_(built), query_(mesh_, query_config()), memo_(std::move(memo)) {}

  static nav::NavMesh build(const Map& map, double radius_mm, Team team) {
    return nav::NavMesh(nav::nav_input_from_map(map, team, obstacle_elements(map)), make_config(radius_mm));
  }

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
    if (!memo_) return find(from, to);
    const PathMemo::Key key = memo_key(history_, from, to);
    const auto it = memo_->paths.find(key);
    if (it != memo_->paths.end()) return it->second;
    if (memo_->paths.size() >= PathMemo::kMaxPaths) memo_->paths.clear();
    return memo_->paths.emplace(key, find(from, to)).first->second;
  }

  NavPath find(Vec2 from, Vec2 to) {
    query_.find_path(from, to, result_);
    NavPath p;
    if (result_.status != nav::PathStatus::Found) return p;
    std::vector<Vec2>& w = result_.waypoints;
    merge_stops(w);
    p.found = true;
    p.waypoints.assign(w.begin() + 1, w.end());
    for (std::size_t i = 1; i < w.size(); ++i) p.length_mm += distance(w[i - 1], w[i]);
    return p;
  }

  /// Fewer stops: two waypoints b, c of a-b-c-d become the point where a-b and d-c meet, when both new
  /// segments are free and the detour is shorter than a stop (kStopCostMm). Repeated until nothing changes.
  void merge_stops(std::vector<Vec2>& w) const {
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t i = 1; i + 2 < w.size(); ++i) {
        const std::optional<Vec2> m = meet_ahead(w[i - 1], w[i], w[i + 1], w[i + 2]);
        if (!m) continue;
        const double before = distance(w[i - 1], w[i]) + distance(w[i], w[i + 1]) + distance(w[i + 1], w[i + 2]);
        const double after = distance(w[i - 1], *m) + distance(*m, w[i + 2]);
        if (after - before >= kStopCostMm || !nav::segment_free(mesh_, w[i - 1], *m) || !nav::segment_free(mesh_, *m, w[i + 2])) continue;
        w[i] = *m;
        w.erase(w.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        changed = true;
      }
    }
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

  std::vector<Disc> sync_elements(const BoardState& board) override {
    std::vector<Disc> freed;
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      const int which = static_cast<int>(i);
      if (mesh_.obstacle_removed(which)) continue;
      const std::uint32_t e = elements_[i].index;
      const ElementState& now = board.elements.at(e);
      const bool in_place = now.on_table() && now.stack < 0 && !now.placed && now.position_mm == map_.elements[e].position_mm;
      if (in_place || !mesh_.remove_obstacle(which)) continue;
      history_ = mix(mix(history_, 1.0), static_cast<double>(which));
      // A disc round the footprint's bounds, grown by the inflation and a cell diagonal (cells are blocked
      // by their centres).
      const Rect b = bounds(footprint(map_.elements[e]));
      const double half = std::max(b.max.x - b.min.x, b.max.y - b.min.y) * std::sqrt(0.5);
      const Vec2 c{(b.min.x + b.max.x) / 2.0, (b.min.y + b.max.y) / 2.0};
      freed.push_back({c, half + mesh_.inflation_mm() + mesh_.config().cell_mm * std::sqrt(2.0)});
    }
    return freed;
  }

  void set_opponent(std::optional<Disc> opponent) override {
    history_ = mix(history_, 2.0);
    if (opponent) history_ = mix(mix(mix(history_, opponent->center.x), opponent->center.y), opponent->radius);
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
  const Map& map_;
  std::vector<ElementId> elements_;  // the mesh's removable obstacles, in order
  nav::NavMesh mesh_;
  nav::PathQuery query_;
  nav::PathResult result_;
  int opponent_id_ = -1;
  std::shared_ptr<PathMemo> memo_;  // shared with the factory's other navigators (none: no memo)
  std::uint64_t history_ = 0;       // what happened to the mesh since the factory built it (see PathMemo)
};

}  // namespace

std::vector<ElementId> obstacle_elements(const Map& map) {
  std::vector<ElementId> ids;
  for (std::uint32_t i = 0; i < map.elements.size(); ++i) {
    const Element& e = map.elements[i];
    const bool kind = e.type == ElementType::Stand || e.type == ElementType::Cup || e.type == ElementType::Bulb;
    if (kind && e.held_by.empty()) ids.push_back({i});
  }
  return ids;
}

std::unique_ptr<Navigator> make_navmesh_navigator(const Map& map, double radius_mm, Team team) {
  return std::make_unique<NavMeshNavigator>(map, radius_mm, team);
}

struct NavMeshNavigatorFactory::Cache {
  struct Entry {
    const Map* map;
    double radius_mm;
    Team team;
    nav::NavMesh mesh;
    std::shared_ptr<PathMemo> memo = std::make_shared<PathMemo>();
  };
  std::vector<Entry> entries;
};

NavMeshNavigatorFactory::NavMeshNavigatorFactory() : cache_(std::make_unique<Cache>()) {}
NavMeshNavigatorFactory::~NavMeshNavigatorFactory() = default;
NavMeshNavigatorFactory::NavMeshNavigatorFactory(NavMeshNavigatorFactory&&) noexcept = default;
NavMeshNavigatorFactory& NavMeshNavigatorFactory::operator=(NavMeshNavigatorFactory&&) noexcept = default;

std::unique_ptr<Navigator> NavMeshNavigatorFactory::operator()(const Map& map, double radius_mm, Team team) {
  for (const Cache::Entry& e : cache_->entries) {
    if (e.map == &map && e.radius_mm == radius_mm && e.team == team) return std::make_unique<NavMeshNavigator>(map, e.mesh, e.memo);
  }
  cache_->entries.push_back({&map, radius_mm, team, NavMeshNavigator::build(map, radius_mm, team)});
  return std::make_unique<NavMeshNavigator>(map, cache_->entries.back().mesh, cache_->entries.back().memo);
}

}  // namespace eurosim::match
