// The hostile-input suite, in process: every file loader and wire decoder gets every hostile shape at the
// largest size its kind allows (1 MB for files), and must answer with the expected outcome and message
// within 200 MB of heap — counted by this executable's allocator (AllocationCounter.h), so the bound is
// deterministic. The allocation traffic is bounded too: a quadratic loader would allocate terabytes on
// these inputs (the nesting case once cost 4 GB at 200 KB).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <functional>

#include "tests/hostile/AllocationCounter.h"
#include "tests/hostile/HostileInputs.h"
#include "core/common/AtomicFile.h"
#include "core/common/JsonReader.h"
#include "core/common/Text.h"
#include "core/experiment/Runner.h"
#include "core/goap/GridDomain.h"
#include "core/goap/StateFile.h"
#include "core/field/PlanFile.h"
#include "core/learn/PolicyFile.h"
#include "core/telemetry/Commands.h"
#include "core/telemetry/LiveState.h"
#include "core/telemetry/Recording.h"
#include "workbench/Settings.h"
#include "core/world/MapFile.h"

namespace eurosim::test {
namespace {

constexpr std::size_t kMegabyte = 1024 * 1024;  // the acceptance's "any input of <= 1 MB"
#ifdef EUROSIM_SANITIZED_BUILD
constexpr std::size_t kFileBytes = kMegabyte / 4;  // the same shapes, smaller: the sanitizers run 5-20x slower
#else
constexpr std::size_t kFileBytes = kMegabyte;
#endif
constexpr std::size_t kMaxPeakBytes = 200 * 1024 * 1024;
constexpr std::size_t kMaxAllocatedBytes = 512 * 1024 * 1024;

/// What a loader said about one input: accepted, or the first message (and how many there were).
struct Outcome {
  bool accepted = false;
  std::string first;
  std::size_t problems = 0;
};

Outcome from(const Diagnostics& d, bool ok) {
  Outcome o;
  o.accepted = ok;
  o.problems = d.size();
  if (!d.items().empty()) o.first = d.format("input").front();
  return o;
}

Outcome from(const std::string& error, bool ok) { return {ok, error.substr(0, error.find('\n')), error.empty() ? 0u : 1u}; }

const GridSpec& small_grid() {
  static const MapLoadResult map = load_map_file(EUROSIM_MAPS_DIR "/thesis/small_1.json");
  return map.map->grid;
}

struct Loader {
  const char* name;
  std::function<Outcome(const std::string&)> load;
  std::size_t bytes = kFileBytes;  ///< the largest input of its kind worth trying
};

std::vector<Loader> file_loaders() {
  return {
      {"map", [](const std::string& t) { const MapLoadResult r = parse_map(t); return from(r.problems, r.ok()); }},
      {"policy", [](const std::string& t) {
         const learn::PolicyLoadResult r = learn::parse_policy(t);
         return from(r.problems, r.ok());
       }},
      {"plan", [](const std::string& t) {
         const field::PlanLoadResult r = field::parse_plan(t);
         return from(r.problems, r.ok());
       }},
      {"state", [](const std::string& t) {
         static const grid::GridEnv env(small_grid());
         static const goap::GridDomain domain(env);
         const goap::StateLoadResult r = goap::parse_grid_state(t, small_grid(), domain.initial_state());
         return from(r.problems, r.ok());
       }},
      {"job", [](const std::string& t) {
         const auto r = experiment::parse_job(t, "input");
         return from(r.error, r.ok());
       }},
      {"recording line", [](const std::string& t) {
         // A valid header, then the hostile text as a frame line.
         const std::string text = telemetry::recording_header_line("s", "t") + t + "\n";
         const telemetry::RecordingContents r = telemetry::parse_recording(text, "input");
         return from(r.error, r.ok);
       }, telemetry::kMaxRecordingLineBytes},
      {"settings", [](const std::string& t) {
         const std::string path = (std::filesystem::temp_directory_path() /
                                   ("eurosim_hostile_settings_" + std::to_string(::getpid()) + ".json")).string();
         EXPECT_TRUE(write_file_atomically(path, t).ok);
         workbench::WorkbenchSettings s;
         std::string error;
         const bool ok = workbench::load_settings(path, s, error);
         std::filesystem::remove(path);
         return from(error, ok);
       }},
  };
}

/// The message a loader must give for each JSON shape: parse-level problems are the same for every loader.
const char* expected_fragment(const std::string& shape) {
  if (shape.rfind("nested", 0) == 0 || shape == "unclosed arrays") return "nested deeper than 64 levels";
  if (shape == "byte order mark") return "byte order mark";
  if (shape == "overflowing numbers") return "number overflow";
  if (shape == "wide bad UTF-8 strings") return "invalid string: ill-formed UTF-8 byte";
  if (shape == "one repeated key" || shape == "long key with repeats inside") return "duplicate key";
  return "";  // valid JSON of the wrong shape: each loader's own message
}

/// Runs `load` on `text` and checks the outcome's form and the heap it took; returns the outcome.
Outcome measured(const std::string& what, const std::function<Outcome(const std::string&)>& load, const std::string& text) {
  HeapScope heap;
  const Outcome o = load(text);
  const HeapUse use = heap.use();
  EXPECT_LE(use.peak_bytes, kMaxPeakBytes) << what;
  EXPECT_LE(use.allocated_bytes, kMaxAllocatedBytes) << what;
  if (!o.accepted) {
    EXPECT_FALSE(o.first.empty()) << what << ": rejected without a message";
    EXPECT_TRUE(is_valid_utf8(o.first) && !has_control_character(o.first)) << what << ": " << printable(o.first);
    EXPECT_LE(o.first.size(), 2048u) << what;
  }
  std::printf("  %-44s %-9s peak %6.1f MB, allocated %7.1f MB: %s\n", what.c_str(), o.accepted ? "accepted" : "rejected",
              static_cast<double>(use.peak_bytes) / 1048576.0, static_cast<double>(use.allocated_bytes) / 1048576.0, printable(o.first, 110).c_str());
  return o;
}

TEST(HostileLoaders, EveryJsonShapeOfOneMegabyteIsRejectedWithItsMessageInBoundedMemory) {
  for (const Loader& l : file_loaders()) {
    for (const hostile::Input& in : hostile::json_shapes(l.bytes)) {
      const Outcome o = measured(std::string(l.name) + ": " + in.name, l.load, in.text);
      EXPECT_FALSE(o.accepted) << l.name << ": " << in.name;
      EXPECT_NE(o.first.find(expected_fragment(in.name)), std::string::npos) << l.name << ": " << in.name << ": " << o.first;
    }
  }
}

TEST(HostileLoaders, DepthIsCountedTheSameByEveryReader) {
  // kMaxJsonDepth levels parse; one more is rejected at the byte that opens it.
  for (const std::size_t depth : {std::size_t{kMaxJsonDepth}, std::size_t{kMaxJsonDepth} + 1}) {
    Json j;
    std::vector<JsonProblem> problems;
    EXPECT_EQ(parse_json_document(hostile::nested_arrays(depth), j, problems), depth <= kMaxJsonDepth) << depth;
    nlohmann::ordered_json o;
    EXPECT_EQ(parse_json_document(hostile::nested_objects(depth), o, problems), depth <= kMaxJsonDepth) << depth;
  }
  Diagnostics d;
  EXPECT_FALSE(parse_json_strict(hostile::nested_arrays(100000), d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.format("f").front(),
            "f: byte 64: invalid JSON: nested deeper than 64 levels of arrays and objects (the limit of every EuroSim reader)");
}

TEST(HostileLoaders, ProblemsAreCountedButAtMostAThousandKept) {
  // 1,000 wrong elements: 5 problems each counted, 1,000 kept and shown, one line says how many more.
  std::string text = R"({"format":"eurosim-map","version":1,"name":"n","kind":"field","field":{"width_mm":3000,)"
                     R"("height_mm":2000},"obstacles":[],"zones":[],"robots":[],"elements":[)";
  const std::string item = R"({"id":"e","bogus":1},)";
  const std::size_t n = kMaxMapElements;
  for (std::size_t i = 0; i < n; ++i) text += item;
  text.back() = ']';
  text += "}";
  const MapLoadResult r = parse_map(text);
  EXPECT_EQ(r.problems.size(), 5 * n);  // bogus unknown; type, team, x_mm, y_mm missing
  EXPECT_EQ(r.problems.items().size(), Diagnostics::kMaxKept);
  const std::vector<std::string> lines = r.problems.format("m.json");
  EXPECT_EQ(lines.size(), Diagnostics::kMaxKept + 1);
  EXPECT_EQ(lines.back(), "m.json: ... and " + std::to_string(r.problems.size() - Diagnostics::kMaxKept) +
                              " more problems (the first 1000 are shown)");
}

TEST(HostileLoaders, MapsAtAndBeyondTheComplexityLimits) {
  const auto map = [](const std::string& t) { const MapLoadResult r = parse_map(t); return from(r.problems, r.ok()); };
  // The largest valid field map is accepted.
  const std::string largest = hostile::largest_valid_field_map();
  EXPECT_LE(largest.size(), kMegabyte);
  const Outcome ok = measured("map: largest valid field map", map, largest);
  EXPECT_TRUE(ok.accepted) << ok.first;
  // One element over each count limit: refused before validation, naming the limit.
  const Outcome stacked_5000 = measured("map: 5,000 stacked stands", map, hostile::stacked_elements_map(5000));
  EXPECT_EQ(stacked_5000.first, "input: elements: 5000 items is over the limit of 1000");
  // 1,000 stands on one spot: each reported once, against the first (not 499,500 pairs).
  const Outcome stacked = measured("map: 1,000 stacked stands", map, hostile::stacked_elements_map(kMaxMapElements));
  EXPECT_EQ(stacked.problems, kMaxMapElements - 1);
  EXPECT_EQ(stacked.first, "input: elements[1]: stand \"s1\" at (1500, 1000) overlaps elements[0] (\"s0\")");
  const Outcome polygon = measured("map: polygon of 100,000 points", map, hostile::big_polygon_map(100000));
  EXPECT_EQ(polygon.first, "input: obstacles[0].shape.points_mm: 100000 points is over the limit of 256");
  const Outcome at_limit = measured("map: polygon of 256 points", map, hostile::big_polygon_map(kMaxPolygonPoints));
  EXPECT_TRUE(at_limit.accepted) << at_limit.first;
  const Outcome combs = measured("map: 16 comb polygons over a 10 m field", map, hostile::comb_obstacles_map());
  EXPECT_FALSE(combs.accepted);
  EXPECT_NE(combs.first.find("lies inside obstacle \"comb0\""), std::string::npos) << combs.first;
}

TEST(HostileLoaders, IdsAndNamesWithControlCharactersAreRefused) {
  for (const char* bad : {R"("s\u0000")", R"("s\u001b[31m")", R"("s\u007f")"}) {
    std::string text = hostile::stacked_elements_map(1);
    const std::string id = "\"s0\"";
    text.replace(text.find(id), id.size(), bad);
    const MapLoadResult r = parse_map(text);
    ASSERT_FALSE(r.ok()) << bad;
    const std::string first = r.problems.format("m").front();
    EXPECT_EQ(first.rfind("m: elements[0].id: expected at most 128 bytes without control characters, got \"s\\x", 0), 0u)
        << first;
  }
}

// ---- wire messages: the largest each channel takes --------------------------------------------------------

TEST(HostileLoaders, EveryJsonShapeAsTelemetryAndRequestIsRejectedPrintably) {
  const FieldSpec field;
  telemetry::LiveState live;
  for (const hostile::Input& in : hostile::json_shapes(telemetry::kMaxPayloadBytes)) {
    const auto pose = [&](const std::string& t) {
      const telemetry::Decoded d = telemetry::decode("pose", t, "1", field);
      live.apply(1.0, d);
      return from(d.error, d.message.has_value());
    };
    const Outcome o = measured(std::string("telemetry: ") + in.name, pose, in.text);
    EXPECT_FALSE(o.accepted);
    EXPECT_NE(o.first.find(expected_fragment(in.name)), std::string::npos) << in.name << ": " << o.first;
    // The live view's JSON status line quotes the last error: it must serialise.
    EXPECT_NO_THROW((void)nlohmann::json({{"last_error", live.last_error()}}).dump()) << in.name;
  }
  for (const hostile::Input& in : hostile::json_shapes(telemetry::kMaxCommandBytes)) {
    const auto request = [&](const std::string& t) {
      const telemetry::DecodedRequest d = telemetry::decode_request(t, field);
      // The server's reply to it must encode (nlohmann's dump throws on bad UTF-8) and decode again.
      const std::string reply = telemetry::encode_reply(telemetry::rejection_reply(d));
      EXPECT_TRUE(telemetry::decode_reply(reply, field).reply.has_value()) << reply;
      return from(d.error, d.request.has_value());
    };
    const Outcome o = measured(std::string("request: ") + in.name, request, in.text);
    EXPECT_FALSE(o.accepted);
    EXPECT_NE(o.first.find(expected_fragment(in.name)), std::string::npos) << in.name << ": " << o.first;
  }
}

}  // namespace
}  // namespace eurosim::test
