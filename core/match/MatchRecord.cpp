#include "core/match/MatchRecord.h"

#include <algorithm>
#include <array>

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

std::vector<telemetry::Message> tick_messages(const TickRecord& r, const RecordHeader& h) {
  const bool swap = h.frame != nullptr && h.frame->mirrored;  // a mirror swaps left and right
  // A simulated robot has no MotorController queue: driving and queue_length stay unset (not written).
  return {pose_message(r.ours, h.frame), pose_message(r.opponent, h.frame),
          telemetry::ControllerMsg{r.ours.name, to_string(r.ours.state), r.ours.target, false, 0, r.ours.gripper_closed,
                                   r.ours.arm_out, r.ours.final_drive},
          telemetry::SensorsMsg{r.ours.name, r.sensors[0], r.sensors[swap ? 2 : 1], r.sensors[swap ? 1 : 2]},
          telemetry::MatchMsg{r.t, r.score_ours, r.score_opponent, h.team}};
}

std::vector<telemetry::Message> board_messages(const Match& m, const OwnFrame* frame) {
  std::vector<const ElementChange*> latest(m.map().elements.size(), nullptr);
  for (const ElementChange& c : m.element_changes()) {
    if (c.element < latest.size()) latest[c.element] = &c;
  }
  std::vector<telemetry::Message> out;
  for (const ElementChange* c : latest) {
    if (c != nullptr) out.push_back(element_message(m, *c, frame));
  }
  std::array<const ScoreChange*, 2> scores{};
  for (const ScoreChange& c : m.score_changes()) scores[static_cast<std::size_t>(c.team) % 2] = &c;
  for (const ScoreChange* c : scores) {
    if (c != nullptr) out.push_back(score_message(*c, frame));
  }
  return out;
}

void RecordStream::changes_until(const Match& m, double t_s, std::vector<TimedMessage>& out) {
  // The events in the order they happened, then the element and score changes.
  const auto& events = m.events();
  const auto& elements = m.element_changes();
  const auto& scores = m.score_changes();
  const double t = t_s + 1e-9;
  for (; events_ < events.size() && events[events_].t <= t; ++events_) out.push_back({events[events_].t, event_message(events[events_])});
  for (; elements_ < elements.size() && elements[elements_].t <= t; ++elements_) {
    out.push_back({elements[elements_].t, element_message(m, elements[elements_], header_.frame)});
  }
  for (; scores_ < scores.size() && scores[scores_].t <= t; ++scores_) {
    out.push_back({scores[scores_].t, score_message(scores[scores_], header_.frame)});
  }
}

std::optional<telemetry::PlanMsg> PlanMessages::next(const RobotSnapshot& r, const OwnFrame* frame) {
  // The same plan while the action and its target stay and the path is what is left of the last one.
  const bool same_action = started_ && r.decision == decision_ && r.plan_step == step_ && r.target == target_;
  const bool path_left = r.path.size() <= path_.size() && std::equal(r.path.begin(), r.path.end(), path_.end() - static_cast<std::ptrdiff_t>(r.path.size()),
                                                                      [](const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; });
  const bool changed = !same_action || !path_left;
  started_ = true;
  decision_ = r.decision;
  step_ = r.plan_step;
  target_ = r.target;
  path_ = r.path;
  if (!changed || r.target.empty()) return std::nullopt;
  telemetry::PlanMsg msg{r.name, r.target, {r.target}, {}};
  msg.path_mm.reserve(r.path.size());
  for (const Vec2& p : r.path) msg.path_mm.push_back(frame != nullptr ? frame->point(p) : p);
  return msg;
}

std::size_t RecordStream::next(const Match& m, std::vector<TimedMessage>& out, std::size_t max_ticks) {
  std::size_t n = 0;
  for (const auto& ticks = m.record(); ticks_ < ticks.size() && n < max_ticks; ++ticks_, ++n) {
    changes_until(m, ticks[ticks_].t, out);
    if (auto plan = plans_.next(ticks[ticks_].ours, header_.frame)) out.push_back({ticks[ticks_].t, std::move(*plan)});
    for (telemetry::Message& msg : tick_messages(ticks[ticks_], header_)) out.push_back({ticks[ticks_].t, std::move(msg)});
  }
  return n;
}

std::string record_to_jsonl(const Match& m, const RecordHeader& h) {
  std::string out = header_line(h);
  RecordStream stream(h);
  std::vector<TimedMessage> messages;  // one tick's at a time: a whole match's would be megabytes
  const auto write = [&] {
    for (const TimedMessage& msg : messages) out += telemetry::match_record_line(msg.t, msg.message);
    messages.clear();
  };
  while (stream.next(m, messages, 1) > 0) write();
  stream.rest(m, messages);
  write();
  return out;
}

std::string record_hash(const std::string& jsonl) { return content_hash(jsonl); }

}  // namespace eurosim::match
