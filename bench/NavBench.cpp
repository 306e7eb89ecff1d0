// NavMesh (thesis section 4.5) on maps/eurobot2015.json, yellow, radius 150 mm, margin 20 mm, cell 10 mm:
// build time, and path-query latency over 1,000 seeded random start/goal pairs (p50/p95 in microseconds) for
// both query methods, beside a plain 8-connected grid A* on the same inflated raster and the same pairs.
// Each map twice: static obstacles only, and with every table element blocked (the cluttered case).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <vector>

#include "core/common/Random.h"
#include "core/nav/NavMesh.h"
#include "core/nav/PathQuery.h"
#include "core/world/MapFile.h"

namespace {

using namespace eurosim;
using namespace eurosim::nav;

Map load_eurobot() {
  MapLoadResult r = load_map_file(std::string(EUROSIM_MAPS_DIR) + "/eurobot2015.json");
  if (!r.ok()) std::abort();
  return *r.map;
}

NavInput input(bool block_elements) {
  const Map map = load_eurobot();
  return nav_input_from_map(map, Team::Yellow, block_elements ? table_elements_except(map) : std::vector<ElementId>{});
}

/// Plain 8-connected A* over the mesh's raster (no corner cutting, octile costs and heuristic), scratch
/// reused across queries: the baseline. Returns the path length in mm, or -1.
class GridAStar {
 public:
  explicit GridAStar(const NavMesh& mesh) : mesh_(mesh), nx_(mesh.width_cells()), ny_(mesh.height_cells()) {
    const auto n = static_cast<std::size_t>(nx_ * ny_);
    g_.resize(n);
    stamp_.resize(n, 0);
    closed_.resize(n, 0);
  }

  double find(Vec2 start, Vec2 goal) {
    const double c = mesh_.config().cell_mm;
    const int sx = static_cast<int>(start.x / c);
    const int sy = static_cast<int>(start.y / c);
    const int gx = static_cast<int>(goal.x / c);
    const int gy = static_cast<int>(goal.y / c);
    if (!mesh_.cell_free(sx, sy) || !mesh_.cell_free(gx, gy)) return -1.0;
    ++search_;
    open_.clear();
    const auto h = [&](int x, int y) {
      const double dx = std::abs(x - gx);
      const double dy = std::abs(y - gy);
      return (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy)) * c;
    };
    relax(sx, sy, 0.0, h(sx, sy));
    while (!open_.empty()) {
      std::pop_heap(open_.begin(), open_.end(), std::greater<>());
      const int k = open_.back().second;
      open_.pop_back();
      if (closed_[static_cast<std::size_t>(k)] == search_) continue;
      closed_[static_cast<std::size_t>(k)] = search_;
      const int x = k % nx_;
      const int y = k / nx_;
      if (x == gx && y == gy) return g_[static_cast<std::size_t>(k)];
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || !mesh_.cell_free(x + dx, y + dy)) continue;
          if (dx != 0 && dy != 0 && (!mesh_.cell_free(x + dx, y) || !mesh_.cell_free(x, y + dy))) continue;
          const double step = (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) * c;
          relax(x + dx, y + dy, g_[static_cast<std::size_t>(k)] + step, h(x + dx, y + dy));
        }
      }
    }
    return -1.0;
  }

 private:
  void relax(int x, int y, double g, double h) {
    const auto k = static_cast<std::size_t>(y * nx_ + x);
    if (stamp_[k] == search_ && (closed_[k] == search_ || g >= g_[k])) return;
    stamp_[k] = search_;
    g_[k] = g;
    open_.emplace_back(g + h, static_cast<int>(k));
    std::push_heap(open_.begin(), open_.end(), std::greater<>());
  }

  const NavMesh& mesh_;
  int nx_;
  int ny_;
  std::uint32_t search_ = 0;
  std::vector<double> g_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint32_t> closed_;
  std::vector<std::pair<double, int>> open_;
};

struct Fixture {
  NavMesh mesh;
  std::vector<std::pair<Vec2, Vec2>> pairs;

  explicit Fixture(bool block_elements) : mesh(input(block_elements)) {
    Rng rng(42);
    const auto free_point = [&] {
      for (;;) {
        const Vec2 p{3000.0 * rng.uniform(), 2000.0 * rng.uniform()};
        if (mesh.locate(p) >= 0) return p;
      }
    };
    while (pairs.size() < 1000) pairs.emplace_back(free_point(), free_point());
  }
};

Fixture& fixture(bool block_elements) {
  static Fixture bare(false);
  static Fixture cluttered(true);
  return block_elements ? cluttered : bare;
}

/// Times `query_one(start, goal)` (returns the path length, or < 0) on every pair of `f`.
template <typename F>
void latency(benchmark::State& state, const Fixture& f, F&& query_one) {
  std::vector<double> us;
  double length = 0.0;
  for (auto _ : state) {
    us.clear();
    length = 0.0;
    for (const auto& [s, g] : f.pairs) {
      const auto t0 = std::chrono::steady_clock::now();
      const double l = query_one(s, g);
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      benchmark::DoNotOptimize(l);
      length += std::max(l, 0.0);
    }
  }
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p95_us"] = us[us.size() * 95 / 100];
  state.counters["max_us"] = us.back();
  state.counters["mean_len_mm"] = length / static_cast<double>(f.pairs.size());
  state.counters["rects"] = static_cast<double>(f.mesh.rects().size());
}

void BM_NavMeshBuild(benchmark::State& state) {
  const NavInput in = input(state.range(0) != 0);
  std::size_t rects = 0;
  for (auto _ : state) {
    const NavMesh mesh(in);
    rects = mesh.rects().size();
    benchmark::DoNotOptimize(rects);
  }
  state.counters["rects"] = static_cast<double>(rects);
}
BENCHMARK(BM_NavMeshBuild)->ArgName("elements")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void query_with(benchmark::State& state, PathMethod method) {
  const Fixture& f = fixture(state.range(0) != 0);
  PathQueryConfig config;
  config.method = method;
  PathQuery query(f.mesh, config);
  PathResult result;
  latency(state, f, [&](Vec2 s, Vec2 g) {
    query.find_path(s, g, result);
    return result.status == PathStatus::Found ? result.length_mm : -1.0;
  });
}

void BM_PathQueryExact(benchmark::State& state) { query_with(state, PathMethod::Exact); }
BENCHMARK(BM_PathQueryExact)->ArgName("elements")->Arg(0)->Arg(1)->Iterations(5)->Unit(benchmark::kMillisecond);

void BM_PathQueryCorridor(benchmark::State& state) { query_with(state, PathMethod::Corridor); }
BENCHMARK(BM_PathQueryCorridor)->ArgName("elements")->Arg(0)->Arg(1)->Iterations(5)->Unit(benchmark::kMillisecond);

void BM_BaselineGridAStar(benchmark::State& state) {
  const Fixture& f = fixture(state.range(0) != 0);
  GridAStar astar(f.mesh);
  latency(state, f, [&](Vec2 s, Vec2 g) { return astar.find(s, g); });
}
BENCHMARK(BM_BaselineGridAStar)->ArgName("elements")->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

/// The opponent moving: one dynamic obstacle moved to a new place per iteration (re-merge of the cut
/// rectangles only).
void BM_NavMeshMoveOpponent(benchmark::State& state) {
  NavMesh mesh(input(state.range(0) != 0));
  Rng rng(7);
  const int id = mesh.add_dynamic_obstacle({{1500.0, 1000.0}, 150.0});
  for (auto _ : state) {
    mesh.move_dynamic_obstacle(id, {{300.0 + 2400.0 * rng.uniform(), 300.0 + 1400.0 * rng.uniform()}, 150.0});
    benchmark::DoNotOptimize(mesh.rects().size());
  }
}
BENCHMARK(BM_NavMeshMoveOpponent)->ArgName("elements")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// Elements leaving the table: every removable element taken off a copy of the built mesh, one by one (the
/// cells it alone blocked re-tested and merged), beside rebuilding the mesh from scratch after each removal.
void BM_NavMeshRemoveElements(benchmark::State& state) {
  const NavMesh built(input(true));
  const auto n = static_cast<int>(built.removable_count());
  for (auto _ : state) {
    NavMesh mesh = built;
    for (int i = 0; i < n; ++i) mesh.remove_obstacle(i);
    benchmark::DoNotOptimize(mesh.rects().size());
  }
  state.counters["removals"] = n;
  state.counters["us_per_removal"] = benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()),
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_NavMeshRemoveElements)->Unit(benchmark::kMicrosecond);

void BM_BaselineRebuildPerRemoval(benchmark::State& state) {
  const NavInput full = input(true);
  for (auto _ : state) {
    NavInput rest = full;
    while (!rest.removable.empty()) {
      rest.removable.pop_back();
      NavMesh mesh(rest);
      benchmark::DoNotOptimize(mesh.rects().size());
    }
  }
  state.counters["removals"] = static_cast<double>(full.removable.size());
}
BENCHMARK(BM_BaselineRebuildPerRemoval)->Unit(benchmark::kMicrosecond);

}  // namespace
