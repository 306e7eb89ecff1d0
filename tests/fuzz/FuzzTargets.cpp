#include "FuzzTargets.h"

#include "experiment/Runner.h"
#include "goap/GridDomain.h"
#include "goap/StateFile.h"
#include "learn/PolicyFile.h"
#include "telemetry/Commands.h"
#include "telemetry/Recording.h"
#include "telemetry/Telemetry.h"
#include "world/MapFile.h"

namespace eurosim::fuzz {
namespace {

/// A rejected input must say why, naming where.
std::string check_message(bool accepted, const std::string& error, const char* what) {
  if (!accepted && error.empty()) return std::string(what) + ": rejected without a message";
  return {};
}

std::string problems_text(const Diagnostics& d) {
  std::string out;
  for (const std::string& line : d.format("input")) out += line + "\n";
  return out;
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

}  // namespace

std::string map_file(std::string_view input) {
  const MapLoadResult r = parse_map(std::string(input));
  if (!r.ok()) return r.problems.empty() ? "map: rejected without a problem" : "";
  const std::string canonical = serialize_map(*r.map);
  const MapLoadResult again = parse_map(canonical);
  if (!again.ok()) return "map: the canonical text of an accepted map is rejected:\n" + problems_text(again.problems);
  if (serialize_map(*again.map) != canonical) return "map: the canonical text changes when parsed and written again";
  return {};
}

std::string policy_file(std::string_view input) {
  const learn::PolicyLoadResult r = learn::parse_policy(std::string(input));
  if (!r.ok()) return r.problems.empty() ? "policy: rejected without a problem" : "";
  const std::string canonical = learn::serialize_policy(*r.policy);
  const learn::PolicyLoadResult again = learn::parse_policy(canonical);
  if (!again.ok()) return "policy: an accepted policy does not read back:\n" + problems_text(again.problems);
  if (learn::serialize_policy(*again.policy) != canonical) return "policy: the text changes when read and written again";
  return {};
}

std::string recording(std::string_view input) {
  const telemetry::RecordingContents r = telemetry::parse_recording(std::string(input), "input");
  if (auto m = check_message(r.ok, r.error, "recording"); !m.empty()) return m;
  std::size_t lines = 0;
  for (const char c : input) lines += c == '\n' ? 1 : 0;
  if (r.ok && r.frames.size() > lines + 1) return "recording: more frames than lines";
  return {};
}

std::string telemetry_message(std::string_view input) {
  const std::vector<std::string_view> part = split_nul(input, 3);
  const telemetry::Decoded d = telemetry::decode(part[0], part[1], part[2], kField);
  const bool accepted = d.message.has_value();
  if (accepted != (d.problem == telemetry::Problem::None)) return "telemetry: message and problem disagree";
  if (auto m = check_message(accepted, d.error, "telemetry"); !m.empty()) return m;
  if (!accepted) return {};
  const telemetry::Frame f = telemetry::encode(*d.message, d.timestamp_s);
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
    const std::string text = telemetry::encode_request(*rq.request);
    const telemetry::DecodedRequest again = telemetry::decode_request(text, kField);
    if (!again.request) return "request: the re-encoded request is rejected: " + again.error;
    if (telemetry::encode_request(*again.request) != text) return "request: re-encoding changes it";
  } else {
    telemetry::rejection_reply(rq);  // what the server answers must be buildable from any rejection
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
  const workbench::Loaded<experiment::JobResult> r = experiment::parse_job(std::string(input), "input");
  if (auto m = check_message(r.ok(), r.error, "job"); !m.empty()) return m;
  if (!r.ok()) return {};
  const std::string text = experiment::serialize_job(*r.value);
  const workbench::Loaded<experiment::JobResult> again = experiment::parse_job(text, "input");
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
  if (!r.ok()) return r.problems.empty() ? "state: rejected without a problem" : "";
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
