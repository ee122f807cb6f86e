#include "core/pim/pose_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/ik/penetration.h"
#include "core/statics/surface_contacts.h"

namespace foothold::pim {

PoseChecker::PoseChecker(const robot::RobotModel& model, const geometry::Surface& surface,
                         Eigen::VectorXd build_limits)
    : model_(&model), surface_(&surface), build_limits_(std::move(build_limits)) {}

std::string PoseChecker::CheckGeometry(const kinematics::Kinematics& k, ContactState state) const {
  const Eigen::VectorXd& q = k.q();
  const Eigen::VectorXd lo = model_->lower_bounds(), hi = model_->upper_bounds();
  for (int j = 0; j < model_->num_joints(); ++j) {
    const int d = robot::kBaseDofs + j;
    if (q[d] < lo[d] - 1e-9 || q[d] > hi[d] + 1e-9) {
      return absl::StrFormat("joint %s at %.1f deg is outside its limits",
                             model_->joints()[j].name, q[d] * 180.0 / std::numbers::pi);
    }
  }
  // Designated points may touch the surface even when they carry no load (a contact being made
  // or broken); the links between them may not.
  std::vector<int> touching;
  for (int c = 0; c < model_->num_contacts(); ++c) {
    const double d = surface_->SignedDistance(k.ContactPosition(c));
    if (Has(state, c) && std::abs(d) > kContactTolerance) {
      return absl::StrFormat("contact %s is %.2g m off the surface", model_->contacts()[c].name, d);
    }
    if (Has(state, c) || std::abs(d) <= kContactTolerance) touching.push_back(c);
  }
  const ik::BodyCheck body = ik::CheckBodyAgainstSurface(k, *surface_, touching, kContactTolerance);
  return body.ok ? std::string() : body.reason;
}

std::vector<statics::ActiveContact> PoseChecker::ActiveContacts(const kinematics::Kinematics& k,
                                                                ContactState state,
                                                                Slide slide) const {
  std::vector<statics::ActiveContact> out =
      statics::ContactsOnSurface(k, *surface_, pim::ActiveContacts(state));
  for (statics::ActiveContact& a : out) a.slide = Has(slide.contacts, a.contact) ? slide.direction : 0;
  return out;
}

PoseVerdict PoseChecker::Check(const Eigen::VectorXd& q, ContactState state, Slide slide) const {
  PoseVerdict out;
  const kinematics::Kinematics k(*model_, q);
  out.reason = CheckGeometry(k, state);
  if (!out.reason.empty()) return out;
  const statics::StaticsProblem problem(k, ActiveContacts(k, state, slide));
  statics::EquilibriumOptions options;
  options.explain = false;
  const statics::EquilibriumResult eq = problem.Solve(build_limits_, options);
  if (!eq.feasible) {
    out.reason = eq.reason;
    return out;
  }
  const int nj = model_->num_joints();
  out.need.ratio = RoundUp(eq.max_torque_ratio);
  out.need.sufficient.resize(nj);
  for (int j = 0; j < nj; ++j) out.need.sufficient[j] = RoundUp(eq.required_torque[j]);
  out.need.necessary.resize(static_cast<std::size_t>(kNumCaps) * nj);
  for (int c = 0; c < kNumCaps; ++c) {
    const Eigen::VectorXd cap = kNeedCaps[c] * build_limits_;
    for (int j = 0; j < nj; ++j) {
      out.need.necessary[c * nj + j] = RoundUp(problem.MinimumTorque(j, cap));
    }
  }
  out.feasible = true;
  return out;
}

bool PoseChecker::Feasible(const Eigen::VectorXd& q, ContactState state, Slide slide,
                           double* ratio, std::string* reason) const {
  const kinematics::Kinematics k(*model_, q);
  std::string why = CheckGeometry(k, state);
  if (why.empty()) {
    statics::EquilibriumOptions options;
    options.explain = reason != nullptr;
    options.refine = false;  // a yes/no answer: the torques themselves are not kept
    const statics::EquilibriumResult eq =
        statics::StaticsProblem(k, ActiveContacts(k, state, slide)).Solve(build_limits_, options);
    if (eq.feasible) {
      if (ratio) *ratio = eq.max_torque_ratio;
      return true;
    }
    why = eq.reason;
  }
  if (reason) *reason = std::move(why);
  return false;
}

statics::EquilibriumResult PoseChecker::Solve(const Eigen::VectorXd& q, ContactState state,
                                              const Eigen::VectorXd& limits, Slide slide) const {
  const kinematics::Kinematics k(*model_, q);
  std::string geometry = CheckGeometry(k, state);
  if (!geometry.empty()) {
    statics::EquilibriumResult out;
    out.reason = std::move(geometry);
    out.max_torque_ratio = std::numeric_limits<double>::infinity();
    return out;
  }
  return statics::StaticsProblem(k, ActiveContacts(k, state, slide)).Solve(limits);
}

bool PoseChecker::FeasibleUnder(const Eigen::VectorXd& q, ContactState state,
                                const Eigen::VectorXd& limits, Slide slide) const {
  const kinematics::Kinematics k(*model_, q);
  if (!CheckGeometry(k, state).empty()) return false;
  return statics::StaticsProblem(k, ActiveContacts(k, state, slide)).FeasibleUnderLimits(limits);
}

std::vector<Eigen::Vector2d> PoseChecker::DesignatedPoints(const Eigen::VectorXd& q) const {
  const kinematics::Kinematics k(*model_, q);
  std::vector<Eigen::Vector2d> points;
  for (int c = 0; c < model_->num_contacts(); ++c) points.push_back(k.ContactPosition(c));
  for (int j = 0; j < model_->num_joints(); ++j) points.push_back(k.JointPosition(j));
  points.push_back(k.Point(0, Eigen::Vector2d::Zero()));
  points.push_back(k.Point(model_->num_links() - 1, model_->distal_point(model_->num_links() - 1)));
  return points;
}

double PoseChecker::Travel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  const std::vector<Eigen::Vector2d> pa = DesignatedPoints(a), pb = DesignatedPoints(b);
  double most = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) most = std::max(most, (pa[i] - pb[i]).norm());
  return most;
}

ContactState PoseChecker::Touching(const Eigen::VectorXd& q) const {
  const kinematics::Kinematics k(*model_, q);
  ContactState state = 0;
  for (int c = 0; c < model_->num_contacts(); ++c) {
    if (std::abs(surface_->SignedDistance(k.ContactPosition(c))) <= kContactTolerance) state = With(state, c);
  }
  return state;
}

}  // namespace foothold::pim
