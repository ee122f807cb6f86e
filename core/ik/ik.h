// Damped least-squares inverse kinematics on contact constraints: move the chosen contact points
// onto given world positions (or arc-length positions on a surface) from a seed, within the
// joint limits. The base (x, z, pitch) is free; locked joints stay at their seed value.
//
// Each iteration solves dq = J^T (J J^T + lambda^2 I)^{-1} e for the stacked contact errors e,
// with Levenberg-Marquardt control of lambda (halved after a step that reduces the error,
// quadrupled after one that does not) and joint limits enforced by clamping; a joint at a limit
// that the step pushes outward is dropped from that step. Redundant dofs move as little as the
// damping allows, so the answer stays near the seed (what redundancy resolution wants).
#ifndef FOOTHOLD_CORE_IK_IK_H_
#define FOOTHOLD_CORE_IK_IK_H_

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "core/geometry/surface.h"
#include "core/robot/model.h"

namespace foothold::ik {

using robot::Vec2;

struct PointTarget {
  int contact = 0;  // index into RobotModel::contacts()
  Vec2 position = Vec2::Zero();
};

struct SurfaceTarget {
  int contact = 0;
  double s = 0.0;  // global arc length on the surface
};

struct IkOptions {
  int max_iterations = 100;
  double tolerance = 1e-9;  // m: converged when every contact is this close to its target
  double initial_damping = 1e-2;
  double max_step = 0.5;  // cap on |dq| per iteration (rad / m)
  std::vector<int> locked_joints;
};

struct IkResult {
  bool converged = false;
  Eigen::VectorXd q;
  double error = std::numeric_limits<double>::infinity();  // worst contact distance, m
  int iterations = 0;
  std::string reason;  // why it did not converge; empty on success
};

IkResult SolveIk(const robot::RobotModel& model, const std::vector<PointTarget>& targets,
                 const Eigen::VectorXd& seed, const IkOptions& options = {});

std::vector<PointTarget> TargetsOnSurface(const geometry::Surface& surface,
                                          const std::vector<SurfaceTarget>& targets);

IkResult SolveIkOnSurface(const robot::RobotModel& model, const geometry::Surface& surface,
                          const std::vector<SurfaceTarget>& targets, const Eigen::VectorXd& seed,
                          const IkOptions& options = {});

// Necessary condition for reachability, checked before iterating: two targets cannot be
// farther apart than the chain between their contacts is long (and two contacts on one rigid
// link must keep their distance). Returns an empty string if it passes, else the reason.
std::string CheckReach(const robot::RobotModel& model, const std::vector<PointTarget>& targets,
                       double tolerance);

// The seed with its base translated so that `contact` lies on `position` (pitch and joints
// kept): a cheap way to start the IK next to its targets.
Eigen::VectorXd AnchorSeed(const robot::RobotModel& model, const Eigen::VectorXd& q, int contact,
                           const Vec2& position);

}  // namespace foothold::ik

#endif  // FOOTHOLD_CORE_IK_IK_H_
