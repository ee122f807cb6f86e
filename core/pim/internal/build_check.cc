#include "core/pim/internal/build_check.h"

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "core/pim/contact_state.h"
#include "core/statics/margin.h"
#include "text/quote.h"

static_assert(foothold::robot::kMaxContacts <= foothold::pim::kMaxContacts,
              "contact states are a bit mask of the robot's contacts");

namespace foothold::pim {
namespace {

absl::Status Range(const std::string& what, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return absl::OkStatus();  // false for NaN
  return absl::InvalidArgumentError(
      absl::StrCat(what, " must be in [", lo, ", ", hi, "], got ", value));
}

// The search settings (Alg. 1 and 2): bounds that keep one build finite, far above any use.
absl::Status CheckSearch(const RecoveryBuildParams& p) {
  for (const absl::Status& s : {
           Range("sampling.max_per_state", p.sampling.max_per_state, 1, 1e6),
           Range("reach.resolution", p.reach.resolution, 1e-3, 1.0),
           Range("reach.contraction", p.reach.contraction, 0.01, 0.99),
           Range("reach.max_depth", p.reach.max_depth, 1, 64),
           Range("select.random_candidates", p.select.random_candidates, 0, 1000),
           Range("select.max_straight", p.select.max_straight, 0, 4),
           Range("select.ik_iterations", p.select.ik_iterations, 1, 10000),
           Range("select.per_sample", p.select.per_sample, 1, 64),
           Range("select.distinct", p.select.distinct, 0.0, 10.0),
           Range("transition_links", p.transition_links, 0, 64),
           Range("threads", p.threads, 0, 256),
           Range("extra_poses", static_cast<double>(p.extra_poses.size()), 0, 1e4),
       }) {
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status CheckBuildLimits(const robot::RobotModel& model, const Eigen::VectorXd& limits) {
  if (limits.size() != model.num_joints()) {
    return absl::InvalidArgumentError(absl::StrCat("build limits: expected ", model.num_joints(),
                                                   " values, got ", limits.size()));
  }
  int weakest = 0, strongest = 0;
  for (int j = 0; j < limits.size(); ++j) {
    const std::string what =
        absl::StrCat("build limit of joint ", QuoteText(model.joints()[j].name));
    if (absl::Status s = Range(what + " (Nm)", limits[j], robot::kMinTorque, robot::kMaxTorque);
        !s.ok()) {
      return s;
    }
    if (limits[j] < limits[weakest]) weakest = j;
    if (limits[j] > limits[strongest]) strongest = j;
  }
  if (limits.size() > 0 && limits[strongest] > kMaxLimitSpread * limits[weakest]) {
    return absl::InvalidArgumentError(absl::StrCat(
        "build limits span more than a factor ", kMaxLimitSpread, " (joint ",
        QuoteText(model.joints()[strongest].name), " at ", limits[strongest], " Nm, joint ",
        QuoteText(model.joints()[weakest].name), " at ", limits[weakest],
        " Nm): the statics lose their precision; bring them closer together"));
  }
  return absl::OkStatus();
}

absl::Status CheckBuildParams(const robot::RobotModel& model, const geometry::Surface& surface,
                              const RecoveryBuildParams& params) {
  if (surface.num_loops() != 1 || surface.loops()[0].shape != geometry::LoopShape::kProfile) {
    return absl::InvalidArgumentError(
        "surface: a recovery map needs a single open ground profile ({\"profile\": ...})");
  }
  if (model.num_contacts() < 1 || model.num_contacts() > kMaxContacts) {
    return absl::InvalidArgumentError(absl::StrCat("the robot has ", model.num_contacts(),
                                                   " contact points; 1 to ", kMaxContacts,
                                                   " are supported"));
  }
  if (absl::Status s =
          Range("lattice step (m)", params.sampling.step, kMinLatticeStep, kMaxLatticeStep);
      !s.ok()) {
    return s;
  }
  // 0 (or any step up to the lattice step): regular; an adaptive lattice widens by doublings.
  if (const double coarsest = params.sampling.coarsest_step;
      coarsest != 0.0 && !(coarsest >= 2.0 * params.sampling.step && coarsest <= kMaxLatticeStep)) {
    return absl::InvalidArgumentError(
        absl::StrCat("coarsest step (m) must be 0 (a regular lattice) or in [2 x lattice step = ",
                     2.0 * params.sampling.step, ", ", kMaxLatticeStep, "], got ", coarsest));
  }
  if (absl::Status s =
          Range("stability margin (m)", params.stability_margin, 0.0, statics::kMaxMargin);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = CheckSearch(params); !s.ok()) return s;
  return CheckBuildLimits(
      model, params.build_limits.size() == 0 ? model.torque_limits() : params.build_limits);
}

}  // namespace foothold::pim
