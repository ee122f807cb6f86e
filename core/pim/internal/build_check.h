// The ranges of a recovery map's build parameters, checked once where they enter (BuildRoadmap
// and, before any record is made, the service): each message names the parameter and its
// range. Beyond them a build either loses its numerics or cannot end in useful time.
//
// Build limits in particular: each within the robot's torque range [kMinTorque, kMaxTorque],
// and the strongest at most kMaxLimitSpread times the weakest. The statics LP scales its rows
// by the limits; measured on skeleton5 at step 0.3 (1 133 vertices with 100 Nm everywhere),
// an elbow limit of 1e6 Nm (a spread of 1e4) builds 1 134 vertices, 1e8 Nm (1e6) loses 290
// edges and 1e20 Nm leaves 64 vertices and a map on which prone has no path (issue 15).
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_BUILD_CHECK_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_BUILD_CHECK_H_

#include "absl/status/status.h"
#include "core/geometry/surface.h"
#include "core/pim/internal/builder.h"
#include "core/robot/model.h"

namespace foothold::pim {

inline constexpr double kMinLatticeStep = 0.001;  // m
inline constexpr double kMaxLatticeStep = 10.0;   // m
inline constexpr double kMaxLimitSpread = 1e4;

// The limits a build would use (params.build_limits, or the robot's when empty) checked against
// the robot: one per joint, each in range, their spread at most kMaxLimitSpread.
absl::Status CheckBuildLimits(const robot::RobotModel& model, const Eigen::VectorXd& limits);

// Every parameter of a build: the surface one open profile, the lattice step, resolution,
// build limits and the search settings in range. InvalidArgument naming the first one out.
absl::Status CheckBuildParams(const robot::RobotModel& model, const geometry::Surface& surface,
                              const RecoveryBuildParams& params);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_BUILD_CHECK_H_
