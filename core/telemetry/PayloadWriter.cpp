#include "core/telemetry/PayloadWriter.h"

namespace eurosim::telemetry::detail {
namespace {

using OJson = nlohmann::ordered_json;

OJson points_json(const std::vector<Vec2>& points) {
  OJson a = OJson::array();
  for (const Vec2& p : points) a.push_back(OJson::array({p.x, p.y}));
  return a;
}

OJson to_json(const PoseMsg& m) {
  return {{"robot", m.robot}, {"x_mm", m.pose.position_mm.x}, {"y_mm", m.pose.position_mm.y},
          {"theta_rad", m.pose.theta_rad}, {"moving", m.moving}};
}
OJson to_json(const SensorsMsg& m) {
  return {{"robot", m.robot}, {"front_mm", m.front_mm}, {"rear_left_mm", m.rear_left_mm},
          {"rear_right_mm", m.rear_right_mm}};
}
OJson to_json(const ActuatorsMsg& m) {
  OJson angles = OJson::object();
  for (const auto& [name, angle] : m.angles_rad) angles[name] = angle;
  return {{"robot", m.robot}, {"gripper_closed", m.gripper_closed}, {"arm_out", m.arm_out}, {"angles_rad", angles}};
}
OJson to_json(const ControllerMsg& m) {
  OJson j = {{"robot", m.robot},
             {"state", m.state},
             {"target", m.target},
             {"gripper_closed", m.gripper_closed},
             {"arm_out", m.arm_out},
             {"final_drive", m.final_drive}};
  // The MotorController's queue: a sender without one (a match record) leaves both at their defaults.
  if (m.driving || m.queue_length != 0) {
    j["driving"] = m.driving;
    j["queue_length"] = m.queue_length;
  }
  return j;
}
OJson to_json(const PlanMsg& m) {
  return {{"robot", m.robot}, {"target", m.target}, {"steps", m.steps}, {"path_mm", points_json(m.path_mm)}};
}
OJson to_json(const MatchMsg& m) {
  OJson j = {{"time_s", m.time_s}, {"score", m.score}, {"opponent_score", m.opponent_score}};
  if (!m.team.empty()) j["team"] = m.team;
  return j;
}
OJson to_json(const OpponentMsg& m) {
  OJson j = {{"x_mm", m.position_mm.x}, {"y_mm", m.position_mm.y}, {"radius_mm", m.radius_mm}};
  if (!m.source.empty()) j["source"] = m.source;
  return j;
}
OJson to_json(const EventMsg& m) { return {{"robot", m.robot}, {"kind", m.kind}, {"detail", m.detail}}; }
OJson to_json(const ElementMsg& m) {
  return {{"id", m.id},           {"x_mm", m.position_mm.x}, {"y_mm", m.position_mm.y}, {"held_by", m.held_by},
          {"upright", m.upright}, {"popcorn", m.popcorn},    {"closed", m.closed},       {"stack", m.stack},
          {"level", m.level},     {"walkway", m.walkway},    {"steps_covered", m.steps_covered}, {"placed", m.placed}};
}
OJson to_json(const ScoreMsg& m) {
  return {{"team", m.team},           {"stands", m.stands},       {"spotlights", m.spotlights},
          {"clapperboards", m.clapperboards}, {"popcorn", m.popcorn}, {"carpets", m.carpets},
          {"climbing", m.climbing},   {"bonus", m.bonus},         {"penalties", m.penalties},
          {"total", m.total}};
}

}  // namespace

OJson payload_json(const Message& m) {
  OJson payload = std::visit([](const auto& msg) { return to_json(msg); }, m);
  payload["v"] = kProtocolVersion;
  return payload;
}

}  // namespace eurosim::telemetry::detail
