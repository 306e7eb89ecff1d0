#pragma once
/// Match records as JSON Lines: a header line (`"format"` and `"version"`: telemetry::kMatchRecordFormat and
/// kMatchRecordVersion), then one message per line in the topic schema the live telemetry uses
/// (`{"t": seconds, "topic": ..., "payload": {..., "v": 1}}`, written by telemetry::match_record_line), so
/// one writer and one replay path serve a simulated match and a recorded robot.
#include <cstdint>
#include <string>

#include "core/match/Match.h"
#include "core/world/TeamFrame.h"

namespace eurosim::match {

struct RecordHeader {
  std::string map;
  std::uint64_t seed = 0;
  std::string opponent;
  std::string program_version;
  /// Our colour on the table. With `frame` mirrored (our robot green: the engine played the mirror image),
  /// poses are written in table coordinates and the rear left/right sensors swap sides.
  std::string team = "yellow";
  OwnFrame const* frame = nullptr;
};

/// Every tick as "pose" (both robots), "controller", "sensors" and "match" messages, plus every event as an
/// "event" message at its time, in time order.
std::string record_to_jsonl(const Match& m, const RecordHeader& header);

/// FNV-1a 64 of the record text, as 16 hex digits: the golden hash of determinism tests.
std::string record_hash(const std::string& jsonl);

}  // namespace eurosim::match
