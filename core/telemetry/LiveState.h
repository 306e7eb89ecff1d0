#pragma once
/// What the live view knows about the robots at the other end of the telemetry link, fed with decoded
/// messages and their receive times. Memory is bounded whatever arrives: a fixed number of robots, a ring
/// buffer of poses per robot, a ring of recent events. No clock reads: every time is seconds on the
/// receiver's clock passed in by the caller, so tests give exact times.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/telemetry/Telemetry.h"

namespace eurosim::telemetry {

struct LiveConfig {
  std::size_t history_length = 600;   ///< poses kept per robot (60 s at 10 Hz) [Limit: >= 1]
  std::size_t max_robots = 8;         ///< robots tracked; messages about further robots are ignored [Limit: >= 1]
  std::size_t event_log_length = 200; ///< recent events kept [Limit: >= 1]
  std::size_t latency_window = 101;   ///< messages the latency median is taken over [Limit: >= 1]
  double stale_after_s = 0.5;         ///< Connected while the last valid message is at most this old [Units: s]
  double lost_after_s = 3.0;          ///< Stale until then, Disconnected after [Units: s] [Limit: >= stale_after_s]
};

enum class LinkStatus : std::uint8_t { Disconnected, Connected, Stale };
const char* to_string(LinkStatus s);

/// A fixed-capacity ring: pushing onto a full ring drops the oldest item.
template <class T>
class Ring {
 public:
  explicit Ring(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}
  void push(T item) {
    if (items_.size() < capacity_) {
      items_.push_back(std::move(item));
    } else {
      items_[head_] = std::move(item);
      head_ = (head_ + 1) % capacity_;
    }
  }
  std::size_t size() const { return items_.size(); }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return items_.empty(); }
  /// Item `i` counted from the oldest (0) to the newest (size() - 1).
  const T& operator[](std::size_t i) const { return items_[(head_ + i) % items_.size()]; }
  const T& newest() const { return (*this)[items_.size() - 1]; }

 private:
  std::size_t capacity_;
  std::size_t head_ = 0;  ///< index of the oldest item once full
  std::vector<T> items_;
};

struct TimedPose {
  double rx_s = 0.0;  ///< receive time
  Pose pose;
};
struct TimedEvent {
  double rx_s = 0.0;
  EventMsg event;
};

/// The latest of each per-robot topic, with its receive time.
struct RobotView {
  explicit RobotView(std::string robot_name, std::size_t history_length)
      : name(std::move(robot_name)), history(history_length) {}
  std::string name;
  std::optional<PoseMsg> pose;
  std::optional<SensorsMsg> sensors;
  std::optional<ActuatorsMsg> actuators;
  std::optional<ControllerMsg> controller;
  std::optional<PlanMsg> plan;
  double last_rx_s = 0.0;  ///< receive time of the robot's latest message
  Ring<TimedPose> history;
};

struct LinkCounters {
  std::uint64_t received = 0;  ///< every message passed to apply()
  std::uint64_t valid = 0;
  std::uint64_t invalid = 0;
  std::array<std::uint64_t, kProblemCount> invalid_by_problem{};  ///< indexed by Problem
  std::uint64_t dropped = 0;            ///< lost before decoding (queue overflow), as reported by the network layer
  std::uint64_t bad_framing = 0;        ///< discarded before decoding: not exactly 3 frames (network layer)
  std::uint64_t version_mismatches = 0; ///< payloads with a "v" that is a number other than kProtocolVersion
  int last_version_seen = 0;            ///< the last such "v" (0 when none)
  std::uint64_t ignored_robots = 0;     ///< valid messages about robots beyond LiveConfig::max_robots
  std::uint64_t elements_ignored = 0;   ///< element messages about new ids beyond LiveState::kMaxElementStates
};

class LiveState {
 public:
  explicit LiveState(LiveConfig config = {});

  /// Takes one decoded message received at `rx_s`: counts it, and when valid, applies it.
  void apply(double rx_s, const Decoded& d);
  /// Messages the network layer lost before decoding (receive queue overflow).
  void add_dropped(std::uint64_t count) { counters_.dropped += count; }
  /// Messages the network layer discarded for their number of frames (counted as bad framing).
  void add_bad_framing(std::uint64_t count) { counters_.bad_framing += count; }

  /// Connected, Stale or Disconnected at `now_s` (see LiveConfig).
  LinkStatus status(double now_s) const;
  /// Valid messages per second over the last second before `now_s` (counted in 0.1 s buckets, so the window
  /// is between 0.9 and 1 s long). [Units: 1/s]
  double message_rate_hz(double now_s) const;
  /// Age of the last valid message at `now_s`; nullopt when none arrived yet. [Units: s]
  std::optional<double> age_s(double now_s) const;
  /// Median of (receive time - sender timestamp) over the last LiveConfig::latency_window valid messages.
  /// It includes the offset between the sender's and the receiver's clocks (unsynchronised machines can give
  /// a negative or a huge value): compare it over time rather than read it as transport delay. [Units: s]
  std::optional<double> latency_median_s() const;

  const LinkCounters& counters() const { return counters_; }
  const std::vector<RobotView>& robots() const { return robots_; }
  const RobotView* robot(const std::string& name) const;
  const std::optional<MatchMsg>& match() const { return match_; }
  const std::optional<OpponentMsg>& opponent() const { return opponent_; }
  const Ring<TimedEvent>& events() const { return events_; }
  /// The latest state of every element the link reported (element topic), by id.
  const std::map<std::string, ElementMsg>& elements() const { return elements_; }
  /// The latest score per rule of each team (score topic): [0] yellow, [1] green.
  const std::array<std::optional<ScoreMsg>, 2>& scores() const { return scores_; }
  /// Distinct element ids kept at most.
  static constexpr std::size_t kMaxElementStates = 1000;
  /// The last rejection's message (for the status line), empty when none; always printable (Text.h).
  const std::string& last_error() const { return last_error_; }
  const LiveConfig& config() const { return config_; }

 private:
  static constexpr int kRateBuckets = 10;
  static constexpr double kRateBucketS = 0.1;

  RobotView* robot_for(const std::string& name);
  void count_rate(double rx_s);
  void apply_message(double rx_s, const Message& m);

  LiveConfig config_;
  LinkCounters counters_;
  std::vector<RobotView> robots_;
  std::optional<MatchMsg> match_;
  std::optional<OpponentMsg> opponent_;
  Ring<TimedEvent> events_;
  std::map<std::string, ElementMsg> elements_;
  std::array<std::optional<ScoreMsg>, 2> scores_;
  Ring<double> latencies_s_;
  std::optional<double> last_valid_rx_s_;
  std::array<std::int64_t, kRateBuckets> bucket_index_{};
  std::array<std::uint64_t, kRateBuckets> bucket_count_{};
  std::string last_error_;
};

}  // namespace eurosim::telemetry
