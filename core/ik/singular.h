// Singular candidate configurations for a sample (thesis 2.4 and 4.3.2): poses with one or more
// joints straight (the knee or elbow unbent, links collinear), where the leg or arm holds loads
// along itself with the least torque. SelectOptimal picks among these (plus random ones) the
// one needing least torque.
#ifndef FOOTHOLD_CORE_IK_SINGULAR_H_
#define FOOTHOLD_CORE_IK_SINGULAR_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/common/termination.h"
#include "core/ik/ik.h"

namespace foothold::ik {

// The value of joint j that lines its child link up with its parent link, pointing the same
// way (parent origin -> joint, joint -> child's distal point), if the joint limits allow it.
// skeleton5: knee 0, hip 0, shoulder pi (arm overhead), elbow 0.
std::optional<double> StraightAngle(const robot::RobotModel& model, int joint);

struct CandidateOptions {
  IkOptions ik;
  int max_straight = 2;  // at most this many joints straightened at once
  // Two candidates closer than this (max-norm in q) are one.
  double duplicate_distance = 1e-6;
  // Polled before every solve: once it says stop, the candidates found so far are returned.
  // Must outlive the call.
  const Termination* stop = &Termination::Never();
};

// For each seed and each set of 1..max_straight straightenable joints: set them straight, lock
// them, and solve the IK for the targets. Returns the converged configurations, de-duplicated,
// in a deterministic order (seed-major, then joint sets in lexicographic order).
std::vector<Eigen::VectorXd> SingularCandidates(const robot::RobotModel& model,
                                                const std::vector<PointTarget>& targets,
                                                const std::vector<Eigen::VectorXd>& seeds,
                                                const CandidateOptions& options = {});

// The same for arc-length targets on a surface.
std::vector<Eigen::VectorXd> SingularCandidatesOnSurface(const robot::RobotModel& model,
                                                         const geometry::Surface& surface,
                                                         const std::vector<SurfaceTarget>& targets,
                                                         const std::vector<Eigen::VectorXd>& seeds,
                                                         const CandidateOptions& options = {});

}  // namespace foothold::ik

#endif  // FOOTHOLD_CORE_IK_SINGULAR_H_
