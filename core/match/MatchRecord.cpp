#include "core/match/MatchRecord.h"

#include <nlohmann/json.hpp>

#include "core/common/Hash.h"
#include "core/common/JsonReader.h"
#include "core/telemetry/Recording.h"

namespace eurosim::match {
namespace {

telemetry::Message pose_message(const RobotSnapshot& r, const OwnFrame* frame) {
  return telemetry::PoseMsg{r.name, frame != nullptr ? frame->pose(r.pose) : r.pose, r.moving};
}

telemetry::Message event_message(const MatchEvent& e) { return telemetry::EventMsg{e.robot, e.kind, e.detail}; }

std::string header_line(const RecordHeader& h) {
  const nlohmann::ordered_json j = {{"format", telemetry::kMatchRecordFormat}, {"version", telemetry::kMatchRecordVersion},
                                    {"map", h.map},          {"seed", h.seed},
                                    {"opponent", h.opponent}, {"team", h.team},
                                    {"program_version", h.program_version}};
  return dump_json(j) + "\n";
}

/// One tick's messages in record order: both poses, the controller, the sensors, the match.
std::string tick_lines(const TickRecord& r, const RecordHeader& h) {
  std::string out = telemetry::match_record_line(r.t, pose_message(r.ours, h.frame));
  out += telemetry::match_record_line(r.t, pose_message(r.opponent, h.frame));
  // A simulated robot has no MotorController queue: driving and queue_length stay unset (not written).
  out += telemetry::match_record_line(r.t, telemetry::ControllerMsg{r.ours.name, to_string(r.ours.state), r.ours.target, false, 0,
                                                      r.ours.gripper_closed, r.ours.arm_out, r.ours.final_drive});
  const bool swap = h.frame != nullptr && h.frame->mirrored;  // a mirror swaps left and right
  out += telemetry::match_record_line(r.t, telemetry::SensorsMsg{r.ours.name, r.sensors[0], r.sensors[swap ? 2 : 1], r.sensors[swap ? 1 : 2]});
  out += telemetry::match_record_line(r.t, telemetry::MatchMsg{r.t, r.score_ours, r.score_opponent, h.team});
  return out;
}

}  // namespace

std::string record_to_jsonl(const Match& m, const RecordHeader& h) {
  std::string out = header_line(h);
  std::size_t e = 0;
  const auto& events = m.events();
  for (const TickRecord& r : m.record()) {
    // Events up to this tick's time come first, in the order they happened.
    for (; e < events.size() && events[e].t <= r.t + 1e-9; ++e) out += telemetry::match_record_line(events[e].t, event_message(events[e]));
    out += tick_lines(r, h);
  }
  for (; e < events.size(); ++e) out += telemetry::match_record_line(events[e].t, event_message(events[e]));
  return out;
}

std::string record_hash(const std::string& jsonl) { return content_hash(jsonl); }

}  // namespace eurosim::match
