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
#include "tools/recovery/perturbed_starts.h"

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

// A robot shipped in deploy/robots by name (NAME.urdf and NAME.contacts.json).
inline robot::RobotModel LoadDeployRobot(const std::string& name) {
  const std::string dir = std::string(FOOTHOLD_DEPLOY_DIR) + "/robots/";
  absl::StatusOr<robot::RobotModel> m =
      robot::LoadRobotFiles(dir + name + ".urdf", dir + name + ".contacts.json");
  EXPECT_TRUE(m.ok()) << m.status();
  return *std::move(m);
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

}  // namespace foothold::pim

#endif  // FOOTHOLD_TESTS_PIM_TEST_DATA_H_
