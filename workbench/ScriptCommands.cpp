#include "workbench/ScriptCommands.h"

#include "core/common/AtomicFile.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <thread>

#include "workbench/WorkbenchModel.h"

namespace eurosim::workbench {

/// The words of a script line after the command's name, read one by one with clear errors. An argument
/// without an explicit description is named as the command's table entry names it at its position.
class ScriptArgs {
 public:
  ScriptArgs(std::vector<std::string> words, std::size_t name_words, const ScriptCommand& entry)
      : words_(std::move(words)), first_(name_words), next_(name_words), entry_(entry) {}
  bool empty() const { return next_ >= words_.size(); }
  /// The command's first word ("edit" for edit's subcommands).
  const std::string& command() const { return words_.front(); }

  std::string word(std::string_view what) {
    if (empty()) {
      error_ = "missing " + std::string(what);
      return {};
    }
    return words_[next_++];
  }
  std::string word() { return word(name()); }
  double number() {
    const std::string what(name());
    const std::string w = word(what);
    if (!error_.empty()) return 0.0;
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0' || !std::isfinite(v)) error_ = what + ": expected a number, got \"" + w + "\"";
    return v;
  }
  int integer() {
    const std::string what(name());
    const double v = number();
    if (error_.empty() && (v != std::floor(v) || std::abs(v) > 1e9)) error_ = what + ": expected a whole number";
    return static_cast<int>(v);
  }
  /// An optional whole number (`fallback` when the line ends here).
  int integer_or(int fallback) { return empty() ? fallback : integer(); }
  bool on_off() {
    const std::string what(name());
    const std::string w = word(what);
    if (error_.empty() && w != "on" && w != "off") error_ = what + ": expected on or off, got \"" + w + "\"";
    return w == "on";
  }
  void fail(std::string message) {
    if (error_.empty()) error_ = std::move(message);
  }
  /// The error so far, or "unexpected ..." when words are left over.
  std::string finish() {
    if (error_.empty() && !empty()) error_ = "unexpected \"" + words_[next_] + "\" after the command";
    return error_;
  }
  bool ok() const { return error_.empty(); }

 private:
  /// The table's name of the next argument (a variadic command's last one repeats).
  std::string_view name() const {
    const std::vector<std::string_view>& args = entry_.args;
    if (args.empty()) return "argument";
    return args[std::min(next_ - first_, args.size() - 1)];
  }

  std::vector<std::string> words_;
  std::size_t first_;  ///< words of the command's name
  std::size_t next_;
  const ScriptCommand& entry_;
  std::string error_;
};

namespace {

// ---- Helpers ------------------------------------------------------------------------------------------------

/// Fails with the model's last message (what open_map, load_policy, ... reported).
void fail_with_report(const WorkbenchModel& w, ScriptArgs& a) { a.fail(w.messages().back().text); }

bool need_session(const WorkbenchModel& w, ScriptArgs& a) {
  if (!w.session()) a.fail("\"" + a.command() + "\" needs a match: the map is not a field map");
  return w.session() != nullptr;
}

/// A whole number in [0, last] written as digits; none otherwise.
std::optional<std::size_t> index_in(const std::string& w, std::size_t last) {
  char* end = nullptr;
  const long k = std::strtol(w.c_str(), &end, 10);
  if (*end != '\0' || k < 0 || static_cast<std::size_t>(k) > last) return std::nullopt;
  return static_cast<std::size_t>(k);
}

std::optional<ElementType> parse_element_type(const std::string& s) {
  for (int t = 0; t < kElementTypeCount; ++t) {
    if (s == to_string(static_cast<ElementType>(t))) return static_cast<ElementType>(t);
  }
  return std::nullopt;
}

std::optional<Team> parse_team(const std::string& s) {
  for (Team t : {Team::Yellow, Team::Green, Team::Common}) {
    if (s == to_string(t)) return t;
  }
  return std::nullopt;
}

std::optional<ZoneRole> parse_zone_role(const std::string& s) {
  for (int k = 0; k < kZoneRoleCount; ++k) {
    if (s == to_string(static_cast<ZoneRole>(k))) return static_cast<ZoneRole>(k);
  }
  return std::nullopt;
}

std::optional<GridCellKind> parse_cell_kind(const std::string& s) {
  if (s == "free") return GridCellKind::Free;
  if (s == "blocked") return GridCellKind::Blocked;
  if (s == "box") return GridCellKind::Box;
  if (s == "stand") return GridCellKind::Stand;
  return std::nullopt;
}

// ---- Map and policy -----------------------------------------------------------------------------------------

void cmd_map(WorkbenchModel& w, ScriptArgs& a) {
  if (!w.open_map(a.word())) fail_with_report(w, a);
}

void cmd_policy(WorkbenchModel& w, ScriptArgs& a) {
  if (!w.load_policy(a.word())) fail_with_report(w, a);
}

void cmd_strategy(WorkbenchModel& w, ScriptArgs& a) {
  const std::string name = a.word();
  const auto parsed = match::parse_strategy(name);
  if (!parsed || *parsed == match::Strategy::External) {
    a.fail("strategy: expected auto, policy, astar, admissible or plan, got \"" + name + "\"");
  }
  const std::string file = a.ok() && parsed == match::Strategy::Plan ? a.word() : std::string();
  if (a.ok() && !w.set_strategy(*parsed, file)) fail_with_report(w, a);
}

void cmd_team(WorkbenchModel& w, ScriptArgs& a) {
  const std::string name = a.word();
  const auto team = parse_playing_team(name);
  if (!team) a.fail("team: expected yellow or green, got \"" + name + "\"");
  if (a.ok() && !w.set_team(*team)) fail_with_report(w, a);
}

// ---- The match ----------------------------------------------------------------------------------------------

/// Restarts the match with `seed` and `kind` where given, else the current ones.
void restart_match(WorkbenchModel& w, ScriptArgs& a, std::optional<std::uint64_t> seed, std::optional<match::OpponentKind> kind) {
  const MatchSession* s = w.session();
  if (a.ok() && need_session(w, a)) {
    w.restart(seed.value_or(s->config().seed), kind.value_or(s->config().opponent));
  }
}

void cmd_seed(WorkbenchModel& w, ScriptArgs& a) {
  const int s = a.integer();
  if (a.ok() && s < 0) a.fail("seed: expected a non-negative number");
  restart_match(w, a, static_cast<std::uint64_t>(s), std::nullopt);
}

void cmd_opponent(WorkbenchModel& w, ScriptArgs& a) {
  const std::string k = a.word();
  const auto parsed = match::parse_opponent_kind(k);
  if (!parsed) a.fail("opponent: expected static, patrol, random or rival, got \"" + k + "\"");
  restart_match(w, a, std::nullopt, parsed);
}

void cmd_restart(WorkbenchModel& w, ScriptArgs& a) { restart_match(w, a, std::nullopt, std::nullopt); }

void cmd_seek(WorkbenchModel& w, ScriptArgs& a) {
  const double t = a.number();
  if (a.ok() && need_session(w, a)) w.session()->seek(t);
}

void step_ticks(WorkbenchModel& w, ScriptArgs& a, bool forward) {
  const int n = a.integer_or(1);
  if (!a.ok() || !need_session(w, a)) return;
  for (int i = 0; i < n; ++i) {
    if (!(forward ? w.session()->step() : w.session()->step_back())) break;
  }
}
void cmd_step(WorkbenchModel& w, ScriptArgs& a) { step_ticks(w, a, true); }
void cmd_back(WorkbenchModel& w, ScriptArgs& a) { step_ticks(w, a, false); }

void cmd_next_decision(WorkbenchModel& w, ScriptArgs& a) {
  if (need_session(w, a) && !w.session()->step_to_next_decision()) {
    a.fail("no decision after t = " + std::to_string(w.session()->time()) + " s");
  }
}

void cmd_end(WorkbenchModel& w, ScriptArgs& a) {
  if (!need_session(w, a)) return;
  w.session()->finish();
  w.session()->seek(w.session()->config().duration_s);
}

void cmd_playing(WorkbenchModel& w, ScriptArgs& a) {
  const bool on = a.on_off();
  if (!a.ok() || !need_session(w, a)) return;
  if (on) w.session()->play();
  else w.session()->pause();
}

void cmd_speed(WorkbenchModel& w, ScriptArgs& a) {
  const std::string s = a.word();
  if (!need_session(w, a)) return;
  if (s == "max") {
    w.session()->set_speed(0.0);
    return;
  }
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (*end != '\0' || !(v >= 0.1 && v <= 100.0)) a.fail("speed: expected 0.1 to 100 or max, got \"" + s + "\"");
  else w.session()->set_speed(v);
}

// ---- Plan and grid ------------------------------------------------------------------------------------------

void cmd_select_decision(WorkbenchModel& w, ScriptArgs& a) {
  const std::string s = a.word();
  if (!need_session(w, a)) return;
  const std::size_t shown = w.session()->decisions_shown();
  const auto d = s == "current" ? std::optional<std::size_t>() : shown > 0 ? index_in(s, shown - 1) : std::nullopt;
  if (s != "current" && !d) {
    a.fail("select-decision: expected current or 0.." + std::to_string(static_cast<long>(shown) - 1) + ", got \"" + s + "\"");
  } else {
    w.selected_decision = d ? static_cast<int>(*d) : -1;
  }
  w.selected_candidate = -1;
}

void cmd_select_candidate(WorkbenchModel& w, ScriptArgs& a) {
  const std::string s = a.word();
  if (!need_session(w, a)) return;
  const int d = w.shown_decision();
  const auto& decisions = w.session()->decisions();
  const auto* e = d >= 0 && decisions[static_cast<std::size_t>(d)].explanation ? &*decisions[static_cast<std::size_t>(d)].explanation : nullptr;
  if (s == "none") {
    w.selected_candidate = -1;
  } else if (e == nullptr) {
    a.fail("select-candidate: the shown decision has no candidates (no policy, or no decision yet)");
  } else if (const auto c = e->candidates.empty() ? std::nullopt : index_in(s, e->candidates.size() - 1)) {
    w.selected_candidate = static_cast<int>(*c);
  } else {
    a.fail("select-candidate: expected none or 0.." + std::to_string(e->candidates.size() - 1) + ", got \"" + s + "\"");
  }
}

void cmd_grid_step(WorkbenchModel& w, ScriptArgs& a) {
  const std::string s = a.word();
  if (!w.grid_episode()) {
    a.fail("grid-step needs a grid map and a policy");
    return;
  }
  const std::size_t last = w.grid_episode()->decisions();
  if (s == "next") {
    w.grid_step = std::min(w.grid_step + 1, last);
  } else if (s == "back") {
    w.grid_step = w.grid_step > 0 ? w.grid_step - 1 : 0;
  } else if (s == "end") {
    w.grid_step = last;
  } else if (const auto k = index_in(s, last)) {
    w.grid_step = *k;
  } else {
    a.fail("grid-step: expected 0.." + std::to_string(last) + ", next, back or end, got \"" + s + "\"");
  }
}

// ---- View ---------------------------------------------------------------------------------------------------

void cmd_layer(WorkbenchModel& w, ScriptArgs& a) {
  const std::string name = a.word();
  const bool on = a.on_off();
  MatchLayers& l = w.layers;
  bool* flag = name == "sensors" ? &l.sensors : name == "path" ? &l.path : name == "route" ? &l.route
               : name == "trails" ? &l.trails : name == "navmesh" ? &l.navmesh : nullptr;
  if (a.ok() && flag == nullptr) a.fail("layer: expected sensors, path, route, trails or navmesh, got \"" + name + "\"");
  if (a.ok()) *flag = on;
}

void cmd_panel(WorkbenchModel& w, ScriptArgs& a) {
  const std::string name = a.word();
  const auto p = parse_panel(name);
  if (!p) a.fail("panel: expected map, match, plan, editor, training or live, got \"" + name + "\"");
  else w.panel = *p;
}

void cmd_help(WorkbenchModel& w, ScriptArgs& a) { w.help_open = a.on_off(); }

// ---- Editing ------------------------------------------------------------------------------------------------

/// After an edit: its failure, and the match follows the map.
void edited(WorkbenchModel& w, ScriptArgs& a, const EditResult& r) {
  if (!r.ok) a.fail(r.message);
  w.sync();
}

Vec2 xy(ScriptArgs& a) {
  const double x = a.number();
  const double y = a.number();
  return {x, y};
}

Cell cell(ScriptArgs& a) {
  const int x = a.integer();
  const int y = a.integer();
  return {x, y};
}

void cmd_edit_move(WorkbenchModel& w, ScriptArgs& a) {
  const std::string id = a.word();
  const Vec2 p = xy(a);
  if (a.ok()) edited(w, a, w.editor().move_element(id, p));
}

void cmd_edit_add(WorkbenchModel& w, ScriptArgs& a) {
  const std::string type = a.word();
  const std::string team = a.word();
  const Vec2 p = xy(a);
  const auto t = parse_element_type(type);
  const auto tm = parse_team(team);
  if (a.ok() && !t) a.fail("edit add: unknown element type \"" + type + "\"");
  if (a.ok() && !tm) a.fail("edit add: expected yellow, green or common, got \"" + team + "\"");
  if (a.ok()) edited(w, a, w.editor().add_element(*t, *tm, p));
}

void cmd_edit_delete(WorkbenchModel& w, ScriptArgs& a) { edited(w, a, w.editor().delete_element(a.word())); }

void cmd_edit_mirror(WorkbenchModel& w, ScriptArgs& a) {
  const std::string name = a.word();
  const EditResult r = w.editor().mirror_to_other_team(name);
  if (r.ok) w.report(false, "mirrored " + name + " to " + r.created);
  edited(w, a, r);
}

void cmd_edit_obstacle_move(WorkbenchModel& w, ScriptArgs& a) {
  const std::string name = a.word();
  const Vec2 p = xy(a);
  if (a.ok()) edited(w, a, w.editor().move_obstacle(name, p));
}

void cmd_edit_zone_move(WorkbenchModel& w, ScriptArgs& a) {
  const std::string name = a.word();
  const Vec2 p = xy(a);
  if (a.ok()) edited(w, a, w.editor().move_zone(name, p));
}

/// A rectangle's centre, width and height (obstacle-add, zone-add) [Units: mm].
struct Box {
  Vec2 centre;
  Vec2 size;
};
Box box(ScriptArgs& a) {
  const Vec2 c = xy(a);
  const double width = a.number();
  const double height = a.number();
  return {c, {width, height}};
}

void cmd_edit_obstacle_add(WorkbenchModel& w, ScriptArgs& a) {
  const Box b = box(a);
  if (a.ok()) edited(w, a, w.editor().add_obstacle(b.centre, b.size));
}

void cmd_edit_zone_add(WorkbenchModel& w, ScriptArgs& a) {
  const std::string r = a.word();
  const std::string t = a.word();
  const auto role = parse_zone_role(r);
  const auto team = parse_team(t);
  if (a.ok() && !role) a.fail("edit zone-add: unknown zone role \"" + r + "\"");
  if (a.ok() && !team) a.fail("edit zone-add: expected yellow, green or common, got \"" + t + "\"");
  const Box b = box(a);
  if (a.ok()) edited(w, a, w.editor().add_zone(*role, *team, b.centre, b.size));
}

void cmd_edit_zone_delete(WorkbenchModel& w, ScriptArgs& a) { edited(w, a, w.editor().delete_zone(a.word())); }

void cmd_edit_obstacle_delete(WorkbenchModel& w, ScriptArgs& a) { edited(w, a, w.editor().delete_obstacle(a.word())); }

/// A position and an optional heading (theta in rad, 0 when left out).
Pose pose(ScriptArgs& a) {
  const Vec2 p = xy(a);
  const double theta = a.empty() ? 0.0 : a.number();
  return {p, theta};
}

void cmd_edit_start(WorkbenchModel& w, ScriptArgs& a) {
  const std::string robot = a.word();
  const Pose p = pose(a);
  if (a.ok()) edited(w, a, w.editor().set_robot_start(robot, p));
}

void cmd_edit_opponent(WorkbenchModel& w, ScriptArgs& a) {
  const Pose p = pose(a);
  if (a.ok()) edited(w, a, w.editor().set_opponent_start(p));
}

void cmd_edit_behaviour(WorkbenchModel& w, ScriptArgs& a) {
  const std::string b = a.word();
  if (b != "static" && b != "patrol") a.fail("edit behaviour: expected static or patrol, got \"" + b + "\"");
  else edited(w, a, w.editor().set_opponent_behaviour(b == "patrol" ? OpponentBehaviour::Patrol : OpponentBehaviour::Static));
}

void cmd_edit_waypoint_add(WorkbenchModel& w, ScriptArgs& a) {
  const Vec2 p = xy(a);
  const std::optional<int> at = a.empty() ? std::nullopt : std::optional<int>(a.integer());
  if (a.ok()) edited(w, a, w.editor().add_waypoint(p, at));
}

void cmd_edit_waypoint_move(WorkbenchModel& w, ScriptArgs& a) {
  const int i = a.integer();
  const Vec2 p = xy(a);
  if (a.ok()) edited(w, a, w.editor().move_waypoint(i, p));
}

void cmd_edit_waypoint_delete(WorkbenchModel& w, ScriptArgs& a) {
  const int i = a.integer();
  if (a.ok()) edited(w, a, w.editor().delete_waypoint(i));
}

void cmd_edit_cell(WorkbenchModel& w, ScriptArgs& a) {
  const Cell c = cell(a);
  const std::string kind = a.word();
  const auto k = parse_cell_kind(kind);
  if (a.ok() && !k) a.fail("edit cell: expected free, blocked, box or stand, got \"" + kind + "\"");
  if (a.ok()) edited(w, a, w.editor().paint_cell(c, *k));
}

void cmd_edit_start_cell(WorkbenchModel& w, ScriptArgs& a) {
  const Cell c = cell(a);
  if (a.ok()) edited(w, a, w.editor().set_start_cell(c));
}

void cmd_edit_grid_opponent(WorkbenchModel& w, ScriptArgs& a) {
  const Cell c = cell(a);
  if (a.ok()) edited(w, a, w.editor().set_grid_opponent(c));
}

/// select NAME (element, obstacle, zone or robot id) | opponent | waypoint I | none
void cmd_select(WorkbenchModel& w, ScriptArgs& a) {
  const std::string what = a.word();
  const Map& map = w.editor().map();
  if (what == "none") {
    w.selection.reset();
  } else if (what == "opponent" || what == "waypoint") {
    const int index = what == "waypoint" ? a.integer() : -1;
    if (a.ok() && !map.opponent) a.fail("select: the map has no opponent");
    if (a.ok() && what == "waypoint" && (index < 0 || static_cast<std::size_t>(index) >= map.opponent->waypoints_mm.size())) {
      a.fail("select: no waypoint " + std::to_string(index));
    }
    if (a.ok()) {
      const bool opponent = what == "opponent";
      w.selection = PickHit{opponent ? PickKind::Opponent : PickKind::Waypoint, opponent ? map.opponent->name : std::string(), index, {}};
    }
  } else {
    std::optional<PickHit> hit;
    if (map.find_element(what).index < map.elements.size()) hit = PickHit{PickKind::Element, what, -1, {}};
    for (const Obstacle& o : map.obstacles) {
      if (!hit && o.name == what) hit = PickHit{PickKind::Obstacle, what, -1, {}};
    }
    for (const Zone& z : map.zones) {
      if (!hit && z.name == what) hit = PickHit{PickKind::Zone, what, -1, {}};
    }
    for (const RobotSpec& r : map.robots) {
      if (!hit && r.name == what) hit = PickHit{PickKind::RobotStart, what, -1, {}};
    }
    if (!hit) a.fail("select: nothing called \"" + what + "\" on the map");
    w.selection = hit;
  }
}

void cmd_snap(WorkbenchModel& w, ScriptArgs& a) {
  const double mm = a.number();
  if (a.ok()) w.editor().set_snap_step_mm(mm);
}

void history(WorkbenchModel& w, ScriptArgs& a, bool undo) {
  const int n = a.integer_or(1);
  for (int i = 0; a.ok() && i < n; ++i) {
    if (!(undo ? w.editor().undo() : w.editor().redo())) a.fail("nothing to " + a.command());
  }
  w.sync();
}
void cmd_undo(WorkbenchModel& w, ScriptArgs& a) { history(w, a, true); }
void cmd_redo(WorkbenchModel& w, ScriptArgs& a) { history(w, a, false); }

void cmd_save(WorkbenchModel& w, ScriptArgs& a) {
  const EditResult r = a.empty() ? w.editor().save() : w.editor().save_as(a.word());
  if (!r.ok) a.fail(r.message);
}

// ---- Training -----------------------------------------------------------------------------------------------

/// One `key=value` option of train into `spec`; false when the key or value is not one of train's.
bool train_option(ScriptArgs& a, const std::string& key, const std::string& value, TrainingSpec& spec) {
  char* end = nullptr;
  const long n = std::strtol(value.c_str(), &end, 10);
  const bool whole = !value.empty() && *end == '\0';
  std::string error;
  if (key == "episodes" && whole && n >= 1 && n <= 100000000) {
    spec.config.episodes = static_cast<int>(n);
  } else if (key == "runs" && whole && n >= 1 && n <= 64) {
    spec.runs = static_cast<int>(n);
  } else if (key == "seed" && whole && n >= 0) {
    spec.config.seed = static_cast<std::uint64_t>(n);
  } else if (key == "features") {
    const auto f = learn::parse_feature_set(value, error);
    if (f) spec.config.features = *f;
    else a.fail("train: features: " + error);
  } else if (key == "weights" && (value == "single" || value == "per-action")) {
    spec.config.weights = value == "single" ? learn::WeightsMode::Single : learn::WeightsMode::PerAction;
  } else if (key == "params" && learn::find_params_preset(value)) {
    spec.config.params = *learn::find_params_preset(value);
    spec.config.params_name = value;
  } else {
    return false;
  }
  return true;
}

/// train MAP... [episodes=N] [runs=R] [seed=S] [features=F] [weights=single|per-action] [params=P]
void cmd_train(WorkbenchModel& w, ScriptArgs& a) {
  TrainingSpec spec;
  std::string unused;
  spec.config.features = *learn::parse_feature_set("ActionStates+Time+StaticThreat", unused);
  spec.config.params = *learn::find_params_preset("tuned");
  spec.config.params_name = "tuned";
  spec.config.weights = learn::WeightsMode::PerAction;
  spec.config.episodes = 3000;
  spec.runs = 4;
  spec.threads = 2;
  while (a.ok() && !a.empty()) {
    const std::string s = a.word();
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos) {
      spec.map_paths.push_back(s);
    } else if (!train_option(a, s.substr(0, eq), s.substr(eq + 1), spec)) {
      a.fail("train: bad option \"" + s + "\" (episodes=1.., runs=1..64, seed=0.., features=..., weights=single|per-action, params=normal|multi|initial|tuned)");
    }
  }
  if (a.ok() && spec.map_paths.empty()) a.fail("train: needs at least one grid map file");
  if (a.ok() && !w.start_training(std::move(spec))) fail_with_report(w, a);
}

void cmd_wait_training(WorkbenchModel& w, ScriptArgs& a) {
  if (!w.training()) {
    a.fail("wait-training: no training was started");
    return;
  }
  w.training()->wait();
  const JobSnapshot snap = w.training()->snapshot();
  if (snap.state == JobState::Failed) a.fail("training failed: " + snap.message);
}

void cmd_cancel_training(WorkbenchModel& w, ScriptArgs&) {
  if (w.training()) w.training()->cancel();
}

void cmd_save_policy(WorkbenchModel& w, ScriptArgs& a) {
  if (!w.save_best_policy(a.word())) fail_with_report(w, a);
}

/// evaluate POLICY... on MAP...
void cmd_evaluate(WorkbenchModel& w, ScriptArgs& a) {
  std::vector<std::string> policies;
  std::vector<std::string> maps;
  bool on = false;
  while (!a.empty()) {
    const std::string s = a.word();
    if (s == "on") on = true;
    else (on ? maps : policies).push_back(s);
  }
  if (!on) a.fail("evaluate: expected POLICY... on MAP...");
  if (a.ok() && !w.evaluate(policies, maps)) fail_with_report(w, a);
}

// ---- Live and replay ----------------------------------------------------------------------------------------

void cmd_connect(WorkbenchModel& w, ScriptArgs& a) {
  if (!w.connect_live(a.word())) fail_with_report(w, a);
}

void cmd_disconnect(WorkbenchModel& w, ScriptArgs&) { w.disconnect_live(); }

void cmd_record(WorkbenchModel& w, ScriptArgs& a) {
  const std::string path = a.word();
  if (!w.live()) a.fail("record: not connected (connect ENDPOINT first)");
  else if (path == "off") w.live()->stop_recording();
  else if (!w.live()->start_recording(path, "script")) a.fail(w.live()->error());
}

/// The live view, or none with a message naming the command.
LiveView* need_live(WorkbenchModel& w, ScriptArgs& a) {
  if (a.ok() && !w.live()) a.fail(a.command() + ": not connected (connect ENDPOINT first)");
  return a.ok() ? w.live() : nullptr;
}

void cmd_live_wait(WorkbenchModel& w, ScriptArgs& a) {
  const int n = a.integer();
  LiveView* live = need_live(w, a);
  if (live == nullptr) return;
  // Polls the link as the window's frames would, until n valid messages came or kLiveWaitS passed.
  constexpr double kLiveWaitS = 20.0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(kLiveWaitS);
  while (live->state().counters().valid < static_cast<std::uint64_t>(std::max(0, n))) {
    if (std::chrono::steady_clock::now() > end) {
      a.fail("live-wait: " + std::to_string(live->state().counters().valid) + " of " + std::to_string(n) +
             " messages arrived in " + std::to_string(static_cast<int>(kLiveWaitS)) + " s");
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    w.update_live(0.0);
  }
}

void cmd_live_signals(WorkbenchModel& w, ScriptArgs& a) {
  const std::string names = a.word();
  LiveView* live = need_live(w, a);
  std::string error;
  if (live != nullptr && !live->set_signals(names, error)) a.fail("live-signals: " + error);
}

/// live-csv and replay-csv: the chosen `signals` as CSV into `path`; `chooser` is the command that chooses them.
void write_signals_csv(ScriptArgs& a, const std::string& path, const std::vector<telemetry::SignalSeries>& signals,
                       const std::string& chooser) {
  if (signals.empty()) {
    a.fail(a.command() + ": no signals chosen (" + chooser + " NAME,... first)");
    return;
  }
  const WriteResult wr = write_file_atomically(path, telemetry::signals_csv(signals));
  if (!wr.ok) a.fail(a.command() + ": " + wr.error);
}

void cmd_live_csv(WorkbenchModel& w, ScriptArgs& a) {
  const std::string path = a.word();
  if (LiveView* live = need_live(w, a)) write_signals_csv(a, path, live->signals(), "live-signals");
}

void cmd_replay(WorkbenchModel& w, ScriptArgs& a) {
  if (!w.open_replay(a.word())) fail_with_report(w, a);
}

/// The open replay, or none with a message naming the command.
ReplaySession* need_replay(WorkbenchModel& w, ScriptArgs& a) {
  if (a.ok() && !w.replay()) a.fail(a.command() + ": no recording open (replay FILE first)");
  return a.ok() ? w.replay() : nullptr;
}

void cmd_replay_seek(WorkbenchModel& w, ScriptArgs& a) {
  const double t = a.number();
  if (ReplaySession* r = need_replay(w, a)) r->seek(r->start_s() + t);
}

void cmd_replay_event(WorkbenchModel& w, ScriptArgs& a) {
  const int i = a.integer();
  ReplaySession* r = need_replay(w, a);
  if (r != nullptr && (i < 0 || !r->seek_event(static_cast<std::size_t>(i)))) {
    a.fail("replay-event: expected an event index in 0.." + std::to_string(static_cast<long>(r->events().size()) - 1) + ", got " +
           std::to_string(i));
  }
}

void cmd_replay_signals(WorkbenchModel& w, ScriptArgs& a) {
  const std::string names = a.word();
  ReplaySession* r = need_replay(w, a);
  std::string error;
  if (r != nullptr && !r->set_signals(names, error)) a.fail("replay-signals: " + error);
}

void cmd_replay_csv(WorkbenchModel& w, ScriptArgs& a) {
  const std::string path = a.word();
  if (ReplaySession* r = need_replay(w, a)) write_signals_csv(a, path, r->signals(), "replay-signals");
}

void cmd_replay_speed(WorkbenchModel& w, ScriptArgs& a) {
  const double v = a.number();
  if (ReplaySession* r = need_replay(w, a)) r->set_speed(v);
}

void cmd_replay_playing(WorkbenchModel& w, ScriptArgs& a) {
  const bool on = a.on_off();
  ReplaySession* r = need_replay(w, a);
  if (r != nullptr && on) r->play();
  else if (r != nullptr) r->pause();
}

void cmd_replay_view(WorkbenchModel& w, ScriptArgs& a) {
  const std::string first = a.word();
  ReplaySession* r = need_replay(w, a);
  if (r == nullptr) return;
  const double span = r->end_s() - r->start_s();
  if (first == "full" && a.empty()) {
    r->chart_view().reset();
    return;
  }
  char* end = nullptr;
  const double t0 = std::strtod(first.c_str(), &end);
  if (end == first.c_str() || *end != '\0' || !std::isfinite(t0)) {
    a.fail("replay-view: expected a start time in seconds or full, got \"" + first + "\"");
    return;
  }
  const double t1 = a.number();
  if (a.ok() && !(t1 > t0 && t0 < span && t1 > 0)) {
    a.fail("replay-view: expected 0 <= start < end, overlapping the replay's 0.." + std::to_string(span) + " s, got " + first + " " +
           std::to_string(t1));
  }
  if (a.ok()) r->chart_view().set(t0, t1, 0.0, span);
}

void cmd_board(WorkbenchModel& w, ScriptArgs& a) {
  using Mode = WorkbenchModel::BoardMode;
  const std::string s = a.word();
  if (s == "match") w.board_mode = Mode::Match;
  else if (s == "live" && w.live()) w.board_mode = Mode::Live;
  else if (s == "replay" && w.replay()) w.board_mode = Mode::Replay;
  else a.fail("board: expected match, live (when connected) or replay (with a recording), got \"" + s + "\"");
}

// ---- Teleop -------------------------------------------------------------------------------------------------
// A script waits for the robot (the window never does: it only updates the session once per frame).

TeleopSession* need_teleop(WorkbenchModel& w, ScriptArgs& a) {
  if (a.ok() && !w.teleop()) a.fail(a.command() + ": not connected (teleop-connect ENDPOINT first)");
  return a.ok() ? w.teleop() : nullptr;
}

/// Updates the session every 5 ms for `seconds` with `input` held, then with nothing held (a dead-man let go
/// stops the robot) until nothing is queued or waits for a reply, at most `settle_s` more.
void run_teleop(WorkbenchModel& w, const telemetry::TeleopInput& input, double seconds, double settle_s = 1.0) {
  const auto tick = [&] {
    w.update_teleop();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  };
  for (const double until = WorkbenchModel::teleop_clock_s() + seconds; WorkbenchModel::teleop_clock_s() < until;) {
    w.teleop()->set_input(input);
    tick();
  }
  const double settled = WorkbenchModel::teleop_clock_s() + settle_s;
  do {
    tick();
  } while (!w.teleop()->idle() && WorkbenchModel::teleop_clock_s() < settled);
}

/// A number in [lo, hi] ("FORWARD: expected a number in -1..1, got 2").
double number_in(ScriptArgs& a, const std::string& what, double lo, double hi) {
  const double v = a.number();
  if (a.ok() && (v < lo || v > hi)) {
    std::ostringstream e;
    e << what << ": expected a number in " << lo << ".." << hi << ", got " << v;
    a.fail(e.str());
  }
  return v;
}

void cmd_teleop_connect(WorkbenchModel& w, ScriptArgs& a) {
  if (!w.connect_teleop(a.word())) {
    fail_with_report(w, a);
    return;
  }
  // The script goes on once the robot answered, or fails when it did not within the connect timeout.
  while (w.teleop()->phase() == TeleopSession::Phase::Connecting) {
    w.update_teleop();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (w.teleop()->phase() != TeleopSession::Phase::Connected) {
    a.fail("teleop-connect: " + w.teleop()->status_line());
    w.disconnect_teleop();
  }
}

void cmd_teleop_hold(WorkbenchModel& w, ScriptArgs& a) {
  telemetry::TeleopInput input;
  input.forward = number_in(a, "FORWARD", -1.0, 1.0);
  input.turn = number_in(a, "TURN", -1.0, 1.0);
  const double seconds = number_in(a, "SECONDS", 0.0, kMaxTeleopHoldSeconds);
  input.deadman = true;
  TeleopSession* t = need_teleop(w, a);
  if (t == nullptr) return;
  w.update_teleop();
  if (const std::string why = t->not_driving_reason(); !why.empty()) {
    a.fail("teleop-hold: not driving: " + why);
    return;
  }
  run_teleop(w, input, seconds);
  if (!t->robot_message().empty()) a.fail("teleop-hold: " + t->robot_message());
}

void cmd_teleop_estop(WorkbenchModel& w, ScriptArgs& a) {
  if (TeleopSession* t = need_teleop(w, a)) {
    t->estop();
    run_teleop(w, {}, 0.0);
  }
}

void cmd_teleop_reset(WorkbenchModel& w, ScriptArgs& a) {
  if (TeleopSession* t = need_teleop(w, a)) t->reset_estop();
}

void cmd_teleop_actuator(WorkbenchModel& w, ScriptArgs& a) {
  const std::string name = a.word();
  const double angle = number_in(a, "ANGLE_RAD", -100.0, 100.0);
  TeleopSession* t = need_teleop(w, a);
  if (t == nullptr) return;
  if (const std::string error = t->set_actuator(name, angle); !error.empty()) {
    a.fail("teleop-actuator: " + error);
    return;
  }
  run_teleop(w, {}, 0.0);
  if (!t->robot_message().empty()) a.fail("teleop-actuator: " + t->robot_message());
}

void cmd_teleop_disconnect(WorkbenchModel& w, ScriptArgs&) { w.disconnect_teleop(); }

// ---- The table ----------------------------------------------------------------------------------------------

constexpr int kAny = ScriptCommand::kAnyCount;
constexpr std::string_view kFiles = "Map and policy";
constexpr std::string_view kMatch = "The match";
constexpr std::string_view kPlan = "Plan and grid";
constexpr std::string_view kView = "View";
constexpr std::string_view kEdit = "Editing";
constexpr std::string_view kTraining = "Training";
constexpr std::string_view kLive = "Live and replay";
constexpr std::string_view kTeleop = "Teleop";

std::vector<ScriptCommand> make_table() {
  return {
      {"map", kFiles, "FILE", "open a map (the editor and the match switch to it)", {"map file"}, 1, 1, cmd_map},
      {"policy", kFiles, "FILE|none", "the policy our robot (and the rival) plans with; none: A* goal by goal",
       {"policy file (or none)"}, 1, 1, cmd_policy},
      {"strategy", kFiles, "auto|policy|astar|admissible|plan FILE", "how our robot plans (plan: a plan file of eurosim solve -o)",
       {"strategy (policy, astar, admissible, plan FILE)", "plan file"}, 1, 2, cmd_strategy},
      {"team", kFiles, "yellow|green", "our colour: the match restarts with the robots on the other sides",
       {"team (yellow or green)"}, 1, 1, cmd_team},

      {"seed", kMatch, "N", "start the match again with this seed", {"seed"}, 1, 1, cmd_seed},
      {"opponent", kMatch, "static|patrol|random|rival", "start the match again against this opponent",
       {"opponent (static, patrol, random, rival)"}, 1, 1, cmd_opponent},
      {"restart", kMatch, "", "start the match again", {}, 0, 0, cmd_restart},
      {"play", kMatch, "T", "show the match at T seconds (simulating up to it)", {"time in seconds"}, 1, 1, cmd_seek},
      {"seek", kMatch, "T", "the same as play T", {"time in seconds"}, 1, 1, cmd_seek},
      {"step", kMatch, "[N]", "N ticks forward (1 when left out)", {"tick count"}, 0, 1, cmd_step},
      {"back", kMatch, "[N]", "N ticks back", {"tick count"}, 0, 1, cmd_back},
      {"next-decision", kMatch, "", "forward to the next plan", {}, 0, 0, cmd_next_decision},
      {"end", kMatch, "", "to the end of the match", {}, 0, 0, cmd_end},
      {"playing", kMatch, "on|off", "play or pause", {"state"}, 1, 1, cmd_playing},
      {"speed", kMatch, "X|max", "playback speed: 0.1x to 100x, or as fast as possible", {"speed (0.1 to 100, or max)"}, 1, 1, cmd_speed},

      {"select-decision", kPlan, "I|current", "the decision the plan stepper shows (current: the one being carried out)",
       {"decision index (or current)"}, 1, 1, cmd_select_decision},
      {"select-candidate", kPlan, "I|none", "the candidate whose path is previewed on the board",
       {"candidate index (or none)"}, 1, 1, cmd_select_candidate},
      {"grid-step", kPlan, "K|next|back|end", "grid maps: the greedy episode's decision shown",
       {"decision (a number, next, back or end)"}, 1, 1, cmd_grid_step},

      {"layer", kView, "sensors|path|route|trails|navmesh on|off", "a board layer on or off",
       {"layer (sensors, path, route, trails, navmesh)", "state"}, 2, 2, cmd_layer},
      {"panel", kView, "map|match|plan|editor|training|live", "the side panel's tab",
       {"panel (map, match, plan, editor, training, live)"}, 1, 1, cmd_panel},
      {"help", kView, "on|off", "the help overlay", {"state"}, 1, 1, cmd_help},

      {"edit move", kEdit, "ID X Y", "move an element (mm)", {"element id", "x", "y"}, 3, 3, cmd_edit_move},
      {"edit add", kEdit, "TYPE TEAM X Y", "add an element of a type (stand, cup, ...) and team (yellow, green, common)",
       {"element type", "team", "x", "y"}, 4, 4, cmd_edit_add},
      {"edit delete", kEdit, "ID", "delete an element", {"element id"}, 1, 1, cmd_edit_delete},
      {"edit mirror", kEdit, "NAME", "mirror an element or zone to the other team (x -> 3000 - x, the other colour)",
       {"element or zone name"}, 1, 1, cmd_edit_mirror},
      {"edit obstacle-add", kEdit, "X Y W H", "add a rectangular obstacle (centre, width, height)",
       {"x", "y", "width in mm", "height in mm"}, 4, 4, cmd_edit_obstacle_add},
      {"edit obstacle-move", kEdit, "NAME X Y", "move an obstacle by the centre of its bounds", {"name", "x", "y"}, 3, 3, cmd_edit_obstacle_move},
      {"edit obstacle-delete", kEdit, "NAME", "delete an obstacle", {"obstacle name"}, 1, 1, cmd_edit_obstacle_delete},
      {"edit zone-add", kEdit, "ROLE TEAM X Y W H", "add a rectangular zone (roles as in map files: starting_area, ...)",
       {"zone role", "team", "x", "y", "width in mm", "height in mm"}, 6, 6, cmd_edit_zone_add},
      {"edit zone-move", kEdit, "NAME X Y", "move a zone by the centre of its bounds", {"name", "x", "y"}, 3, 3, cmd_edit_zone_move},
      {"edit zone-delete", kEdit, "NAME", "delete a zone", {"zone name"}, 1, 1, cmd_edit_zone_delete},
      {"edit start", kEdit, "ROBOT X Y [THETA]", "a robot's start (theta in rad, 0 when left out)",
       {"robot id", "x", "y", "theta in rad"}, 3, 4, cmd_edit_start},
      {"edit opponent", kEdit, "X Y [THETA]", "the opponent's start", {"x", "y", "theta in rad"}, 2, 3, cmd_edit_opponent},
      {"edit behaviour", kEdit, "static|patrol", "the opponent's behaviour", {"behaviour (static, patrol)"}, 1, 1, cmd_edit_behaviour},
      {"edit waypoint-add", kEdit, "X Y [I]", "add a patrol waypoint (at index I, else at the end)", {"x", "y", "index"}, 2, 3, cmd_edit_waypoint_add},
      {"edit waypoint-move", kEdit, "I X Y", "move a patrol waypoint", {"waypoint index", "x", "y"}, 3, 3, cmd_edit_waypoint_move},
      {"edit waypoint-delete", kEdit, "I", "delete a patrol waypoint", {"waypoint index"}, 1, 1, cmd_edit_waypoint_delete},
      {"edit cell", kEdit, "X Y free|blocked|box|stand", "grid maps: paint a cell",
       {"cell x", "cell y", "cell kind (free, blocked, box, stand)"}, 3, 3, cmd_edit_cell},
      {"edit start-cell", kEdit, "X Y", "grid maps: the robot's start cell", {"cell x", "cell y"}, 2, 2, cmd_edit_start_cell},
      {"edit grid-opponent", kEdit, "X Y", "grid maps: the opponent's cell", {"cell x", "cell y"}, 2, 2, cmd_edit_grid_opponent},
      {"select", kEdit, "ID|opponent|waypoint I|none", "the editor's selection (highlighted on the board)",
       {"what to select (an id, opponent, waypoint I or none)", "waypoint index"}, 1, 2, cmd_select},
      {"snap", kEdit, "MM", "the editor's snapping step", {"snap step in mm"}, 1, 1, cmd_snap},
      {"undo", kEdit, "[N]", "undo N edits (1 when left out)", {"step count"}, 0, 1, cmd_undo},
      {"redo", kEdit, "[N]", "redo N edits", {"step count"}, 0, 1, cmd_redo},
      {"save", kEdit, "[PATH]", "save the map (atomic), or save it as PATH", {"path"}, 0, 1, cmd_save},

      {"train", kTraining, "MAP... [episodes=N] [runs=R] [seed=S] [features=F] [weights=single|per-action] [params=P]",
       "start training on grid maps in the background", {"map or option"}, 0, kAny, cmd_train},
      {"wait-training", kTraining, "", "wait for the training (fails if the job failed)", {}, 0, 0, cmd_wait_training},
      {"cancel-training", kTraining, "", "stop the training", {}, 0, 0, cmd_cancel_training},
      {"save-policy", kTraining, "PATH", "save the finished training's best run", {"policy file"}, 1, 1, cmd_save_policy},
      {"evaluate", kTraining, "POLICY... on MAP...", "greedy play of each policy on each grid map beside the optimum",
       {"file"}, 0, kAny, cmd_evaluate},

      {"connect", kLive, "ENDPOINT", "watch a robot live (tcp://127.0.0.1:5556) on the current field map",
       {"endpoint (tcp://127.0.0.1:5556)"}, 1, 1, cmd_connect},
      {"disconnect", kLive, "", "stop watching the live robot", {}, 0, 0, cmd_disconnect},
      {"record", kLive, "FILE|off", "record the live telemetry into FILE, or stop recording",
       {"recording file (or off)"}, 1, 1, cmd_record},
      {"live-wait", kLive, "N", "poll the live link until N valid messages have arrived (at most 20 s; for scripts)",
       {"message count"}, 1, 1, cmd_live_wait},
      {"live-signals", kLive, "NAME,...|none",
       "plot these signals of the live link over time (as replay-signals; the ghost drift is ghost[ROBOT].drift_mm and .drift_deg)",
       {"signal names"}, 1, 1, cmd_live_signals},
      {"live-csv", kLive, "PATH", "write the live link's plotted signals over its history as CSV (atomically)", {"CSV file"},
       1, 1, cmd_live_csv},
      {"replay", kLive, "FILE", "open a recording (eurosim live --record) or match record for replay",
       {"recording or match record file"}, 1, 1, cmd_replay},
      {"replay-seek", kLive, "T", "the replay at T seconds from its start", {"time in seconds"}, 1, 1, cmd_replay_seek},
      {"replay-event", kLive, "I", "the replay at its event I (0: the first; the event list's order)", {"event index"}, 1, 1,
       cmd_replay_event},
      {"replay-speed", kLive, "X", "the replay's speed", {"speed"}, 1, 1, cmd_replay_speed},
      {"replay-playing", kLive, "on|off", "play or pause the replay", {"state"}, 1, 1, cmd_replay_playing},
      {"replay-view", kLive, "T0 T1|full", "the replay's charts show T0..T1 seconds from its start (as zoomed with the wheel), or all of it",
       {"start in seconds (or full)", "end in seconds"}, 1, 2, cmd_replay_view},
      {"replay-signals", kLive, "NAME,...|none",
       "plot these signals of the replay over time (TOPIC.FIELD or TOPIC[ROBOT].FIELD; eurosim replay FILE --signals lists them)",
       {"signal names"}, 1, 1, cmd_replay_signals},
      {"replay-csv", kLive, "PATH", "write the plotted signals as CSV (atomically)", {"CSV file"}, 1, 1, cmd_replay_csv},
      {"board", kLive, "match|live|replay", "what the board shows: the match, the live robot or the replay",
       {"board mode (match, live, replay)"}, 1, 1, cmd_board},

      {"teleop-connect", kTeleop, "ENDPOINT",
       "drive the robot at this MotorController endpoint by hand (waits until it answers; fails after the connect timeout)",
       {"endpoint (tcp://127.0.0.1:5557)"}, 1, 1, cmd_teleop_connect},
      {"teleop-hold", kTeleop, "FORWARD TURN SECONDS",
       "hold the dead-man for SECONDS (at most 60) with FORWARD and TURN in -1..1, then let go (the robot stops)",
       {"FORWARD", "TURN", "SECONDS"}, 3, 3, cmd_teleop_hold},
      {"teleop-estop", kTeleop, "", "emergency stop: the robot stops, latched until teleop-reset", {}, 0, 0, cmd_teleop_estop},
      {"teleop-reset", kTeleop, "", "clear a latched emergency stop", {}, 0, 0, cmd_teleop_reset},
      {"teleop-actuator", kTeleop, "NAME ANGLE_RAD", "set an actuator of the robot", {"actuator name", "ANGLE_RAD"}, 2, 2,
       cmd_teleop_actuator},
      {"teleop-disconnect", kTeleop, "", "stop driving by hand (a moving robot gets a stop)", {}, 0, 0, cmd_teleop_disconnect},
  };
}

const ScriptCommand* find_command(std::string_view name) {
  const std::vector<ScriptCommand>& table = script_commands();
  const auto it = std::find_if(table.begin(), table.end(), [&](const ScriptCommand& c) { return c.name == name; });
  return it == table.end() ? nullptr : &*it;
}

/// True when `word` starts two-word commands ("edit").
bool is_prefix(const std::string& word) {
  const std::vector<ScriptCommand>& table = script_commands();
  return std::any_of(table.begin(), table.end(), [&](const ScriptCommand& c) {
    return c.name.size() > word.size() && c.name.substr(0, word.size()) == word && c.name[word.size()] == ' ';
  });
}

}  // namespace

const std::vector<ScriptCommand>& script_commands() {
  static const std::vector<ScriptCommand> table = make_table();
  return table;
}

std::string run_script_command(WorkbenchModel& model, const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty()) return {};
  // 1. The command: its first word, or the first two for a group of subcommands ("edit move").
  const ScriptCommand* c = find_command(words[0]);
  std::size_t name_words = 1;
  if (c == nullptr) {
    const std::string& group = words[0];
    if (!is_prefix(group)) return "unknown command \"" + group + "\"";
    if (words.size() < 2) return "missing " + group + " command";
    c = find_command(group + " " + words[1]);
    if (c == nullptr) return group + ": unknown " + group + " command \"" + words[1] + "\"";
    name_words = 2;
  }
  // 2. Its argument count, as the table gives it (the handler checks the values).
  const std::size_t count = words.size() - name_words;
  if (count < static_cast<std::size_t>(c->min_args)) return "missing " + std::string(c->args[count]);
  if (c->max_args != ScriptCommand::kAnyCount && count > static_cast<std::size_t>(c->max_args)) {
    return "unexpected \"" + words[name_words + static_cast<std::size_t>(c->max_args)] + "\" after the command";
  }
  // 3. The handler.
  ScriptArgs args(std::move(words), name_words, *c);
  c->handler(model, args);
  return args.finish();
}

std::string script_help() {
  constexpr std::size_t kColumn = 44;  // where the help starts; longer commands put it on the next line
  std::ostringstream out;
  out << "Script commands (eurosim gui --script FILE: one per line, # starts a comment; see docs/workbench.md)\n";
  std::string_view group;
  for (const ScriptCommand& c : script_commands()) {
    if (c.group != group) {
      group = c.group;
      out << "\n" << group << ":\n";
    }
    std::string usage = "  " + std::string(c.name);
    if (!c.synopsis.empty()) usage += " " + std::string(c.synopsis);
    out << usage;
    if (usage.size() + 2 > kColumn) out << "\n" << std::string(kColumn, ' ');
    else out << std::string(kColumn - usage.size(), ' ');
    out << c.help << "\n";
  }
  return out.str();
}

}  // namespace eurosim::workbench
