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
#include <optional>
#include <string>
#include <string_view>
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

/// Every frame that carries the field; frames whose payload is not a JSON object (or the field not a
/// number or bool) are skipped. Linear in the frames.
std::vector<SignalSeries> extract_signals(const std::vector<RecordedFrame>& frames, const std::vector<SignalRef>& refs);

/// Every signal the frames offer (numeric leaves of each topic and robot, plus latency_ms and rate_hz),
/// sorted by name, at most `limit`.
std::vector<std::string> available_signals(const std::vector<RecordedFrame>& frames, std::size_t limit = 1000);

/// The series as CSV: `t_s,NAME,...` then one row per time at which any series has a value, the other
/// cells empty. Numbers with 9 significant digits.
std::string signals_csv(const std::vector<SignalSeries>& series);

}  // namespace eurosim::telemetry
