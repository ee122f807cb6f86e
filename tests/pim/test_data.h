// The default robot and grounds shipped in deploy/, for the pim tests.
#ifndef FOOTHOLD_TESTS_PIM_TEST_DATA_H_
#define FOOTHOLD_TESTS_PIM_TEST_DATA_H_

#include <fstream>
#include <map>
#include <memory>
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

// The default robot and flat ground, and a map of them built once per test binary for each
// (lattice step, postures per sample): the fixtures that need a real map share it.
struct FlatWorld {
  robot::RobotModel model;
  geometry::Surface flat;
  Roadmap map;
};

inline const FlatWorld& SharedFlatWorld(double step, int per_sample) {
  static std::map<std::pair<double, int>, std::unique_ptr<FlatWorld>> worlds;
  std::unique_ptr<FlatWorld>& world = worlds[{step, per_sample}];
  if (!world) {
    robot::RobotModel model = LoadSkeleton5();
    geometry::Surface flat = LoadGround("flat");
    RecoveryBuildParams params;
    params.sampling.step = step;
    params.select.per_sample = per_sample;
    params.threads = 2;
    absl::StatusOr<Roadmap> map = BuildRoadmap(model, flat, params);
    EXPECT_TRUE(map.ok()) << map.status();
    world.reset(new FlatWorld{std::move(model), std::move(flat), map.ok() ? *std::move(map) : Roadmap()});
  }
  return *world;
}

}  // namespace foothold::pim

#endif  // FOOTHOLD_TESTS_PIM_TEST_DATA_H_
