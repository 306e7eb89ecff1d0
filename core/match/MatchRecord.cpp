#include "core/match/MatchRecord.h"

#include <nlohmann/json.hpp>

#include "core/common/Hash.h"

namespace eurosim::match {
namespace {

using J = nlohmann::ordered_json;

std::string line(double t, const char* topic, J payload) {
  payload["v"] = kRecordVersion;
  return J{{"t", t}, {"topic", topic}, {"payload", std::move(payload)}}.dump() + "\n";
}

J pose_payload(const RobotSnapshot& r, const OwnFrame* frame) {
  const Pose p = frame != nullptr ? frame->pose(r.pose) : r.pose;
  return J{{"robot", r.name}, {"x_mm", p.position_mm.x}, {"y_mm", p.position_mm.y},
           {"theta_rad", p.theta_rad}, {"moving", r.moving}};
}

}  // namespace

std::string record_to_jsonl(const Match& m, const RecordHeader& h) {
  std::string out = J{{"format", "eurosim-record"}, {"version", kRecordVersion}, {"map", h.map}, {"seed", h.seed},
                      {"opponent", h.opponent}, {"team", h.team}, {"program_version", h.program_version}}
                        .dump() +
                    "\n";
  std::size_t e = 0;
  const auto& events = m.events();
  for (const TickRecord& r : m.record()) {
    // Events up to this tick's time come first, in the order they happened.
    for (; e < events.size() && events[e].t <= r.t + 1e-9; ++e) {
      out += line(events[e].t, "event", J{{"robot", events[e].robot}, {"kind", events[e].kind}, {"detail", events[e].detail}});
    }
    out += line(r.t, "pose", pose_payload(r.ours, h.frame));
    out += line(r.t, "pose", pose_payload(r.opponent, h.frame));
    out += line(r.t, "controller", J{{"robot", r.ours.name}, {"state", to_string(r.ours.state)}, {"target", r.ours.target},
                                     {"gripper_closed", r.ours.gripper_closed}, {"arm_out", r.ours.arm_out},
                                     {"final_drive", r.ours.final_drive}});
    const bool swap = h.frame != nullptr && h.frame->mirrored;  // a mirror swaps left and right
    out += line(r.t, "sensors", J{{"robot", r.ours.name}, {"front_mm", r.sensors[0]},
                                  {"rear_left_mm", r.sensors[swap ? 2 : 1]}, {"rear_right_mm", r.sensors[swap ? 1 : 2]}});
    out += line(r.t, "match", J{{"time_s", r.t}, {"score", r.score_ours}, {"opponent_score", r.score_opponent}, {"team", h.team}});
  }
  for (; e < events.size(); ++e) {
    out += line(events[e].t, "event", J{{"robot", events[e].robot}, {"kind", events[e].kind}, {"detail", events[e].detail}});
  }
  return out;
}

std::string record_hash(const std::string& jsonl) { return content_hash(jsonl); }

}  // namespace eurosim::match
