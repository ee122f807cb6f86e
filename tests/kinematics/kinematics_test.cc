#include "core/kinematics/kinematics.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/robot/skeleton5.h"
#include "core/robot/urdf_import.h"

namespace foothold::kinematics {
namespace {

namespace s5 = robot::skeleton5;
constexpr double kPi = std::numbers::pi;

robot::RobotModel Skeleton() {
  auto m = s5::Load(FOOTHOLD_DEPLOY_DIR);
  EXPECT_TRUE(m.ok()) << m.status();
  return *m;
}

Eigen::VectorXd Config(double x, double z, double pitch, double knee, double hip, double shoulder,
                       double elbow) {
  Eigen::VectorXd q(7);
  q << x, z, pitch, knee, hip, shoulder, elbow;
  return q;
}

Eigen::VectorXd RandomConfig(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-kPi, kPi);
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = u(rng);
  return q;
}

double Potential(const robot::RobotModel& m, const Eigen::VectorXd& q) {
  Kinematics k(m, q);
  return m.total_mass() * robot::kGravity * k.CenterOfMass().y();
}

TEST(Kinematics, StandingStraightWithHangingArms) {
  const auto m = Skeleton();
  Kinematics k(m, Config(1.0, 0.0, 0, 0, 0, 0, 0));
  EXPECT_TRUE(k.ContactPosition(s5::kHeel).isApprox(Vec2(1.0, 0.0)));
  EXPECT_TRUE(k.ContactPosition(s5::kToe).isApprox(Vec2(1.12, 0.0)));
  EXPECT_TRUE(k.ContactPosition(s5::kKneeContact).isApprox(Vec2(1.0, 0.25)));
  EXPECT_TRUE(k.ContactPosition(s5::kHipContact).isApprox(Vec2(1.0, 0.5)));
  EXPECT_TRUE(k.ContactPosition(s5::kShoulderContact).isApprox(Vec2(1.0, 1.0)));
  EXPECT_TRUE(k.ContactPosition(s5::kElbowContact).isApprox(Vec2(1.0, 0.75)));
  EXPECT_TRUE(k.ContactPosition(s5::kHandContact).isApprox(Vec2(1.0, 0.5)));
  // Centre of mass height: sum of m_i z_i / 15.5.
  const double z = (2.0 * 0.125 + 3.0 * 0.375 + 8.0 * 0.75 + 1.5 * 0.875 + 1.0 * 0.625) / 15.5;
  EXPECT_NEAR(k.CenterOfMass().y(), z, 1e-12);
  EXPECT_NEAR(k.CenterOfMass().x(), 1.0, 1e-12);
}

TEST(Kinematics, LyingOnTheBackWithArmsOverhead) {
  const auto m = Skeleton();
  Kinematics k(m, Config(0.0, 0.0, kPi / 2, 0, 0, kPi, 0));
  const double xs[] = {0.0, 0.0, -0.25, -0.5, -1.0, -1.25, -1.5};
  for (int c = 0; c < 7; ++c) {
    const Vec2 p = k.ContactPosition(c);
    EXPECT_NEAR(p.y(), c == s5::kToe ? 0.12 : 0.0, 1e-12) << c;
    EXPECT_NEAR(p.x(), xs[c], 1e-12) << c;
  }
}

TEST(Kinematics, KneeFlexionSwingsTheHipBack) {
  const auto m = Skeleton();
  Kinematics k(m, Config(0, 0, 0, kPi / 2, 0, 0, 0));
  EXPECT_TRUE(k.ContactPosition(s5::kHipContact).isApprox(Vec2(-0.25, 0.25)));
}

TEST(Kinematics, JacobiansMatchFiniteDifferences) {
  const auto m = Skeleton();
  std::mt19937_64 rng(7);
  const double h = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = RandomConfig(rng, m.num_dofs());
    Kinematics k(m, q);
    for (int c = 0; c < m.num_contacts(); ++c) {
      const Matrix2X J = k.ContactJacobian(c);
      for (int i = 0; i < m.num_dofs(); ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Vec2 fd =
            (Kinematics(m, qp).ContactPosition(c) - Kinematics(m, qm).ContactPosition(c)) / (2 * h);
        EXPECT_NEAR((J.col(i) - fd).norm(), 0.0, 1e-8) << "contact " << c << " dof " << i;
      }
    }
    const Matrix2X Jc = k.CenterOfMassJacobian();
    const Eigen::VectorXd G = k.GravityVector();
    for (int i = 0; i < m.num_dofs(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Vec2 fd =
          (Kinematics(m, qp).CenterOfMass() - Kinematics(m, qm).CenterOfMass()) / (2 * h);
      EXPECT_NEAR((Jc.col(i) - fd).norm(), 0.0, 1e-8) << "com dof " << i;
      const double gfd = (Potential(m, qp) - Potential(m, qm)) / (2 * h);
      EXPECT_NEAR(G[i], gfd, 1e-6) << "gravity dof " << i;
    }
    // G is the weight mapped through the centre-of-mass Jacobian.
    const Eigen::VectorXd Gj = m.total_mass() * robot::kGravity * Jc.row(1).transpose();
    EXPECT_NEAR((G - Gj).norm(), 0.0, 1e-9);
  }
}

// The stability margin's gravity change: a model whose every link's centre of mass is moved by
// delta along world x at this q (each com shifted in its own link frame) has G + delta * rate.
TEST(Kinematics, GravityShiftRateIsTheGravityOfHorizontallyDisplacedMasses) {
  const robot::RobotModel m = Skeleton();
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::VectorXd q = RandomConfig(rng, m.num_dofs());
    const Kinematics k(m, q);
    for (const double delta : {0.02, -0.05}) {
      std::vector<robot::Link> links = m.links();
      for (int i = 0; i < m.num_links(); ++i) {
        const Frame& f = k.link_frame(i);
        // World (delta, 0) in link i's frame.
        links[i].com += Vec2(f.cos * delta, -f.sin * delta);
      }
      auto shifted =
          robot::MakeRobotModel(m.name(), links, m.joints(), m.contacts(), m.default_friction());
      ASSERT_TRUE(shifted.ok()) << shifted.status();
      const Kinematics ks(*shifted, q);
      EXPECT_NEAR((ks.CenterOfMass() - k.CenterOfMass() - Vec2(delta, 0)).norm(), 0.0, 1e-12);
      const Eigen::VectorXd expected = ks.GravityVector();
      const Eigen::VectorXd got = k.GravityVector() + delta * k.GravityShiftRate();
      EXPECT_NEAR((expected - got).cwiseAbs().maxCoeff(), 0.0, 1e-9) << "delta " << delta;
    }
  }
}

TEST(Kinematics, ClockwiseJointsAndOffsetsMatchFiniteDifferences) {
  // A three-link chain with axis +y (clockwise) joints and pitched joint origins.
  const char urdf[] = R"(<robot name="c">
    <link name="a"><inertial><origin xyz="0.1 0 0.2"/><mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0"/></inertial></link>
    <link name="b"><inertial><origin xyz="0 0 0.3"/><mass value="2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0"/></inertial></link>
    <link name="c"><inertial><origin xyz="0.05 0 0.1"/><mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0"/></inertial></link>
    <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
      <origin xyz="0.1 0 0.4" rpy="0 0.4 0"/><axis xyz="0 1 0"/>
      <limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
    <joint name="j2" type="continuous"><parent link="b"/><child link="c"/>
      <origin xyz="0 0 0.6" rpy="0 -0.7 0"/><axis xyz="0 -1 0"/>
      <limit effort="10" velocity="1"/></joint></robot>)";
  auto m = robot::ParseRobot(
      urdf, R"({"contacts": [{"name": "t", "link": "c", "position": [0.2, 0.3]}]})");
  ASSERT_TRUE(m.ok()) << m.status();
  std::mt19937_64 rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = RandomConfig(rng, m->num_dofs());
    Kinematics k(*m, q);
    const Matrix2X J = k.ContactJacobian(0);
    const Eigen::VectorXd G = k.GravityVector();
    for (int i = 0; i < m->num_dofs(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Vec2 fd =
          (Kinematics(*m, qp).ContactPosition(0) - Kinematics(*m, qm).ContactPosition(0)) / (2 * h);
      EXPECT_NEAR((J.col(i) - fd).norm(), 0.0, 1e-8);
      EXPECT_NEAR(G[i], (Potential(*m, qp) - Potential(*m, qm)) / (2 * h), 1e-6);
    }
  }
  // Joint j1 (axis +y) turns clockwise; its origin pitch 0.4 about +y is planar -0.4.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  Kinematics k0(*m, q);
  EXPECT_NEAR(k0.link_frame(1).angle, -0.4, 1e-12);
  q[3] = 0.1;
  Kinematics k1(*m, q);
  EXPECT_NEAR(k1.link_frame(1).angle, -0.5, 1e-12);
}

}  // namespace
}  // namespace foothold::kinematics
