#pragma once
/// Match records as JSON Lines: a header line (`"format"` and `"version"`: telemetry::kMatchRecordFormat and
/// kMatchRecordVersion), then one message per line in the topic schema the live telemetry uses
/// (`{"t": seconds, "topic": ..., "payload": {..., "v": 1}}`, written by telemetry::match_record_line), so
/// one writer and one replay path serve a simulated match and a recorded robot.
#include <cstdint>
#include <string>

#include "core/match/Match.h"
#include "core/telemetry/Telemetry.h"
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
/// "event" message, every element change as an "element" message and every score change as a "score"
/// message at its time, in time order.
std::string record_to_jsonl(const Match& m, const RecordHeader& header);

/// The telemetry of an element change and of a score change, in table coordinates (`frame` mirrors back a
/// green robot's match; null: as played). The emulator sends them and records store them.
telemetry::ElementMsg element_message(const Match& m, const ElementChange& c, const OwnFrame* frame);
telemetry::ScoreMsg score_message(const ScoreChange& c, const OwnFrame* frame);

/// FNV-1a 64 of the record text, as 16 hex digits: the golden hash of determinism tests.
std::string record_hash(const std::string& jsonl);

}  // namespace eurosim::match
