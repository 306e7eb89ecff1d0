#include "workbench/MapEditor.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "core/common/JsonReader.h"
#include "core/grid/MapGenerator.h"
#include "core/world/MapFile.h"
#include "core/world/TeamFrame.h"

namespace eurosim::workbench {
namespace {

// The loader's range for headings; the editor refuses what the loader would refuse.
constexpr double kMaxThetaRad = 2.0 * M_PI;

std::string quoted(const std::string& s) { return "\"" + s + "\""; }
std::string cell_text(Cell c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; }

const char* to_string(GridCellKind k) {
  switch (k) {
    case GridCellKind::Free: return "free";
    case GridCellKind::Blocked: return "blocked";
    case GridCellKind::Box: return "box";
    case GridCellKind::Stand: return "stand";
  }
  return "?";
}

EditResult failure(std::string message) { return {false, std::move(message), {}}; }

std::string check_coordinate(const char* key, double v, double max) {
  if (v >= 0.0 && v <= max) return {};  // written so that NaN fails too
  return std::string(key) + " " + format_number(v) + " is outside the field [0, " + format_number(max) + "]";
}

std::string check_point(Vec2 p, const FieldSpec& f) {
  std::string error = check_coordinate("x_mm", p.x, f.width_mm);
  return error.empty() ? check_coordinate("y_mm", p.y, f.height_mm) : error;
}

std::string check_pose(const Pose& p, const FieldSpec& f) {
  std::string error = check_point(p.position_mm, f);
  if (error.empty() && !(std::abs(p.theta_rad) <= kMaxThetaRad)) {
    error = "theta_rad " + format_number(p.theta_rad) + " is outside [-2π, 2π]";
  }
  return error;
}

std::string check_cell(Cell c, const GridSpec& g) {
  if (c.x >= 0 && c.y >= 0 && c.x < g.width_cells && c.y < g.height_cells) return {};
  return "cell " + cell_text(c) + " is outside the grid (" + std::to_string(g.width_cells) + " × " +
         std::to_string(g.height_cells) + " cells)";
}

std::string check_waypoint(const Map& m, int index) {
  if (!m.opponent) return "the map has no opponent";
  const std::size_t count = m.opponent->waypoints_mm.size();
  if (index >= 0 && static_cast<std::size_t>(index) < count) return {};
  return "no waypoint " + std::to_string(index) + " (the opponent has " + std::to_string(count) + ")";
}
template <typename T>
int index_of(const std::vector<T>& list, const std::string& name) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int index_of(const std::vector<Cell>& cells, Cell c) {
  const auto it = std::find(cells.begin(), cells.end(), c);
  return it == cells.end() ? -1 : static_cast<int>(it - cells.begin());
}

/// Calls `f` on every point a shape stores in the file (the loader range-checks exactly these).
template <typename S, typename F>
void each_point(S& shape, F&& f) {
  if (auto* r = std::get_if<Rect>(&shape)) {
    f(r->min);
    f(r->max);
  } else if (auto* d = std::get_if<Disc>(&shape)) {
    f(d->center);
  } else {
    for (auto& p : std::get<Polygon>(shape).points) f(p);
  }
}

/// Finds an entry by id; the error names the kind of entry (`no obstacle with id "x"`).
template <typename T>
std::string find_named(std::vector<T>& list, const std::string& name, const char* what, T*& found) {
  const int i = index_of(list, name);
  if (i < 0) return std::string("no ") + what + " with id " + quoted(name);
  found = &list[static_cast<std::size_t>(i)];
  return {};
}

template <typename T>
std::string erase_named(std::vector<T>& list, const std::string& name, const char* what) {
  T* found = nullptr;
  std::string error = find_named(list, name, what, found);
  if (error.empty()) list.erase(list.begin() + (found - list.data()));
  return error;
}

/// Translates the shapes of the entry `what` `name` so that the centre of their joint bounding box lands on
/// `centre`; an error names the first stored point that would leave the field.
std::string move_shapes(const char* what, const std::string& name, Shape* first, Shape* last, Vec2 centre,
                        const FieldSpec& field) {
  if (first == last) return {};
  Rect box = bounds(*first);
  for (Shape* s = first; s != last; ++s) {
    const Rect b = bounds(*s);
    box = {{std::min(box.min.x, b.min.x), std::min(box.min.y, b.min.y)},
           {std::max(box.max.x, b.max.x), std::max(box.max.y, b.max.y)}};
  }
  const Vec2 delta{centre.x - (box.min.x + box.max.x) / 2.0, centre.y - (box.min.y + box.max.y) / 2.0};
  std::string error;
  for (Shape* s = first; s != last; ++s) {
    each_point(*s, [&](Vec2& p) {
      p = {p.x + delta.x, p.y + delta.y};
      if (error.empty()) error = check_point(p, field);
    });
  }
  return error.empty() ? error : std::string(what) + " " + quoted(name) + " would leave the field: " + error;
}

bool id_taken(const Map& m, const std::string& id) {
  return index_of(m.elements, id) >= 0 || index_of(m.obstacles, id) >= 0 || index_of(m.zones, id) >= 0 ||
         index_of(m.robots, id) >= 0 || (m.opponent && m.opponent->name == id);
}

/// "TYPE.TEAM.N" (or "TYPE.N" for common elements) with N one above the highest N of that prefix in use.
std::string next_element_id(const Map& m, ElementType type, Team team) {
  const std::string prefix =
      std::string(to_string(type)) + (team == Team::Common ? "" : std::string(".") + to_string(team)) + ".";
  int n = 0;
  for (const Element& e : m.elements) {
    if (e.name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = e.name.substr(prefix.size());
    const bool number = !rest.empty() && rest.size() <= 9 &&
                        std::all_of(rest.begin(), rest.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    if (number) n = std::max(n, std::stoi(rest));
  }
  std::string id;
  do {
    id = prefix + std::to_string(++n);
  } while (id_taken(m, id));
  return id;
}

int initial_popcorn(ElementType type) {
  if (type == ElementType::Cup) return 4;
  return type == ElementType::PopcornMachine ? 5 : 0;
}

std::optional<Map> load(const std::string& path, EditResult& result) {
  MapLoadResult r = load_map_file(path);
  if (!r.ok()) {
    result.ok = false;
    for (const std::string& line : r.problems.format(path)) {
      result.message += (result.message.empty() ? "" : "\n") + line;
    }
  }
  return std::move(r.map);
}

/// The lists that hold painted cells, in GridCellKind order after Free.
std::array<std::vector<Cell>*, 3> painted_lists(GridSpec& g) { return {&g.blocked, &g.boxes, &g.stands}; }

template <typename T, typename Hit>
void pick_list(const std::vector<T>& list, PickKind kind, Hit&& hit, std::vector<PickHit>& out) {
  for (std::size_t i = list.size(); i-- > 0;) {
    if (hit(list[i])) out.push_back({kind, list[i].name, static_cast<int>(i), {}});
  }
}

void pick_field(const Map& m, Vec2 p, double tol, std::vector<PickHit>& out) {
  if (m.opponent) {
    const OpponentSpec& o = *m.opponent;
    if (distance(p, o.start.position_mm) <= o.radius_mm + tol) out.push_back({PickKind::Opponent, o.name, -1, {}});
    for (std::size_t i = o.waypoints_mm.size(); i-- > 0;) {
      if (distance(p, o.waypoints_mm[i]) <= kWaypointHandleRadiusMm + tol) {
        out.push_back({PickKind::Waypoint, {}, static_cast<int>(i), {}});
      }
    }
  }
  const auto near = [&](const Shape& s) { return signed_distance(s, p) <= tol; };
  pick_list(m.robots, PickKind::RobotStart,
            [&](const RobotSpec& r) { return distance(p, r.start.position_mm) <= r.radius_mm + tol; }, out);
  pick_list(m.elements, PickKind::Element,
            [&](const Element& e) { return e.held_by.empty() && near(footprint(e)); }, out);
  pick_list(m.obstacles, PickKind::Obstacle, [&](const Obstacle& o) { return near(o.shape); }, out);
  pick_list(m.zones, PickKind::Zone,
            [&](const Zone& z) { return std::any_of(z.shapes.begin(), z.shapes.end(), near); }, out);
}

void pick_grid(const GridSpec& g, Vec2 p, std::vector<PickHit>& out) {
  const Cell c{static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
  if (!check_cell(c, g).empty()) return;
  if (g.opponent && g.opponent->cell == c) out.push_back({PickKind::Opponent, {}, -1, c});
  if (g.start == c) out.push_back({PickKind::RobotStart, {}, -1, c});
  const std::pair<const std::vector<Cell>*, PickKind> lists[] = {
      {&g.boxes, PickKind::Box}, {&g.stands, PickKind::Stand}, {&g.blocked, PickKind::BlockedCell}};
  for (const auto& [cells, kind] : lists) {
    const int i = index_of(*cells, c);
    if (i >= 0) out.push_back({kind, {}, i, c});
  }
}

}  // namespace

MapEditor::MapEditor() : saved_text_(serialize_map(map_)) {}

// ---- Document -------------------------------------------------------------------------------------------------

void MapEditor::replace_document(Map map, std::string path) {
  set_map(std::move(map));
  path_ = std::move(path);
  saved_text_ = text();
  undo_.clear();
  redo_.clear();
  group_.reset();
}

EditResult MapEditor::open(const std::string& path) {
  EditResult r;
  if (std::optional<Map> m = load(path, r)) replace_document(std::move(*m), path);
  return r;
}

EditResult MapEditor::new_from_template(const std::string& template_path) {
  EditResult r;
  if (std::optional<Map> m = load(template_path, r)) replace_document(std::move(*m), {});
  return r;
}

EditResult MapEditor::new_grid(const NewGridOptions& options) {
  const std::optional<grid::GridPreset> preset = grid::find_preset(options.preset);
  if (!preset) return failure("unknown grid preset " + quoted(options.preset) + " (expected small, medium or large)");
  if (options.blocked_cells < 0 || !grid::preset_fits(*preset, options.blocked_cells)) {
    return failure("preset " + preset->name + " has no room for " + std::to_string(options.blocked_cells) +
                   " blocked cells");
  }
  grid::GenerateOptions g;
  g.preset = *preset;
  g.seed = options.seed;
  g.time_limit_updates = options.time_limit_updates;
  g.opponent = options.opponent;
  g.blocked_cells = options.blocked_cells;
  replace_document(grid::generate_grid_map(g), {});
  return {};
}

void MapEditor::reset(Map map, std::string path) { replace_document(std::move(map), std::move(path)); }

EditResult MapEditor::save(BeforeRenameHook before_rename) {
  if (path_.empty()) return failure("the map is untitled: use save as to choose a file");
  return save_as(path_, before_rename);
}

EditResult MapEditor::save_as(const std::string& path, BeforeRenameHook before_rename) {
  // A file that fails validation could not be opened again (the loader refuses it), so it is never written.
  if (!diagnostics().empty()) {
    return failure(path + ": not saved: the map has " + std::to_string(diagnostics().size()) +
                   " problem(s) that would stop it from loading; first: " + diagnostic_lines().front());
  }
  // save_map_file writes exactly this text; the hook lets tests interrupt the write before the rename.
  const WriteResult w = write_file_atomically(path, text(), before_rename);
  if (!w.ok) return failure(w.error);
  path_ = path;
  saved_text_ = text();
  return {};
}

const std::string& MapEditor::text() const {
  if (!text_) text_ = serialize_map(map_);
  return *text_;
}

void MapEditor::set_map(Map map) {
  map_ = std::move(map);
  text_.reset();
  diagnostics_.reset();
}

// ---- Validation -----------------------------------------------------------------------------------------------

const Diagnostics& MapEditor::diagnostics() const {
  // Parsing the canonical text runs exactly what `map check` runs on the saved file: the loader's structural
  // checks (ranges, a patrol without waypoints), then validate_map when those pass.
  if (!diagnostics_) diagnostics_ = parse_map(text()).problems;
  return *diagnostics_;
}

std::vector<std::string> MapEditor::diagnostic_lines() const {
  return diagnostics().format(path_.empty() ? "untitled" : path_);
}

std::vector<std::string> MapEditor::mirror_warnings() const {
  std::vector<std::string> out;
  for (const std::string& part : unmirrored_parts(map_)) out.push_back(part + " has no mirror image for the other team");
  return out;
}

// ---- Commands -------------------------------------------------------------------------------------------------

template <typename Edit>
EditResult MapEditor::apply(MapKind kind, const std::string& label, Edit&& edit) {
  if (map_.kind != kind) {
    return failure(label + ": needs a " + eurosim::to_string(kind) + " map (this is a " +
                   eurosim::to_string(map_.kind) + " map)");
  }
  Map next = map_;  // edits work on a copy, so that a failing one leaves the map untouched
  std::string error = edit(next);
  if (!error.empty()) return failure(std::move(error));
  std::string next_text = serialize_map(next);
  if (next_text == text()) return {};  // nothing changed: no undo step, no redo loss
  if (!group_) undo_.push_back({label, map_});
  redo_.clear();
  set_map(std::move(next));
  text_ = std::move(next_text);
  return {};
}

Vec2 MapEditor::snap(Vec2 p) const {
  if (snap_step_mm_ <= 0.0) return p;
  // A point inside the field never snaps out of it; one outside stays outside, for the range check to see.
  const auto s = [&](double v, double max) {
    return std::clamp(std::round(v / snap_step_mm_) * snap_step_mm_, std::min(v, 0.0), std::max(v, max));
  };
  return {s(p.x, map_.field.width_mm), s(p.y, map_.field.height_mm)};
}

EditResult MapEditor::move_element(const std::string& id, Vec2 to_mm) {
  return apply(MapKind::Field, "move " + id, [&](Map& m) -> std::string {
    Element* element = nullptr;
    if (std::string e = find_named(m.elements, id, "element", element); !e.empty()) return e;
    if (std::string e = check_point(to_mm, m.field); !e.empty()) return e;
    element->position_mm = snap(to_mm);
    return {};
  });
}

EditResult MapEditor::add_element(ElementType type, Team team, Vec2 at_mm) {
  const std::string id = next_element_id(map_, type, team);
  EditResult r = apply(MapKind::Field, "add " + id, [&](Map& m) -> std::string {
    if (std::string error = check_point(at_mm, m.field); !error.empty()) return error;
    Element e;
    e.name = id;
    e.type = type;
    e.team = team;
    e.position_mm = snap(at_mm);
    e.popcorn = initial_popcorn(type);
    m.elements.push_back(e);
    return {};
  });
  if (r.ok) r.created = id;
  return r;
}

EditResult MapEditor::delete_element(const std::string& id) {
  return apply(MapKind::Field, "delete " + id, [&](Map& m) { return erase_named(m.elements, id, "element"); });
}

EditResult MapEditor::move_obstacle(const std::string& name, Vec2 centre_mm) {
  return apply(MapKind::Field, "move obstacle " + name, [&](Map& m) -> std::string {
    Obstacle* o = nullptr;
    if (std::string e = find_named(m.obstacles, name, "obstacle", o); !e.empty()) return e;
    return move_shapes("obstacle", name, &o->shape, &o->shape + 1, snap(centre_mm), m.field);
  });
}

EditResult MapEditor::delete_obstacle(const std::string& name) {
  return apply(MapKind::Field, "delete obstacle " + name, [&](Map& m) { return erase_named(m.obstacles, name, "obstacle"); });
}

namespace {

/// The first "PREFIX.N" (N = 1, 2, ...) no entry of `list` is called.
template <typename T>
std::string next_name(const std::vector<T>& list, const std::string& prefix) {
  for (int n = 1;; ++n) {
    const std::string name = prefix + "." + std::to_string(n);
    if (std::none_of(list.begin(), list.end(), [&](const T& x) { return x.name == name; })) return name;
  }
}

/// A rectangle of `size` centred on `centre`, or an error naming what does not fit.
std::string centred_rect(Vec2 centre, Vec2 size, const FieldSpec& field, Rect& out) {
  if (!(size.x > 0.0) || !(size.y > 0.0)) {
    return "size " + format_number(size.x) + " x " + format_number(size.y) + " mm: both sides must be > 0";
  }
  out = {{centre.x - size.x / 2.0, centre.y - size.y / 2.0}, {centre.x + size.x / 2.0, centre.y + size.y / 2.0}};
  if (out.min.x < 0.0 || out.min.y < 0.0 || out.max.x > field.width_mm || out.max.y > field.height_mm) {
    return "a " + format_number(size.x) + " x " + format_number(size.y) + " mm rectangle at (" + format_number(centre.x) +
           ", " + format_number(centre.y) + ") reaches outside the field [0, " + format_number(field.width_mm) +
           "] x [0, " + format_number(field.height_mm) + "]";
  }
  return {};
}

}  // namespace

EditResult MapEditor::add_obstacle(Vec2 centre_mm, Vec2 size_mm) {
  const std::string name = next_name(map_.obstacles, "obstacle");
  EditResult r = apply(MapKind::Field, "add " + name, [&](Map& m) -> std::string {
    Rect box;
    if (std::string e = centred_rect(snap(centre_mm), size_mm, m.field, box); !e.empty()) return e;
    m.obstacles.push_back({name, box});
    return {};
  });
  if (r.ok) r.created = name;
  return r;
}

EditResult MapEditor::add_zone(ZoneRole role, Team team, Vec2 centre_mm, Vec2 size_mm) {
  const std::string name = next_name(map_.zones, "zone");
  EditResult r = apply(MapKind::Field, "add " + name, [&](Map& m) -> std::string {
    Rect box;
    if (std::string e = centred_rect(snap(centre_mm), size_mm, m.field, box); !e.empty()) return e;
    Zone z;
    z.name = name;
    z.team = team;
    z.roles = {role};
    if (role == ZoneRole::Forbidden && team != Team::Common) z.forbidden_to = opposite(team);
    z.shapes = {box};
    m.zones.push_back(z);
    return {};
  });
  if (r.ok) r.created = name;
  return r;
}

EditResult MapEditor::delete_zone(const std::string& name) {
  return apply(MapKind::Field, "delete zone " + name, [&](Map& m) { return erase_named(m.zones, name, "zone"); });
}

EditResult MapEditor::move_zone(const std::string& name, Vec2 centre_mm) {
  return apply(MapKind::Field, "move zone " + name, [&](Map& m) -> std::string {
    Zone* z = nullptr;
    if (std::string e = find_named(m.zones, name, "zone", z); !e.empty()) return e;
    Shape* shapes = z->shapes.data();
    return move_shapes("zone", name, shapes, shapes + z->shapes.size(), snap(centre_mm), m.field);
  });
}

namespace {

/// `name` with "yellow" and "green" swapped; empty when it names no colour.
std::string other_colour_name(const std::string& name) {
  std::string out;
  bool swapped = false;
  for (std::size_t i = 0; i < name.size();) {
    if (name.compare(i, 6, "yellow") == 0) {
      out += "green";
      i += 6;
      swapped = true;
    } else if (name.compare(i, 5, "green") == 0) {
      out += "yellow";
      i += 5;
      swapped = true;
    } else {
      out += name[i++];
    }
  }
  return swapped ? out : std::string();
}

}  // namespace

EditResult MapEditor::mirror_to_other_team(const std::string& name) {
  std::string image_name;
  EditResult r = apply(MapKind::Field, "mirror " + name, [&](Map& m) -> std::string {
    const Mirror mirror{m.field.width_mm};
    const std::string other = other_colour_name(name);
    for (std::size_t i = 0; i < m.elements.size(); ++i) {
      if (m.elements[i].name != name) continue;
      Element image = m.elements[i];
      image.team = opposite(image.team);
      image.position_mm = mirror.point(image.position_mm);
      image.held_by.clear();
      if (!other.empty()) {
        image.name = other;
        for (Element& e : m.elements) {
          if (e.name != other) continue;
          if (e.type != image.type) return "element " + other + " is a " + eurosim::to_string(e.type) + ", not a " +
                                            eurosim::to_string(image.type) + " like " + name;
          image.held_by = e.held_by;
          e = image;
          image_name = other;
          return {};
        }
      } else {
        const std::vector<int> images = element_mirrors(m);
        if (images[i] >= 0) {  // already there (or on the axis: its own image)
          image_name = m.elements[static_cast<std::size_t>(images[i])].name;
          return {};
        }
        image.name = next_element_id(m, image.type, image.team);
      }
      image_name = image.name;
      m.elements.push_back(image);
      return {};
    }
    for (const Zone& z : m.zones) {
      if (z.name != name) continue;
      Zone image = z;
      image.team = opposite(image.team);
      if (image.forbidden_to) image.forbidden_to = opposite(*image.forbidden_to);
      for (Shape& sh : image.shapes) sh = mirror.shape(sh);
      image.name = other.empty() ? name + ".mirror" : other;
      image_name = image.name;
      for (Zone& existing : m.zones) {
        if (existing.name == image.name) {
          existing = image;
          return {};
        }
      }
      m.zones.push_back(image);
      return {};
    }
    return "no element or zone called \"" + name + "\"";
  });
  if (r.ok) r.created = image_name;
  return r;
}

EditResult MapEditor::set_robot_start(const std::string& robot, Pose start) {
  return apply(MapKind::Field, "set start of " + robot, [&](Map& m) -> std::string {
    RobotSpec* r = nullptr;
    if (std::string e = find_named(m.robots, robot, "robot", r); !e.empty()) return e;
    if (std::string e = check_pose(start, m.field); !e.empty()) return e;
    r->start = {snap(start.position_mm), start.theta_rad};
    return {};
  });
}

EditResult MapEditor::set_opponent_start(Pose start) {
  return apply(MapKind::Field, "move opponent", [&](Map& m) -> std::string {
    if (!m.opponent) return "the map has no opponent";
    if (std::string e = check_pose(start, m.field); !e.empty()) return e;
    m.opponent->start = {snap(start.position_mm), start.theta_rad};
    return {};
  });
}

EditResult MapEditor::set_opponent_behaviour(OpponentBehaviour behaviour) {
  return apply(MapKind::Field, std::string("set opponent behaviour ") + eurosim::to_string(behaviour),
               [&](Map& m) -> std::string {
                 if (!m.opponent) return "the map has no opponent";
                 m.opponent->behaviour = behaviour;
                 return {};
               });
}

EditResult MapEditor::add_waypoint(Vec2 at_mm, std::optional<int> index) {
  const int count = map_.opponent ? static_cast<int>(map_.opponent->waypoints_mm.size()) : 0;
  const int at = index.value_or(count);
  return apply(MapKind::Field, "add waypoint " + std::to_string(at), [&](Map& m) -> std::string {
    if (!m.opponent) return "the map has no opponent";
    if (at < 0 || at > count) {
      return "waypoint index " + std::to_string(at) + " is outside 0.." + std::to_string(count);
    }
    if (std::string e = check_point(at_mm, m.field); !e.empty()) return e;
    m.opponent->waypoints_mm.insert(m.opponent->waypoints_mm.begin() + at, snap(at_mm));
    return {};
  });
}

EditResult MapEditor::move_waypoint(int index, Vec2 to_mm) {
  return apply(MapKind::Field, "move waypoint " + std::to_string(index), [&](Map& m) -> std::string {
    if (std::string e = check_waypoint(m, index); !e.empty()) return e;
    if (std::string e = check_point(to_mm, m.field); !e.empty()) return e;
    m.opponent->waypoints_mm[static_cast<std::size_t>(index)] = snap(to_mm);
    return {};
  });
}

EditResult MapEditor::delete_waypoint(int index) {
  return apply(MapKind::Field, "delete waypoint " + std::to_string(index), [&](Map& m) -> std::string {
    if (std::string e = check_waypoint(m, index); !e.empty()) return e;
    m.opponent->waypoints_mm.erase(m.opponent->waypoints_mm.begin() + index);
    return {};
  });
}

EditResult MapEditor::paint_cell(Cell cell, GridCellKind kind) {
  return apply(MapKind::Grid, "paint cell " + cell_text(cell) + " " + to_string(kind), [&](Map& m) -> std::string {
    if (std::string e = check_cell(cell, m.grid); !e.empty()) return e;
    const std::array<std::vector<Cell>*, 3> lists = painted_lists(m.grid);
    std::vector<Cell>* target = kind == GridCellKind::Free ? nullptr : lists[static_cast<std::size_t>(kind) - 1];
    // Already that kind: leave the lists alone (re-adding would reorder them and change the text).
    if (target != nullptr && index_of(*target, cell) >= 0) return {};
    for (std::vector<Cell>* list : lists) list->erase(std::remove(list->begin(), list->end(), cell), list->end());
    if (target != nullptr) target->push_back(cell);
    return {};
  });
}

EditResult MapEditor::set_start_cell(Cell cell) {
  return apply(MapKind::Grid, "set start cell " + cell_text(cell), [&](Map& m) -> std::string {
    if (std::string e = check_cell(cell, m.grid); !e.empty()) return e;
    m.grid.start = cell;
    return {};
  });
}

EditResult MapEditor::set_grid_opponent(Cell cell) {
  return apply(MapKind::Grid, "move opponent to " + cell_text(cell), [&](Map& m) -> std::string {
    if (std::string e = check_cell(cell, m.grid); !e.empty()) return e;
    if (!m.grid.opponent) m.grid.opponent = GridOpponent{};
    m.grid.opponent->cell = cell;
    return {};
  });
}

EditResult MapEditor::remove_grid_opponent() {
  return apply(MapKind::Grid, "remove opponent", [&](Map& m) -> std::string {
    if (!m.grid.opponent) return "the map has no opponent";
    m.grid.opponent.reset();
    return {};
  });
}

// ---- Undo / redo ----------------------------------------------------------------------------------------------

bool MapEditor::step(std::vector<Step>& from, std::vector<Step>& to) {
  end_group();
  if (from.empty()) return false;
  Step s = std::move(from.back());
  from.pop_back();
  to.push_back({s.label, map_});
  set_map(std::move(s.map));
  return true;
}

bool MapEditor::undo() { return step(undo_, redo_); }
bool MapEditor::redo() { return step(redo_, undo_); }

std::vector<std::string> MapEditor::labels(const std::vector<Step>& steps) {
  std::vector<std::string> out;
  out.reserve(steps.size());
  for (const Step& s : steps) out.push_back(s.label);
  return out;
}

std::vector<std::string> MapEditor::undo_labels() const { return labels(undo_); }
std::vector<std::string> MapEditor::redo_labels() const { return labels(redo_); }

void MapEditor::begin_group(std::string label) {
  end_group();
  group_ = Step{std::move(label), map_};
}

void MapEditor::end_group() {
  if (!group_) return;
  Step g = std::move(*group_);
  group_.reset();
  if (serialize_map(g.map) != text()) undo_.push_back(std::move(g));
}

// ---- Hit testing ----------------------------------------------------------------------------------------------

std::vector<PickHit> MapEditor::pick(Vec2 point, double tolerance_mm) const {
  std::vector<PickHit> hits;
  if (map_.kind == MapKind::Field) {
    pick_field(map_, point, std::max(0.0, tolerance_mm), hits);
  } else {
    pick_grid(map_.grid, point, hits);
  }
  return hits;
}

}  // namespace eurosim::workbench
