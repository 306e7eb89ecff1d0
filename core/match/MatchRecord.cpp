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

telemetry::ElementMsg element_message(const Match& m, const ElementChange& c, const OwnFrame* frame) {
  const ElementState& s = c.state;
  return {m.map().elements[c.element].name, frame != nullptr ? frame->point(s.position_mm) : s.position_mm, s.held_by, s.upright,
          s.popcorn, s.closed, s.stack, s.level, s.walkway, s.steps_covered, s.placed};
}

telemetry::ScoreMsg score_message(const ScoreChange& c, const OwnFrame* frame) {
  // The engine plays a green robot as yellow on the mirror image: its yellow is the table's green.
  const Team team = frame != nullptr && frame->mirrored ? opposite(c.team) : c.team;
  const ScoreBreakdown& b = c.score;
  return {to_string(team), b.stands, b.spotlights, b.clapperboards, b.popcorn, b.carpets, b.climbing, b.bonus, b.penalties, b.total};
}

std::string record_to_jsonl(const Match& m, const RecordHeader& h) {
  std::string out = header_line(h);
  std::size_t e = 0, el = 0, sc = 0;
  const auto& events = m.events();
  const auto& elements = m.element_changes();
  const auto& scores = m.score_changes();
  // Up to time `t`: the events in the order they happened, then the element and score changes.
  const auto until = [&](double t) {
    for (; e < events.size() && events[e].t <= t + 1e-9; ++e) out += telemetry::match_record_line(events[e].t, event_message(events[e]));
    for (; el < elements.size() && elements[el].t <= t + 1e-9; ++el) {
      out += telemetry::match_record_line(elements[el].t, element_message(m, elements[el], h.frame));
    }
    for (; sc < scores.size() && scores[sc].t <= t + 1e-9; ++sc) {
      out += telemetry::match_record_line(scores[sc].t, score_message(scores[sc], h.frame));
    }
  };
  for (const TickRecord& r : m.record()) {
    until(r.t);
    out += tick_lines(r, h);
  }
  until(1e300);
  return out;
}

std::string record_hash(const std::string& jsonl) { return content_hash(jsonl); }

}  // namespace eurosim::match
