#include "workbench/LiveView.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include "core/motion/MotionModel.h"
#include "core/world/BoardState.h"
#include "core/world/DrawOverlays.h"

namespace eurosim::workbench {
namespace {

constexpr std::size_t kCheckpointFrames = 2000;

const RobotSpec* spec_for(const Map& map, const std::string& robot) {
  for (const RobotSpec& r : map.robots) {
    if (r.name == robot) return &r;
  }
  return map.robots.empty() ? nullptr : &map.robots.front();
}

/// Applies `f` to `state`; the robot of a valid pose message ("" for any other message).
std::string apply_frame(telemetry::LiveState& state, const Map& map, const telemetry::RecordedFrame& f) {
  const telemetry::Decoded d = telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, map.field);
  state.apply(f.rx_s, d);
  const auto* pose = d.message ? std::get_if<telemetry::PoseMsg>(&*d.message) : nullptr;
  return pose != nullptr ? pose->robot : std::string();
}

/// What a kept frame costs (LiveHistoryLimits::max_bytes).
std::size_t frame_bytes(const telemetry::RecordedFrame& f) {
  return sizeof(telemetry::RecordedFrame) + f.frame.topic.size() + f.frame.payload.size() + f.frame.timestamp.size();
}

Vec2 ahead(const Pose& p, double forward, double left) {
  return {p.position_mm.x + forward * std::cos(p.theta_rad) - left * std::sin(p.theta_rad),
          p.position_mm.y + forward * std::sin(p.theta_rad) + left * std::cos(p.theta_rad)};
}

}  // namespace

void GhostTracker::observe(const telemetry::LiveState& state, double rx_s) {
  for (const telemetry::RobotView& r : state.robots()) {
    if (!r.plan || !r.pose || r.plan->path_mm.empty()) continue;
    auto it = std::find_if(tracks_.begin(), tracks_.end(), [&](const Track& t) { return t.robot == r.name; });
    if (it != tracks_.end() && it->path == r.plan->path_mm) continue;
    Track t{r.name, r.plan->path_mm, r.pose->pose, rx_s};
    if (it == tracks_.end()) {
      tracks_.push_back(std::move(t));
      continue;
    }
    // A new plan ends the decision before it: its drift is the ghost against the robot now.
    if (const std::optional<Ghost> g = ghost_of(*it, state, rx_s)) {
      if (drifts_.size() == kMaxDecisionDrifts) drifts_.erase(drifts_.begin());
      drifts_.push_back({r.name, it->since_s, rx_s, g->drift_mm, g->drift_deg});
    }
    *it = std::move(t);
  }
}

std::optional<Ghost> GhostTracker::ghost_of(const Track& t, const telemetry::LiveState& state, double now_s) const {
  const telemetry::RobotView* r = state.robot(t.robot);
  const RobotSpec* spec = spec_for(*map_, t.robot);
  if (r == nullptr || !r->pose || spec == nullptr) return std::nullopt;
  const motion::MotionPlan plan(motion::MotionParams::from(*spec), t.start, t.path);
  Ghost g{t.robot, plan.pose_at(std::max(0.0, now_s - t.since_s))};
  const Pose& actual = r->pose->pose;
  g.drift_mm = distance(g.pose.position_mm, actual.position_mm);
  const double turn = std::remainder(g.pose.theta_rad - actual.theta_rad, 2.0 * M_PI);
  g.drift_deg = std::abs(turn) * 180.0 / M_PI;
  g.warning = g.drift_mm > kGhostDriftWarnMm || g.drift_deg > kGhostDriftWarnDeg;
  return g;
}

std::optional<Ghost> GhostTracker::ghost(const telemetry::LiveState& state, const std::string& robot, double now_s) const {
  for (const Track& t : tracks_) {
    if (t.robot == robot) return ghost_of(t, state, now_s);
  }
  return std::nullopt;
}

std::vector<Ghost> GhostTracker::ghosts(const telemetry::LiveState& state, double now_s) const {
  std::vector<Ghost> out;
  for (const Track& t : tracks_) {
    if (const std::optional<Ghost> g = ghost_of(t, state, now_s)) out.push_back(*g);
  }
  return out;
}

BoardState board_from_telemetry(const Map& map, const telemetry::LiveState& state) {
  BoardState board = initial_board(map);
  for (std::size_t i = 0; i < map.elements.size(); ++i) {
    const auto it = state.elements().find(map.elements[i].name);
    if (it == state.elements().end()) continue;
    const telemetry::ElementMsg& e = it->second;
    ElementState& s = board.elements[i];
    s.position_mm = e.position_mm;
    s.held_by = e.held_by;
    s.upright = e.upright;
    s.popcorn = e.popcorn;
    s.closed = e.closed;
    s.stack = e.stack;
    s.level = e.level;
    s.walkway = e.walkway;
    s.steps_covered = e.steps_covered;
    s.placed = e.placed;
    // A held element rides with its robot: where telemetry last put that robot.
    if (const telemetry::RobotView* r = s.held_by.empty() ? nullptr : state.robot(s.held_by); r != nullptr && r->pose) {
      s.position_mm = r->pose->pose.position_mm;
    }
  }
  return board;
}

void draw_live(const Map& map, const telemetry::LiveState& state, const std::vector<Ghost>& ghosts,
               const MatchLayers& layers, DrawSink& table) {
  // Overlays end at the table's border: a real robot's readings and plans can reach past it.
  TableClipSink sink(table, map_extent(map));
  draw_board(map, board_from_telemetry(map, state), sink);
  const std::string ours = map.robots.empty() ? std::string() : map.robots.front().name;
  for (const telemetry::RobotView& r : state.robots()) {
    const RobotSpec* spec = spec_for(map, r.name);
    const Team team = spec ? spec->team : Team::Common;
    if (layers.trails && r.history.size() > 1) {
      for (std::size_t i = 0; i + 1 < r.history.size(); ++i) {
        sink.segment(r.history[i].pose.position_mm, r.history[i + 1].pose.position_mm, DrawRole::Trail, team);
      }
    }
    if (layers.path && r.plan && r.pose && !r.plan->path_mm.empty()) {
      Vec2 from = r.pose->pose.position_mm;
      for (const Vec2& w : r.plan->path_mm) {
        sink.segment(from, w, DrawRole::Path, team);
        from = w;
      }
      sink.circle(r.plan->path_mm.back(), 45.0, DrawRole::Target, Team::Common, false);
    }
  }
  for (const Ghost& g : ghosts) {
    const RobotSpec* spec = spec_for(map, g.robot);
    sink.circle(g.pose.position_mm, spec ? spec->radius_mm : 150.0, DrawRole::Preview, spec ? spec->team : Team::Common, false);
  }
  if (const auto& o = state.opponent()) {
    const Team team = map.opponent ? map.opponent->team : Team::Green;
    draw_robot_pose(o->position_mm, 0.0, o->radius_mm, DrawRole::Opponent, team, sink);
  }
  for (const telemetry::RobotView& r : state.robots()) {
    if (!r.pose) continue;
    const RobotSpec* spec = spec_for(map, r.name);
    const bool opponent = map.opponent && r.name == map.opponent->name;
    const Team team = opponent ? map.opponent->team : (spec ? spec->team : Team::Common);
    const double radius = opponent ? map.opponent->radius_mm : (spec ? spec->radius_mm : 150.0);
    draw_robot_pose(r.pose->pose.position_mm, r.pose->pose.theta_rad, radius, opponent ? DrawRole::Opponent : DrawRole::Robot,
                    team, sink);
    if (layers.sensors && r.sensors && r.name == ours) {
      const Pose& p = r.pose->pose;
      const double range = 800.0;
      const auto ray = [&](Vec2 origin, double dir, double reading) {
        const double len = std::min(reading, range);
        const Vec2 end{origin.x + len * std::cos(dir), origin.y + len * std::sin(dir)};
        sink.segment(origin, end, DrawRole::SensorRay, Team::Common);
        if (reading < range) sink.circle(end, 12.0, DrawRole::SensorHit, Team::Common, true);
      };
      ray(ahead(p, radius, 0.0), p.theta_rad, r.sensors->front_mm);
      ray(ahead(p, -radius, radius / 2.0), p.theta_rad + 3.14159265358979323846, r.sensors->rear_left_mm);
      ray(ahead(p, -radius, -radius / 2.0), p.theta_rad + 3.14159265358979323846, r.sensors->rear_right_mm);
    }
  }
}

// ---- Signals of the ghost ------------------------------------------------------------------------------------

std::vector<std::string> with_ghost_signals(std::vector<std::string> names) {
  const std::string plan = "plan[";
  const std::string ghost = std::string(kGhostTopic);
  // A link's own "ghost" topic offers nothing: the derived signals take its name.
  names.erase(std::remove_if(names.begin(), names.end(),
                             [&](const std::string& n) { return n.compare(0, ghost.size(), ghost) == 0 && n.size() > ghost.size() &&
                                                                (n[ghost.size()] == '.' || n[ghost.size()] == '['); }),
              names.end());
  std::vector<std::string> ghosts;
  for (const std::string& n : names) {
    const std::size_t close = n.find("].");
    if (n.compare(0, plan.size(), plan) != 0 || close == std::string::npos) continue;
    const std::string robot = n.substr(plan.size(), close - plan.size());
    for (const char* field : {".drift_deg", ".drift_mm"}) ghosts.push_back(std::string(kGhostTopic) + "[" + robot + "]" + field);
  }
  names.insert(names.end(), ghosts.begin(), ghosts.end());
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::optional<std::vector<telemetry::SignalRef>> parse_signals(const std::string& names, std::string& error) {
  std::optional<std::vector<telemetry::SignalRef>> refs = telemetry::parse_signal_list(names, error);
  if (!refs) return std::nullopt;
  for (const telemetry::SignalRef& r : *refs) {
    if (r.topic != kGhostTopic) continue;
    if (r.robot.empty() || (r.field != "drift_mm" && r.field != "drift_deg")) {
      error = "signal \"" + r.name() + "\": the ghost's signals are ghost[ROBOT].drift_mm and ghost[ROBOT].drift_deg";
      return std::nullopt;
    }
  }
  return refs;
}

telemetry::SignalExtractor signal_extractor(const std::vector<telemetry::SignalRef>& refs) {
  return telemetry::SignalExtractor(refs, {kGhostTopic});
}

void append_ghost(telemetry::SignalExtractor& x, const Ghost& g, double t_s) {
  for (std::size_t i = 0; i < x.series().size(); ++i) {
    const telemetry::SignalRef& r = x.series()[i].ref;
    if (r.topic != kGhostTopic || r.robot != g.robot) continue;
    x.append(i, t_s, r.field == "drift_mm" ? g.drift_mm : g.drift_deg);
  }
}

std::vector<telemetry::SignalSeries> extract_signals_with_ghosts(const Map& map,
                                                                const std::vector<telemetry::RecordedFrame>& frames,
                                                                const std::vector<telemetry::SignalRef>& refs,
                                                                telemetry::LiveConfig config) {
  const bool ghosts_wanted = std::any_of(refs.begin(), refs.end(), [](const auto& r) { return r.topic == kGhostTopic; });
  if (!ghosts_wanted) return telemetry::extract_signals(frames, refs);
  telemetry::SignalExtractor x = signal_extractor(refs);
  telemetry::LiveState state(config);
  GhostTracker tracker(map);
  for (const telemetry::RecordedFrame& f : frames) {
    const std::string posed = apply_frame(state, map, f);
    tracker.observe(state, f.rx_s);
    x.add(f);
    if (posed.empty()) continue;
    if (const std::optional<Ghost> g = tracker.ghost(state, posed, f.rx_s)) append_ghost(x, *g, f.rx_s);
  }
  return x.take();
}

// ---- Live ---------------------------------------------------------------------------------------------------

LiveView::LiveView(const Map& map, std::unique_ptr<telemetry::FrameSource> source, telemetry::LiveConfig config,
                   LiveHistoryLimits history)
    : map_(map), source_(std::move(source)), state_(config), ghosts_(map), limits_(history) {}

LiveView::~LiveView() = default;

void LiveView::update(double now_s) {
  now_s_ = now_s;
  scratch_.clear();
  source_->poll(scratch_);
  for (const telemetry::RecordedFrame& f : scratch_) {
    const std::string posed = apply_frame(state_, map_, f);
    ghosts_.observe(state_, f.rx_s);
    if (writer_ && !writer_->append(f.rx_s, f.frame)) {
      error_ = writer_->error();
      writer_.reset();
    }
    // The signals: appended frame by frame, the drift at every pose of a robot with a ghost.
    catalog_.add(f);
    signals_.add(f);
    keep(f);
    if (posed.empty()) continue;
    if (const std::optional<Ghost> g = ghosts_.ghost(state_, posed, f.rx_s)) {
      drifts_.push_back({f.rx_s, *g});
      append_ghost(signals_, *g, f.rx_s);
    }
  }
  forget_old(now_s);
  const std::uint64_t dropped = source_->dropped();
  if (dropped > dropped_seen_) {
    state_.add_dropped(dropped - dropped_seen_);
    dropped_seen_ = dropped;
  }
  const std::uint64_t bad_framing = source_->bad_framing();
  if (bad_framing > bad_framing_seen_) {
    state_.add_bad_framing(bad_framing - bad_framing_seen_);
    bad_framing_seen_ = bad_framing;
  }
}

void LiveView::keep(const telemetry::RecordedFrame& f) {
  history_.push_back(f);
  history_bytes_ += frame_bytes(f);
}

void LiveView::forget_old(double now_s) {
  const std::size_t before = history_.size();
  while (!history_.empty() && (history_.size() > limits_.max_frames || history_bytes_ > limits_.max_bytes ||
                               history_.front().rx_s < now_s - limits_.max_age_s)) {
    history_bytes_ -= frame_bytes(history_.front());
    history_.pop_front();
  }
  if (history_.size() == before) return;
  // The samples go with their frames: nothing older than the oldest frame kept (everything when none is).
  const double oldest = history_.empty() ? INFINITY : history_.front().rx_s;
  while (!drifts_.empty() && drifts_.front().t_s < oldest) drifts_.pop_front();
  signals_.drop_before(oldest);
}

bool LiveView::set_signals(const std::string& names, std::string& error) {
  if (names.empty() || names == "none") {
    signals_ = signal_extractor({});
    return true;
  }
  const std::optional<std::vector<telemetry::SignalRef>> refs = parse_signals(names, error);
  if (!refs) return false;
  // The history's samples at once: its frames, and the drift of its poses.
  telemetry::SignalExtractor x = signal_extractor(*refs);
  for (const telemetry::RecordedFrame& f : history_) x.add(f);
  for (const DriftSample& d : drifts_) append_ghost(x, d.ghost, d.t_s);
  signals_ = std::move(x);
  return true;
}

bool LiveView::start_recording(const std::string& path, const std::string& started) {
  auto w = std::make_unique<telemetry::RecordingWriter>(path, source_->describe(), started);
  if (!w->ok()) {
    error_ = w->error();
    return false;
  }
  writer_ = std::move(w);
  return true;
}

void LiveView::stop_recording() { writer_.reset(); }

std::string LiveView::status_line() const {
  const telemetry::LinkCounters& c = state_.counters();
  char line[320];
  const auto age = state_.age_s(now_s_);
  const auto latency = state_.latency_median_s();
  std::snprintf(line, sizeof line, "%s  %.0f msg/s  last %s  latency %s  valid %llu  invalid %llu  dropped %llu  protocol v%d%s",
                telemetry::to_string(state_.status(now_s_)), state_.message_rate_hz(now_s_),
                age ? (std::to_string(static_cast<int>(*age * 1000.0)) + " ms ago").c_str() : "never",
                latency ? (std::to_string(static_cast<int>(*latency * 1000.0)) + " ms").c_str() : "-",
                static_cast<unsigned long long>(c.valid), static_cast<unsigned long long>(c.invalid),
                static_cast<unsigned long long>(c.dropped), telemetry::kProtocolVersion,
                c.version_mismatches > 0 ? ("  (peer speaks v" + std::to_string(c.last_version_seen) + ")").c_str() : "");
  return line;
}

void LiveView::draw(const MatchLayers& layers, DrawSink& sink) const { draw_live(map_, state_, ghosts(), layers, sink); }

// ---- Replay -------------------------------------------------------------------------------------------------

ReplaySession::ReplaySession(const Map& map, telemetry::RecordingContents recording, telemetry::LiveConfig config)
    : Playback(false), map_(map), recording_(std::move(recording)), config_(config),
      state_(std::make_unique<telemetry::LiveState>(config)), ghosts_(map) {
  if (!recording_.frames.empty()) {
    start_s_ = recording_.frames.front().rx_s;
    end_s_ = recording_.frames.back().rx_s;
    for (const telemetry::RecordedFrame& f : recording_.frames) {
      start_s_ = std::min(start_s_, f.rx_s);
      end_s_ = std::max(end_s_, f.rx_s);
    }
  }
  for (const telemetry::RecordedFrame& f : recording_.frames) {
    // Only the event and match topics feed the list and the score: the rest is decoded when it is applied.
    if (f.frame.topic != "event" && f.frame.topic != "match") continue;
    const telemetry::Decoded d = telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, map_.field);
    if (!d.message) continue;
    if (const auto* e = std::get_if<telemetry::EventMsg>(&*d.message)) events_.push_back({f.rx_s, e->robot, e->kind, e->detail});
    if (const auto* m = std::get_if<telemetry::MatchMsg>(&*d.message)) scores_.push_back({f.rx_s, m->score, m->opponent_score});
  }
  cursor_s_ = start_s_;
  checkpoints_.push_back({0, *state_, ghosts_});
  apply_until(cursor_s_);
}

namespace {
/// Every choice of a replay's signals gets a number no other choice (of any replay) had.
std::uint64_t next_signals_revision() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}
}  // namespace

bool ReplaySession::set_signals(const std::string& names, std::string& error) {
  if (names.empty() || names == "none") {
    signals_.clear();
    signals_revision_ = next_signals_revision();
    return true;
  }
  const std::optional<std::vector<telemetry::SignalRef>> refs = parse_signals(names, error);
  if (!refs) return false;
  std::vector<telemetry::SignalSeries> series = extract_signals_with_ghosts(map_, recording_.frames, *refs, config_);
  for (const telemetry::SignalSeries& s : series) {
    if (s.t_s.empty()) {
      error = "the file has no value of " + s.ref.name() + " (replay FILE --signals lists them)";
      return false;
    }
  }
  signals_ = std::move(series);
  signals_revision_ = next_signals_revision();
  return true;
}

bool ReplaySession::seek_event(std::size_t index) {
  if (index >= events_.size()) return false;
  // An event happens within a tick; the board it changed comes with that tick's messages, the next match
  // message at or after it (the event's own time when there is none).
  const double at = events_[index].t_s;
  double to = at;
  bool found = false;
  for (const ReplayScore& s : scores_) {
    if (s.t_s >= at && (!found || s.t_s < to)) {
      to = s.t_s;
      found = true;
    }
  }
  seek(to);
  return true;
}

std::optional<std::size_t> ReplaySession::event_at_cursor() const {
  // Receive times need not be in order (a recorder's clock may step back): the latest event not after the cursor.
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < events_.size(); ++i) {
    if (events_[i].t_s <= cursor_s_ && (!best || events_[i].t_s >= events_[*best].t_s)) best = i;
  }
  return best;
}

void ReplaySession::apply_until(double t_s) {
  const auto& frames = recording_.frames;
  while (next_ < frames.size() && frames[next_].rx_s <= t_s + 1e-9) {
    if (next_ % kCheckpointFrames == 0 && next_ > checkpoints_.back().next) checkpoints_.push_back({next_, *state_, ghosts_});
    apply_frame(*state_, map_, frames[next_]);
    ghosts_.observe(*state_, frames[next_].rx_s);
    ++next_;
  }
}

void ReplaySession::seek(double t_s) {
  t_s = std::clamp(t_s, start_s_, end_s_);
  if (t_s < cursor_s_) {
    // Back to the last checkpoint whose frames all lie before t, then forwards.
    std::size_t c = checkpoints_.size() - 1;
    while (c > 0 && (checkpoints_[c].next > 0 && recording_.frames[checkpoints_[c].next - 1].rx_s > t_s)) --c;
    *state_ = checkpoints_[c].state;
    ghosts_ = checkpoints_[c].ghosts;
    next_ = checkpoints_[c].next;
  }
  cursor_s_ = t_s;
  apply_until(t_s);
}

void ReplaySession::update(double wall_s) {
  if (!playing()) return;
  seek(cursor_s_ + std::max(0.0, wall_s) * speed());
  if (cursor_s_ >= end_s_) pause();
}

void ReplaySession::draw(const MatchLayers& layers, DrawSink& sink) const {
  draw_live(map_, *state_, ghosts(), layers, sink);
}

}  // namespace eurosim::workbench
