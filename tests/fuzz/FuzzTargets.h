#pragma once
/// The fuzz targets of every input boundary, as plain functions: libFuzzer's entry points (FuzzMain.cpp) call
/// them, and the regular test suite replays the committed corpora and regression inputs through them
/// (FuzzCorpusTest.cpp). Each returns an empty string when the input was handled correctly — accepted, or
/// rejected with a message naming where and what — and otherwise says which property broke. A crash, a hang
/// or a sanitizer report is the other kind of failure.
#include <string>
#include <string_view>
#include <vector>

namespace eurosim::fuzz {

/// A target: its name (the corpus folder under tests/fuzz/corpus/) and its check.
struct Target {
  const char* name;
  std::string (*check)(std::string_view input);
  const char* what;
};

/// Map files: parse_map; an accepted map serialises to a canonical text that parses back to the same text.
std::string map_file(std::string_view input);
/// Policy files: parse_policy; accepted policies round-trip through serialize_policy.
std::string policy_file(std::string_view input);
/// Recordings and match records: parse_recording; every frame it returns came from a complete line.
std::string recording(std::string_view input);
/// Telemetry messages: `TOPIC \0 PAYLOAD \0 TIMESTAMP` (missing parts are empty); an accepted message
/// re-encodes to a frame that decodes to the same bytes again.
std::string telemetry_message(std::string_view input);
/// MotorController commands and replies: the input decoded as a request and as a reply; accepted ones
/// round-trip through encode_request / encode_reply.
std::string command(std::string_view input);
/// Experiment job files: parse_job; accepted jobs round-trip through serialize_job.
std::string experiment_job(std::string_view input);
/// Mid-game state files (`plan --state`) against maps/thesis/small_1.json: parse_grid_state; an accepted
/// state holds only cells, counts and flags the map allows.
std::string state_file(std::string_view input);

/// Every target, in corpus-folder order.
const std::vector<Target>& targets();

}  // namespace eurosim::fuzz
