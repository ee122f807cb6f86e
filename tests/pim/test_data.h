// The default robot and grounds shipped in deploy/, for the pim tests.
#ifndef FOOTHOLD_TESTS_PIM_TEST_DATA_H_
#define FOOTHOLD_TESTS_PIM_TEST_DATA_H_

#include <cmath>
#include <fstream>
#include <random>
#include <map>
#include <memory>
#include <tuple>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/geometry/surface_json.h"
#include "core/ik/ik.h"
#include "core/pim/builder.h"
#include "core/pim/pose_check.h"
#include "core/pim/roadmap.h"
#include "core/robot/skeleton5.h"

namespace foothold::pim {

// A shipped ground by name (deploy/surfaces/NAME.json), or a file path (anything with a '/').
inline geometry::Surface LoadGround(const std::string& name) {
  std::ifstream f(name.find('/') != std::string::npos
                      ? name
                      : std::string(FOOTHOLD_DEPLOY_DIR) + "/surfaces/" + name + ".json");
  std::stringstream ss;
  ss << f.rdbuf();
  absl::StatusOr<geometry::Surface> s = geometry::ParseSurfaceJson(ss.str());
  EXPECT_TRUE(s.ok()) << s.status();
  return *std::move(s);
}

inline robot::RobotModel LoadSkeleton5() {
  absl::StatusOr<robot::RobotModel> m = robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  EXPECT_TRUE(m.ok()) << m.status();
  return *std::move(m);
}

// The default robot on one of the shipped grounds, and a map of them built once per test
// binary for each (ground, lattice step, postures per sample): fixtures share it.
struct World {
  robot::RobotModel model;
  geometry::Surface ground;
  Roadmap map;
};

inline const World& SharedWorld(const std::string& ground, double step, int per_sample) {
  static std::map<std::tuple<std::string, double, int>, std::unique_ptr<World>> worlds;
  std::unique_ptr<World>& world = worlds[{ground, step, per_sample}];
  if (!world) {
    robot::RobotModel model = LoadSkeleton5();
    geometry::Surface surface = LoadGround(ground);
    RecoveryBuildParams params;
    params.sampling.step = step;
    params.select.per_sample = per_sample;
    params.threads = 2;
    absl::StatusOr<Roadmap> map = BuildRoadmap(model, surface, params);
    EXPECT_TRUE(map.ok()) << map.status();
    world.reset(new World{std::move(model), std::move(surface), map.ok() ? *std::move(map) : Roadmap()});
  }
  return *world;
}


// Fallen poses around prone, settled on a flat ground by IK and checked to rest under the
// robot's limits: toe, knee and hip stay down (the legs lie; their spacing is fixed by the
// links), the torso lies too or is propped on the hand somewhere ahead of the hip, and the
// joints are perturbed by up to 0.6 rad. Deterministic for a seed.
inline std::vector<Eigen::VectorXd> PerturbedProneStarts(const robot::RobotModel& model,
                                                         const geometry::Surface& flat,
                                                         const Eigen::VectorXd& prone, int count,
                                                         unsigned seed, int max_tries = 2000) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const PoseChecker poses(model, flat, model.torque_limits());
  const double s0 = 0.5 * flat.total_length(), knee_toe = std::hypot(0.12, 0.25);
  std::vector<Eigen::VectorXd> starts;
  for (int tried = 0; static_cast<int>(starts.size()) < count && tried < max_tries; ++tried) {
    std::vector<ik::SurfaceTarget> targets = {{1, s0}, {2, s0 + knee_toe}, {3, s0 + knee_toe + 0.25}};
    if (unit(rng) > 0.0) {
      targets.push_back({4, s0 + knee_toe + 0.75});
    } else {
      targets.push_back({6, s0 + knee_toe + 0.25 + 0.6 + 0.35 * unit(rng)});
    }
    Eigen::VectorXd q = prone;
    for (int d = robot::kBaseDofs; d < model.num_dofs(); ++d) q[d] += 0.6 * unit(rng);
    const ik::IkResult r = ik::SolveIkOnSurface(model, flat, targets, q);
    if (!r.converged) continue;
    if (!poses.Feasible(r.q, poses.Touching(r.q))) continue;
    starts.push_back(r.q);
  }
  return starts;
}

}  // namespace foothold::pim

#endif  // FOOTHOLD_TESTS_PIM_TEST_DATA_H_
