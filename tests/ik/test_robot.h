// Shared helpers for the IK tests.
#ifndef FOOTHOLD_TESTS_IK_TEST_ROBOT_H_
#define FOOTHOLD_TESTS_IK_TEST_ROBOT_H_

#include <gtest/gtest.h>

#include "core/geometry/surface_json.h"
#include "core/robot/skeleton5.h"

namespace foothold::ik::testing {

inline robot::RobotModel Skeleton() {
  auto m = robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  EXPECT_TRUE(m.ok()) << m.status();
  return *m;
}

inline Eigen::VectorXd Q(double x, double z, double pitch, double knee, double hip, double shoulder,
                         double elbow) {
  Eigen::VectorXd q(7);
  q << x, z, pitch, knee, hip, shoulder, elbow;
  return q;
}

inline geometry::Surface Surface(const std::string& json) {
  auto s = geometry::ParseSurfaceJson(json);
  EXPECT_TRUE(s.ok()) << s.status();
  return *s;
}

inline geometry::Surface FlatGround() {
  return Surface(R"({"name": "flat", "loops": [{"profile": [[-5, 0], [5, 0]]}]})");
}

}  // namespace foothold::ik::testing

#endif  // FOOTHOLD_TESTS_IK_TEST_ROBOT_H_
