#include "core/statics/feasible.h"

#include "absl/strings/str_format.h"
#include "core/ik/penetration.h"
#include "core/statics/surface_contacts.h"

namespace foothold::statics {

FeasibleResult CheckFeasible(const kinematics::Kinematics& k, const geometry::Surface& surface,
                             const std::vector<int>& active_contacts,
                             const Eigen::VectorXd& torque_limits, const FeasibleOptions& options) {
  FeasibleResult out;
  const robot::RobotModel& model = k.model();
  for (int j = 0; j < model.num_joints(); ++j) {
    const robot::Joint& joint = model.joints()[j];
    const double v = k.q()[robot::kBaseDofs + j];
    if (v < joint.lower || v > joint.upper) {
      out.reason = absl::StrFormat("joint %s at %.4f rad is outside its limits [%.4f, %.4f]",
                                   joint.name, v, joint.lower, joint.upper);
      return out;
    }
  }
  const ik::BodyCheck body =
      ik::CheckBodyAgainstSurface(k, surface, active_contacts, options.surface_tolerance);
  if (!body.ok) {
    out.reason = body.reason;
    return out;
  }
  out.equilibrium = CheckEquilibrium(k, ContactsOnSurface(k, surface, active_contacts),
                                     torque_limits, options.statics);
  out.feasible = out.equilibrium.feasible;
  out.reason = out.equilibrium.reason;
  return out;
}

}  // namespace foothold::statics
