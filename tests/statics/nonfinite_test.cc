// Statics fed numbers that are not finite (what a robot with a 1e308 kg link gave before the
// model refused it, issue 15 defect 1): an answer, never an out-of-range index.
//
// For the owner of core/statics: OverflowingMassIsAnAnswer reproduced the crash (Solve named
// joint -1: std::bad_alloc) until robot::MakeRobotModel refused such masses; it now skips,
// saying so. The two DISABLED_ tests fail today: a NaN configuration or NaN limits are
// reported feasible. Enable them with the statics change that decides on a finite ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/robot/skeleton5.h"
#include "core/robot/urdf_import.h"
#include "core/statics/equilibrium.h"

namespace foothold::statics {
namespace {

namespace s5 = robot::skeleton5;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<ActiveContact> Feet() {
  return {{s5::kHeel, Vec2::UnitY(), 0.6, 0}, {s5::kToe, Vec2::UnitY(), 0.6, 0}};
}

TEST(StaticsNonFinite, DISABLED_NanConfigurationIsAnAnswer) {
  absl::StatusOr<robot::RobotModel> model = s5::Load(FOOTHOLD_DEPLOY_DIR);
  ASSERT_TRUE(model.ok()) << model.status();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model->num_dofs());
  q[3] = kNaN;
  const kinematics::Kinematics k(*model, q);
  const EquilibriumResult r = CheckEquilibrium(k, Feet(), model->torque_limits());
  EXPECT_FALSE(r.feasible);
  EXPECT_GE(r.limiting_joint, -1);
  EXPECT_LT(r.limiting_joint, model->num_joints());
}

TEST(StaticsNonFinite, DISABLED_NanLimitsAreNotFeasible) {
  absl::StatusOr<robot::RobotModel> model = s5::Load(FOOTHOLD_DEPLOY_DIR);
  ASSERT_TRUE(model.ok()) << model.status();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model->num_dofs());
  const kinematics::Kinematics k(*model, q);
  Eigen::VectorXd limits = Eigen::VectorXd::Constant(model->num_joints(), kNaN);
  const EquilibriumResult r = CheckEquilibrium(k, Feet(), limits);
  EXPECT_FALSE(r.feasible);
  EXPECT_GE(r.limiting_joint, -1);
  EXPECT_LT(r.limiting_joint, model->num_joints());
}

// A link of 1e308 kg (accepted by the URDF import before issue 15): gravity's moments
// overflow and the torque ratios become NaN; Solve then named joint -1.
TEST(StaticsNonFinite, OverflowingMassIsAnAnswer) {
  std::ifstream in(std::string(FOOTHOLD_DEPLOY_DIR) + "/robots/skeleton5.urdf");
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::string light = "<mass value=\"2.0\"/>";
  urdf.replace(urdf.find(light), light.size(), "<mass value=\"1e308\"/>");
  std::ifstream sidecar(std::string(FOOTHOLD_DEPLOY_DIR) + "/robots/skeleton5.contacts.json");
  std::stringstream contacts;
  contacts << sidecar.rdbuf();
  absl::StatusOr<robot::RobotModel> model = robot::ParseRobot(urdf, contacts.str());
  if (!model.ok()) GTEST_SKIP() << "the model boundary refuses it: " << model.status();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model->num_dofs());
  q[4] = -0.5;
  const kinematics::Kinematics k(*model, q);
  const EquilibriumResult r = CheckEquilibrium(k, Feet(), model->torque_limits());
  EXPECT_FALSE(r.feasible);
  EXPECT_LT(r.limiting_joint, model->num_joints());
}

}  // namespace
}  // namespace foothold::statics
