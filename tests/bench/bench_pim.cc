// Recovery map (core/pim): build time and size per lattice step, mask decisions, and the query.
// The map build is the expensive part; the smoke run in CI only builds the coarsest map.
#include <fstream>
#include <numbers>
#include <sstream>

#include <benchmark/benchmark.h>

#include "core/geometry/surface_json.h"
#include "core/pim/builder.h"
#include "core/pim/query.h"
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

const Roadmap& CoarseMap() {
  static const Roadmap map = *BuildRoadmap(Model(), Flat(), Params(0.4));
  return map;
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
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["MB"] = bytes / 1e6;
}
BENCHMARK(BM_Build)->Arg(40)->Arg(20)->Arg(10)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// One mask decision per vertex of the map: what a masked query pays instead of a rebuild.
void BM_MaskClassify(benchmark::State& state) {
  const Roadmap& map = CoarseMap();
  Eigen::VectorXd limits = Eigen::VectorXd::Constant(4, 20.0);
  limits[3] = 5.0;  // elbow at a quarter
  int feasible = 0;
  for (auto _ : state) {
    feasible = 0;
    for (const Vertex& v : map.vertices()) {
      feasible += Classify(v.need, limits, map.info().build_limits) == MaskVerdict::kFeasible;
    }
    benchmark::DoNotOptimize(feasible);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(map.vertices().size()));
  state.counters["feasible"] = feasible;
}
BENCHMARK(BM_MaskClassify);

void BM_QuerySupine(benchmark::State& state) {
  const Roadmap& map = CoarseMap();
  const RecoveryPlanner planner(map, Model(), Flat());
  const StandingGoal standing = *StandingFor(Model());
  Eigen::VectorXd supine(7);
  supine << 10.0, 0.0, std::numbers::pi / 2, 0.0, 0.0, std::numbers::pi, 0.0;
  QueryParams params;
  params.limits = Eigen::VectorXd::Constant(4, static_cast<double>(state.range(0)));
  bool feasible = false;
  for (auto _ : state) {
    absl::StatusOr<RecoveryPlan> plan = planner.Plan(supine, std::nullopt, standing, params);
    feasible = plan.ok() && plan->feasible;
  }
  state.counters["feasible"] = feasible;
}
BENCHMARK(BM_QuerySupine)->Arg(100)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foothold::pim
