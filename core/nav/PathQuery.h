#pragma once
/// Path queries on a NavMesh, separate from building it (as Detour is from Recast). A PathQuery holds the
/// search scratch (open lists, costs, parents, node pool) and is reused across queries; keep one per thread.
/// Two methods (PathMethod): the exact any-angle search (default), and the classic corridor pipeline: A* over
/// rectangles, string pulling through the portals, line-of-sight smoothing. Failures are statuses, never
/// exceptions.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/nav/NavMesh.h"

namespace eurosim::nav {

enum class PathStatus : std::uint8_t {
  Found,         ///< `waypoints` lead from start to goal through free cells
  NoPath,        ///< start and goal are free but not connected (e.g. a dynamic obstacle closes the way)
  StartBlocked,  ///< the start is not in a free cell, nor within `snap_radius_mm` of one: move away first
  GoalBlocked,   ///< the goal is not in a free cell, nor within `snap_radius_mm` of one: pick another goal
};

const char* to_string(PathStatus s);

enum class PathMethod : std::uint8_t {
  /// The shortest path inside the free cells (any angle), by A* over (root, interval) nodes on the
  /// rectangles' portals (Polyanya, Cui et al. 2017): paths bend only at reflex corners of the free space.
  /// Work grows with the corners in reach: on eurobot2015 p95 ≈ 4 µs bare, ≈ 60 µs with every table element
  /// blocked (bench/NavBench.cpp).
  Exact,
  /// A* over rectangles, each entered at the portal point best on the way to the goal; then string pulling
  /// through the corridor (funnel) and line-of-sight smoothing. Near-shortest (within 5 % on ≥ 95 % of
  /// queries; may go round an obstacle the longer way), and about 3–4 times cheaper than Exact.
  Corridor,
};

struct PathQueryConfig {
  PathMethod method = PathMethod::Exact;
  /// A blocked start or goal moves to the nearest point of a free cell within this distance (0: never).
  /// Useful when the robot stands inside the margin, e.g. right after touching an element. [Limit: >= 0] [Units: mm]
  double snap_radius_mm = 0.0;
  bool smooth = true;  ///< Corridor: line-of-sight smoothing after string pulling (off: the taut corridor path)
};

struct PathResult {
  PathStatus status = PathStatus::NoPath;
  /// Found: start, ..., goal in mm; consecutive waypoints are joined by straight segments in free cells.
  /// With `start_snapped`, waypoints[1] is the snapped start and the first hop begins outside free cells.
  /// With `goal_snapped`, the last waypoint is the snapped goal, not the requested one. Empty otherwise.
  std::vector<Vec2> waypoints;
  double length_mm = 0.0;      ///< sum of the segment lengths (0 unless Found)
  bool start_snapped = false;
  bool goal_snapped = false;
  int expanded = 0;            ///< search nodes expanded (rectangles for Corridor, intervals for Exact)
};

class PathQuery {
 public:
  /// The query reads `mesh` at every call (dynamic obstacles included); `mesh` must outlive the query.
  explicit PathQuery(const NavMesh& mesh, PathQueryConfig config = {});

  PathResult find_path(Vec2 start, Vec2 goal);
  /// Same, writing into `out` so that its waypoint storage is reused.
  void find_path(Vec2 start, Vec2 goal, PathResult& out);

  const PathQueryConfig& config() const { return config_; }

 private:
  struct Node {
    double g = 0.0;        ///< path length from the start to `pos`
    Vec2 pos;              ///< where the search enters this rectangle
    int parent = -1;
    int portal = -1;       ///< portal from the parent
    std::uint32_t stamp = 0;  ///< search that last touched the node; other values mean "unvisited"
    bool closed = false;
  };

  /// Exact search node: the region seen from `root` through the interval a–b into `rect`.
  struct IntervalNode {
    Vec2 root;
    Vec2 a;                ///< interval ends, on the portal's line
    Vec2 b;
    int rect = -1;         ///< rectangle entered; -1 marks the goal node
    int link = -1;         ///< the entry portal, as an index into the mesh's link array on `rect`'s side
    double g = 0.0;        ///< path length from the start to `root`
    int root_vertex = -1;  ///< grid vertex index of `root`, -1 for the start and the goal node
    int parent = -1;       ///< node whose expansion made this one
  };

  int endpoint_rect(Vec2 p, Vec2& snapped, bool& was_snapped) const;
  // Corridor method.
  bool search(int start_rect, int goal_rect, Vec2 start, Vec2 goal, int& expanded);
  void pull_string(int goal_rect, Vec2 start, Vec2 goal, std::vector<Vec2>& out);
  void smooth(std::vector<Vec2>& path);
  Node& visit(int rect);
  // Exact method.
  bool search_exact(Vec2 start, Vec2 goal, std::vector<Vec2>& out, int& expanded);
  void expand(int node, Vec2 goal);
  void push_interval(const IntervalNode& n, Vec2 goal);

  const NavMesh& mesh_;
  PathQueryConfig config_;
  std::vector<Node> nodes_;
  std::vector<std::pair<double, int>> open_;  ///< binary min-heap of (f, rect)
  std::uint32_t stamp_ = 0;
  std::vector<std::pair<Vec2, Vec2>> gates_;  ///< (left, right) ends of each portal along the corridor
  std::vector<Vec2> pulled_;
  std::vector<Vec2> scratch_;
  std::vector<IntervalNode> pool_;            ///< exact search nodes of the current query
  std::vector<int> immediate_;                ///< nodes to expand before the next pop (single-exit rectangles)
  double current_f_ = 0.0;                    ///< f of the node last taken from the open list
  std::vector<double> root_g_;                ///< per grid vertex: best g of a root there (this search)
  std::vector<std::uint32_t> root_stamp_;
};

/// True when every point of segment a–b lies in a free cell (closed square) of the mesh as it is now, static
/// and dynamic obstacles included: the robot's centre may drive along it. Walks the rectangles it crosses.
bool segment_free(const NavMesh& mesh, Vec2 a, Vec2 b);

}  // namespace eurosim::nav
