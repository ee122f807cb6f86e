// Feasible(q) of the recovery planner (thesis 4.3.1), all four conditions in one call:
//   joint limits;  q in C \ C_obs^o (the body touches the surface only at the active contacts,
//   which lie on it: core/ik/penetration.h);  static equilibrium with friction cones whose
//   normals and friction come from the surface;  |tau| <= limits.
// Cheap tests run first; the reason names the first condition that fails.
#ifndef FOOTHOLD_CORE_STATICS_FEASIBLE_H_
#define FOOTHOLD_CORE_STATICS_FEASIBLE_H_

#include <string>
#include <vector>

#include "core/geometry/surface.h"
#include "core/statics/equilibrium.h"

namespace foothold::statics {

struct FeasibleOptions {
  EquilibriumOptions statics;
  double surface_tolerance = 1e-6;  // m, for touching and for contacts being on the surface
};

struct FeasibleResult {
  bool feasible = false;
  std::string reason;
  EquilibriumResult equilibrium;  // filled when the geometric tests pass
};

FeasibleResult CheckFeasible(const kinematics::Kinematics& k, const geometry::Surface& surface,
                             const std::vector<int>& active_contacts,
                             const Eigen::VectorXd& torque_limits,
                             const FeasibleOptions& options = {});

}  // namespace foothold::statics

#endif  // FOOTHOLD_CORE_STATICS_FEASIBLE_H_
