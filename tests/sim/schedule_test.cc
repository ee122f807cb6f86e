// The plan in time: leg timing, the cycloid's ends at rest, dwells, holds, unwrapped angles.
#include "sim/schedule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tests/pim/test_data.h"

namespace foothold::sim {
namespace {

pim::Waypoint At(const Eigen::VectorXd& q, pim::ContactState state, double torque) {
  pim::Waypoint w;
  w.q = q;
  w.state = state;
  w.torque = Eigen::VectorXd::Constant(4, torque);
  return w;
}

// Standing, then the knee bent by `knee` rad in the same state, then a contact change there.
std::vector<pim::Waypoint> Plan(double knee) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  std::vector<pim::Waypoint> plan = {At(q, 3u, 0.0)};
  q[3] = knee;
  plan.push_back(At(q, 3u, 10.0));
  plan.push_back(At(q, 7u, 20.0));
  return plan;
}

TEST(Schedule, LegsDwellsAndHolds) {
  const robot::RobotModel model = pim::LoadSkeleton5();
  const std::vector<pim::Waypoint> plan = Plan(0.2);
  const std::vector<double> travel = CumulativeTravel(model, plan);
  ASSERT_EQ(travel.size(), 3u);
  EXPECT_GT(travel[1], 0.0);
  EXPECT_EQ(travel[2], travel[1]);
  ScheduleOptions o;
  o.point_speed = 0.1;
  const Schedule s(model, plan, o);
  const double leg = travel[1] / 0.1;
  EXPECT_DOUBLE_EQ(s.plan_start(), 0.5);
  ASSERT_EQ(s.waypoint_times().size(), 3u);
  EXPECT_DOUBLE_EQ(s.waypoint_times()[1], 0.5 + leg);
  EXPECT_DOUBLE_EQ(s.waypoint_times()[2], 0.5 + leg + 0.5);
  EXPECT_DOUBLE_EQ(s.plan_end(), 0.5 + leg + 0.5);
  EXPECT_DOUBLE_EQ(s.end(), s.plan_end() + 2.0);
  Target t;
  s.At(0.25, t);  // settling on waypoint 0
  EXPECT_EQ(t.q, plan[0].q);
  EXPECT_FALSE(t.holding);
  // The leg: at rest at both ends, at twice the mean speed half-way, the torque linear in s.
  s.At(0.5, t);
  EXPECT_NEAR(t.qd.norm(), 0.0, 1e-12);
  s.At(0.5 + 0.5 * leg, t);
  EXPECT_NEAR(t.q[3], 0.1, 1e-12);
  EXPECT_NEAR(t.qd[3], 2.0 * 0.2 / leg, 1e-9);
  EXPECT_NEAR(t.torque[0], 5.0, 1e-9);
  s.At(0.5 + leg - 1e-9, t);
  EXPECT_NEAR(t.qd[3], 0.0, 1e-6);
  // The dwell: pose fixed, both states in play, only those in both loaded, torque blended.
  s.At(0.5 + leg + 0.25, t);
  EXPECT_EQ(t.q, plan[1].q);
  EXPECT_EQ(t.planned, 7u);
  EXPECT_EQ(t.loaded, 3u);
  EXPECT_NEAR(t.torque[0], 15.0, 1e-9);
  s.At(s.end() - 0.1, t);
  EXPECT_TRUE(t.holding);
  EXPECT_EQ(t.waypoint, 2);
  EXPECT_EQ(t.torque[0], 20.0);
}

// A plan that turns the pitch by 2 pi between two waypoints (the same pose) does not spin.
TEST(Schedule, PitchIsUnwrapped) {
  const robot::RobotModel model = pim::LoadSkeleton5();
  std::vector<pim::Waypoint> plan = Plan(0.2);
  plan[0].q[2] = -1.9;
  plan[1].q[2] = -1.8 + 2.0 * std::numbers::pi;
  plan[2].q[2] = plan[1].q[2];
  const Schedule s(model, plan, {});
  Target t;
  for (double time = 0.0; time <= s.end(); time += 0.01) {
    s.At(time, t);
    EXPECT_GE(t.q[2], -1.9 - 1e-12);
    EXPECT_LE(t.q[2], -1.8 + 1e-12);
  }
}

}  // namespace
}  // namespace foothold::sim
