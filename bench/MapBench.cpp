// Map loading benchmarks. The baseline is a bare JSON parse of the same bytes, so the ratio
// "load + validate / parse" tells what validation costs independently of the machine's speed.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "core/common/AtomicFile.h"
#include "core/world/MapFile.h"
#include "core/world/MapValidation.h"

namespace {

std::string read_map_text() {
  std::string text;
  std::string error;
  if (!eurosim::read_whole_file(EUROSIM_MAPS_DIR "/eurobot2015.json", text, error)) std::abort();
  return text;
}

void BM_BaselineJsonParse(benchmark::State& state) {
  const std::string text = read_map_text();
  for (auto _ : state) benchmark::DoNotOptimize(nlohmann::json::parse(text));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_BaselineJsonParse)->Unit(benchmark::kMicrosecond);

void BM_LoadAndValidateEurobotMap(benchmark::State& state) {
  const std::string text = read_map_text();
  for (auto _ : state) {
    eurosim::MapLoadResult r = eurosim::parse_map(text);
    if (!r.ok()) state.SkipWithError("map invalid");
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_LoadAndValidateEurobotMap)->Unit(benchmark::kMicrosecond);

void BM_ValidateOnly(benchmark::State& state) {
  const eurosim::Map map = *eurosim::parse_map(read_map_text()).map;
  for (auto _ : state) {
    eurosim::Diagnostics d;
    eurosim::validate_map(map, d);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_ValidateOnly)->Unit(benchmark::kMicrosecond);

void BM_SerializeEurobotMap(benchmark::State& state) {
  const eurosim::Map map = *eurosim::parse_map(read_map_text()).map;
  for (auto _ : state) benchmark::DoNotOptimize(eurosim::serialize_map(map));
}
BENCHMARK(BM_SerializeEurobotMap)->Unit(benchmark::kMicrosecond);

}  // namespace
