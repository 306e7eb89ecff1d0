#pragma once
/// Signals over time from telemetry frames (a recording, a match record, or frames received live): any
/// numeric field of any topic as a series of (time, value), for the Live and Replay tabs' plots and for
/// `eurosim replay FILE --csv SIGNAL,...`. Booleans count as 0/1. Two fields are made for every topic:
/// `latency_ms` (receive time − the sender's timestamp) and `rate_hz` (messages of that topic, and robot, in
/// the last second).
///
/// A signal is named `TOPIC.FIELD`, or `TOPIC[ROBOT].FIELD` to take only the messages about one robot
/// (payloads with `"robot": ROBOT`); nested objects add `.KEY` (`actuators[main].angles_rad.arm_left`).
/// Without `[ROBOT]` every message of the topic counts.
#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/telemetry/Recording.h"

namespace eurosim::telemetry {

struct SignalRef {
  std::string topic;
  std::string robot;  ///< empty: any
  std::string field;  ///< dotted path inside the payload, or "latency_ms" / "rate_hz"
  std::string name() const;  ///< the text it was parsed from, canonical
};

/// Signals in one request at most, and bytes of one signal name.
inline constexpr std::size_t kMaxSignals = 64;
inline constexpr std::size_t kMaxSignalNameBytes = 200;

/// Parses `TOPIC[.FIELD...]` names separated by commas; nullopt with `error` naming the bad one.
std::optional<std::vector<SignalRef>> parse_signal_list(std::string_view text, std::string& error);

struct SignalSeries {
  SignalRef ref;
  std::vector<double> t_s;    ///< receive times, non-decreasing for a recording [Units: s]
  std::vector<double> value;
};

/// Signals extracted frame by frame, for a live link: add() appends the samples one frame gives (parsing its
/// payload only when a chosen signal has its topic), drop_before() forgets the samples older than a time (the
/// oldest frame a live view still keeps). extract_signals is this over a whole vector, so both give the same
/// series. Memory: the series' samples, and for rate_hz the receive times of the last second of at most
/// kMaxRateWindows topics and robots (messages about further robots get no rate_hz sample).
class SignalExtractor {
 public:
  /// `derived_topics`: topics whose signals the caller computes and append()s itself (the workbench's ghost
  /// drift); frames that claim such a topic give them no sample.
  explicit SignalExtractor(std::vector<SignalRef> refs = {}, std::vector<std::string> derived_topics = {});
  /// True when a frame of `topic` can give a sample of a chosen signal.
  bool wants(std::string_view topic) const;
  /// The samples of one frame received after the ones before (a receive time before the last one's is kept
  /// as it comes: a recording's clock may step back).
  void add(const RecordedFrame& f);
  /// A sample of series `index` computed by the caller (a derived topic's signal). [Limit: index < series().size()]
  void append(std::size_t index, double t_s, double value);
  /// Forgets every sample received before `t_s` (of receive times in order: the samples before the first one
  /// at or after `t_s`).
  void drop_before(double t_s);
  /// One series per chosen signal, in the order they were given.
  const std::vector<SignalSeries>& series() const { return series_; }
  std::vector<SignalSeries> take() { return std::move(series_); }
  static constexpr std::size_t kMaxRateWindows = 64;

 private:
  std::vector<SignalSeries> series_;
  std::vector<bool> derived_;  ///< per series: its topic is a derived one
  std::vector<std::string> rate_topics_;  ///< topics with a rate_hz signal
  std::map<std::pair<std::string, std::string>, std::deque<double>> recent_;  ///< (topic, robot) → receive times
};

/// Every frame that carries the field; frames whose payload is not a JSON object (or the field not a
/// number or bool) are skipped. Linear in the frames.
std::vector<SignalSeries> extract_signals(const std::vector<RecordedFrame>& frames, const std::vector<SignalRef>& refs);

/// The signals frames offer, collected frame by frame (a live link's list grows as topics and robots appear):
/// the numeric leaves of the first message of each topic and robot, plus latency_ms and rate_hz. Bounded:
/// at most `limit` names, and as many topic-and-robot pairs looked at.
class SignalCatalog {
 public:
  explicit SignalCatalog(std::size_t limit = 1000) : limit_(limit) {}
  void add(const RecordedFrame& f);
  /// Sorted by name, at most the limit.
  std::vector<std::string> names() const;
  /// Topic-and-robot pairs whose fields were collected. [Limit: <= the limit]
  std::size_t pairs_seen() const { return seen_.size(); }

 private:
  std::size_t limit_;
  std::set<std::string> names_;
  std::set<std::pair<std::string, std::string>> seen_;  ///< (topic, robot) whose fields were collected
};

/// Every signal the frames offer (numeric leaves of each topic and robot, plus latency_ms and rate_hz),
/// sorted by name, at most `limit`.
std::vector<std::string> available_signals(const std::vector<RecordedFrame>& frames, std::size_t limit = 1000);

/// The series as CSV: `t_s,NAME,...` then one row per time at which any series has a value, the other
/// cells empty. Numbers with 9 significant digits.
std::string signals_csv(const std::vector<SignalSeries>& series);

}  // namespace eurosim::telemetry
