#include "workbench/WorkbenchModel.h"

#include "core/world/TeamFrame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/field/FieldModel.h"
#include "core/field/PlanFile.h"
#include "core/goap/FieldPolicyRater.h"
#include "core/world/MapFile.h"
#include "core/world/TeamFrame.h"
#include "workbench/ScriptCommands.h"

namespace eurosim::workbench {
namespace {

constexpr Panel kPanels[] = {Panel::Map, Panel::Match, Panel::Plan, Panel::Editor, Panel::Training, Panel::Live};

/// The bounding box of all of a zone's shapes, as a polygon.
Polygon bounds_polygon(const Zone& z) {
  Rect b = bounds(z.shapes.front());
  for (const Shape& s : z.shapes) {
    const Rect r = bounds(s);
    b = {{std::min(b.min.x, r.min.x), std::min(b.min.y, r.min.y)}, {std::max(b.max.x, r.max.x), std::max(b.max.y, r.max.y)}};
  }
  return outline(Shape{b});
}

}  // namespace

const char* to_string(Panel p) {
  switch (p) {
    case Panel::Map: return "map";
    case Panel::Match: return "match";
    case Panel::Plan: return "plan";
    case Panel::Editor: return "editor";
    case Panel::Training: return "training";
    case Panel::Live: return "live";
  }
  return "?";
}

std::optional<Panel> parse_panel(const std::string& name) {
  for (Panel p : kPanels) {
    if (name == to_string(p)) return p;
  }
  return std::nullopt;
}

WorkbenchModel::WorkbenchModel(Map map, std::string path, std::string policy_path) {
  editor_.reset(std::move(map), std::move(path));
  if (!policy_path.empty()) load_policy(policy_path);
  sync();
}

WorkbenchModel::~WorkbenchModel() = default;

void WorkbenchModel::report(bool error, std::string text) { messages_.push_back({error, std::move(text)}); }

match::MatchConfig WorkbenchModel::base_config() const {
  match::MatchConfig c = session_ ? session_->config() : match::MatchConfig{};
  // A policy rates the actions of its own world only: a field policy the match's, a grid policy the grid's.
  const bool field_policy = policy_ && goap::field_policy_problem(policy_->features, policy_->q).empty();
  c.policy = field_policy ? match::PolicyRef{&policy_->q, policy_->features} : match::PolicyRef{};
  c.strategy = strategy_;
  c.plan = plan_;
  if (!session_ && match_map_.opponent && match_map_.opponent->behaviour == OpponentBehaviour::Patrol) {
    c.opponent = match::OpponentKind::Patrol;
  }
  return c;
}

void WorkbenchModel::start_session(const match::MatchConfig& config) {
  selected_decision = -1;
  selected_candidate = -1;
  if (match_map_.kind != MapKind::Field) {
    session_.reset();
    grid_episode_ = policy_ && !learn::is_field_set(policy_->features) ? std::make_unique<GridEpisode>(match_map_, *policy_)
                                                                          : nullptr;
    grid_step = 0;
    return;
  }
  grid_episode_.reset();
  if (session_) {
    session_->restart(config);
  } else {
    std::optional<Mirror> table;
    if (mirrored_) table = Mirror{table_map_.field.width_mm};
    session_ = std::make_unique<MatchSession>(match_map_, config, table);
  }
}

void WorkbenchModel::sync() {
  const std::string& text = editor_.text();
  if (text == match_text_) return;
  stale_ = !editor_.diagnostics().items().empty();
  if (stale_ && !match_text_.empty()) return;  // keep playing the last valid map
  valid_map_ = editor_.map();
  match_text_ = text;
  play_valid_map();
}

void WorkbenchModel::play_valid_map() {
  // The session refers to match_map_: drop it before the map changes under it.
  const match::MatchConfig config = base_config();
  session_.reset();
  table_map_ = valid_map_;
  if (team_ && table_map_.kind == MapKind::Field && !table_map_.robots.empty() && table_map_.robots[0].team != *team_) {
    std::string error;
    if (std::optional<Map> played = play_as(table_map_, *team_, error)) {
      table_map_ = std::move(*played);
    } else {
      report(true, std::string("team ") + to_string(*team_) + ": " + error);
      team_.reset();
    }
  }
  OwnFrame frame = own_frame(table_map_);
  match_map_ = std::move(frame.map);
  mirrored_ = frame.mirrored;
  start_session(config);
}

bool WorkbenchModel::set_team(Team team) {
  if (match_map_.kind != MapKind::Field || valid_map_.robots.empty()) {
    report(true, "team: matches are played on field maps with a robot");
    return false;
  }
  if (team == this->team()) return true;
  team_ = team;
  play_valid_map();  // the last valid map again, from the other side (an edit in progress stays in the editor)
  return team_.has_value();
}

Team WorkbenchModel::team() const {
  return table_map_.robots.empty() ? Team::Yellow : table_map_.robots[0].team;
}

bool WorkbenchModel::open_map(const std::string& path) {
  const EditResult r = editor_.open(path);
  if (!r.ok) {
    report(true, r.message);
    return false;
  }
  sync();
  return true;
}

bool WorkbenchModel::load_policy(const std::string& path) {
  if (path.empty() || path == "none") {
    policy_.reset();
    policy_path_.clear();
  } else {
    learn::PolicyLoadResult r = learn::load_policy_file(path);
    if (!r.ok()) {
      std::string all;
      for (const std::string& line : r.problems.format(path)) all += (all.empty() ? "" : "\n") + line;
      report(true, all);
      return false;
    }
    policy_ = std::move(*r.policy);
    policy_path_ = path;
    const bool field = learn::is_field_set(policy_->features);
    if (field != (match_map_.kind == MapKind::Field)) {
      report(false, path + ": a " + (field ? "field" : "grid") + " policy; this " + to_string(match_map_.kind) +
                        " map plays without it" + (field ? "" : " (A* goal by goal)"));
    }
  }
  if (session_ || match_map_.kind == MapKind::Grid) start_session(base_config());
  return true;
}

bool WorkbenchModel::set_strategy(match::Strategy strategy, const std::string& plan_path) {
  if (match_map_.kind != MapKind::Field) {
    report(true, "strategy: matches are played on field maps");
    return false;
  }
  if (strategy == match::Strategy::Policy && !(policy_ && learn::is_field_set(policy_->features))) {
    report(true, "strategy policy: load a field policy first (policy FILE)");
    return false;
  }
  std::vector<goap::PlanAction> plan;
  if (strategy == match::Strategy::Plan) {
    const field::PlanLoadResult r = field::load_plan_file(plan_path);
    Diagnostics problems = r.problems;
    if (r.ok()) {
      const field::FieldModel model(match_map_, 0, r.plan->duration_s);
      if (auto actions = field::resolve_plan(*r.plan, model.domain(), problems)) plan = *actions;
    }
    if (!problems.empty()) {
      std::string all;
      for (const std::string& line : problems.format(plan_path)) all += (all.empty() ? "" : "\n") + line;
      report(true, all);
      return false;
    }
  }
  strategy_ = strategy;
  plan_path_ = strategy == match::Strategy::Plan ? plan_path : std::string();
  plan_ = std::move(plan);
  const match::MatchConfig current = base_config();
  restart(current.seed, current.opponent);
  return true;
}

void WorkbenchModel::restart(std::uint64_t seed, match::OpponentKind opponent) {
  match::MatchConfig c = base_config();
  c.seed = seed;
  c.opponent = opponent;
  start_session(c);
}

bool WorkbenchModel::start_training(TrainingSpec spec) {
  if (training_ && !training_->done()) {
    report(true, "a training job is running: cancel it or wait for it");
    return false;
  }
  training_ = std::make_unique<TrainingJob>(std::move(spec));
  return true;
}

bool WorkbenchModel::save_best_policy(const std::string& path) {
  if (!training_) {
    report(true, "no training to save: train first");
    return false;
  }
  const JobSnapshot snap = training_->snapshot();
  int best = -1;
  for (std::size_t k = 0; k < snap.policies.size(); ++k) {
    const int run = snap.weights.column_runs[k];
    if (best < 0 || snap.runs[static_cast<std::size_t>(run)].greedy_pf >
                        snap.runs[static_cast<std::size_t>(snap.weights.column_runs[static_cast<std::size_t>(best)])].greedy_pf) {
      best = static_cast<int>(k);
    }
  }
  if (best < 0) {
    report(true, "no finished run to save yet");
    return false;
  }
  const WriteResult w = learn::save_policy(path, snap.policies[static_cast<std::size_t>(best)]);
  report(!w.ok, w.ok ? "saved run " + std::to_string(snap.weights.column_runs[static_cast<std::size_t>(best)]) + " to " + path : w.error);
  return w.ok;
}

bool WorkbenchModel::evaluate(const std::vector<std::string>& policy_paths, const std::vector<std::string>& map_paths) {
  if (policy_paths.empty() || map_paths.empty()) {
    report(true, "evaluation needs at least one policy file and one grid map file");
    return false;
  }
  Loaded<learn::Evaluation> e = learn::evaluate_policy_files(policy_paths, map_paths);
  if (!e.ok()) {
    report(true, e.error);
    return false;
  }
  evaluation_ = std::move(*e.value);
  evaluation_names_.clear();
  for (const std::string& p : policy_paths) {
    const std::size_t slash = p.find_last_of('/');
    std::string stem = slash == std::string::npos ? p : p.substr(slash + 1);
    if (const std::size_t dot = stem.rfind('.'); dot != std::string::npos && dot > 0) stem.resize(dot);
    evaluation_names_.push_back(stem);
  }
  return true;
}

std::optional<Shape> WorkbenchModel::selection_outline() const {
  if (!selection) return std::nullopt;
  const Map& map = editor_.map();
  const PickHit& h = *selection;
  switch (h.kind) {
    case PickKind::Element: {
      const ElementId id = map.find_element(h.name);
      if (id.index >= map.elements.size()) return std::nullopt;
      return footprint(map.element(id));
    }
    case PickKind::Obstacle:
      for (const Obstacle& o : map.obstacles) {
        if (o.name == h.name) return o.shape;
      }
      return std::nullopt;
    case PickKind::Zone:
      for (const Zone& z : map.zones) {
        if (z.name == h.name && !z.shapes.empty()) return Shape{bounds_polygon(z)};
      }
      return std::nullopt;
    case PickKind::RobotStart:
      for (const RobotSpec& r : map.robots) {
        if (r.name == h.name) return Shape{Disc{r.start.position_mm, r.radius_mm}};
      }
      return std::nullopt;
    case PickKind::Opponent:
      if (map.opponent) return Shape{Disc{map.opponent->start.position_mm, map.opponent->radius_mm}};
      return std::nullopt;
    case PickKind::Waypoint:
      if (map.opponent && h.index >= 0 && static_cast<std::size_t>(h.index) < map.opponent->waypoints_mm.size()) {
        return Shape{Disc{map.opponent->waypoints_mm[static_cast<std::size_t>(h.index)], 40.0}};
      }
      return std::nullopt;
    default: {
      const Vec2 c{h.cell.x + 0.5, h.cell.y + 0.5};  // grid maps: the picked cell
      return Shape{Rect{{c.x - 0.5, c.y - 0.5}, {c.x + 0.5, c.y + 0.5}}};
    }
  }
}

bool WorkbenchModel::animating() const {
  return (session_ && session_->playing()) || (replay_ && replay_->playing()) || (training_ && !training_->done()) ||
         live_ != nullptr || teleop_ != nullptr;
}

bool WorkbenchModel::connect_live(const std::string& endpoint) {
  if (!connector_) {
    report(true, "live mode is not available here (no network layer)");
    return false;
  }
  if (match_map_.kind != MapKind::Field) {
    report(true, "live mode needs a field map");
    return false;
  }
  std::string error;
  std::unique_ptr<telemetry::FrameSource> source = connector_(endpoint, error);
  if (!source) {
    report(true, "cannot connect to " + endpoint + ": " + error);
    return false;
  }
  live_.reset();
  live_map_ = table_map_;
  live_ = std::make_unique<LiveView>(live_map_, std::move(source));
  board_mode = BoardMode::Live;
  return true;
}

void WorkbenchModel::disconnect_live() {
  live_.reset();
  if (board_mode == BoardMode::Live) board_mode = BoardMode::Match;
}

bool WorkbenchModel::open_replay(const std::string& path) {
  telemetry::RecordingContents rec = telemetry::read_recording(path);
  if (!rec.ok) {
    report(true, rec.error);
    return false;
  }
  if (!rec.truncated.empty()) report(false, rec.truncated + " (the frames before it are replayed)");
  replay_.reset();
  live_map_ = match_map_.kind == MapKind::Field ? table_map_ : Map{};
  replay_ = std::make_unique<ReplaySession>(live_map_, std::move(rec));
  replay_path_ = path;
  board_mode = BoardMode::Replay;
  return true;
}

void WorkbenchModel::update_live(double wall_s) {
  if (live_) live_->update(live_clock_ ? live_clock_() : 0.0);
  if (replay_) replay_->update(wall_s);
  update_teleop();
}

double WorkbenchModel::teleop_clock_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool WorkbenchModel::connect_teleop(const std::string& endpoint) {
  if (!teleop_connector_) {
    report(true, "teleop is not available here (no network layer)");
    return false;
  }
  if (table_map_.kind != MapKind::Field || table_map_.robots.empty()) {
    report(true, "teleop needs a field map with a robot (its speed limits)");
    return false;
  }
  std::string error;
  std::unique_ptr<telemetry::CommandLink> link = teleop_connector_(endpoint, error);
  if (!link) {
    report(true, "teleop: cannot connect to " + endpoint + ": " + error);
    return false;
  }
  disconnect_teleop();
  TeleopSessionOptions o;
  o.limits = teleop_limits_for(table_map_);
  teleop_ = std::make_unique<TeleopSession>(std::move(link), o, teleop_clock_s());
  update_teleop();  // the first get_state leaves now
  return true;
}

void WorkbenchModel::disconnect_teleop() {
  if (teleop_) teleop_->close();
  teleop_.reset();
}

void WorkbenchModel::update_teleop() {
  if (!teleop_) return;
  teleop_->set_refusal(session_ && session_->playing()
                           ? "a match is playing in the workbench (Match tab): pause it to drive by hand"
                           : "");
  teleop_->update(teleop_clock_s());
}

int WorkbenchModel::shown_decision() const {
  if (!session_) return -1;
  if (selected_decision >= 0 && static_cast<std::size_t>(selected_decision) < session_->decisions_shown()) {
    return selected_decision;
  }
  return session_->current_decision();
}

std::vector<Vec2> WorkbenchModel::preview() const {
  if (!session_ || selected_candidate < 0) return {};
  return session_->preview(shown_decision(), selected_candidate);
}

std::string WorkbenchModel::command(const std::string& line) { return run_script_command(*this, line); }

std::string WorkbenchModel::run_script(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string error = command(line);
    if (!error.empty()) return source + ":" + std::to_string(n) + ": " + error;
  }
  return {};
}

}  // namespace eurosim::workbench
