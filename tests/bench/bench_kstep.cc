// K-step map benchmarks in the thesis room (10 x 5, circle r = 1.5 at the centre, 15 deg).
// Thesis (MATLAB, Core i5-2430): build 0.22 s / 0.84 s / 3.89 s at ds = 1 / 0.5 / 0.25,
// query 0.05 s. Foothold targets: ds = 0.25 < 5 ms, ds = 0.05 < 250 ms, query < 50 us.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <random>

#include "core/geometry/surface_json.h"
#include "core/kstep/map.h"

namespace foothold::kstep {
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

MapParams Params(double ds) {
  MapParams params;
  params.ds = ds;
  params.goal = Goal{geometry::Vec2(8.5, 1.0), 0.4};
  return params;
}

// ds in thousandths, so it can be a benchmark argument.
double Ds(const benchmark::State& state) { return static_cast<double>(state.range(0)) / 1000.0; }

void BM_Build(benchmark::State& state) {
  const MapParams params = Params(Ds(state));
  std::size_t trajectories = 0, points = 0, memory = 0, bytes = 0;
  int k_max = 0, unreachable = 0;
  for (auto _ : state) {
    absl::StatusOr<Map> map = Map::Build(Room(), params);
    if (!map.ok()) {
      state.SkipWithError(std::string(map.status().message()).c_str());
      return;
    }
    trajectories = map->trajectories().size();
    points = map->points().size();
    memory = map->memory_bytes();
    k_max = map->k_max();
    unreachable = map->num_unreachable();
    if (state.iterations() == 0) bytes = map->Serialize().size();
    benchmark::DoNotOptimize(map);
  }
  state.counters["N"] = static_cast<double>(points);
  state.counters["T"] = static_cast<double>(trajectories);
  state.counters["k_max"] = k_max;
  state.counters["unreachable"] = unreachable;
  state.counters["MiB"] = static_cast<double>(memory) / (1 << 20);
  state.counters["serialized_KiB"] = static_cast<double>(bytes) / 1024;
}
BENCHMARK(BM_Build)->Arg(1000)->Arg(500)->Arg(250)->Arg(100)->Arg(50)->Unit(
    benchmark::kMillisecond);

const Map& CachedMap(double ds) {
  static std::map<double, std::unique_ptr<Map>> maps;
  auto& slot = maps[ds];
  if (!slot) slot = std::make_unique<Map>(*Map::Build(Room(), Params(ds)));
  return *slot;
}

void BM_Deserialize(benchmark::State& state) {
  const std::string bytes = CachedMap(Ds(state)).Serialize();
  for (auto _ : state) {
    absl::StatusOr<Map> map = Map::Deserialize(bytes, Room());
    benchmark::DoNotOptimize(map);
  }
  state.counters["KiB"] = static_cast<double>(bytes.size()) / 1024;
}
BENCHMARK(BM_Deserialize)->Arg(250)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_Query(benchmark::State& state) {
  const Map& map = CachedMap(Ds(state));
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(0.0, 10.0), y(0.0, 5.0), a(-3.14159, 3.14159);
  std::vector<std::pair<geometry::Vec2, geometry::Vec2>> queries;
  while (queries.size() < 1024) {
    const geometry::Vec2 start(x(rng), y(rng));
    if (!Room().InFreeSpace(start, 1e-6)) continue;
    const double angle = a(rng);
    queries.emplace_back(start, geometry::Vec2(std::cos(angle), std::sin(angle)));
  }
  size_t i = 0, feasible = 0, contacts = 0;
  for (auto _ : state) {
    const auto& [start, direction] = queries[i++ % queries.size()];
    absl::StatusOr<Plan> plan = map.PlanFrom(start, direction);
    if (plan.ok() && plan->feasible) {
      ++feasible;
      contacts += plan->contacts;
    }
    benchmark::DoNotOptimize(plan);
  }
  state.counters["feasible_pct"] = 100.0 * feasible / static_cast<double>(i);
  state.counters["mean_contacts"] = feasible ? contacts / static_cast<double>(feasible) : 0.0;
}
BENCHMARK(BM_Query)->Arg(1000)->Arg(500)->Arg(250)->Arg(100)->Arg(50)->Unit(
    benchmark::kMicrosecond);

}  // namespace
}  // namespace foothold::kstep
