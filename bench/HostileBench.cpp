// The loaders on hostile inputs (tests/hostile/HostileInputs.h), each beside a bare nlohmann::json::parse of
// the same bytes as the baseline measured in the same run: the ratio says what the checks of the input
// policy cost (docs/formats.md), and that a rejection costs no more than reading the bytes once.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "tests/hostile/HostileInputs.h"
#include "core/learn/PolicyFile.h"
#include "core/world/MapFile.h"

namespace {

namespace hostile = eurosim::test::hostile;

const std::string& input(int which) {
  static const std::vector<std::string> texts = {
      hostile::largest_valid_field_map(),          // 0: accepted, every limit at once
      hostile::comb_obstacles_map(),               // 1: 16 comb polygons over a 10 m field
      hostile::nested_arrays(512 * 1024),          // 2: 1 MB of nesting
      hostile::repeated("0", 1024 * 1024),         // 3: 1 MB of numbers
      hostile::many_keys(1024 * 1024),             // 4: 1 MB of unknown keys
      hostile::repeated("\"a\":0", 1024 * 1024, "{", "}"),  // 5: 1 MB of one repeated key
  };
  return texts[static_cast<std::size_t>(which)];
}

const char* kNames[] = {"largest valid field map", "comb obstacles map", "1 MB nested arrays", "1 MB of numbers",
                        "1 MB of unknown keys", "1 MB of one repeated key"};

void BM_BaselineParse(benchmark::State& state) {
  const std::string& text = input(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    // nlohmann takes the last of repeated keys and has no depth limit: it reads every byte.
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    benchmark::DoNotOptimize(j);
  }
  state.SetLabel(kNames[state.range(0)]);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_BaselineParse)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

void BM_LoadMap(benchmark::State& state) {
  const std::string& text = input(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    eurosim::MapLoadResult r = eurosim::parse_map(text);
    if (r.ok() != (state.range(0) == 0)) state.SkipWithError("unexpected outcome");
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(kNames[state.range(0)]);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_LoadMap)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

void BM_LoadPolicy(benchmark::State& state) {
  const std::string& text = input(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    eurosim::learn::PolicyLoadResult r = eurosim::learn::parse_policy(text);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(kNames[state.range(0)]);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_LoadPolicy)->DenseRange(2, 5)->Unit(benchmark::kMillisecond);

}  // namespace
