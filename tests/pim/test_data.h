// The default robot and grounds shipped in deploy/, for the pim tests.
#ifndef FOOTHOLD_TESTS_PIM_TEST_DATA_H_
#define FOOTHOLD_TESTS_PIM_TEST_DATA_H_

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/geometry/surface_json.h"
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

}  // namespace foothold::pim

#endif  // FOOTHOLD_TESTS_PIM_TEST_DATA_H_
