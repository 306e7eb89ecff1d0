#include "workbench/WorkbenchModel.h"

#include "core/world/TeamFrame.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/field/FieldModel.h"
#include "core/field/PlanFile.h"
#include "core/goap/FieldPolicyRater.h"
#include "core/world/MapFile.h"
#include "core/world/TeamFrame.h"

namespace eurosim::workbench {
namespace {

constexpr Panel kPanels[] = {Panel::Map, Panel::Match, Panel::Plan, Panel::Editor, Panel::Training, Panel::Live};

/// The words of a script line, and the arguments read off them one by one with clear errors.
class Args {
 public:
  explicit Args(const std::string& line) {
    std::istringstream in(line);
    for (std::string w; in >> w;) words_.push_back(w);
  }
  bool empty() const { return next_ >= words_.size(); }
  std::size_t left() const { return words_.size() - next_; }
  const std::string& command() const { return words_.front(); }

  std::string word(const char* what) {
    if (empty()) {
      error_ = std::string("missing ") + what;
      return {};
    }
    return words_[next_++];
  }
  double number(const char* what) {
    const std::string w = word(what);
    if (!error_.empty()) return 0.0;
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0' || !std::isfinite(v)) error_ = std::string(what) + ": expected a number, got \"" + w + "\"";
    return v;
  }
  int integer(const char* what) {
    const double v = number(what);
    if (error_.empty() && (v != std::floor(v) || std::abs(v) > 1e9)) error_ = std::string(what) + ": expected a whole number";
    return static_cast<int>(v);
  }
  /// An optional whole number (`fallback` when the line ends here).
  int integer_or(const char* what, int fallback) { return empty() ? fallback : integer(what); }
  bool on_off(const char* what) {
    const std::string w = word(what);
    if (error_.empty() && w != "on" && w != "off") error_ = std::string(what) + ": expected on or off, got \"" + w + "\"";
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
  std::vector<std::string> words_;
  std::size_t next_ = 1;  // after the command
  std::string error_;
};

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

std::optional<GridCellKind> parse_cell_kind(const std::string& s) {
  if (s == "free") return GridCellKind::Free;
  if (s == "blocked") return GridCellKind::Blocked;
  if (s == "box") return GridCellKind::Box;
  if (s == "stand") return GridCellKind::Stand;
  return std::nullopt;
}

std::string edit_result(const EditResult& r) { return r.ok ? std::string() : r.message; }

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

std::string WorkbenchModel::command(const std::string& line) {
  Args a(line);
  if (a.empty() && line.find_first_not_of(" \t\r") == std::string::npos) return {};
  const std::string cmd = a.command();
  const auto need_session = [&]() -> bool {
    if (!session_) a.fail("\"" + cmd + "\" needs a match: the map is not a field map");
    return session_ != nullptr;
  };
  if (cmd == "map") {
    const std::string path = a.word("map file");
    if (a.ok() && !open_map(path)) a.fail(messages_.back().text);
  } else if (cmd == "policy") {
    const std::string path = a.word("policy file (or none)");
    if (a.ok() && !load_policy(path)) a.fail(messages_.back().text);
  } else if (cmd == "strategy") {
    const std::string name = a.word("strategy (policy, astar, admissible, plan FILE)");
    const auto parsed = match::parse_strategy(name);
    if (a.ok() && (!parsed || *parsed == match::Strategy::External)) {
      a.fail("strategy: expected auto, policy, astar, admissible or plan, got \"" + name + "\"");
    }
    const std::string file = a.ok() && parsed == match::Strategy::Plan ? a.word("plan file") : std::string();
    if (a.ok() && !set_strategy(*parsed, file)) a.fail(messages_.back().text);
  } else if (cmd == "team") {
    const std::string name = a.word("team (yellow or green)");
    const auto team = parse_playing_team(name);
    if (a.ok() && !team) a.fail("team: expected yellow or green, got \"" + name + "\"");
    if (a.ok() && !set_team(*team)) a.fail(messages_.back().text);
  } else if (cmd == "seed" || cmd == "opponent" || cmd == "restart") {
    std::uint64_t seed = session_ ? session_->config().seed : 1;
    match::OpponentKind kind = session_ ? session_->config().opponent : match::OpponentKind::Static;
    if (cmd == "seed") {
      const int s = a.integer("seed");
      if (a.ok() && s < 0) a.fail("seed: expected a non-negative number");
      seed = static_cast<std::uint64_t>(s);
    } else if (cmd == "opponent") {
      const std::string k = a.word("opponent (static, patrol, random, rival)");
      const auto parsed = match::parse_opponent_kind(k);
      if (a.ok() && !parsed) a.fail("opponent: expected static, patrol, random or rival, got \"" + k + "\"");
      if (parsed) kind = *parsed;
    }
    if (a.ok() && need_session()) restart(seed, kind);
  } else if (cmd == "play" || cmd == "seek") {
    const double t = a.number("time in seconds");
    if (a.ok() && need_session()) session_->seek(t);
  } else if (cmd == "step" || cmd == "back") {
    const int n = a.integer_or("tick count", 1);
    if (a.ok() && need_session()) {
      for (int i = 0; i < n; ++i) {
        if (!(cmd == "step" ? session_->step() : session_->step_back())) break;
      }
    }
  } else if (cmd == "grid-step") {
    const std::string w = a.word("decision (a number, next, back or end)");
    if (a.ok() && !grid_episode_) a.fail("grid-step needs a grid map and a policy");
    if (a.ok()) {
      const std::size_t last = grid_episode_->decisions();
      if (w == "next") {
        grid_step = std::min(grid_step + 1, last);
      } else if (w == "back") {
        grid_step = grid_step > 0 ? grid_step - 1 : 0;
      } else if (w == "end") {
        grid_step = last;
      } else {
        char* end = nullptr;
        const long k = std::strtol(w.c_str(), &end, 10);
        if (*end != '\0' || k < 0 || static_cast<std::size_t>(k) > last) {
          a.fail("grid-step: expected 0.." + std::to_string(last) + ", next, back or end, got \"" + w + "\"");
        } else {
          grid_step = static_cast<std::size_t>(k);
        }
      }
    }
  } else if (cmd == "connect") {
    const std::string ep = a.word("endpoint (tcp://127.0.0.1:5556)");
    if (a.ok() && !connect_live(ep)) a.fail(messages_.back().text);
  } else if (cmd == "disconnect") {
    disconnect_live();
  } else if (cmd == "record") {
    const std::string path = a.word("recording file (or off)");
    if (a.ok() && !live_) a.fail("record: not connected (connect ENDPOINT first)");
    if (a.ok() && path == "off") live_->stop_recording();
    else if (a.ok() && !live_->start_recording(path, "script")) a.fail(live_->error());
  } else if (cmd == "replay") {
    const std::string path = a.word("recording or match record file");
    if (a.ok() && !open_replay(path)) a.fail(messages_.back().text);
  } else if (cmd == "replay-seek" || cmd == "replay-speed") {
    const double v = a.number(cmd == "replay-seek" ? "time in seconds" : "speed");
    if (a.ok() && !replay_) a.fail(cmd + ": no recording open (replay FILE first)");
    if (a.ok() && cmd == "replay-seek") replay_->seek(replay_->start_s() + v);
    if (a.ok() && cmd == "replay-speed") replay_->set_speed(v);
  } else if (cmd == "board") {
    const std::string w = a.word("board mode (match, live, replay)");
    if (a.ok() && w == "match") board_mode = BoardMode::Match;
    else if (a.ok() && w == "live" && live_) board_mode = BoardMode::Live;
    else if (a.ok() && w == "replay" && replay_) board_mode = BoardMode::Replay;
    else if (a.ok()) a.fail("board: expected match, live (when connected) or replay (with a recording), got \"" + w + "\"");
  } else if (cmd == "playing") {
    const bool on = a.on_off("state");
    if (a.ok() && need_session()) {
      if (on) session_->play();
      else session_->pause();
    }
  } else if (cmd == "next-decision") {
    if (need_session() && !session_->step_to_next_decision()) a.fail("no decision after t = " + std::to_string(session_->time()) + " s");
  } else if (cmd == "end") {
    if (need_session()) {
      session_->finish();
      session_->seek(session_->config().duration_s);
    }
  } else if (cmd == "speed") {
    const std::string w = a.word("speed (0.1 to 100, or max)");
    if (a.ok() && need_session()) {
      if (w == "max") {
        session_->set_speed(0.0);
      } else {
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (*end != '\0' || !(v >= 0.1 && v <= 100.0)) a.fail("speed: expected 0.1 to 100 or max, got \"" + w + "\"");
        else session_->set_speed(v);
      }
    }
  } else if (cmd == "select-decision") {
    const std::string w = a.word("decision index (or current)");
    if (a.ok() && need_session()) {
      if (w == "current") {
        selected_decision = -1;
      } else {
        char* end = nullptr;
        const long d = std::strtol(w.c_str(), &end, 10);
        if (*end != '\0' || d < 0 || static_cast<std::size_t>(d) >= session_->decisions_shown()) {
          a.fail("select-decision: expected current or 0.." + std::to_string(static_cast<long>(session_->decisions_shown()) - 1) + ", got \"" + w + "\"");
        } else {
          selected_decision = static_cast<int>(d);
        }
      }
      selected_candidate = -1;
    }
  } else if (cmd == "select-candidate") {
    const std::string w = a.word("candidate index (or none)");
    if (a.ok() && need_session()) {
      const int d = shown_decision();
      const auto* e = d >= 0 && session_->decisions()[static_cast<std::size_t>(d)].explanation
                          ? &*session_->decisions()[static_cast<std::size_t>(d)].explanation
                          : nullptr;
      if (w == "none") {
        selected_candidate = -1;
      } else if (e == nullptr) {
        a.fail("select-candidate: the shown decision has no candidates (no policy, or no decision yet)");
      } else {
        char* end = nullptr;
        const long c = std::strtol(w.c_str(), &end, 10);
        if (*end != '\0' || c < 0 || static_cast<std::size_t>(c) >= e->candidates.size()) {
          a.fail("select-candidate: expected none or 0.." + std::to_string(e->candidates.size() - 1) + ", got \"" + w + "\"");
        } else {
          selected_candidate = static_cast<int>(c);
        }
      }
    }
  } else if (cmd == "layer") {
    const std::string name = a.word("layer (sensors, path, route, trails, navmesh)");
    const bool on = a.on_off("state");
    bool* flag = name == "sensors" ? &layers.sensors : name == "path" ? &layers.path : name == "route" ? &layers.route
                 : name == "trails" ? &layers.trails : name == "navmesh" ? &layers.navmesh : nullptr;
    if (a.ok() && flag == nullptr) a.fail("layer: expected sensors, path, route, trails or navmesh, got \"" + name + "\"");
    if (a.ok()) *flag = on;
  } else if (cmd == "panel") {
    const std::string name = a.word("panel (map, match, plan, editor, training, live)");
    const auto p = parse_panel(name);
    if (a.ok() && !p) a.fail("panel: expected map, match, plan, editor, training or live, got \"" + name + "\"");
    if (p) panel = *p;
  } else if (cmd == "help") {
    help_open = a.on_off("state");
  } else if (cmd == "undo" || cmd == "redo") {
    const int n = a.integer_or("step count", 1);
    for (int i = 0; a.ok() && i < n; ++i) {
      if (!(cmd == "undo" ? editor_.undo() : editor_.redo())) a.fail("nothing to " + cmd);
    }
    sync();
  } else if (cmd == "save") {
    const EditResult r = a.empty() ? editor_.save() : editor_.save_as(a.word("path"));
    if (!r.ok) a.fail(r.message);
  } else if (cmd == "select") {
    // select NAME (element, obstacle, zone or robot id) | opponent | waypoint I | none
    const std::string what = a.word("what to select (an id, opponent, waypoint I or none)");
    if (what == "none") {
      selection.reset();
    } else if (what == "opponent" || what == "waypoint") {
      const int index = what == "waypoint" ? a.integer("waypoint index") : -1;
      const Map& map = editor_.map();
      if (a.ok() && !map.opponent) a.fail("select: the map has no opponent");
      if (a.ok() && what == "waypoint" && (index < 0 || static_cast<std::size_t>(index) >= map.opponent->waypoints_mm.size())) {
        a.fail("select: no waypoint " + std::to_string(index));
      }
      if (a.ok()) selection = PickHit{what == "opponent" ? PickKind::Opponent : PickKind::Waypoint, what == "opponent" ? map.opponent->name : std::string(), index, {}};
    } else if (a.ok()) {
      const Map& map = editor_.map();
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
      selection = hit;
    }
  } else if (cmd == "snap") {
    const double mm = a.number("snap step in mm");
    if (a.ok()) editor_.set_snap_step_mm(mm);
  } else if (cmd == "train") {
    // train MAP... [episodes=N] [runs=R] [seed=S] [features=F] [weights=single|per-action] [params=P]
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
      const std::string w = a.word("map or option");
      const std::size_t eq = w.find('=');
      if (eq == std::string::npos) {
        spec.map_paths.push_back(w);
        continue;
      }
      const std::string key = w.substr(0, eq);
      const std::string value = w.substr(eq + 1);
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
        a.fail("train: bad option \"" + w + "\" (episodes=1.., runs=1..64, seed=0.., features=..., weights=single|per-action, params=normal|multi|initial|tuned)");
      }
    }
    if (a.ok() && spec.map_paths.empty()) a.fail("train: needs at least one grid map file");
    if (a.ok() && !start_training(std::move(spec))) a.fail(messages_.back().text);
  } else if (cmd == "wait-training") {
    if (!training_) {
      a.fail("wait-training: no training was started");
    } else {
      training_->wait();
      const JobSnapshot snap = training_->snapshot();
      if (snap.state == JobState::Failed) a.fail("training failed: " + snap.message);
    }
  } else if (cmd == "cancel-training") {
    if (training_) training_->cancel();
  } else if (cmd == "save-policy") {
    const std::string path = a.word("policy file");
    if (a.ok() && !save_best_policy(path)) a.fail(messages_.back().text);
  } else if (cmd == "evaluate") {
    // evaluate POLICY... on MAP...
    std::vector<std::string> policies;
    std::vector<std::string> maps;
    bool on = false;
    while (!a.empty()) {
      const std::string w = a.word("file");
      if (w == "on") on = true;
      else (on ? maps : policies).push_back(w);
    }
    if (!on) a.fail("evaluate: expected POLICY... on MAP...");
    if (a.ok() && !evaluate(policies, maps)) a.fail(messages_.back().text);
  } else if (cmd == "edit") {
    const std::string what = a.word("edit command");
    const auto xy = [&] {
      const double x = a.number("x");
      const double y = a.number("y");
      return Vec2{x, y};
    };
    const auto cell = [&] {
      const int x = a.integer("cell x");
      const int y = a.integer("cell y");
      return Cell{x, y};
    };
    std::string failed;
    if (what == "move") {
      const std::string id = a.word("element id");
      const Vec2 p = xy();
      if (a.ok()) failed = edit_result(editor_.move_element(id, p));
    } else if (what == "add") {
      const std::string type = a.word("element type");
      const std::string team = a.word("team");
      const Vec2 p = xy();
      const auto t = parse_element_type(type);
      const auto tm = parse_team(team);
      if (a.ok() && !t) a.fail("edit add: unknown element type \"" + type + "\"");
      if (a.ok() && !tm) a.fail("edit add: expected yellow, green or common, got \"" + team + "\"");
      if (a.ok()) failed = edit_result(editor_.add_element(*t, *tm, p));
    } else if (what == "delete") {
      const std::string id = a.word("element id");
      if (a.ok()) failed = edit_result(editor_.delete_element(id));
    } else if (what == "mirror") {
      const std::string name = a.word("element or zone name");
      if (a.ok()) {
        const EditResult r = editor_.mirror_to_other_team(name);
        failed = edit_result(r);
        if (r.ok) report(false, "mirrored " + name + " to " + r.created);
      }
    } else if (what == "obstacle-move" || what == "zone-move") {
      const std::string name = a.word("name");
      const Vec2 p = xy();
      if (a.ok()) failed = edit_result(what == "obstacle-move" ? editor_.move_obstacle(name, p) : editor_.move_zone(name, p));
    } else if (what == "obstacle-add" || what == "zone-add") {
      std::optional<ZoneRole> role;
      std::optional<Team> team;
      if (what == "zone-add") {
        const std::string r = a.word("zone role");
        for (int k = 0; k < kZoneRoleCount; ++k) {
          if (r == to_string(static_cast<ZoneRole>(k))) role = static_cast<ZoneRole>(k);
        }
        const std::string t = a.word("team");
        team = parse_team(t);
        if (a.ok() && !role) a.fail("edit zone-add: unknown zone role \"" + r + "\"");
        if (a.ok() && !team) a.fail("edit zone-add: expected yellow, green or common, got \"" + t + "\"");
      }
      const Vec2 c = xy();
      const double w = a.number("width in mm");
      const double h = a.number("height in mm");
      if (a.ok()) {
        failed = edit_result(what == "zone-add" ? editor_.add_zone(*role, *team, c, {w, h}) : editor_.add_obstacle(c, {w, h}));
      }
    } else if (what == "zone-delete") {
      const std::string name = a.word("zone name");
      if (a.ok()) failed = edit_result(editor_.delete_zone(name));
    } else if (what == "obstacle-delete") {
      const std::string name = a.word("obstacle name");
      if (a.ok()) failed = edit_result(editor_.delete_obstacle(name));
    } else if (what == "start" || what == "opponent") {
      const std::string robot = what == "start" ? a.word("robot id") : std::string();
      const Vec2 p = xy();
      const double theta = a.empty() ? 0.0 : a.number("theta in rad");
      if (a.ok()) {
        failed = edit_result(what == "start" ? editor_.set_robot_start(robot, {p, theta})
                                             : editor_.set_opponent_start({p, theta}));
      }
    } else if (what == "behaviour") {
      const std::string b = a.word("behaviour (static, patrol)");
      if (a.ok() && b != "static" && b != "patrol") a.fail("edit behaviour: expected static or patrol, got \"" + b + "\"");
      if (a.ok()) failed = edit_result(editor_.set_opponent_behaviour(b == "patrol" ? OpponentBehaviour::Patrol : OpponentBehaviour::Static));
    } else if (what == "waypoint-add") {
      const Vec2 p = xy();
      const std::optional<int> at = a.empty() ? std::nullopt : std::optional<int>(a.integer("index"));
      if (a.ok()) failed = edit_result(editor_.add_waypoint(p, at));
    } else if (what == "waypoint-move") {
      const int i = a.integer("waypoint index");
      const Vec2 p = xy();
      if (a.ok()) failed = edit_result(editor_.move_waypoint(i, p));
    } else if (what == "waypoint-delete") {
      const int i = a.integer("waypoint index");
      if (a.ok()) failed = edit_result(editor_.delete_waypoint(i));
    } else if (what == "cell") {
      const Cell c = cell();
      const std::string kind = a.word("cell kind (free, blocked, box, stand)");
      const auto k = parse_cell_kind(kind);
      if (a.ok() && !k) a.fail("edit cell: expected free, blocked, box or stand, got \"" + kind + "\"");
      if (a.ok()) failed = edit_result(editor_.paint_cell(c, *k));
    } else if (what == "start-cell") {
      const Cell c = cell();
      if (a.ok()) failed = edit_result(editor_.set_start_cell(c));
    } else if (what == "grid-opponent") {
      const Cell c = cell();
      if (a.ok()) failed = edit_result(editor_.set_grid_opponent(c));
    } else if (a.ok()) {
      a.fail("edit: unknown edit command \"" + what + "\"");
    }
    if (!failed.empty()) a.fail(failed);
    sync();
  } else {
    a.fail("unknown command \"" + cmd + "\"");
  }
  return a.finish();
}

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
