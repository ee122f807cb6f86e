// The calls the recovery map builder makes millions of times, on skeleton5.
#include <benchmark/benchmark.h>

#include <numbers>
#include <vector>

#include "core/geometry/surface_json.h"
#include "core/ik/ik.h"
#include "core/ik/penetration.h"
#include "core/ik/singular.h"
#include "core/robot/skeleton5.h"
#include "core/statics/equilibrium.h"

namespace foothold {
namespace {

namespace s5 = robot::skeleton5;
constexpr double kPi = std::numbers::pi;

const robot::RobotModel& Model() {
  static const robot::RobotModel m = *s5::Load(FOOTHOLD_DEPLOY_DIR);
  return m;
}

Eigen::VectorXd Q(double x, double z, double pitch, double knee, double hip, double shoulder,
                  double elbow) {
  Eigen::VectorXd q(7);
  q << x, z, pitch, knee, hip, shoulder, elbow;
  return q;
}

std::vector<statics::ActiveContact> Floor(std::vector<int> ids) {
  std::vector<statics::ActiveContact> out;
  for (int id : ids) out.push_back({id, robot::Vec2::UnitY(), 0.6, 0});
  return out;
}

// Kneeling: knee at x = 0 and hand at x = 0.55 on the floor, placed by the IK once.
Eigen::VectorXd Kneel() {
  static const Eigen::VectorXd q = [] {
    const auto& m = Model();
    const std::vector<ik::PointTarget> targets = {{s5::kKneeContact, robot::Vec2(0, 0)},
                                                  {s5::kHandContact, robot::Vec2(0.55, 0)}};
    const Eigen::VectorXd seed =
        ik::AnchorSeed(m, Q(0, 0, -1.5, 1.5, -0.8, 1.2, 0.2), s5::kKneeContact, robot::Vec2(0, 0));
    return ik::SolveIk(m, targets, seed).q;
  }();
  return q;
}

void BM_Feasibility(benchmark::State& state, statics::LpBackend backend, bool refine) {
  const auto& m = Model();
  const Eigen::VectorXd q = Q(0, 0, 0, 0, -0.3, kPi / 2, 0);
  const auto contacts = Floor({s5::kHeel, s5::kToe});
  const Eigen::VectorXd limits = m.torque_limits();
  kinematics::Kinematics k(m, q);
  bool feasible = false;
  for (auto _ : state) {
    k.Update(q);  // what a caller pays per configuration: kinematics + LP
    auto r = statics::CheckEquilibrium(k, contacts, limits, {backend, true, refine});
    feasible = r.feasible;
    benchmark::DoNotOptimize(r);
  }
  state.counters["feasible"] = feasible;
}
BENCHMARK_CAPTURE(BM_Feasibility, dense_standing, statics::LpBackend::kDenseSimplex, true);
BENCHMARK_CAPTURE(BM_Feasibility, dense_standing_unrefined, statics::LpBackend::kDenseSimplex,
                  false);
BENCHMARK_CAPTURE(BM_Feasibility, clp_standing, statics::LpBackend::kClp, true);

void BM_FeasibilityLying(benchmark::State& state, statics::LpBackend backend, bool refine) {
  const auto& m = Model();
  const Eigen::VectorXd q = Q(0, 0, kPi / 2, 0, 0, kPi, 0);
  const auto contacts = Floor({s5::kHeel, s5::kKneeContact, s5::kHipContact, s5::kShoulderContact,
                               s5::kElbowContact, s5::kHandContact});
  const Eigen::VectorXd limits = m.torque_limits();
  kinematics::Kinematics k(m, q);
  bool feasible = false;
  for (auto _ : state) {
    k.Update(q);
    auto r = statics::CheckEquilibrium(k, contacts, limits, {backend, true, refine});
    feasible = r.feasible;
    benchmark::DoNotOptimize(r);
  }
  state.counters["feasible"] = feasible;
}
BENCHMARK_CAPTURE(BM_FeasibilityLying, dense_six_contacts, statics::LpBackend::kDenseSimplex, true);
BENCHMARK_CAPTURE(BM_FeasibilityLying, dense_six_contacts_unrefined,
                  statics::LpBackend::kDenseSimplex, false);
BENCHMARK_CAPTURE(BM_FeasibilityLying, clp_six_contacts, statics::LpBackend::kClp, true);

void BM_TorqueMask(benchmark::State& state) {
  const auto& m = Model();
  kinematics::Kinematics k(m, Q(0, 0, 0, 0, -0.3, kPi / 2, 0));
  statics::StaticsProblem p(k, Floor({s5::kHeel, s5::kToe}));
  Eigen::VectorXd mask = m.torque_limits();
  mask[s5::kElbow] = 5.0;
  for (auto _ : state) benchmark::DoNotOptimize(p.FeasibleUnderLimits(mask));
}
BENCHMARK(BM_TorqueMask);

void BM_IkSolve(benchmark::State& state) {
  const auto& m = Model();
  // Targets from a known pose; the seed is that pose perturbed, as when a neighbour seeds it.
  const Eigen::VectorXd truth = Kneel();
  kinematics::Kinematics k(m, truth);
  const std::vector<ik::PointTarget> targets = {
      {s5::kKneeContact, k.ContactPosition(s5::kKneeContact)},
      {s5::kHandContact, k.ContactPosition(s5::kHandContact)}};
  Eigen::VectorXd seed = truth;
  seed.array() += 0.15;
  int iterations = 0;
  for (auto _ : state) {
    auto r = ik::SolveIk(m, targets, seed);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_IkSolve);

void BM_IkUnreachable(benchmark::State& state) {
  // Within the chain's reach but only with a hyperextended knee: the solver has to give up.
  const auto& m = Model();
  const std::vector<ik::PointTarget> targets = {{s5::kHeel, robot::Vec2(0, 0)},
                                                {s5::kToe, robot::Vec2(0.12, 0)},
                                                {s5::kHipContact, robot::Vec2(0.2, 0.4)}};
  const Eigen::VectorXd seed = Q(0, 0, 0, 0.3, 0, 0, 0);
  int iterations = 0;
  for (auto _ : state) {
    auto r = ik::SolveIk(m, targets, seed);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_IkUnreachable);

void BM_SingularCandidates(benchmark::State& state) {
  // SelectOptimal's candidate set for the kneeling sample from two seeds (up to 10 IK solves
  // per seed: 4 straightenable joints, 1 or 2 at a time).
  const auto& m = Model();
  kinematics::Kinematics k(m, Kneel());
  const std::vector<ik::PointTarget> targets = {
      {s5::kKneeContact, k.ContactPosition(s5::kKneeContact)},
      {s5::kHandContact, k.ContactPosition(s5::kHandContact)}};
  const std::vector<Eigen::VectorXd> seeds = {Kneel(), Kneel().array() + 0.2};
  size_t found = 0;
  for (auto _ : state) {
    auto c = ik::SingularCandidates(m, targets, seeds);
    found = c.size();
    benchmark::DoNotOptimize(c);
  }
  state.counters["candidates"] = static_cast<double>(found);
}
BENCHMARK(BM_SingularCandidates);

void BM_Slidable(benchmark::State& state) {
  const auto& m = Model();
  const Eigen::VectorXd q = Kneel();
  kinematics::Kinematics k(m, q);
  // Put the contacts on the floor as they are in this pose (normals up).
  const auto contacts = Floor({s5::kKneeContact, s5::kHandContact});
  const Eigen::VectorXd limits = m.torque_limits();
  bool feasible = false;
  for (auto _ : state) {
    k.Update(q);
    auto r = statics::CheckSlidable(k, contacts, 1, robot::Vec2(1, 0), limits,
                                    {statics::LpBackend::kDenseSimplex, true, false});
    feasible = r.feasible;
    benchmark::DoNotOptimize(r);
  }
  state.counters["feasible"] = feasible;
}
BENCHMARK(BM_Slidable);

void BM_BodyCheck(benchmark::State& state) {
  const auto& m = Model();
  const auto room = *geometry::ParseSurfaceJson(R"({"name": "thesis-room", "loops": [
      {"polygon": [[0,0],[10,0],[10,5],[0,5]], "free": "inside"},
      {"circle": {"center": [5,2.5], "radius": 1.5}, "free": "outside"}]})");
  kinematics::Kinematics k(m, Q(2, 0, kPi / 2, 0, 0, kPi, 0));
  const std::vector<int> active = {s5::kHeel,         s5::kKneeContact,
                                   s5::kHipContact,   s5::kShoulderContact,
                                   s5::kElbowContact, s5::kHandContact};
  bool ok = false;
  for (auto _ : state) {
    auto r = ik::CheckBodyAgainstSurface(k, room, active);
    ok = r.ok;
    benchmark::DoNotOptimize(r);
  }
  state.counters["clear"] = ok;
}
BENCHMARK(BM_BodyCheck);

}  // namespace
}  // namespace foothold
