#include "core/telemetry/LiveState.h"

#include <algorithm>
#include <cmath>

#include "core/common/Text.h"

namespace eurosim::telemetry {
namespace {

/// The robot a message is about, or nullptr for the field-wide topics (match, opponent, event, element, score).
const std::string* robot_of(const Message& m) {
  return std::visit(
      [](const auto& msg) -> const std::string* {
        using T = std::decay_t<decltype(msg)>;
        if constexpr (std::is_same_v<T, MatchMsg> || std::is_same_v<T, OpponentMsg> || std::is_same_v<T, EventMsg> ||
                      std::is_same_v<T, ElementMsg> || std::is_same_v<T, ScoreMsg>) {
          return nullptr;
        } else {
          return &msg.robot;
        }
      },
      m);
}

/// The rate bucket of time `t_s`; times the caller got wrong (non-finite, absurd) land in bucket 0.
std::int64_t bucket_of(double t_s, double bucket_s) {
  const double b = std::floor(t_s / bucket_s);
  return std::isfinite(b) && std::abs(b) < 1e15 ? static_cast<std::int64_t>(b) : 0;
}

}  // namespace

const char* to_string(LinkStatus s) {
  switch (s) {
    case LinkStatus::Disconnected: return "disconnected";
    case LinkStatus::Connected: return "connected";
    case LinkStatus::Stale: return "stale";
  }
  return "?";
}

LiveState::LiveState(LiveConfig config)
    : config_(config), events_(config.event_log_length), latencies_s_(config.latency_window) {
  config_.max_robots = std::max<std::size_t>(config_.max_robots, 1);
  robots_.reserve(config_.max_robots);
  bucket_index_.fill(-1);
}

void LiveState::apply(double rx_s, const Decoded& d) {
  ++counters_.received;
  if (d.problem != Problem::None || !d.message) {
    ++counters_.invalid;
    ++counters_.invalid_by_problem[static_cast<std::size_t>(d.problem == Problem::None ? Problem::BadJson : d.problem)];
    if (d.problem == Problem::BadVersion && d.version != 0 && d.version != kProtocolVersion) {
      ++counters_.version_mismatches;
      counters_.last_version_seen = d.version;
    }
    last_error_ = printable(d.error);  // decoders already make it printable; the status line relies on it
    return;
  }
  ++counters_.valid;
  last_valid_rx_s_ = rx_s;
  latencies_s_.push(rx_s - d.timestamp_s);
  count_rate(rx_s);
  apply_message(rx_s, *d.message);
}

RobotView* LiveState::robot_for(const std::string& name) {
  for (RobotView& r : robots_) {
    if (r.name == name) return &r;
  }
  if (robots_.size() >= config_.max_robots) return nullptr;
  robots_.emplace_back(name, config_.history_length);
  return &robots_.back();
}

void LiveState::apply_message(double rx_s, const Message& m) {
  if (const std::string* name = robot_of(m)) {
    RobotView* r = robot_for(*name);
    if (!r) {
      ++counters_.ignored_robots;
      return;
    }
    r->last_rx_s = rx_s;
    std::visit(
        [&](const auto& msg) {
          using T = std::decay_t<decltype(msg)>;
          if constexpr (std::is_same_v<T, PoseMsg>) {
            r->pose = msg;
            r->history.push({rx_s, msg.pose});
          } else if constexpr (std::is_same_v<T, SensorsMsg>) {
            r->sensors = msg;
          } else if constexpr (std::is_same_v<T, ActuatorsMsg>) {
            r->actuators = msg;
          } else if constexpr (std::is_same_v<T, ControllerMsg>) {
            r->controller = msg;
          } else if constexpr (std::is_same_v<T, PlanMsg>) {
            r->plan = msg;
          }
        },
        m);
    return;
  }
  if (const auto* match = std::get_if<MatchMsg>(&m)) match_ = *match;
  if (const auto* opponent = std::get_if<OpponentMsg>(&m)) opponent_ = *opponent;
  if (const auto* event = std::get_if<EventMsg>(&m)) events_.push({rx_s, *event});
  if (const auto* element = std::get_if<ElementMsg>(&m)) {
    // A sender naming ever new elements cannot grow the state without bound: past the limit, new ids are
    // ignored (known ones still update).
    const auto it = elements_.find(element->id);
    if (it != elements_.end()) {
      it->second = *element;
    } else if (elements_.size() < kMaxElementStates) {
      elements_.emplace(element->id, *element);
    } else {
      ++counters_.elements_ignored;
    }
  }
  if (const auto* score = std::get_if<ScoreMsg>(&m)) scores_[score->team == "green" ? 1 : 0] = *score;
}

void LiveState::count_rate(double rx_s) {
  const std::int64_t b = bucket_of(rx_s, kRateBucketS);
  const std::size_t slot = static_cast<std::size_t>(((b % kRateBuckets) + kRateBuckets) % kRateBuckets);
  if (b < bucket_index_[slot]) return;  // older than the window this slot holds: out of the last second anyway
  if (b != bucket_index_[slot]) {
    bucket_index_[slot] = b;
    bucket_count_[slot] = 0;
  }
  ++bucket_count_[slot];
}

double LiveState::message_rate_hz(double now_s) const {
  const std::int64_t now = bucket_of(now_s, kRateBucketS);
  std::uint64_t n = 0;
  for (int i = 0; i < kRateBuckets; ++i) {
    if (bucket_index_[i] > now - kRateBuckets && bucket_index_[i] <= now) n += bucket_count_[i];
  }
  return static_cast<double>(n) / (kRateBuckets * kRateBucketS);
}

std::optional<double> LiveState::age_s(double now_s) const {
  if (!last_valid_rx_s_) return std::nullopt;
  return now_s - *last_valid_rx_s_;
}

LinkStatus LiveState::status(double now_s) const {
  const std::optional<double> age = age_s(now_s);
  if (!age || *age > config_.lost_after_s) return LinkStatus::Disconnected;
  return *age <= config_.stale_after_s ? LinkStatus::Connected : LinkStatus::Stale;
}

std::optional<double> LiveState::latency_median_s() const {
  if (latencies_s_.empty()) return std::nullopt;
  std::vector<double> v;
  v.reserve(latencies_s_.size());
  for (std::size_t i = 0; i < latencies_s_.size(); ++i) v.push_back(latencies_s_[i]);
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double upper = v[mid];
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return (lower + upper) / 2.0;
}

const RobotView* LiveState::robot(const std::string& name) const {
  for (const RobotView& r : robots_) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

}  // namespace eurosim::telemetry
