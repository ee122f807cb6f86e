// Fallen poses around prone, curled or any resting pose, for experiments and tests: how a map
// copes with starts a robot really lies in, not only the named poses.
#ifndef FOOTHOLD_TOOLS_RECOVERY_PERTURBED_STARTS_H_
#define FOOTHOLD_TOOLS_RECOVERY_PERTURBED_STARTS_H_

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "core/geometry/surface.h"
#include "core/ik/ik.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/sampling.h"
#include "core/robot/model.h"

namespace foothold::pim {

// Up to `count` starts from `pose`: each try takes the IK targets `targets_for` gives (it may
// draw from `rng`), perturbs every joint by up to `amplitude` rad, lays the pose on the ground
// by IK and keeps it if it rests under the robot's limits; at most `max_tries` tries.
template <typename Targets>
std::vector<Eigen::VectorXd> LaidBackStarts(const robot::RobotModel& model,
                                            const geometry::Surface& ground,
                                            const Eigen::VectorXd& pose, int count, int max_tries,
                                            double amplitude, std::mt19937& rng,
                                            const Targets& targets_for) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const PoseChecker poses(model, ground, model.torque_limits());
  std::vector<Eigen::VectorXd> starts;
  for (int tried = 0; static_cast<int>(starts.size()) < count && tried < max_tries; ++tried) {
    const std::vector<ik::SurfaceTarget> targets = targets_for();
    Eigen::VectorXd q = pose;
    for (int d = robot::kBaseDofs; d < model.num_dofs(); ++d) q[d] += amplitude * unit(rng);
    const ik::IkResult r = ik::SolveIkOnSurface(model, ground, targets, q);
    if (!r.converged) continue;
    if (!poses.Feasible(r.q, poses.Touching(r.q))) continue;
    starts.push_back(r.q);
  }
  return starts;
}

// Fallen poses around prone, settled on the ground by IK and checked to rest under the
// robot's limits: toe, knee and hip stay down (the legs lie; their spacing is fixed by the
// links), the torso lies too or is propped on the hand somewhere ahead of the hip, and the
// joints are perturbed by up to `amplitude` rad (0.6 by default). The toe lies at `at` of the
// ground's length (the middle by default). Deterministic for a seed.
inline std::vector<Eigen::VectorXd> PerturbedProneStarts(const robot::RobotModel& model,
                                                         const geometry::Surface& ground,
                                                         const Eigen::VectorXd& prone, int count,
                                                         unsigned seed, int max_tries = 2000,
                                                         double amplitude = 0.6, double at = 0.5) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // Rigid pairs (toe-knee on the shin, knee-hip on the thigh, hip-shoulder on the torso) sit at
  // their chord distance along the ground, so that the layout also fits a curved one.
  const double s0 = at * ground.total_length(), knee_toe = std::hypot(0.12, 0.25);
  const std::optional<double> knee = ChordPoint(ground, s0, knee_toe, 1);
  const std::optional<double> hip = knee ? ChordPoint(ground, *knee, 0.25, 1) : std::nullopt;
  const std::optional<double> shoulder = hip ? ChordPoint(ground, *hip, 0.5, 1) : std::nullopt;
  if (!shoulder) return {};
  return LaidBackStarts(model, ground, prone, count, max_tries, amplitude, rng, [&] {
    std::vector<ik::SurfaceTarget> targets = {{1, s0}, {2, *knee}, {3, *hip}};
    if (unit(rng) > 0.0) {
      targets.push_back({4, *shoulder});
    } else {
      targets.push_back({6, *hip + 0.6 + 0.35 * unit(rng)});
    }
    return targets;
  });
}

// Fallen poses around `pose` (resting on `ground`, e.g. the named curled pose): its joints
// perturbed by up to `amplitude` rad, then laid back by IK with the contacts it rests on at the
// places they rest at, and checked to rest under the robot's limits. Deterministic for a seed.
inline std::vector<Eigen::VectorXd> PerturbedStartsAround(const robot::RobotModel& model,
                                                          const geometry::Surface& ground,
                                                          const Eigen::VectorXd& pose, int count,
                                                          unsigned seed, int max_tries = 2000,
                                                          double amplitude = 0.6) {
  std::mt19937 rng(seed);
  const PoseChecker poses(model, ground, model.torque_limits());
  const kinematics::Kinematics at_rest(model, pose);
  std::vector<ik::SurfaceTarget> targets;
  for (int c : ActiveContacts(poses.Touching(pose)))
    targets.push_back({c, ground.ClosestPoint(at_rest.ContactPosition(c)).s});
  return LaidBackStarts(model, ground, pose, count, max_tries, amplitude, rng,
                        [&] { return targets; });
}

}  // namespace foothold::pim

#endif  // FOOTHOLD_TOOLS_RECOVERY_PERTURBED_STARTS_H_
