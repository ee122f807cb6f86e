// The default robot and grounds shipped in deploy/, for the pim tests.
#ifndef FOOTHOLD_TESTS_PIM_TEST_DATA_H_
#define FOOTHOLD_TESTS_PIM_TEST_DATA_H_

#include <fstream>
#include <map>
#include <memory>
#include <tuple>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/geometry/surface_json.h"
#include "core/pim/builder.h"
#include "core/pim/roadmap.h"
#include "core/robot/skeleton5.h"

namespace foothold::pim {

inline geometry::Surface LoadGround(const std::string& name) {
  std::ifstream f(std::string(FOOTHOLD_DEPLOY_DIR) + "/surfaces/" + name + ".json");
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

}  // namespace foothold::pim

#endif  // FOOTHOLD_TESTS_PIM_TEST_DATA_H_
