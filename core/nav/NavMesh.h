#pragma once
/// The navigation mesh of thesis section 4.5: the space where the centre of our disc robot may go, as
/// axis-aligned rectangles of free raster cells joined by portals (the edge segments two rectangles share).
/// Building it (this file) is separate from querying it (PathQuery.h), as Recast is from Detour.
///
/// Units: millimetres on the field; cells on the raster, where cell (x, y) covers
/// [x·cell_mm, (x+1)·cell_mm) × [y·cell_mm, (y+1)·cell_mm).
///
/// Clearance guarantee: a cell is free when its centre lies at least `robot_radius_mm + margin_mm` from every
/// obstacle and from the field border. Every point of a free cell (its closed square) therefore keeps
/// `guaranteed_clearance_mm()` = radius + margin − cell_mm·√2/2, which is ≥ robot_radius_mm whenever
/// margin_mm ≥ cell_mm·√2/2 (the defaults: 20 ≥ 7.07). Paths that stay in free cells keep the footprint clear.
#include <cstdint>
#include <vector>

#include "core/world/Geometry.h"
#include "core/world/Map.h"

namespace eurosim::nav {

/// How finely and how cautiously the mesh is built.
struct NavMeshConfig {
  double cell_mm = 10.0;           ///< raster cell side [Limit: > 0; at most 4096 cells per field side] [Units: mm]
  double robot_radius_mm = 150.0;  ///< our footprint radius [Limit: > 0] [Units: mm]
  double margin_mm = 20.0;         ///< clearance beyond the radius [Limit: >= cell_mm·√2/2 for the guarantee]
};

/// What the mesh is built from. Obstacles are inflated by radius + margin; forbidden areas only bound the
/// robot's centre, so they are inflated by half a cell diagonal (to keep whole cells out), not by the radius.
struct NavInput {
  FieldSpec field;               ///< the border is an obstacle too
  std::vector<Shape> obstacles;  ///< the footprint must stay clear: stairs, popcorn machines, blocked elements
  std::vector<Shape> forbidden;  ///< the centre must stay out: the shapes of zones forbidden to our team
  /// Obstacles like `obstacles` that may be taken away later with NavMesh::remove_obstacle (game elements on
  /// the table: a robot picks them up). Indices into this list identify them.
  std::vector<Shape> removable;
};

/// The input for `team` on `map`: the map's obstacles, every popcorn machine, the shapes of zones forbidden to
/// the team, and the footprints of `blocked_elements` at their map positions as `removable` obstacles, in the
/// order given (the game elements that are not the current target). Elements that moved during a match: push
/// their footprints onto `obstacles` instead.
NavInput nav_input_from_map(const Map& map, Team team, const std::vector<ElementId>& blocked_elements);

/// The elements lying on the table at the map's start (not held, not popcorn machines, which are always
/// blocked) except `except`: the usual `blocked_elements` when driving to `except`.
std::vector<ElementId> table_elements_except(const Map& map, ElementId except = {});

/// Cells [x0, x1) × [y0, y1).
struct CellBox {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
};

inline bool operator==(const CellBox& a, const CellBox& b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}

/// One rectangle of free cells, in cells and in millimetres (`mm` = `cells` × cell_mm).
struct NavRect {
  CellBox cells;
  Rect mm;
};

/// The segment two rectangles share, from `from` to `to` (`from` has the smaller x or y). [Units: mm]
struct Portal {
  int rect_a = -1;  ///< index into `NavMesh::rects()`
  int rect_b = -1;
  Vec2 from;
  Vec2 to;
};

inline bool operator==(const Portal& a, const Portal& b) {
  return a.rect_a == b.rect_a && a.rect_b == b.rect_b && a.from == b.from && a.to == b.to;
}

/// Position of point `p` on side `side` of `box`, counter-clockwise along the boundary from `box.min`:
/// side 0 (bottom, y = min.y) covers [0, w], 1 (right) [w, w + h], 2 (top) [w + h, 2w + h], 3 (left)
/// [2w + h, 2w + 2h], for w × h the box's size. [Units: mm]
double perimeter_position(const Rect& box, Vec2 p, int side);

/// A rectangle's neighbour, the portal leading to it, and where that portal lies on this rectangle's
/// boundary (what path queries need per step, computed once per mesh change).
struct NavLink {
  int rect = -1;          ///< the neighbour
  int portal = -1;
  int back = -1;          ///< the same portal's link from the neighbour (index into the link array)
  int side = 0;           ///< side of this rectangle the portal lies on (see perimeter_position)
  double s0 = 0.0;        ///< the portal's ends as perimeter positions, s0 < s1 [Units: mm]
  double s1 = 0.0;
  int vertex0 = -1;       ///< grid vertex of the end at s0: y·(width_cells + 1) + x
  int vertex1 = -1;
  bool reflex0 = false;   ///< that end is a reflex corner of the free space (exactly one of its 4 cells blocked)
  bool reflex1 = false;
};

/// The links of one rectangle, iterable with range-for.
struct LinkRange {
  const NavLink* first = nullptr;
  const NavLink* last = nullptr;
  const NavLink* begin() const { return first; }
  const NavLink* end() const { return last; }
};

/// The mesh. Built once from static input (steps 1–4 in the constructor); dynamic obstacles (the opponent)
/// are discs added and removed afterwards, which re-merge only the rectangles they cut. Const member
/// functions may be called from several threads at once; changes need exclusive access.
class NavMesh {
 public:
  NavMesh(const NavInput& input, const NavMeshConfig& config = {});

  const NavMeshConfig& config() const { return config_; }
  int width_cells() const { return nx_; }
  int height_cells() const { return ny_; }
  /// Distance from obstacles a free cell's centre keeps: robot_radius_mm + margin_mm. [Units: mm]
  double inflation_mm() const { return inflation_mm_; }
  /// Distance from obstacles every point of a free cell keeps (see the file comment). [Units: mm]
  double guaranteed_clearance_mm() const;

  /// Current rectangles and portals (static ones, re-merged where dynamic obstacles cut them).
  const std::vector<NavRect>& rects() const { return active_.rects; }
  const std::vector<Portal>& portals() const { return active_.portals; }
  /// The rectangle's neighbours and the portals to them. All links lie in one array, rectangle by rectangle:
  /// `links(r)` holds entries link_offset(r) .. link_offset(r + 1) - 1 of it, `link(k)` is entry k.
  /// Rectangle, portal and link indices hold until the next dynamic obstacle change (see revision()).
  LinkRange links(int rect) const;
  int link_offset(int rect) const { return link_begin_[static_cast<std::size_t>(rect)]; }
  const NavLink& link(int k) const { return links_[static_cast<std::size_t>(k)]; }

  /// Index of the rectangle holding cell (x, y), or -1 when the cell is blocked or off the raster.
  int rect_of_cell(int x, int y) const;
  bool cell_free(int x, int y) const { return rect_of_cell(x, y) >= 0; }
  /// Same as `cell_free`, ignoring dynamic obstacles.
  bool static_cell_free(int x, int y) const;
  /// Index of a rectangle whose closed area holds `p` (a point on a cell edge may use either cell), or -1.
  int locate(Vec2 p) const;

  /// Adds a disc the robot's footprint must stay clear of (the opponent: its centre and radius); the mesh
  /// inflates it by robot_radius_mm + margin_mm. Returns its id, never reused. [Limit: radius > 0]
  int add_dynamic_obstacle(Disc disc);
  /// Moves an existing dynamic obstacle in one update; false when `id` is unknown.
  bool move_dynamic_obstacle(int id, Disc disc);
  /// Removes it; the mesh is then exactly as if it had never been added. False when `id` is unknown.
  bool remove_dynamic_obstacle(int id);
  std::size_t dynamic_obstacle_count() const { return dynamic_.size(); }

  /// Takes removable obstacle `which` (NavInput::removable) off the static mesh for good: the cells it alone
  /// blocked become free and are merged into new rectangles joined to their neighbours, without rebuilding
  /// the rest. The free cells are then exactly those of a mesh built without it (rectangles may differ).
  /// False when `which` is out of range or already removed. Counts as a mesh change (revision()).
  bool remove_obstacle(int which);
  bool obstacle_removed(int which) const;
  std::size_t removable_count() const { return input_.removable.size(); }
  /// Increases whenever the mesh changes (a dynamic obstacle added, moved or removed): a cheap replan trigger.
  std::uint64_t revision() const { return revision_; }

 private:
  struct Layer {
    std::vector<NavRect> rects;
    std::vector<Portal> portals;
    std::vector<std::int32_t> owner;  ///< per cell: rectangle index, or a negative mark (blocked)
  };
  struct DynamicObstacle {
    int id = 0;
    Disc disc;
  };

  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x); }
  Vec2 centre(int x, int y) const;
  CellBox cells_near(const Rect& box, double grow_mm) const;
  template <typename Blocked>
  void block_cells(const Rect& box, double grow_mm, Blocked&& blocked);
  std::vector<CellBox> greedy_cover(const Layer& layer, const CellBox& region, bool columns) const;
  void merge_cells(Layer& layer, const CellBox& region) const;
  void add_portals(Layer& layer, int rect, bool lower_sides, int first_new) const;
  void rebuild_dynamic();
  void rebuild_links();
  bool reflex_vertex(int x, int y) const;
  bool blocked_by_input(Vec2 c, const std::vector<const Shape*>& solid, const std::vector<const Shape*>& forbidden) const;
  NavLink describe_link(int rect, int neighbour, int portal, int back) const;

  NavMeshConfig config_;
  NavInput input_;              ///< kept to re-test cells when a removable obstacle goes
  std::vector<char> removed_;   ///< per removable obstacle
  double inflation_mm_ = 0.0;
  int nx_ = 0;
  int ny_ = 0;
  Layer static_;  ///< steps 1–4 on the static input
  Layer active_;  ///< `static_` with the dynamic obstacles cut out
  std::vector<int> link_begin_;  ///< per active rectangle, into `links_` (size rects + 1)
  std::vector<NavLink> links_;
  std::vector<DynamicObstacle> dynamic_;
  int next_dynamic_id_ = 1;
  std::uint64_t revision_ = 0;
};

}  // namespace eurosim::nav
