// The default robot and grounds shipped in deploy/, for the pim tests.
#ifndef FOOTHOLD_TESTS_PIM_TEST_DATA_H_
#define FOOTHOLD_TESTS_PIM_TEST_DATA_H_

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/geometry/surface_json.h"
#include "core/ik/ik.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/roadmap.h"
#include "core/pim/internal/sampling.h"
#include "core/robot/skeleton5.h"
#include "core/robot/urdf_import.h"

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

// `model` with other ranges for some joints, "knee=0:178,hip=-178:178" (degrees):
// to ask which joint range a result depends on. Dev tools read it from PIM_JOINT_RANGE
// (LoadRobotForTools).
inline robot::RobotModel WithJointRanges(const robot::RobotModel& model,
                                         const std::string& ranges) {
  std::vector<robot::Joint> joints = model.joints();
  std::stringstream in(ranges);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::size_t eq = item.find('='), colon = item.find(':', eq);
    EXPECT_TRUE(eq != std::string::npos && colon != std::string::npos)
        << "bad joint range " << item;
    if (eq == std::string::npos || colon == std::string::npos) continue;
    const std::optional<int> j = model.FindJoint(item.substr(0, eq));
    EXPECT_TRUE(j.has_value()) << "no joint " << item.substr(0, eq);
    if (!j) continue;
    joints[*j].lower = std::stod(item.substr(eq + 1, colon - eq - 1)) * std::numbers::pi / 180.0;
    joints[*j].upper = std::stod(item.substr(colon + 1)) * std::numbers::pi / 180.0;
  }
  absl::StatusOr<robot::RobotModel> m = robot::MakeRobotModel(
      model.name(), model.links(), joints, model.contacts(), model.default_friction());
  EXPECT_TRUE(m.ok()) << m.status();
  return *std::move(m);
}

inline robot::RobotModel LoadSkeleton5() {
  absl::StatusOr<robot::RobotModel> m = robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  EXPECT_TRUE(m.ok()) << m.status();
  return *std::move(m);
}

// A robot shipped in deploy/robots by name (NAME.urdf and NAME.contacts.json).
inline robot::RobotModel LoadDeployRobot(const std::string& name) {
  const std::string dir = std::string(FOOTHOLD_DEPLOY_DIR) + "/robots/";
  absl::StatusOr<robot::RobotModel> m =
      robot::LoadRobotFiles(dir + name + ".urdf", dir + name + ".contacts.json");
  EXPECT_TRUE(m.ok()) << m.status();
  return *std::move(m);
}

// For the dev tools: the robot PIM_ROBOT names (default skeleton5), with PIM_JOINT_RANGE
// applied when it is set.
inline robot::RobotModel LoadRobotForTools() {
  const char* name = std::getenv("PIM_ROBOT");
  robot::RobotModel model = name ? LoadDeployRobot(name) : LoadSkeleton5();
  const char* ranges = std::getenv("PIM_JOINT_RANGE");
  return ranges ? WithJointRanges(model, ranges) : model;
}

// The default robot on one of the shipped grounds, and a map of them built once per test
// binary for each (ground, lattice step, postures per sample, stability margin): fixtures
// share it.
struct World {
  robot::RobotModel model;
  geometry::Surface ground;
  Roadmap map;
};

inline const World& SharedWorld(const std::string& ground, double step, int per_sample,
                                double margin = statics::kDefaultMargin) {
  static std::map<std::tuple<std::string, double, int, double>, std::unique_ptr<World>> worlds;
  std::unique_ptr<World>& world = worlds[{ground, step, per_sample, margin}];
  if (!world) {
    robot::RobotModel model = LoadSkeleton5();
    geometry::Surface surface = LoadGround(ground);
    RecoveryBuildParams params;
    params.sampling.step = step;
    params.select.per_sample = per_sample;
    params.stability_margin = margin;
    params.threads = 2;
    absl::StatusOr<Roadmap> map = BuildRoadmap(model, surface, params);
    EXPECT_TRUE(map.ok()) << map.status();
    world.reset(
        new World{std::move(model), std::move(surface), map.ok() ? *std::move(map) : Roadmap()});
  }
  return *world;
}

// Fallen poses around prone, settled on the ground by IK and checked to rest under the
// robot's limits: toe, knee and hip stay down (the legs lie; their spacing is fixed by the
// links), the torso lies too or is propped on the hand somewhere ahead of the hip, and the
// joints are perturbed by up to 0.6 rad. Deterministic for a seed.
inline std::vector<Eigen::VectorXd> PerturbedProneStarts(const robot::RobotModel& model,
                                                         const geometry::Surface& ground,
                                                         const Eigen::VectorXd& prone, int count,
                                                         unsigned seed, int max_tries = 2000) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const PoseChecker poses(model, ground, model.torque_limits());
  // Rigid pairs (toe-knee on the shin, knee-hip on the thigh, hip-shoulder on the torso) sit at
  // their chord distance along the ground, so that the layout also fits a curved one.
  const double s0 = 0.5 * ground.total_length(), knee_toe = std::hypot(0.12, 0.25);
  const std::optional<double> knee = ChordPoint(ground, s0, knee_toe, 1);
  const std::optional<double> hip = knee ? ChordPoint(ground, *knee, 0.25, 1) : std::nullopt;
  const std::optional<double> shoulder = hip ? ChordPoint(ground, *hip, 0.5, 1) : std::nullopt;
  std::vector<Eigen::VectorXd> starts;
  if (!shoulder) return starts;
  for (int tried = 0; static_cast<int>(starts.size()) < count && tried < max_tries; ++tried) {
    std::vector<ik::SurfaceTarget> targets = {{1, s0}, {2, *knee}, {3, *hip}};
    if (unit(rng) > 0.0) {
      targets.push_back({4, *shoulder});
    } else {
      targets.push_back({6, *hip + 0.6 + 0.35 * unit(rng)});
    }
    Eigen::VectorXd q = prone;
    for (int d = robot::kBaseDofs; d < model.num_dofs(); ++d) q[d] += 0.6 * unit(rng);
    const ik::IkResult r = ik::SolveIkOnSurface(model, ground, targets, q);
    if (!r.converged) continue;
    if (!poses.Feasible(r.q, poses.Touching(r.q))) continue;
    starts.push_back(r.q);
  }
  return starts;
}

}  // namespace foothold::pim

#endif  // FOOTHOLD_TESTS_PIM_TEST_DATA_H_
