// Recovery map (core/pim), the numbers issue 5 asks for:
//  * BM_Build/<step cm>: build time, samples (the thesis's unit of map size: 500 took an hour
//    on one 2.2 GHz core), vertices, edges and memory per lattice step;
//  * BM_Query/<limit Nm>: prone to standing on the step-0.2 map, uniform limits and the weak
//    elbow (limit < 0: that uniform limit with the elbow at a quarter);
//  * BM_MaskedReplanVsRebuild: a replan after a motor failure by masking, against rebuilding
//    the map with the new limits (the point of masks is the ratio);
//  * BM_MaskClassify: one mask decision per vertex.
// The smoke run in CI builds only the coarsest map.
#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>

#include "core/geometry/surface_json.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/query.h"
#include "core/pim/internal/sampling.h"
#include "core/robot/skeleton5.h"

namespace foothold::pim {
namespace {

const robot::RobotModel& Model() {
  static const robot::RobotModel model = *robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  return model;
}

const geometry::Surface& Flat() {
  static const geometry::Surface flat = [] {
    std::ifstream f(std::string(FOOTHOLD_DEPLOY_DIR) + "/surfaces/flat.json");
    std::stringstream ss;
    ss << f.rdbuf();
    return *geometry::ParseSurfaceJson(ss.str());
  }();
  return flat;
}

RecoveryBuildParams Params(double step) {
  RecoveryBuildParams p;
  p.sampling.step = step;
  p.threads = 2;
  return p;
}

const Roadmap& MapAt(double step) {
  static std::map<double, Roadmap> maps;
  auto it = maps.find(step);
  if (it == maps.end()) it = maps.emplace(step, *BuildRoadmap(Model(), Flat(), Params(step))).first;
  return it->second;
}

// Samples over every contact state, as the builder draws them.
std::size_t SampleCount(double step) {
  const ContactGeometry geometry(Model());
  std::size_t n = 0;
  for (ContactState s = 1; s < (ContactState{1} << Model().num_contacts()); ++s) {
    n += SampleState(s, geometry, Flat(), Params(step).sampling).size();
  }
  return n;
}

void BM_Build(benchmark::State& state) {
  const double step = state.range(0) / 100.0;
  std::size_t vertices = 0, edges = 0, bytes = 0;
  for (auto _ : state) {
    absl::StatusOr<Roadmap> map = BuildRoadmap(Model(), Flat(), Params(step));
    vertices = map->vertices().size();
    edges = map->edges().size();
    bytes = map->memory_bytes();
  }
  state.counters["samples"] = static_cast<double>(SampleCount(step));
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["MB"] = bytes / 1e6;
}
BENCHMARK(BM_Build)
    ->Arg(40)
    ->Arg(20)
    ->Arg(10)
    ->Arg(5)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

QueryParams Limits(double uniform) {
  QueryParams q;
  q.limits = Eigen::VectorXd::Constant(4, std::abs(uniform));
  if (uniform < 0) q.limits[3] /= 4.0;
  return q;
}

void BM_Query(benchmark::State& state) {
  const double step = state.range(1) / 100.0;
  const Roadmap& map = MapAt(step);
  const RecoveryPlanner planner(map, Model(), Flat());
  const StandingGoal standing = *StandingFor(Model());
  const Eigen::VectorXd prone = *NamedPose(Model(), Flat(), "prone");
  const QueryParams params = Limits(static_cast<double>(state.range(0)));
  bool feasible = false;
  for (auto _ : state) {
    absl::StatusOr<RecoveryPlan> plan = planner.Plan(prone, std::nullopt, standing, params);
    feasible = plan.ok() && plan->feasible;
  }
  state.counters["feasible"] = feasible;
  state.counters["vertices"] = static_cast<double>(map.vertices().size());
}
BENCHMARK(BM_Query)
    ->Args({100, 20})
    ->Args({40, 20})
    ->Args({-40, 20})
    ->Args({25, 20})
    ->Args({100, 10})
    ->Args({-40, 10})
    ->Unit(benchmark::kMillisecond);

// After a motor failure (elbow at a quarter of 40 Nm): mask the map, or rebuild it.
void BM_MaskedReplanVsRebuild(benchmark::State& state) {
  const double step = state.range(0) / 100.0;
  const Roadmap& map = MapAt(step);
  const RecoveryPlanner planner(map, Model(), Flat());
  const StandingGoal standing = *StandingFor(Model());
  const Eigen::VectorXd prone = *NamedPose(Model(), Flat(), "prone");
  const QueryParams weak = Limits(-40);
  double rebuild_s = 0.0;
  {
    RecoveryBuildParams p = Params(step);
    p.build_limits = weak.limits;
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(BuildRoadmap(Model(), Flat(), p));
    rebuild_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  double total = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(planner.Plan(prone, std::nullopt, standing, weak));
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double masked_s = total / static_cast<double>(state.iterations());
  state.counters["rebuild_s"] = rebuild_s;
  state.counters["rebuild_over_masked"] = rebuild_s / masked_s;
}
BENCHMARK(BM_MaskedReplanVsRebuild)->Arg(40)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_MaskClassify(benchmark::State& state) {
  const Roadmap& map = MapAt(0.4);
  const QueryParams weak = Limits(-20);
  int feasible = 0;
  for (auto _ : state) {
    feasible = 0;
    for (const Vertex& v : map.vertices()) {
      feasible += Classify(v.need, weak.limits, map.info().build_limits) == MaskVerdict::kFeasible;
    }
    benchmark::DoNotOptimize(feasible);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(map.vertices().size()));
  state.counters["feasible"] = feasible;
}
BENCHMARK(BM_MaskClassify);

}  // namespace
}  // namespace foothold::pim
