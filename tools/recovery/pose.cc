// A named fallen pose of a robot on a ground, printed: recovery_pose NAME [--robot R]
// [--ground G] (R of deploy/robots, default skeleton5; G of deploy/surfaces, default flat): its
// configuration, every contact's position and height above the ground, the standing goal the
// pose is derived from, and whether it rests.
#include <iostream>

#include "core/kinematics/kinematics.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/standing.h"
#include "tools/recovery/tool_inputs.h"

using namespace foothold;

int main(int argc, char** argv) {
  std::string name;
  tools::ToolInputs inputs;
  CLI::App app("A named fallen pose, contact by contact, and whether it rests.", "recovery_pose");
  app.add_option("pose", name, "prone, supine or curled")->required();
  tools::AddInputFlags(app, inputs);
  CLI11_PARSE(app, argc, argv);
  const robot::RobotModel model = tools::OrExit(tools::LoadRobot(inputs), "robot");
  const geometry::Surface ground = tools::OrExit(tools::LoadGround(inputs), "ground");
  const absl::StatusOr<pim::StandingGoal> standing = pim::StandingFor(model);
  if (!standing.ok()) {
    std::cout << standing.status() << "\n";
  } else {
    std::cout << "standing: upright link " << model.links()[standing->upright_link].name << " at "
              << standing->upright_angle << " rad, "
              << model.contacts()[standing->height_point].name << " at least "
              << standing->min_height << " m high\n";
  }
  const absl::StatusOr<Eigen::VectorXd> q = pim::NamedPose(model, ground, name);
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
