#pragma once
/// Live mode and replay in the workbench, without sockets or a window: frames arrive from a telemetry::FrameSource (the
/// network subscriber of net/, or a test's fake), are decoded and applied to a telemetry::LiveState; a replay
/// plays a recording (or a match record) on a timeline. Both draw the same board: the field, the robots where
/// telemetry last put them, their trails, sensor rays, the plan's path, the detected opponent, and a ghost of
/// where the motion model predicts the robot from its latest plan, so that drift is visible.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/ChartModel.h"
#include "core/telemetry/LiveState.h"
#include "core/telemetry/FrameSource.h"
#include "core/telemetry/Recording.h"
#include "core/telemetry/Signals.h"
#include "workbench/MatchSession.h"
#include "workbench/Playback.h"
#include "core/world/BoardState.h"
#include "core/world/DrawSink.h"

namespace eurosim::workbench {

/// The motion model's prediction for one robot: from the pose it had when its latest plan arrived, along
/// that plan's path.
struct Ghost {
  std::string robot;
  Pose pose;
  double drift_mm = 0.0;   ///< distance between the ghost and the robot's latest pose
  double drift_deg = 0.0;  ///< |heading difference|, in [0, 180] [Units: degrees]
  bool warning = false;    ///< past kGhostDriftWarnMm or kGhostDriftWarnDeg
};

/// Drift past which the Live tab warns: the robot is not where its own plan says it should be.
inline constexpr double kGhostDriftWarnMm = 100.0;
inline constexpr double kGhostDriftWarnDeg = 15.0;

/// The drift one decision ended with: the ghost against the robot when the next plan replaced it.
struct DecisionDrift {
  std::string robot;
  double decided_s = 0.0;  ///< receive time of the plan [Units: s]
  double ended_s = 0.0;    ///< receive time of the plan that replaced it [Units: s]
  double drift_mm = 0.0;
  double drift_deg = 0.0;
};

/// The board as the link reports it: the map's starting board with every element the element topic
/// mentioned where it said (held ones at their robot's latest pose); ids the map does not have are ignored.
BoardState board_from_telemetry(const Map& map, const telemetry::LiveState& state);

/// Everything drawn of the link's robots at one moment: shared by live mode and replay.
void draw_live(const Map& map, const telemetry::LiveState& state, const std::vector<Ghost>& ghosts,
               const MatchLayers& layers, DrawSink& sink);

/// Predicts ghosts for the robots of `state` with a plan (see Ghost) at receive time `now_s`.
class GhostTracker {
 public:
  explicit GhostTracker(const Map& map) : map_(&map) {}
  /// Notes new plans (a plan that differs from the last one of its robot starts a new prediction from the
  /// robot's pose at `rx_s`). Call after every applied frame, with its receive time.
  void observe(const telemetry::LiveState& state, double rx_s);
  std::vector<Ghost> ghosts(const telemetry::LiveState& state, double now_s) const;
  /// The ghost of `robot` at `now_s`, or nullopt when it has no plan (or no pose) yet.
  std::optional<Ghost> ghost(const telemetry::LiveState& state, const std::string& robot, double now_s) const;
  /// Every finished decision's drift, oldest first (the last kMaxDecisionDrifts).
  const std::vector<DecisionDrift>& decision_drifts() const { return drifts_; }
  static constexpr std::size_t kMaxDecisionDrifts = 1000;

 private:
  struct Track {
    std::string robot;
    std::vector<Vec2> path;
    Pose start;
    double since_s = 0.0;
  };
  std::optional<Ghost> ghost_of(const Track& t, const telemetry::LiveState& state, double now_s) const;

  const Map* map_;
  std::vector<Track> tracks_;
  std::vector<DecisionDrift> drifts_;
};

/// The ghost drift as signals (docs/telemetry.md): `ghost[ROBOT].drift_mm` and `ghost[ROBOT].drift_deg`, one
/// sample at every applied pose message of ROBOT once it has a ghost, the drift at that message's receive
/// time (GhostTracker::ghost). "ghost" is no topic of the link: the workbench derives it from the pose and
/// plan topics with the map's motion model, for live links and replays alike.
inline constexpr const char* kGhostTopic = "ghost";

/// `names` (a file's or a link's signals, sorted) with both drift signals of every robot that has plan
/// messages (a `plan[ROBOT].` name) added, still sorted.
std::vector<std::string> with_ghost_signals(std::vector<std::string> names);

/// Parses a signal list as telemetry::parse_signal_list and checks its ghost names (ROBOT given, field
/// drift_mm or drift_deg); nullopt with `error` naming the bad one.
std::optional<std::vector<telemetry::SignalRef>> parse_signals(const std::string& names, std::string& error);

/// The extractor for `refs` with the ghost topic as a derived one (see telemetry::SignalExtractor).
telemetry::SignalExtractor signal_extractor(const std::vector<telemetry::SignalRef>& refs);

/// Appends `g` (the ghost of a robot at time `t_s`) to the matching ghost series of `x`.
void append_ghost(telemetry::SignalExtractor& x, const Ghost& g, double t_s);

/// Signals of `frames` (a recording) as telemetry::extract_signals gives them, the ghost drift included:
/// with ghost names the frames are applied to a LiveState on `map` with a GhostTracker, as a replay does.
std::vector<telemetry::SignalSeries> extract_signals_with_ghosts(const Map& map,
                                                                const std::vector<telemetry::RecordedFrame>& frames,
                                                                const std::vector<telemetry::SignalRef>& refs,
                                                                telemetry::LiveConfig config = {});

/// How much of a live link the view keeps for its signal plots: the frames of the last max_age_s, at most
/// max_frames of them and max_bytes of their bytes (whichever bound is reached drops the oldest frames, and
/// the signals' samples older than the oldest frame kept). Against a hostile fast sender the bytes bound
/// holds: a frame is at most kMaxPayloadBytes of payload plus its topic and timestamp.
struct LiveHistoryLimits {
  double max_age_s = 600.0;              ///< ten minutes: several matches [Units: s] [Limit: > 0]
  std::size_t max_frames = 200'000;      ///< [Limit: >= 1]
  std::size_t max_bytes = 64u << 20;     ///< topic, payload, timestamp and sizeof(RecordedFrame) per frame [Units: bytes]
};

class LiveView {
 public:
  /// `map` (the field the robot plays on) must outlive the view.
  LiveView(const Map& map, std::unique_ptr<telemetry::FrameSource> source, telemetry::LiveConfig config = {},
           LiveHistoryLimits history = {});
  ~LiveView();

  /// Takes what the source received and applies it; `now_s` is the receiver's clock. Frames are also written
  /// to the recording when one is open.
  void update(double now_s);
  /// Starts recording every received frame to `path` (JSON Lines); false with error() when it cannot.
  bool start_recording(const std::string& path, const std::string& started);
  void stop_recording();
  bool recording() const { return writer_ != nullptr; }
  const std::string& error() const { return error_; }

  const telemetry::LiveState& state() const { return state_; }
  double now() const { return now_s_; }
  std::vector<Ghost> ghosts() const { return ghosts_.ghosts(state_, now_s_); }
  const std::vector<DecisionDrift>& decision_drifts() const { return ghosts_.decision_drifts(); }
  const telemetry::FrameSource& source() const { return *source_; }
  /// One line: status, rate, age, latency, counts, protocol version.
  std::string status_line() const;
  void draw(const MatchLayers& layers, DrawSink& sink) const;

  /// The frames kept for the signals, oldest first (see LiveHistoryLimits), and their bytes as counted there.
  const std::deque<telemetry::RecordedFrame>& history() const { return history_; }
  std::size_t history_bytes() const { return history_bytes_; }
  const LiveHistoryLimits& history_limits() const { return limits_; }
  /// The signals the link has offered so far (telemetry::SignalCatalog, with the ghost drift).
  std::vector<std::string> available_signals() const { return with_ghost_signals(catalog_.names()); }
  /// Chooses the plotted signals (as ReplaySession::set_signals; "" or "none" for none): their samples are
  /// taken from the history at once, then appended as frames arrive. A name the link has not sent yet is
  /// accepted (its values may come); false with `error` only for a bad name.
  bool set_signals(const std::string& names, std::string& error);
  /// The chosen signals over the history: receive times on the view's clock.
  const std::vector<telemetry::SignalSeries>& signals() const { return signals_.series(); }
  std::string signals_csv() const { return telemetry::signals_csv(signals_.series()); }

 private:
  struct DriftSample {
    double t_s;
    Ghost ghost;
  };
  void keep(const telemetry::RecordedFrame& f);
  void forget_old(double now_s);

  const Map& map_;
  std::unique_ptr<telemetry::FrameSource> source_;
  telemetry::LiveState state_;
  GhostTracker ghosts_;
  LiveHistoryLimits limits_;
  std::deque<telemetry::RecordedFrame> history_;
  std::size_t history_bytes_ = 0;
  std::deque<DriftSample> drifts_;  ///< every pose's ghost over the history, for signals chosen later
  telemetry::SignalCatalog catalog_;
  telemetry::SignalExtractor signals_;
  std::unique_ptr<telemetry::RecordingWriter> writer_;
  std::vector<telemetry::RecordedFrame> scratch_;
  std::uint64_t dropped_seen_ = 0;
  std::uint64_t bad_framing_seen_ = 0;
  double now_s_ = 0.0;
  std::string error_;
};

/// One event of a replayed file (the `event` topic), for the replay's event list and timeline markers.
struct ReplayEvent {
  double t_s = 0.0;  ///< receive time [Units: s]
  std::string robot;
  std::string kind;
  std::string detail;  ///< printable (decoded text)
};

/// The score at one `match` message of a replayed file.
struct ReplayScore {
  double t_s = 0.0;
  int score = 0;
  int opponent_score = 0;
};

/// A recording (or match record) on a timeline: play, pause, speed, seek; the state at the cursor is the
/// state after applying every frame received up to it, exactly as live mode had it.
class ReplaySession : public Playback {
 public:
  ReplaySession(const Map& map, telemetry::RecordingContents recording, telemetry::LiveConfig config = {});

  double start_s() const { return start_s_; }
  double end_s() const { return end_s_; }
  double cursor_s() const { return cursor_s_; }
  /// Frames applied so far: [0, frames_applied()) of frames().
  std::size_t frames_applied() const { return next_; }
  const std::vector<telemetry::RecordedFrame>& frames() const { return recording_.frames; }
  const telemetry::RecordingContents& recording() const { return recording_; }

  /// Advances the cursor by `wall_s` × speed while playing (pauses at the end).
  void update(double wall_s);
  /// Moves the cursor; going back re-applies from the nearest checkpoint before it.
  void seek(double t_s);

  const telemetry::LiveState& state() const { return *state_; }
  std::vector<Ghost> ghosts() const { return ghosts_.ghosts(*state_, cursor_s_); }
  const std::vector<DecisionDrift>& decision_drifts() const { return ghosts_.decision_drifts(); }
  void draw(const MatchLayers& layers, DrawSink& sink) const;

  /// Every valid event message of the file, in file order (decoded once).
  const std::vector<ReplayEvent>& events() const { return events_; }
  /// Every valid match message's score, in file order: the score over time.
  const std::vector<ReplayScore>& scores() const { return scores_; }
  /// Moves the cursor to event `index` (clicking it in the list): to the first match message at or after it,
  /// the end of the tick that brought the event and its board. False when there is no such event.
  bool seek_event(std::size_t index);
  /// Index of the last event at or before the cursor, or nullopt before the first.
  std::optional<std::size_t> event_at_cursor() const;

  /// The signals the file offers (telemetry::available_signals), and the ones chosen for the plots.
  /// Worked out on the first call (when the signal list is first opened), not when the file is opened.
  const std::vector<std::string>& available_signals() const {
    if (!available_) available_ = with_ghost_signals(telemetry::available_signals(recording_.frames));
    return *available_;
  }
  /// Chooses the plotted signals (`TOPIC.FIELD` or `TOPIC[ROBOT].FIELD`, comma-separated; "" for none);
  /// false with `error` for a bad name or one without any value in the file.
  bool set_signals(const std::string& names, std::string& error);
  const std::vector<telemetry::SignalSeries>& signals() const { return signals_; }
  /// Changes with every set_signals (unique across replays): what a drawing cache of signals() is keyed on.
  std::uint64_t signals_revision() const { return signals_revision_; }
  /// The chosen signals as CSV (telemetry::signals_csv).
  std::string signals_csv() const { return telemetry::signals_csv(signals_); }
  /// The part of the time axis (seconds from start_s()) the replay's charts show, shared by all of them:
  /// zoomed and panned with the mouse or `replay-view`; the full span for a newly opened file.
  chart::XView& chart_view() { return chart_view_; }
  const chart::XView& chart_view() const { return chart_view_; }

 private:
  void apply_until(double t_s);

  const Map& map_;
  telemetry::RecordingContents recording_;
  std::vector<ReplayEvent> events_;
  std::vector<ReplayScore> scores_;
  mutable std::optional<std::vector<std::string>> available_;
  std::vector<telemetry::SignalSeries> signals_;
  std::uint64_t signals_revision_ = 0;
  chart::XView chart_view_;
  telemetry::LiveConfig config_;
  std::unique_ptr<telemetry::LiveState> state_;
  GhostTracker ghosts_;
  struct Checkpoint {
    std::size_t next = 0;  ///< frames applied
    telemetry::LiveState state;
    GhostTracker ghosts;
  };
  /// Every kCheckpointFrames frames, for seeking back.
  std::vector<Checkpoint> checkpoints_;
  std::size_t next_ = 0;
  double start_s_ = 0.0;
  double end_s_ = 0.0;
  double cursor_s_ = 0.0;
};

}  // namespace eurosim::workbench
