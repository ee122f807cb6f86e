// K-step map benchmarks in the thesis room (10 x 5, circle r = 1.5 at the centre, 15 deg).
// Thesis (MATLAB, Core i5-2430): build 0.22 s / 0.84 s / 3.89 s at ds = 1 / 0.5 / 0.25,
// query 0.05 s.
//
// BM_Build/<ds in thousandths>/<threads> times Map::Build; BM_Reference/<ds> the previous,
// single-threaded build (tests/kstep/reference_build.h) in the same run. Times are wall
// clock (the build is multi-threaded). At the end the growth exponent of build time in N,
// fitted over ds = 0.25 ... 0.02, is printed for every thread count and the reference.
// BM_Stages/<ds>/<threads> runs the stages of Map::Build one by one and reports each one's
// wall time per build (counters in ms). BM_BuildAfterIdle/<ds>/<idle ms>/<reserve MiB>
// builds as the daemon does: after idle, keeping its maps, with or without the reserve.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "core/geometry/surface_json.h"
#include "core/kstep/assignment.h"
#include "core/kstep/free_pairs.h"
#include "core/kstep/map.h"
#include "core/kstep/map_data.h"
#include "core/kstep/successor_index.h"
#include "core/kstep/trajectory_set.h"
#include "core/kstep/worker_team.h"
#include "tests/kstep/reference_build.h"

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

// Page faults the process has taken so far (minor and major).
double PageFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_minflt + usage.ru_majflt);
}

// ds in thousandths, so it can be a benchmark argument.
double Ds(const benchmark::State& state) { return static_cast<double>(state.range(0)) / 1000.0; }

void BM_Build(benchmark::State& state) {
  const MapParams params = Params(Ds(state));
  BuildOptions options;
  options.threads = static_cast<int>(state.range(1));
  std::size_t trajectories = 0, points = 0, memory = 0, bytes = 0;
  int k_max = 0, unreachable = 0;
  const double faults_before = PageFaults();
  for (auto _ : state) {
    absl::StatusOr<Map> map = Map::Build(Room(), params, options);
    if (!map.ok()) {
      state.SkipWithError(std::string(map.status().message()).c_str());
      return;
    }
    trajectories = map->trajectories().size();
    points = map->points().size();
    memory = map->memory_bytes();
    k_max = map->k_max();
    unreachable = map->num_unreachable();
    if (bytes == 0) bytes = map->Serialize().size();
    benchmark::DoNotOptimize(map);
  }
  state.counters["N"] = static_cast<double>(points);
  state.counters["T"] = static_cast<double>(trajectories);
  state.counters["k_max"] = k_max;
  state.counters["unreachable"] = unreachable;
  state.counters["MiB"] = static_cast<double>(memory) / (1 << 20);
  state.counters["serialized_KiB"] = static_cast<double>(bytes) / 1024;
  state.counters["faults"] =
      benchmark::Counter(PageFaults() - faults_before, benchmark::Counter::kAvgIterations);
}

void BM_Reference(benchmark::State& state) {
  const MapParams params = Params(Ds(state));
  std::size_t trajectories = 0, points = 0;
  for (auto _ : state) {
    absl::StatusOr<reference::ReferenceMap> map =
        reference::BuildReference(Room(), params, /*list_successors=*/false);
    if (!map.ok()) {
      state.SkipWithError(std::string(map.status().message()).c_str());
      return;
    }
    trajectories = map->trajectories.size();
    points = map->out_begin.size() - 1;
    benchmark::DoNotOptimize(map);
  }
  state.counters["N"] = static_cast<double>(points);
  state.counters["T"] = static_cast<double>(trajectories);
}

// Map::Build's stages (as internal::CompleteMapData runs them), each timed on its own.
void BM_Stages(benchmark::State& state) {
  const MapParams params = Params(Ds(state));
  BuildOptions options;
  BuildProgress progress(options);
  using Clock = std::chrono::steady_clock;
  double prepare = 0, pairs_ms = 0, set_ms = 0, assign_ms = 0, index_ms = 0, free_ms = 0;
  auto ms_since = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  for (auto _ : state) {
    Clock::time_point t = Clock::now();
    auto data = internal::PrepareMapData(Room(), params, options.max_bytes);
    if (!data.ok()) {
      state.SkipWithError(std::string(data.status().message()).c_str());
      return;
    }
    internal::MapData& d = **data;
    WorkerTeam team(
        WorkerTeam::ThreadsFor(static_cast<int>(state.range(1)),
                               FreePairs::NumPairs(static_cast<int64_t>(d.points.size()))));
    prepare += ms_since(t);
    t = Clock::now();
    absl::StatusOr<FreePairs> pairs = FindFreePairs(d.surface, d.points, team, progress, 0, 1);
    pairs_ms += ms_since(t);
    t = Clock::now();
    d.pairs = *std::move(pairs);
    {
      ScratchArena scratch(TrajectoryLinks::ScratchBytes(2 * d.pairs.num_free_pairs()));
      TrajectoryLinks links(&scratch);
      d.set = MakeTrajectorySet(d.points, d.pairs, team, &links);
      set_ms += ms_since(t);
      t = Clock::now();
      absl::StatusOr<AssignmentResult> assignment = AssignKSteps(
          d.points, d.bounce, params.goal, d.set, std::move(links), team, progress, 0, 1);
      d.cost_to_go = std::move(assignment->cost_to_go);
    }
    assign_ms += ms_since(t);
    t = Clock::now();
    d.successors = SuccessorIndex(d.set, d.cost_to_go, &team);
    index_ms += ms_since(t);
    t = Clock::now();
    data->reset();
    free_ms += ms_since(t);
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["prepare_ms"] = prepare / runs;
  state.counters["pairs_ms"] = pairs_ms / runs;
  state.counters["set_ms"] = set_ms / runs;
  state.counters["assign_ms"] = assign_ms / runs;
  state.counters["index_ms"] = index_ms / runs;
  state.counters["free_ms"] = free_ms / runs;
}
BENCHMARK(BM_Stages)
    ->Args({250, 1})
    ->Args({50, 1})
    ->Args({20, 1})
    ->Args({250, 2})
    ->Args({50, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BuildArgs(benchmark::internal::Benchmark* b) {
  for (int ds : {1000, 500, 250, 100, 50, 20}) {
    for (int threads : {1, 2}) b->Args({ds, threads});
  }
}
BENCHMARK(BM_Build)->Apply(BuildArgs)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reference)
    ->Arg(1000)
    ->Arg(500)
    ->Arg(250)
    ->Arg(100)
    ->Arg(50)
    ->Arg(20)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Map::Build as footholdd runs it: after an idle pause, on the default threads, keeping every
// map it builds (the daemon's cache), with or without the huge-page reserve (map.h) topped up
// before each pause, as the daemon's upkeep thread does after a build. A build in a loop, as
// BM_Build, finds warm caches, awake cores and the pages the map before it freed; this one
// pays what a daemon's build pays: on the 2-core VM, freed memory goes back to the host within
// about 2 s and costs about 1.2 ms per 2 MiB to fault again.
// Args: ds in thousandths, idle before each build in ms, reserve in MiB (0: off).
void BM_BuildAfterIdle(benchmark::State& state) {
  const MapParams params = Params(Ds(state));
  const auto idle = std::chrono::milliseconds(state.range(1));
  SetHugePageReserveTarget(static_cast<std::size_t>(state.range(2)) << 20);
  // A daemon has built before: the first build's one-time costs (the room's parse, code
  // paged in) are not what this measures.
  if (!Map::Build(Room(), params, BuildOptions{}).ok()) state.SkipWithError("warm-up failed");
  std::vector<Map> kept;
  double faults = 0;
  for (auto _ : state) {
    state.PauseTiming();
    TopUpHugePageReserve();
    std::this_thread::sleep_for(idle);
    state.ResumeTiming();
    const double faults_before = PageFaults();
    absl::StatusOr<Map> map = Map::Build(Room(), params, BuildOptions{});
    faults += PageFaults() - faults_before;
    if (!map.ok()) {
      state.SkipWithError(std::string(map.status().message()).c_str());
      break;
    }
    kept.push_back(*std::move(map));
  }
  SetHugePageReserveTarget(0);
  state.counters["N"] = kept.empty() ? 0.0 : static_cast<double>(kept.front().points().size());
  state.counters["faults"] = benchmark::Counter(faults, benchmark::Counter::kAvgIterations);
}
void AfterIdleArgs(benchmark::internal::Benchmark* b) {
  for (int ds : {250, 50}) {
    for (int reserve_mb : {0, 32}) b->Args({ds, 3000, reserve_mb});
  }
}
BENCHMARK(BM_BuildAfterIdle)
    ->Apply(AfterIdleArgs)
    ->Iterations(10)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

const Map& CachedMap(double ds) {
  static std::map<double, std::unique_ptr<Map>> maps;
  auto& slot = maps[ds];
  if (!slot) slot = std::make_unique<Map>(*Map::Build(Room(), Params(ds)));
  return *slot;
}

void BM_Deserialize(benchmark::State& state) {
  const std::string bytes = CachedMap(Ds(state)).Serialize();
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    absl::StatusOr<Map> map = Map::Deserialize(bytes, Room(), threads);
    benchmark::DoNotOptimize(map);
  }
  state.counters["KiB"] = static_cast<double>(bytes.size()) / 1024;
}
BENCHMARK(BM_Deserialize)
    ->Args({250, 1})
    ->Args({250, 2})
    ->Args({50, 1})
    ->Args({50, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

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

// Console output as usual, and the build times kept for the growth fit.
class GrowthReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const std::string name = run.run_name.str();
      const auto n = run.counters.find("N");
      if (run.run_type != Run::RT_Iteration || run.error_occurred || n == run.counters.end() ||
          run.iterations == 0) {
        continue;
      }
      // "BM_Build/250/2/real_time" -> series "BM_Build threads=2"; ds from the first arg.
      const size_t first = name.find('/');
      const size_t second = name.find('/', first + 1);
      const int ds = std::atoi(name.c_str() + first + 1);
      if (ds > 250) continue;  // the fit is over ds = 0.25 ... 0.02
      std::string series = name.substr(0, first);
      if (series == "BM_Build") series += " threads=" + std::string(1, name[second + 1]);
      if (series != "BM_Build threads=1" && series != "BM_Build threads=2" &&
          series != "BM_Reference") {
        continue;
      }
      samples_[series][n->second.value].push_back(run.GetAdjustedRealTime());
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const auto& [series, by_n] : samples_) {
      if (by_n.size() < 2) continue;
      // Least squares slope of log(median time) against log(N).
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (auto [n, times] : by_n) {
        std::sort(times.begin(), times.end());
        const double x = std::log(n), y = std::log(times[times.size() / 2]);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
      const double m = static_cast<double>(by_n.size());
      const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
      std::printf("growth exponent of build time in N (%zu sizes, N %.0f..%.0f) %-20s %.2f\n",
                  by_n.size(), by_n.begin()->first, by_n.rbegin()->first, series.c_str(), slope);
    }
  }

 private:
  // series -> N -> wall times of its runs (repetitions).
  std::map<std::string, std::map<double, std::vector<double>>> samples_;
};

}  // namespace
}  // namespace foothold::kstep

int main(int argc, char** argv) {
  // The growth fit is printed with the console table; --benchmark_format=json or csv gets the
  // library's own reporter (a display reporter given here would override the flag).
  bool console = true;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.starts_with("--benchmark_format=")) console = arg == "--benchmark_format=console";
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (console) {
    foothold::kstep::GrowthReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}
