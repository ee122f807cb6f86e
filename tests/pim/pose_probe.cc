// A named fallen pose of a robot on a ground, printed: pim_pose NAME [ROBOT] [GROUND]
// (ROBOT of deploy/robots, default skeleton5; GROUND of deploy/surfaces, default flat): its
// configuration, every contact's position and height above the ground, the standing goal the
// pose is derived from, and whether it rests.
#include <iostream>

#include "core/kinematics/kinematics.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/standing.h"
#include "tests/pim/test_data.h"

using namespace foothold;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: pim_pose prone|supine|curled [ROBOT] [GROUND]\n";
    return 2;
  }
  const robot::RobotModel model = argc > 2 ? pim::LoadDeployRobot(argv[2]) : pim::LoadSkeleton5();
  const geometry::Surface ground = pim::LoadGround(argc > 3 ? argv[3] : "flat");
  const absl::StatusOr<pim::StandingGoal> standing = pim::StandingFor(model);
  if (!standing.ok()) {
    std::cout << standing.status() << "\n";
  } else {
    std::cout << "standing: upright link " << model.links()[standing->upright_link].name << " at "
              << standing->upright_angle << " rad, "
              << model.contacts()[standing->height_point].name << " at least "
              << standing->min_height << " m high\n";
  }
  const absl::StatusOr<Eigen::VectorXd> q = pim::NamedPose(model, ground, argv[1]);
  if (!q.ok()) {
    std::cout << q.status() << "\n";
    return 1;
  }
  std::cout << "q = [" << q->transpose() << "]\n";
  const kinematics::Kinematics k(model, *q);
  for (int c = 0; c < model.num_contacts(); ++c) {
    std::cout << "  " << model.contacts()[c].name << " at (" << k.ContactPosition(c).transpose()
              << "), " << ground.SignedDistance(k.ContactPosition(c)) << " m above the ground\n";
  }
  const pim::PoseChecker poses(model, ground, model.torque_limits());
  const pim::ContactState touching = poses.Touching(*q);
  std::string why;
  std::cout << (poses.Feasible(*q, touching, {}, nullptr, &why) ? "rests" : "does not rest: " + why)
            << "\n";
  return 0;
}
