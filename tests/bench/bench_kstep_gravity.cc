// Gravity K-step map benchmarks in the thesis room (10 x 5, circle r = 1.5, 15 deg), goal
// (8.5, 1) r 0.4, g = (0, -9.81), launch speeds 4 ... 12 m/s, dv_max 3 m/s.
//
// BM_Build/<ds in thousandths>/<speed bins> times Map::Build (one thread) and reports N, the
// trajectories, k_max, the share that cannot reach the goal, the map's memory and its
// serialised size; BM_Query/<ds>/<bins> times PlanFrom over random starts (4 ... 12 m/s).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <vector>

#include "core/geometry/surface_json.h"
#include "core/kstep_gravity/map.h"

namespace foothold::kstep_gravity {
namespace {

constexpr std::string_view kThesisRoom = R"({
  "name": "thesis-room",
  "loops": [
    {"polygon": [[0,0],[10,0],[10,5],[0,5]], "free": "inside"},
    {"circle": {"center": [5,2.5], "radius": 1.5}, "free": "outside"}
  ],
  "friction": 0.6, "theta_max_deg": 15})";

const geometry::Surface& Room() {
  static const geometry::Surface* room = [] {
    absl::StatusOr<geometry::Surface> s = geometry::ParseSurfaceJson(kThesisRoom);
    if (!s.ok()) {
      std::cerr << s.status() << "\n";
      std::abort();
    }
    return new geometry::Surface(*std::move(s));
  }();
  return *room;
}

MapParams Params(const benchmark::State& state) {
  MapParams p;
  p.ds = static_cast<double>(state.range(0)) / 1000.0;
  p.goal = Goal{Vec2(8.5, 1.0), 0.4};
  p.speed_bins = static_cast<int>(state.range(1));
  p.speed_min = p.speed_bins == 1 ? 8.0 : 4.0;
  p.speed_max = p.speed_bins == 1 ? 8.0 : 12.0;
  p.dv_max = 3.0;
  return p;
}

Map BuildOrDie(const MapParams& p) {
  absl::StatusOr<Map> map = Map::Build(Room(), p);
  if (!map.ok()) {
    std::cerr << map.status() << "\n";
    std::abort();
  }
  return *std::move(map);
}

void BM_Build(benchmark::State& state) {
  const MapParams p = Params(state);
  for (auto _ : state) {
    Map map = BuildOrDie(p);
    benchmark::DoNotOptimize(map);
    state.PauseTiming();
    state.counters["N"] = static_cast<double>(map.points().size());
    state.counters["trajectories"] = static_cast<double>(map.trajectories().size());
    state.counters["k_max"] = map.k_max();
    state.counters["unreachable_pct"] =
        100.0 * map.num_unreachable() / std::max<size_t>(1, map.trajectories().size());
    state.counters["memory_MiB"] = static_cast<double>(map.memory_bytes()) / (1 << 20);
    state.counters["serialised_KiB"] = static_cast<double>(map.Serialize().size()) / 1024.0;
    state.ResumeTiming();
  }
}
BENCHMARK(BM_Build)
    ->ArgsProduct({{1000, 500, 250}, {1, 2, 4, 8}})
    ->Args({250, 16})
    ->Args({100, 8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Deserialize(benchmark::State& state) {
  const std::string blob = BuildOrDie(Params(state)).Serialize();
  for (auto _ : state) {
    absl::StatusOr<Map> map = Map::Deserialize(blob, Room());
    benchmark::DoNotOptimize(map);
  }
}
BENCHMARK(BM_Deserialize)->Args({250, 8})->Unit(benchmark::kMillisecond);

void BM_Query(benchmark::State& state) {
  const Map map = BuildOrDie(Params(state));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0.2, 9.8), y(0.2, 4.8), a(-3.14159, 3.14159), v(4, 12);
  std::vector<std::pair<Vec2, Vec2>> starts;
  while (starts.size() < 256) {
    const Vec2 s(x(rng), y(rng));
    if (!Room().InFreeSpace(s, 1e-3)) continue;
    const double angle = a(rng), speed = v(rng);
    starts.push_back({s, Vec2(speed * std::cos(angle), speed * std::sin(angle))});
  }
  size_t i = 0, feasible = 0, total = 0;
  for (auto _ : state) {
    const auto& [s, u] = starts[i++ % starts.size()];
    absl::StatusOr<Plan> plan = map.PlanFrom(s, u);
    feasible += plan.ok() && plan->feasible;
    ++total;
    benchmark::DoNotOptimize(plan);
  }
  state.counters["feasible_pct"] =
      100.0 * static_cast<double>(feasible) / static_cast<double>(total);
}
BENCHMARK(BM_Query)->Args({250, 8})->Args({500, 4})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace foothold::kstep_gravity
