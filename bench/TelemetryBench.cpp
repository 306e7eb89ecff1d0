// Telemetry decoding throughput on a realistic mix: per 60 ms controller tick two poses, a controller, a
// sensors and a match message (what a robot and `eurosim sim --record` send), plus an actuators message every
// tick, a plan every 10 ticks and an opponent every 2 ticks. Baseline in the same run: only parsing the same
// payloads as JSON, so the ratio is what validation costs.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "core/telemetry/LiveState.h"
#include "core/telemetry/Signals.h"
#include "core/telemetry/Telemetry.h"

namespace {

using namespace eurosim;
using namespace eurosim::telemetry;

const std::vector<Frame>& mix() {
  static const std::vector<Frame> frames = [] {
    std::vector<Frame> out;
    for (int tick = 0; tick < 1500; ++tick) {
      const double t = 0.06 * tick;
      const Vec2 p{300.0 + 1.6 * tick, 1000.0 + 0.4 * tick};
      out.push_back(encode(PoseMsg{"main", {p, 0.001 * tick}, true}, t));
      out.push_back(encode(PoseMsg{"opponent", {{2700.0 - p.x * 0.5, 1000.0}, 3.14}, false}, t));
      out.push_back(encode(ControllerMsg{"main", "MoveToTarget", "stand.yellow.3", true, 2, false, false, false}, t));
      out.push_back(encode(SensorsMsg{"main", 800.0, 412.5 + tick % 7, 400.0}, t));
      out.push_back(encode(MatchMsg{t, tick / 100, tick / 150, ""}, t));
      out.push_back(encode(ActuatorsMsg{"main", tick % 2 == 0, false, {{"arm_left", 0.5}, {"arm_right", -0.5}}}, t));
      if (tick % 2 == 0) out.push_back(encode(OpponentMsg{{2200.0, 1300.0}, 160.0, "lidar"}, t));
      if (tick % 10 == 0) {
        out.push_back(encode(PlanMsg{"main", "stand.yellow.3", {"goto", "pick", "goto", "deliver"},
                                     {{p.x, p.y}, {900, 1200}, {1100, 1400}, {1200, 1700}, {400, 1000}}}, t));
      }
    }
    return out;
  }();
  return frames;
}

void BM_TelemetryDecode(benchmark::State& state) {
  const FieldSpec field;
  const std::vector<Frame>& frames = mix();
  for (auto _ : state) {
    for (const Frame& f : frames) {
      Decoded d = decode(f.topic, f.payload, f.timestamp, field);
      benchmark::DoNotOptimize(d.problem);
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * frames.size()));
}
BENCHMARK(BM_TelemetryDecode)->Unit(benchmark::kMillisecond);

/// Baseline: nlohmann::json::parse of the same payloads, no validation.
void BM_BaselineJsonParseOnly(benchmark::State& state) {
  const std::vector<Frame>& frames = mix();
  for (auto _ : state) {
    for (const Frame& f : frames) {
      nlohmann::json j = nlohmann::json::parse(f.payload);
      benchmark::DoNotOptimize(j);
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * frames.size()));
}
BENCHMARK(BM_BaselineJsonParseOnly)->Unit(benchmark::kMillisecond);

/// What a live view does per frame without signals (decode and apply), the baseline of the next one.
void BM_LiveApply(benchmark::State& state) {
  const FieldSpec field;
  const std::vector<Frame>& frames = mix();
  for (auto _ : state) {
    LiveState live;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      live.apply(0.01 * static_cast<double>(i), decode(frames[i].topic, frames[i].payload, frames[i].timestamp, field));
    }
    benchmark::DoNotOptimize(live.counters().valid);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * frames.size()));
}
BENCHMARK(BM_LiveApply)->Unit(benchmark::kMillisecond);

/// The same with the live view's signals: the catalogue of offered names and three chosen signals, frame by frame.
void BM_LiveApplyWithSignals(benchmark::State& state) {
  const FieldSpec field;
  const std::vector<Frame>& frames = mix();
  std::string error;
  const std::vector<SignalRef> refs = *parse_signal_list("pose[main].x_mm,sensors[main].front_mm,pose[main].rate_hz", error);
  for (auto _ : state) {
    LiveState live;
    SignalCatalog catalog;
    SignalExtractor signals(refs);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const RecordedFrame f{0.01 * static_cast<double>(i), frames[i]};
      live.apply(f.rx_s, decode(f.frame.topic, f.frame.payload, f.frame.timestamp, field));
      catalog.add(f);
      signals.add(f);
    }
    benchmark::DoNotOptimize(signals.series().front().value.size());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * frames.size()));
}
BENCHMARK(BM_LiveApplyWithSignals)->Unit(benchmark::kMillisecond);

void BM_TelemetryEncode(benchmark::State& state) {
  const PoseMsg pose{"main", {{1234.5, 567.25}, -1.5}, true};
  for (auto _ : state) {
    Frame f = encode(pose, 12.345);
    benchmark::DoNotOptimize(f.payload);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_TelemetryEncode);

}  // namespace
