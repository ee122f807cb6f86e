// The MJCF model against the core's, independently: MuJoCo computes mass, centre of mass,
// point positions and the gravity generalised force from the MJCF alone, and each must equal
// what core/kinematics computes from the RobotModel.
#include "sim/mjcf.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <random>
#include <string>

#include "core/geometry/surface_json.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/named_poses.h"
#include "sim/mujoco_model.h"
#include "tests/pim/test_data.h"

namespace foothold::sim {
namespace {

using pim::LoadDeployRobot;
using pim::LoadGround;
using pim::LoadSkeleton5;

MujocoModel Load(const robot::RobotModel& model, const geometry::Surface& ground,
                 MjcfOptions options = {}) {
  absl::StatusOr<std::string> xml = MjcfFor(model, ground, options);
  EXPECT_TRUE(xml.ok()) << xml.status();
  absl::StatusOr<MujocoModel> sim = MujocoModel::FromMjcf(xml.ok() ? *xml : "");
  EXPECT_TRUE(sim.ok()) << sim.status();
  return *std::move(sim);
}

// A configuration with every joint inside its range and the base somewhere in the air.
Eigen::VectorXd RandomQ(const robot::RobotModel& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q(model.num_dofs());
  q[0] = -1.0 + 2.0 * unit(rng);
  q[1] = 1.0 + unit(rng);
  q[2] = -M_PI + 2.0 * M_PI * unit(rng);
  for (int j = 0; j < model.num_joints(); ++j) {
    const robot::Joint& joint = model.joints()[j];
    q[robot::kBaseDofs + j] = joint.lower + (joint.upper - joint.lower) * unit(rng);
  }
  return q;
}

Eigen::Vector2d Planar(const mjtNum* p) { return Eigen::Vector2d(p[0], p[2]); }

void ExpectAgrees(const robot::RobotModel& model) {
  const MujocoModel sim = Load(model, LoadGround("flat"));
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  ASSERT_EQ(m->nq, model.num_dofs());
  ASSERT_EQ(m->nv, model.num_dofs());
  ASSERT_EQ(m->nu, model.num_joints());
  EXPECT_NEAR(mj_getTotalmass(m), model.total_mass(), 1e-12);
  const int root = sim.Id(mjOBJ_BODY, LinkBodyName(model.links()[0].name));
  ASSERT_GE(root, 1);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = RandomQ(model, rng);
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = q[i];
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0.0;
    mj_forward(m, d);
    const kinematics::Kinematics k(model, q);
    EXPECT_LT((Planar(d->subtree_com + 3 * root) - k.CenterOfMass()).norm(), 1e-12)
        << "trial " << trial;
    EXPECT_NEAR(d->subtree_com[3 * root + 1], 0.0, 1e-15);
    for (int c = 0; c < model.num_contacts(); ++c) {
      const std::string name = PointName(model.contacts()[c].name);
      const int geom = sim.Id(mjOBJ_GEOM, name), site = sim.Id(mjOBJ_SITE, name);
      ASSERT_GE(geom, 0) << name;
      ASSERT_GE(site, 0) << name;
      EXPECT_LT((Planar(d->geom_xpos + 3 * geom) - k.ContactPosition(c)).norm(), 1e-12) << name;
      EXPECT_LT((Planar(d->site_xpos + 3 * site) - k.ContactPosition(c)).norm(), 1e-12) << name;
    }
    // qfrc_bias at rest is the generalised force that holds the robot against gravity, dV/dq:
    // the core's G(q), with the same sign, dof by dof (base x, z, pitch, then the joints).
    const Eigen::VectorXd G = k.GravityVector();
    for (int i = 0; i < m->nv; ++i) {
      EXPECT_NEAR(d->qfrc_bias[i], G[i], 1e-9 * (1.0 + std::abs(G[i])))
          << "trial " << trial << " dof " << i;
    }
  }
}

TEST(Mjcf, AgreesWithTheCoreModelOnSkeleton5) { ExpectAgrees(LoadSkeleton5()); }

TEST(Mjcf, AgreesWithTheCoreModelOnTheDeepKneeRobot) {
  ExpectAgrees(LoadDeployRobot("skeleton5-deep-knee"));
}

TEST(Mjcf, CapsulesFollowTheBodySegments) {
  const robot::RobotModel model = LoadSkeleton5();
  const MujocoModel sim = Load(model, LoadGround("flat"));
  std::mt19937 rng(3);
  const Eigen::VectorXd q = RandomQ(model, rng);
  for (int i = 0; i < sim.model()->nq; ++i) sim.data()->qpos[i] = q[i];
  mj_forward(sim.model(), sim.data());
  const kinematics::Kinematics k(model, q);
  std::vector<int> per_link(model.num_links(), 0);
  for (const robot::BodySegment& s : model.body_segments()) {
    const std::string name = LinkCapsuleName(model.links()[s.link].name, per_link[s.link]++);
    const int g = sim.Id(mjOBJ_GEOM, name);
    ASSERT_GE(g, 0) << name;
    const Eigen::Vector2d a = k.Point(s.link, s.a), b = k.Point(s.link, s.b);
    EXPECT_LT((Planar(sim.data()->geom_xpos + 3 * g) - 0.5 * (a + b)).norm(), 1e-12) << name;
    EXPECT_NEAR(sim.model()->geom_size[3 * g + 1], 0.5 * (b - a).norm(), 1e-12) << name;
  }
}

// The ground is moved down by the sphere radius: a pose whose points lie on the real ground has
// its spheres exactly touching. Lifted by 1 cm nothing is near; lifted by a micron the points on
// the ground (and nothing else) are listed but carry no force (within touch_distance, in the
// gap); sunk by 0.1 mm they touch at that depth.
void ExpectRestsWithoutPenetration(const std::string& ground_name, const std::string& pose) {
  const robot::RobotModel model = LoadSkeleton5();
  const geometry::Surface ground = LoadGround(ground_name);
  absl::StatusOr<Eigen::VectorXd> q = pim::NamedPose(model, ground, pose);
  ASSERT_TRUE(q.ok()) << q.status();
  const pim::PoseChecker poses(model, ground, model.torque_limits());
  const pim::ContactState touching = poses.Touching(*q);
  ASSERT_GE(pim::NumActive(touching), 3) << ground_name << " " << pose;
  const MujocoModel sim = Load(model, ground);
  for (const double lift : {0.01, 1e-6, -1e-4}) {
    for (int i = 0; i < sim.model()->nq; ++i) sim.data()->qpos[i] = (*q)[i];
    sim.data()->qpos[1] += lift;
    mj_forward(sim.model(), sim.data());
    pim::ContactState in_sim = 0;
    for (int i = 0; i < sim.data()->ncon; ++i) {
      const mjContact& c = sim.data()->contact[i];
      const std::string name1 = mj_id2name(sim.model(), mjOBJ_GEOM, c.geom1);
      const std::string name =
          name1.rfind("ground:", 0) == 0 ? mj_id2name(sim.model(), mjOBJ_GEOM, c.geom2) : name1;
      ASSERT_EQ(name.rfind("point:", 0), 0u)
          << ground_name << " " << pose << ": " << name << " touches";
      in_sim = pim::With(in_sim, *model.FindContact(name.substr(6)));
      const int contact = *model.FindContact(name.substr(6));
      const double gap =
          ground.SignedDistance(kinematics::Kinematics(model, *q).ContactPosition(contact));
      EXPECT_NEAR(c.dist, lift + gap, 2e-6) << ground_name << " " << pose << " " << name;
      EXPECT_EQ(c.exclude, lift + gap > 0 ? 1 : 0)
          << ground_name << " " << pose << " " << name << " lift " << lift;
    }
    // Listed: the points within MjcfOptions::touch_distance of the ground (a named pose may
    // rest with a point a fraction of a millimetre above it).
    pim::ContactState near = 0;
    const kinematics::Kinematics lifted(model, *q + lift * Eigen::VectorXd::Unit(q->size(), 1));
    for (int c = 0; c < model.num_contacts(); ++c) {
      if (ground.SignedDistance(lifted.ContactPosition(c)) < MjcfOptions{}.touch_distance)
        near = pim::With(near, c);
    }
    EXPECT_TRUE((touching & ~near) == 0 || lift > 1e-3) << ground_name << " " << pose;
    EXPECT_EQ(in_sim, near) << ground_name << " " << pose << " lift " << lift;
  }
}

TEST(Mjcf, PlannedContactsRestOnTheGroundWithoutPenetration) {
  ExpectRestsWithoutPenetration("flat", "prone");
  ExpectRestsWithoutPenetration("flat", "supine");
  ExpectRestsWithoutPenetration("incline10", "prone");
  ExpectRestsWithoutPenetration("curved", "prone");
  ExpectRestsWithoutPenetration("curved", "curled");
}

TEST(Mjcf, BadInputIsRefusedNamingTheField) {
  const robot::RobotModel model = LoadSkeleton5();
  const geometry::Surface flat = LoadGround("flat");
  const geometry::Surface room = LoadGround("thesis-room");
  auto message = [&](const geometry::Surface& g, const MjcfOptions& o) {
    absl::StatusOr<std::string> xml = MjcfFor(model, g, o);
    EXPECT_EQ(xml.status().code(), absl::StatusCode::kInvalidArgument);
    return std::string(xml.status().message());
  };
  EXPECT_NE(message(room, {}).find("profile"), std::string::npos);
  MjcfOptions o;
  o.contact_radius = std::nan("");
  EXPECT_NE(message(flat, o).find("contact_radius"), std::string::npos);
  o = {};
  o.link_radius = 0.01;  // thicker than the spheres: links would touch wherever a point does
  EXPECT_NE(message(flat, o).find("link_radius"), std::string::npos);
  o = {};
  o.timestep = 0.0;
  EXPECT_NE(message(flat, o).find("timestep"), std::string::npos);
  o = {};
  o.torque_limits = Eigen::VectorXd::Constant(3, 10.0);
  EXPECT_NE(message(flat, o).find("torque_limits"), std::string::npos);
  o.torque_limits = Eigen::VectorXd::Constant(4, 10.0);
  o.torque_limits[2] = -1.0;
  EXPECT_NE(message(flat, o).find("torque_limits[2] (shoulder)"), std::string::npos);
}

// A robot whose names need escaping still gives MJCF that loads, with the names intact.
TEST(Mjcf, NamesAreEscaped) {
  const robot::RobotModel s5 = LoadSkeleton5();
  std::vector<robot::ContactPoint> contacts = s5.contacts();
  contacts[6].name = "hand \"<&>'";
  absl::StatusOr<robot::RobotModel> odd = robot::MakeRobotModel(
      "odd <robot>", s5.links(), s5.joints(), contacts, s5.default_friction());
  ASSERT_TRUE(odd.ok()) << odd.status();
  const MujocoModel sim = Load(*odd, LoadGround("flat"));
  EXPECT_GE(sim.Id(mjOBJ_GEOM, PointName("hand \"<&>'")), 0);
}

TEST(Mjcf, MalformedMjcfIsAnErrorNotACrash) {
  absl::StatusOr<MujocoModel> bad = MujocoModel::FromMjcf("<mujoco><worldbody><body></mujoco>");
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument) << bad.status();
  EXPECT_EQ(MujocoModel::FromMjcf("").status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace foothold::sim
