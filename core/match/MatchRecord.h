#pragma once
/// Match records as JSON Lines: a header line (`"format"` and `"version"`: telemetry::kMatchRecordFormat and
/// kMatchRecordVersion), then one message per line in the topic schema the live telemetry uses
/// (`{"t": seconds, "topic": ..., "payload": {..., "v": 1}}`, written by telemetry::match_record_line), so
/// one writer and one replay path serve a simulated match and a recorded robot.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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
/// "event" message, every element change as an "element" message, every score change as a "score"
/// message at its time, and our robot's "plan" whenever it changes (PlanMessages), in time order.
std::string record_to_jsonl(const Match& m, const RecordHeader& header);

/// The telemetry of an element change and of a score change, in table coordinates (`frame` mirrors back a
/// green robot's match; null: as played). The emulator sends them and records store them.
telemetry::ElementMsg element_message(const Match& m, const ElementChange& c, const OwnFrame* frame);
telemetry::ScoreMsg score_message(const ScoreChange& c, const OwnFrame* frame);

/// One tick's messages in record order: both poses, the controller, the sensors, the match (in table
/// coordinates with `header.frame`).
std::vector<telemetry::Message> tick_messages(const TickRecord& r, const RecordHeader& header);

/// The latest state of every element that changed so far, then both teams' scores (those that changed): the
/// whole board for a viewer that joined late or lost messages. Table coordinates with `frame` (null: as played).
std::vector<telemetry::Message> board_messages(const Match& m, const OwnFrame* frame);

/// The "plan" messages of one robot (docs/telemetry.md): one whenever the robot starts a new route or a new
/// action, with the action's target as its one step and the waypoints still to drive, so that a viewer's
/// ghost (workbench::GhostTracker) can follow the plan beside the robot's pose. A path that only lost the
/// waypoints the robot reached is the same plan and gives no message.
class PlanMessages {
 public:
  /// The plan message for `r` at this moment when its plan changed since the last call, or nothing.
  std::optional<telemetry::PlanMsg> next(const RobotSnapshot& r, const OwnFrame* frame);

 private:
  bool started_ = false;
  int decision_ = -1;
  int step_ = -1;
  std::string target_;
  std::vector<Vec2> path_;
};

/// One message of a match record and its match time. [Units: s]
struct TimedMessage {
  double t = 0.0;
  telemetry::Message message;
};

/// A match record as a stream of messages, the one source of record_to_jsonl's lines and of a match's live
/// telemetry (`eurosim sim --robot --telemetry`): after every Match::step(), next() gives what the match
/// logged since the last call in record order: up to each tick's time its new events, element changes and
/// score changes, then the tick's messages (tick_messages).
class RecordStream {
 public:
  explicit RecordStream(RecordHeader header) : header_(std::move(header)) {}
  /// Appends the messages of the ticks recorded since the last call (at most `max_ticks` of them) to `out`;
  /// the number of ticks given.
  std::size_t next(const Match& m, std::vector<TimedMessage>& out, std::size_t max_ticks = SIZE_MAX);
  /// Appends every change and event not given yet (those after the last tick) to `out`.
  void rest(const Match& m, std::vector<TimedMessage>& out) { changes_until(m, 1e300, out); }

 private:
  void changes_until(const Match& m, double t_s, std::vector<TimedMessage>& out);

  RecordHeader header_;
  std::size_t ticks_ = 0, events_ = 0, elements_ = 0, scores_ = 0;
  PlanMessages plans_;
};

/// FNV-1a 64 of the record text, as 16 hex digits: the golden hash of determinism tests.
std::string record_hash(const std::string& jsonl);

}  // namespace eurosim::match
