#include "tests/fuzz/FuzzTargets.h"

#include <algorithm>
#include <type_traits>
#include <variant>

#include <nlohmann/json.hpp>

#include "core/common/JsonReader.h"
#include "core/common/Text.h"
#include "core/experiment/Runner.h"
#include "core/goap/GridDomain.h"
#include "core/goap/StateFile.h"
#include "core/learn/PolicyFile.h"
#include "core/telemetry/Commands.h"
#include "core/telemetry/LiveState.h"
#include "core/telemetry/Recording.h"
#include "core/telemetry/Telemetry.h"
#include "core/world/MapFile.h"
#include "core/world/MapLimits.h"

namespace eurosim::fuzz {
namespace {

/// A message may reach a terminal, a log or a JSON output: valid UTF-8 without control characters.
std::string check_printable(const std::string& message, const char* what) {
  if (!is_valid_utf8(message)) return std::string(what) + ": a message is not valid UTF-8: " + printable(message);
  if (has_control_character(message)) return std::string(what) + ": a message holds a control character: " + printable(message);
  return {};
}

/// A rejected input must say why, naming where, in printable text.
std::string check_message(bool accepted, const std::string& error, const char* what) {
  if (!accepted && error.empty()) return std::string(what) + ": rejected without a message";
  return check_printable(error, what);
}

std::string problems_text(const Diagnostics& d) {
  std::string out;
  for (const std::string& line : d.format("input")) out += line + "\n";
  return out;
}

/// Every problem line printable, and a rejection has at least one.
std::string check_problems(bool accepted, const Diagnostics& d, const char* what) {
  if (!accepted && d.empty()) return std::string(what) + ": rejected without a problem";
  for (const std::string& line : d.format("input")) {
    if (std::string m = check_printable(line, what); !m.empty()) return m;
  }
  return {};
}

/// How deeply arrays and objects nest in `text` (brackets outside strings), the way the parser counts.
int nesting_depth(std::string_view text) {
  int depth = 0;
  int deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

/// An accepted JSON text is never nested deeper than every reader allows, nor starts with a BOM.
std::string check_accepted_json(std::string_view text, const char* what) {
  if (nesting_depth(text) > kMaxJsonDepth) return std::string(what) + ": accepted JSON nested deeper than the limit";
  if (text.substr(0, 3) == "\xEF\xBB\xBF") return std::string(what) + ": accepted a byte order mark";
  if (text.find('\0') != std::string_view::npos) return std::string(what) + ": accepted a NUL byte";
  return {};
}

/// A name in an accepted message or file: UTF-8, no control characters, at most `max_bytes`.
bool good_name(const std::string& s, std::size_t max_bytes) {
  return s.size() <= max_bytes && is_valid_utf8(s) && !has_control_character(s);
}

std::vector<std::string_view> split_nul(std::string_view input, std::size_t parts) {
  std::vector<std::string_view> out;
  while (out.size() + 1 < parts) {
    const std::size_t at = input.find('\0');
    if (at == std::string_view::npos) break;
    out.push_back(input.substr(0, at));
    input.remove_prefix(at + 1);
  }
  out.push_back(input);
  out.resize(parts);
  return out;
}

const FieldSpec kField{};  // the 2015 table, 3000 x 2000 mm

/// Every string of an accepted telemetry message: names are good names, texts valid UTF-8.
std::string check_message_strings(const telemetry::Message& msg) {
  std::vector<std::string> names;
  std::string text;
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, telemetry::ElementMsg>) {
          names.push_back(m.id);
          if (!m.held_by.empty()) names.push_back(m.held_by);
        } else if constexpr (std::is_same_v<T, telemetry::ScoreMsg>) {
          names.push_back(m.team);
        } else if constexpr (!std::is_same_v<T, telemetry::MatchMsg> && !std::is_same_v<T, telemetry::OpponentMsg>) {
          names.push_back(m.robot);
        }
        if constexpr (std::is_same_v<T, telemetry::ActuatorsMsg>) for (const auto& [n, a] : m.angles_rad) names.push_back(n);
        if constexpr (std::is_same_v<T, telemetry::ControllerMsg>) names.insert(names.end(), {m.state, m.target});
        if constexpr (std::is_same_v<T, telemetry::PlanMsg>) {
          names.push_back(m.target);
          names.insert(names.end(), m.steps.begin(), m.steps.end());
        }
        if constexpr (std::is_same_v<T, telemetry::OpponentMsg>) names.push_back(m.source);
        if constexpr (std::is_same_v<T, telemetry::EventMsg>) {
          names.push_back(m.kind);
          text = m.detail;
        }
      },
      msg);
  for (const std::string& n : names) {
    if (!good_name(n, 64)) return "telemetry: accepted a bad name " + printable(n);
  }
  return is_valid_utf8(text) ? std::string() : "telemetry: accepted a text that is not UTF-8";
}

}  // namespace

/// An accepted map keeps every complexity limit (MapLimits.h) and every id is a good name.
std::string check_map_limits(const Map& m) {
  std::size_t points = 0;
  const auto polygon_points = [&](const Shape& s) {
    const auto* p = std::get_if<Polygon>(&s);
    points += p ? p->points.size() : 0;
    return p ? p->points.size() : 0;
  };
  bool ok = m.elements.size() <= kMaxMapElements && m.obstacles.size() <= kMaxMapObstacles &&
            m.zones.size() <= kMaxMapZones && m.robots.size() <= kMaxMapRobots && good_name(m.name, kMaxIdBytes);
  for (const Obstacle& o : m.obstacles) ok = ok && polygon_points(o.shape) <= kMaxPolygonPoints && good_name(o.name, kMaxIdBytes);
  for (const Zone& z : m.zones) {
    ok = ok && z.shapes.size() <= kMaxZoneShapes && good_name(z.name, kMaxIdBytes);
    for (const Shape& s : z.shapes) ok = ok && polygon_points(s) <= kMaxPolygonPoints;
  }
  for (const Element& e : m.elements) ok = ok && good_name(e.name, kMaxIdBytes) && good_name(e.held_by, kMaxIdBytes);
  for (const RobotSpec& r : m.robots) ok = ok && good_name(r.name, kMaxIdBytes);
  if (m.opponent) ok = ok && m.opponent->waypoints_mm.size() <= kMaxWaypoints && good_name(m.opponent->name, kMaxIdBytes);
  ok = ok && points <= kMaxMapPolygonPoints && m.field.width_mm <= kMaxFieldMm && m.field.height_mm <= kMaxFieldMm;
  return ok ? std::string() : "map: an accepted map is over a complexity limit or has a bad id";
}

std::string map_file(std::string_view input) {
  const MapLoadResult r = parse_map(std::string(input));
  if (auto m = check_problems(r.ok(), r.problems, "map"); !m.empty()) return m;
  if (!r.ok()) return {};
  if (auto m = check_accepted_json(input, "map"); !m.empty()) return m;
  if (auto m = check_map_limits(*r.map); !m.empty()) return m;
  const std::string canonical = serialize_map(*r.map);
  const MapLoadResult again = parse_map(canonical);
  if (!again.ok()) return "map: the canonical text of an accepted map is rejected:\n" + problems_text(again.problems);
  if (serialize_map(*again.map) != canonical) return "map: the canonical text changes when parsed and written again";
  return {};
}

std::string policy_file(std::string_view input) {
  const learn::PolicyLoadResult r = learn::parse_policy(std::string(input));
  if (auto m = check_problems(r.ok(), r.problems, "policy"); !m.empty()) return m;
  if (!r.ok()) return {};
  if (auto m = check_accepted_json(input, "policy"); !m.empty()) return m;
  const std::string canonical = learn::serialize_policy(*r.policy);
  const learn::PolicyLoadResult again = learn::parse_policy(canonical);
  if (!again.ok()) return "policy: an accepted policy does not read back:\n" + problems_text(again.problems);
  if (learn::serialize_policy(*again.policy) != canonical) return "policy: the text changes when read and written again";
  return {};
}

std::string recording(std::string_view input) {
  const telemetry::RecordingContents r = telemetry::parse_recording(std::string(input), "input");
  if (auto m = check_message(r.ok, r.error, "recording"); !m.empty()) return m;
  if (auto m = check_printable(r.truncated, "recording"); !m.empty()) return m;
  std::size_t lines = 0;
  for (const char c : input) lines += c == '\n' ? 1 : 0;
  if (r.ok && r.frames.size() > lines + 1) return "recording: more frames than lines";
  if (!r.ok) return {};
  // What `replay --summary` does with it: decode every frame, count topics, print JSON. Nothing may throw.
  telemetry::LiveState live;
  nlohmann::ordered_json topics = nlohmann::ordered_json::object();
  for (const telemetry::RecordedFrame& f : r.frames) {
    if (!(f.rx_s >= 0.0 && f.rx_s <= telemetry::kMaxClockS)) return "recording: a receive time out of range";
    live.apply(f.rx_s, telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, kField));
    topics[printable(f.frame.topic, 64)] = 1;
  }
  try {
    (void)nlohmann::ordered_json({{"topics", topics}, {"last_error", live.last_error()}, {"source", r.source}}).dump();
  } catch (const std::exception& e) {
    return std::string("recording: the summary does not serialise: ") + e.what();
  }
  return {};
}

std::string telemetry_message(std::string_view input) {
  const std::vector<std::string_view> part = split_nul(input, 3);
  const telemetry::Decoded d = telemetry::decode(part[0], part[1], part[2], kField);
  const bool accepted = d.message.has_value();
  if (accepted != (d.problem == telemetry::Problem::None)) return "telemetry: message and problem disagree";
  if (auto m = check_message(accepted, d.error, "telemetry"); !m.empty()) return m;
  // The live view keeps the last error for its JSON status line: it must serialise.
  telemetry::LiveState live;
  live.apply(1.0, d);
  try {
    (void)nlohmann::json({{"last_error", live.last_error()}}).dump();
  } catch (const std::exception& e) {
    return std::string("telemetry: the status line does not serialise: ") + e.what();
  }
  if (!accepted) return {};
  if (auto m = check_accepted_json(part[1], "telemetry"); !m.empty()) return m;
  if (!(d.timestamp_s >= 0.0 && d.timestamp_s <= telemetry::kMaxClockS)) return "telemetry: a timestamp out of range";
  if (auto m = check_message_strings(*d.message); !m.empty()) return m;
  const telemetry::Frame f = telemetry::encode(*d.message, d.timestamp_s);
  if (!is_valid_utf8(f.payload)) return "telemetry: an encoded payload is not UTF-8";
  const telemetry::Decoded again = telemetry::decode(f.topic, f.payload, f.timestamp, kField);
  if (!again.message) return "telemetry: the re-encoded message is rejected: " + again.error;
  const telemetry::Frame g = telemetry::encode(*again.message, again.timestamp_s);
  if (g.topic != f.topic || g.payload != f.payload || g.timestamp != f.timestamp) {
    return "telemetry: encode(decode(encode(m))) differs from encode(m)";
  }
  return {};
}

std::string command(std::string_view input) {
  const telemetry::DecodedRequest rq = telemetry::decode_request(input, kField);
  if (auto m = check_message(rq.request.has_value(), rq.error, "request"); !m.empty()) return m;
  if (rq.request) {
    if (auto m = check_accepted_json(input, "request"); !m.empty()) return m;
    if (const auto* a = std::get_if<telemetry::SetActuator>(&rq.request->command);
        a != nullptr && !good_name(a->name, telemetry::kMaxActuatorNameBytes)) {
      return "request: accepted a bad actuator name";
    }
    const std::string text = telemetry::encode_request(*rq.request);
    const telemetry::DecodedRequest again = telemetry::decode_request(text, kField);
    if (!again.request) return "request: the re-encoded request is rejected: " + again.error;
    if (telemetry::encode_request(*again.request) != text) return "request: re-encoding changes it";
  } else {
    // What the server answers to any rejection must encode and read back as a refusal with that message.
    const std::string reply = telemetry::encode_reply(telemetry::rejection_reply(rq));
    const telemetry::DecodedReply back = telemetry::decode_reply(reply, kField);
    if (!back.reply || back.reply->ok || back.reply->error != rq.error) {
      return "request: the rejection reply does not read back: " + printable(reply);
    }
  }
  const telemetry::DecodedReply rp = telemetry::decode_reply(input, kField);
  if (auto m = check_message(rp.reply.has_value(), rp.error, "reply"); !m.empty()) return m;
  if (rp.reply) {
    const std::string text = telemetry::encode_reply(*rp.reply);
    const telemetry::DecodedReply again = telemetry::decode_reply(text, kField);
    if (!again.reply) return "reply: the re-encoded reply is rejected: " + again.error;
    if (telemetry::encode_reply(*again.reply) != text) return "reply: re-encoding changes it";
  }
  return {};
}

std::string experiment_job(std::string_view input) {
  const Loaded<experiment::JobResult> r = experiment::parse_job(std::string(input), "input");
  if (!r.ok() && r.error.empty()) return "job: rejected without a message";
  for (std::size_t at = 0, next = 0; at < r.error.size(); at = next + 1) {  // one problem per line
    next = std::min(r.error.find('\n', at), r.error.size());
    if (auto m = check_printable(r.error.substr(at, next - at), "job"); !m.empty()) return m;
  }
  if (!r.ok()) return {};
  if (auto m = check_accepted_json(input, "job"); !m.empty()) return m;
  const std::string text = experiment::serialize_job(*r.value);
  const Loaded<experiment::JobResult> again = experiment::parse_job(text, "input");
  if (!again.ok()) return "job: an accepted job does not read back: " + again.error;
  if (experiment::serialize_job(*again.value) != text) return "job: the text changes when read and written again";
  return {};
}

std::string state_file(std::string_view input) {
  static const MapLoadResult map = load_map_file(EUROSIM_FUZZ_STATE_MAP);
  if (!map.ok()) return std::string("state: cannot load ") + EUROSIM_FUZZ_STATE_MAP;
  const GridSpec& grid = map.map->grid;
  static const grid::GridEnv env(grid);
  static const goap::GridDomain domain(env);
  static const goap::WorldState base = domain.initial_state();
  const goap::StateLoadResult r = goap::parse_grid_state(std::string(input), grid, base);
  if (auto m = check_problems(r.ok(), r.problems, "state"); !m.empty()) return m;
  if (!r.ok()) return {};
  if (auto m = check_accepted_json(input, "state"); !m.empty()) return m;
  const grid::GridState s = domain.to_grid(*r.state);
  if (s.robot.x < 0 || s.robot.y < 0 || s.robot.x >= grid.width_cells || s.robot.y >= grid.height_cells) {
    return "state: accepted a robot cell outside the grid";
  }
  if (s.carried < 0 || s.carried > grid.capacity || s.updates < 0) return "state: accepted an impossible count";
  if (s.box_available.size() != grid.boxes.size() || s.stand_open.size() != grid.stands.size()) {
    return "state: the flags do not match the map";
  }
  return {};
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"map", map_file, "map files (parse_map)"},
      {"policy", policy_file, "policy files (parse_policy)"},
      {"recording", recording, "recordings and match records (parse_recording)"},
      {"telemetry", telemetry_message, "telemetry messages (decode), TOPIC\\0PAYLOAD\\0TIMESTAMP"},
      {"command", command, "MotorController requests and replies (decode_request, decode_reply)"},
      {"job", experiment_job, "experiment job files (parse_job)"},
      {"state", state_file, "mid-game state files (parse_grid_state) on small_1"},
  };
  return all;
}

}  // namespace eurosim::fuzz
