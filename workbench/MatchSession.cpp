#include "workbench/MatchSession.h"

#include <algorithm>
#include <cmath>

#include "core/world/DrawOverlays.h"

namespace eurosim::workbench {
namespace {

constexpr double kEpsS = 1e-9;
constexpr int kFastTicksPerUpdate = 150;  // "as fast as possible": 9 match seconds per frame

bool in_place(const Map& map, const BoardState& board, ElementId id) {
  const ElementState& s = board.elements.at(id.index);
  return s.on_table() && s.stack < 0 && !s.placed && s.position_mm == map.element(id).position_mm;
}

int held_stands(const Map& map, const BoardState& board, const std::string& robot) {
  int n = 0;
  for (std::size_t i = 0; i < map.elements.size() && i < board.elements.size(); ++i) {
    n += map.elements[i].type == ElementType::Stand && board.elements[i].held_by == robot ? 1 : 0;
  }
  return n;
}

Vec2 rotate(Vec2 v, double a) { return {v.x * std::cos(a) - v.y * std::sin(a), v.x * std::sin(a) + v.y * std::cos(a)}; }
Vec2 add(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }

void polyline(const std::vector<Vec2>& pts, DrawRole role, Team team, DrawSink& sink) {
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) sink.segment(pts[i], pts[i + 1], role, team);
}

void draw_sensor(const match::SensorSpec& s, const Pose& pose, double reading, DrawSink& sink) {
  const Vec2 origin = add(pose.position_mm, rotate({s.forward_mm, s.left_mm}, pose.theta_rad));
  const double a = pose.theta_rad + s.direction_rad;
  const double len = std::min(reading, s.range_mm);
  const Vec2 end{origin.x + len * std::cos(a), origin.y + len * std::sin(a)};
  sink.segment(origin, end, DrawRole::SensorRay, Team::Common);
  if (reading < s.range_mm) sink.circle(end, 12.0, DrawRole::SensorHit, Team::Common, true);
}

/// `held_stands`: how many stands the grippers hold (drawn as a stack's height when more than one).
void draw_robot(const match::RobotSnapshot& r, DrawRole role, int held_stands, DrawSink& sink) {
  const Vec2 c = r.pose.position_mm;
  draw_robot_pose(c, r.pose.theta_rad, r.radius_mm, role, r.team, sink);
  if (r.gripper_closed) {  // the stack in the grippers, at the front edge
    const Vec2 front = add(c, rotate({r.radius_mm * 0.7, 0.0}, r.pose.theta_rad));
    sink.circle(front, 30.0, DrawRole::Stand, r.team, true);
    draw_stack_height(front, held_stands, r.team, sink);
  }
  if (r.arm_out) {  // the side arm, sticking out on the border side (left of the heading when driving +x)
    const Vec2 root = add(c, rotate({0.0, r.radius_mm}, r.pose.theta_rad));
    const Vec2 tip = add(c, rotate({0.0, r.radius_mm + 120.0}, r.pose.theta_rad));
    sink.segment(root, tip, DrawRole::Arm, r.team);
  }
}

}  // namespace

MatchSession::MatchSession(const Map& map, match::MatchConfig config, std::optional<Mirror> table)
    : Playback(true), map_(map), table_(table) {
  restart(std::move(config));
}

MatchSession::~MatchSession() = default;

void MatchSession::restart(match::MatchConfig config) {
  config_ = std::move(config);
  config_.record_decisions = true;
  ++restarts_;
  match_ = std::make_unique<match::Match>(map_, config_, std::ref(navigators_));
  boards_.clear();
  board_of_tick_.clear();
  boards_.push_back(std::make_shared<const BoardState>(match_->board()));
  kept_revision_ = match_->board_revision();
  board_of_tick_.push_back(0);
  cursor_ = 0;
  pause();
  pending_s_ = 0.0;
  mesh_.reset();
  mesh_board_ = SIZE_MAX;
}

void MatchSession::keep_board() {
  if (match_->board_revision() != kept_revision_) {
    boards_.push_back(std::make_shared<const BoardState>(match_->board()));
    kept_revision_ = match_->board_revision();
  }
  board_of_tick_.push_back(boards_.size() - 1);
}

bool MatchSession::simulate_one() {
  if (match_->finished()) return false;
  match_->step();
  keep_board();
  return true;
}

bool MatchSession::step() {
  if (cursor_ + 1 >= recorded() && !simulate_one()) return false;
  ++cursor_;
  return true;
}

bool MatchSession::step_back() {
  if (cursor_ == 0) return false;
  --cursor_;
  return true;
}

bool MatchSession::step_to_next_decision() {
  const std::size_t start = cursor_;
  const std::size_t known = decisions_shown();
  while (step()) {
    if (decisions_shown() > known) return true;
  }
  cursor_ = start;
  return false;
}

void MatchSession::seek(double t_s) {
  while (tick().t + kEpsS < t_s && step()) {
  }
  while (cursor_ > 0 && tick().t > t_s + kEpsS) --cursor_;
}

void MatchSession::finish() {
  while (simulate_one()) {
  }
}

void MatchSession::update(double wall_s) {
  if (!playing()) return;
  if (speed() == 0.0) {
    for (int i = 0; i < kFastTicksPerUpdate && step(); ++i) {
    }
  } else {
    pending_s_ += std::max(0.0, wall_s) * speed();
    while (pending_s_ + kEpsS >= config_.tick_s) {
      if (!step()) break;
      pending_s_ -= config_.tick_s;
    }
  }
  if (at_end()) {
    pause();
    pending_s_ = 0.0;
  }
}

std::size_t MatchSession::events_shown() const {
  const auto& ev = events();
  const double t = time();
  return static_cast<std::size_t>(std::upper_bound(ev.begin(), ev.end(), t + kEpsS,
                                                   [](double v, const match::MatchEvent& e) { return v < e.t; }) -
                                  ev.begin());
}

std::size_t MatchSession::decisions_shown() const {
  const auto& ds = decisions();
  const double t = time();
  return static_cast<std::size_t>(std::upper_bound(ds.begin(), ds.end(), t + kEpsS,
                                                   [](double v, const match::MatchDecision& d) { return v < d.t; }) -
                                  ds.begin());
}

int MatchSession::current_decision() const {
  if (tick().ours.decision >= 0) return tick().ours.decision;
  const std::string& ours = map_.robots.at(0).name;
  for (std::size_t i = decisions_shown(); i > 0; --i) {
    if (decisions()[i - 1].robot == ours) return static_cast<int>(i - 1);
  }
  return -1;
}

std::vector<Vec2> MatchSession::route(int d, int from_step) const {
  std::vector<Vec2> pts;
  for (const RouteLeg& leg : route_legs(d, from_step, {})) pts.insert(pts.end(), leg.points.begin() + 1, leg.points.end());
  return pts;
}

std::vector<RouteLeg> MatchSession::route_legs(int d, int from_step, Vec2 from) const {
  std::vector<RouteLeg> legs;
  if (d < 0 || static_cast<std::size_t>(d) >= decisions().size()) return legs;
  const match::MatchDecision& dec = decisions()[static_cast<std::size_t>(d)];
  const goap::FieldDomain& domain = match_->domain_of(dec.robot);
  // Replayed from the state the plan was made in: where a load goes down depends on the loads before it.
  goap::WorldState s = dec.state;
  for (std::size_t i = 0; i < dec.plan.steps.size(); ++i) {
    const goap::PlanAction a = dec.plan.steps[i].action;
    if (i >= static_cast<std::size_t>(std::max(0, from_step))) {
      RouteLeg leg{static_cast<int>(legs.size()) + 1, {legs.empty() ? from : legs.back().points.back()}};
      leg.points.push_back(domain.target_point(s, a));
      const Vec2 f = domain.finish_point(s, a);
      if (distance(f, leg.points.back()) > 1e-6) leg.points.push_back(f);
      legs.push_back(std::move(leg));
    }
    domain.apply(s, a);
  }
  return legs;
}

std::vector<Vec2> MatchSession::preview(int d, int c) const {
  if (d < 0 || static_cast<std::size_t>(d) >= decisions().size()) return {};
  const match::MatchDecision& dec = decisions()[static_cast<std::size_t>(d)];
  if (!dec.explanation || c < 0 || static_cast<std::size_t>(c) >= dec.explanation->candidates.size()) return {};
  const goap::PlanAction a = dec.explanation->candidates[static_cast<std::size_t>(c)].action;
  const goap::FieldDomain& domain = match_->domain_of(dec.robot);
  // The board when the decision was made: the tick with the decision's time.
  std::size_t k = 0;
  while (k + 1 < recorded() && ticks()[k + 1].t <= dec.t + kEpsS) ++k;
  const RobotSpec& spec = domain.robot();
  const std::unique_ptr<match::Navigator> nav = match::make_navmesh_navigator(map_, spec.radius_mm, spec.team);
  nav->sync_elements(*boards_[board_of_tick_[k]]);
  const Vec2 goal = domain.target_point(dec.state, a);
  const match::NavPath p = nav->path(dec.pose.position_mm, goal);
  if (!p.found) return {};
  std::vector<Vec2> pts{dec.pose.position_mm};
  pts.insert(pts.end(), p.waypoints.begin(), p.waypoints.end());
  const Vec2 f = domain.finish_point(dec.state, a);
  if (distance(f, goal) > 1e-6) pts.push_back(f);
  return pts;
}

const nav::NavMesh& MatchSession::navmesh() const {
  const std::size_t b = board_of_tick_[cursor_];
  if (!pristine_) {
    const RobotSpec& r = map_.robots.at(0);
    mesh_elements_ = match::obstacle_elements(map_);
    nav::NavMeshConfig c;
    c.robot_radius_mm = r.radius_mm;
    pristine_ = std::make_unique<nav::NavMesh>(nav::nav_input_from_map(map_, r.team, mesh_elements_), c);
  }
  if (mesh_board_ == b && mesh_) return *mesh_;
  // Removals only go one way: going back to an earlier board starts from the pristine mesh again.
  const BoardState& board = *boards_[b];
  bool need_fresh = !mesh_;
  for (std::size_t i = 0; !need_fresh && i < mesh_elements_.size(); ++i) {
    need_fresh = mesh_->obstacle_removed(static_cast<int>(i)) && in_place(map_, board, mesh_elements_[i]);
  }
  if (need_fresh) mesh_ = std::make_unique<nav::NavMesh>(*pristine_);
  for (std::size_t i = 0; i < mesh_elements_.size(); ++i) {
    if (!in_place(map_, board, mesh_elements_[i])) mesh_->remove_obstacle(static_cast<int>(i));
  }
  mesh_board_ = b;
  return *mesh_;
}

const std::vector<std::pair<Vec2, Vec2>>& MatchSession::navmesh_edges() const {
  const nav::NavMesh& mesh = navmesh();
  if (edges_board_ == mesh_board_ && edges_revision_ == mesh.revision()) return edges_;
  // Every cell edge between two different rectangles, or between a rectangle and blocked space, merged into
  // maximal straight runs: each outline drawn once, shared edges not twice.
  edges_.clear();
  const double c = mesh.config().cell_mm;
  const int nx = mesh.width_cells();
  const int ny = mesh.height_cells();
  const auto differ = [](int a, int b) { return a != b && (a >= 0 || b >= 0); };
  for (int y = 0; y <= ny; ++y) {  // horizontal lines y = const, between rows y - 1 and y
    for (int x = 0; x < nx;) {
      if (!differ(mesh.rect_of_cell(x, y - 1), mesh.rect_of_cell(x, y))) {
        ++x;
        continue;
      }
      int end = x + 1;
      while (end < nx && differ(mesh.rect_of_cell(end, y - 1), mesh.rect_of_cell(end, y)) &&
             mesh.rect_of_cell(end, y - 1) == mesh.rect_of_cell(end - 1, y - 1) &&
             mesh.rect_of_cell(end, y) == mesh.rect_of_cell(end - 1, y)) {
        ++end;
      }
      edges_.push_back({{x * c, y * c}, {end * c, y * c}});
      x = end;
    }
  }
  for (int x = 0; x <= nx; ++x) {  // vertical lines
    for (int y = 0; y < ny;) {
      if (!differ(mesh.rect_of_cell(x - 1, y), mesh.rect_of_cell(x, y))) {
        ++y;
        continue;
      }
      int end = y + 1;
      while (end < ny && differ(mesh.rect_of_cell(x - 1, end), mesh.rect_of_cell(x, end)) &&
             mesh.rect_of_cell(x - 1, end) == mesh.rect_of_cell(x - 1, end - 1) &&
             mesh.rect_of_cell(x, end) == mesh.rect_of_cell(x, end - 1)) {
        ++end;
      }
      edges_.push_back({{x * c, y * c}, {x * c, end * c}});
      y = end;
    }
  }
  edges_board_ = mesh_board_;
  edges_revision_ = mesh.revision();
  return edges_;
}

Map MatchSession::shown_map() const {
  Map shown = map_;
  const BoardState& b = board();
  for (std::size_t i = 0; i < shown.elements.size() && i < b.elements.size(); ++i) {
    shown.elements[i].position_mm = b.elements[i].position_mm;
    shown.elements[i].held_by = b.elements[i].held_by;
  }
  if (!shown.robots.empty()) shown.robots[0].start = tick().ours.pose;
  if (shown.opponent) shown.opponent->start = tick().opponent.pose;
  return table_ ? mirrored_geometry(shown, *table_) : shown;
}

void MatchSession::draw_board_layer(bool navmesh_layer, DrawSink& table) const {
  std::optional<MirroredSink> mirrored;
  if (table_) mirrored.emplace(table, *table_);
  DrawSink& sink = mirrored ? static_cast<DrawSink&>(*mirrored) : table;
  draw_board(map_, board(), sink);
  if (navmesh_layer) navmesh_into(sink);
}

void MatchSession::draw_navmesh(DrawSink& table) const {
  if (!table_) {
    navmesh_into(table);
    return;
  }
  MirroredSink mirrored(table, *table_);
  navmesh_into(mirrored);
}

void MatchSession::navmesh_into(DrawSink& sink) const {
  const nav::NavMesh& mesh = navmesh();
  for (const auto& [a, b] : navmesh_edges()) sink.segment(a, b, DrawRole::NavRect, Team::Common);
  // Portals as a dot at their middle: the rectangles' outlines already show the shared edges.
  for (const nav::Portal& p : mesh.portals()) {
    sink.circle({(p.from.x + p.to.x) / 2.0, (p.from.y + p.to.y) / 2.0}, 8.0, DrawRole::NavPortal, Team::Common, true);
  }
}

std::uint64_t MatchSession::navmesh_version() const {
  // The shown board decides the mesh; a restart gives the boards new meanings, so it counts too.
  return static_cast<std::uint64_t>(board_of_tick_[cursor_]) * 1000003u + restarts_;
}

void MatchSession::draw(const MatchLayers& layers, const std::vector<Vec2>& preview_path, DrawSink& table,
                        const std::function<void()>& navmesh_layer) const {
  // Overlays end at the table's border (a sensor ray that sees nothing is longer than the table is wide).
  TableClipSink clipped(table, map_extent(map_));
  if (!table_) {
    draw_engine(layers, preview_path, clipped, navmesh_layer);
    return;
  }
  MirroredSink mirrored(clipped, *table_);
  draw_engine(layers, preview_path, mirrored, navmesh_layer);
}

void MatchSession::draw_engine(const MatchLayers& layers, const std::vector<Vec2>& preview_path, DrawSink& sink,
                               const std::function<void()>& navmesh_layer) const {
  const match::TickRecord& now = tick();
  if (layers.board) draw_board(map_, board(), sink);
  if (layers.navmesh) {
    if (navmesh_layer) {
      navmesh_layer();
    } else {
      navmesh_into(sink);
    }
  }
  if (layers.trails) {
    std::vector<Vec2> ours;
    std::vector<Vec2> theirs;
    for (std::size_t k = 0; k <= cursor_; ++k) {
      const match::TickRecord& r = ticks()[k];
      if (r.t + layers.trail_s < now.t) continue;
      ours.push_back(r.ours.pose.position_mm);
      theirs.push_back(r.opponent.pose.position_mm);
    }
    polyline(ours, DrawRole::Trail, now.ours.team, sink);
    polyline(theirs, DrawRole::Trail, now.opponent.team, sink);
  }
  if (layers.route && now.ours.decision >= 0) {
    // From the robot through the action being performed and every one after it, each leg numbered at its target.
    for (const RouteLeg& leg : route_legs(now.ours.decision, now.ours.plan_step, now.ours.pose.position_mm)) {
      polyline(leg.points, DrawRole::Route, now.ours.team, sink);
      sink.text(leg.points[1], std::to_string(leg.number), DrawRole::Route);
    }
  }
  if (layers.path && !now.ours.path.empty()) {
    std::vector<Vec2> path{now.ours.pose.position_mm};
    path.insert(path.end(), now.ours.path.begin(), now.ours.path.end());
    polyline(path, DrawRole::Path, now.ours.team, sink);
    sink.circle(path.back(), 45.0, DrawRole::Target, Team::Common, false);
  }
  if (!preview_path.empty()) {
    polyline(preview_path, DrawRole::Preview, now.ours.team, sink);
    sink.circle(preview_path.back(), 45.0, DrawRole::Preview, now.ours.team, false);
  }
  draw_robot(now.opponent, DrawRole::Opponent, held_stands(map_, board(), now.opponent.name), sink);
  draw_robot(now.ours, DrawRole::Robot, held_stands(map_, board(), now.ours.name), sink);
  if (layers.sensors) {
    const match::SensorConfig& s = config_.sensors;
    draw_sensor(s.front, now.ours.pose, now.sensors[0], sink);
    draw_sensor(s.rear_left, now.ours.pose, now.sensors[1], sink);
    draw_sensor(s.rear_right, now.ours.pose, now.sensors[2], sink);
  }
}

}  // namespace eurosim::workbench
