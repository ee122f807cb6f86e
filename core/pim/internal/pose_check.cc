#include "core/pim/internal/pose_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/ik/penetration.h"
#include "core/statics/margin.h"
#include "core/statics/surface_contacts.h"

namespace foothold::pim {

PoseChecker::PoseChecker(const robot::RobotModel& model, const geometry::Surface& surface,
                         Eigen::VectorXd build_limits, double margin)
    : model_(&model),
      surface_(&surface),
      build_limits_(std::move(build_limits)),
      margin_(margin),
      points_(model) {}

std::string PoseChecker::CheckGeometry(const kinematics::Kinematics& k, ContactState state) const {
  const Eigen::VectorXd& q = k.q();
  const Eigen::VectorXd lo = model_->lower_bounds(), hi = model_->upper_bounds();
  for (int j = 0; j < model_->num_joints(); ++j) {
    const int d = robot::kBaseDofs + j;
    if (q[d] < lo[d] - 1e-9 || q[d] > hi[d] + 1e-9) {
      return absl::StrFormat("joint %s at %.1f deg is outside its limits", model_->joints()[j].name,
                             q[d] * 180.0 / std::numbers::pi);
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
  for (statics::ActiveContact& a : out)
    a.slide = Has(slide.contacts, a.contact) ? slide.direction : 0;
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
  // The need to hold the margin is the larger of the two ends' needs (margin.h).
  const std::vector<statics::StaticsProblem> ends = statics::MarginEnds(problem, margin_);
  const int nj = model_->num_joints();
  out.need.sufficient.assign(nj, 0.0f);
  out.need.necessary.assign(static_cast<std::size_t>(kNumCaps) * nj, 0.0f);
  for (std::size_t e = 0; e < ends.size(); ++e) {
    const statics::EquilibriumResult eq = ends[e].Solve(build_limits_, options);
    if (!eq.feasible) {
      out.reason = EndReason(static_cast<int>(e), eq.reason);
      return out;
    }
    out.need.ratio = std::max(out.need.ratio, RoundUp(eq.max_torque_ratio));
    for (int j = 0; j < nj; ++j) {
      out.need.sufficient[j] = std::max(out.need.sufficient[j], RoundUp(eq.required_torque[j]));
    }
    for (int c = 0; c < kNumCaps; ++c) {
      const Eigen::VectorXd cap = kNeedCaps[c] * build_limits_;
      for (int j = 0; j < nj; ++j) {
        float& need = out.need.necessary[c * nj + j];
        need = std::max(need, RoundUp(ends[e].MinimumTorque(j, cap)));
      }
    }
  }
  out.feasible = true;
  return out;
}

bool PoseChecker::Feasible(const Eigen::VectorXd& q, ContactState state, Slide slide, double* ratio,
                           std::string* reason) const {
  const kinematics::Kinematics k(*model_, q);
  std::string why = CheckGeometry(k, state);
  if (why.empty()) {
    statics::EquilibriumOptions options;
    options.explain = reason != nullptr;
    options.refine = false;  // a yes/no answer: the torques themselves are not kept
    const statics::StaticsProblem problem(k, ActiveContacts(k, state, slide));
    const std::vector<statics::StaticsProblem> ends = statics::MarginEnds(problem, margin_);
    double worst = 0.0;
    for (std::size_t e = 0; e < ends.size() && why.empty(); ++e) {
      const statics::EquilibriumResult eq = ends[e].Solve(build_limits_, options);
      if (eq.feasible) {
        worst = std::max(worst, eq.max_torque_ratio);
      } else {
        why = EndReason(static_cast<int>(e), eq.reason);
      }
    }
    if (why.empty()) {
      if (ratio) *ratio = worst;
      return true;
    }
  }
  if (reason) *reason = std::move(why);
  return false;
}

std::string PoseChecker::EndReason(int end, const std::string& reason) const {
  if (margin_ <= 0.0) return reason;
  return absl::StrFormat("with its centre of mass %.3g m %s (the stability margin): %s", margin_,
                         statics::MarginEndName(end, margin_), reason);
}

PoseStatics PoseChecker::Solve(const Eigen::VectorXd& q, ContactState state,
                               const Eigen::VectorXd& limits, Slide slide) const {
  PoseStatics out;
  const kinematics::Kinematics k(*model_, q);
  out.reason = CheckGeometry(k, state);
  if (!out.reason.empty()) return out;
  const statics::StaticsProblem problem(k, ActiveContacts(k, state, slide));
  out.equilibrium = problem.Solve(limits);
  if (!out.equilibrium.feasible) {
    out.reason = out.equilibrium.reason;
    return out;
  }
  // Balanced undisplaced, so each largest displacement measures the margin that way (and
  // holding margin m is both being >= m: the two LPs decide the margin and report it).
  const double cap = std::max(kMarginCap, margin_);
  for (int e = 0; e < 2; ++e) {
    const int sign = e == 0 ? +1 : -1;
    const double shift = problem.LargestComShift(sign, limits, cap).value_or(0.0);
    out.margin = e == 0 ? shift : std::min(out.margin, shift);
    if (shift < margin_ - 1e-9) {
      out.reason = EndReason(e, problem.WithComShift(sign * margin_).Solve(limits).reason);
      return out;
    }
  }
  out.feasible = true;
  return out;
}

bool PoseChecker::FeasibleUnder(const Eigen::VectorXd& q, ContactState state,
                                const Eigen::VectorXd& limits, Slide slide) const {
  const kinematics::Kinematics k(*model_, q);
  if (!CheckGeometry(k, state).empty()) return false;
  const statics::StaticsProblem problem(k, ActiveContacts(k, state, slide));
  for (const statics::StaticsProblem& end : statics::MarginEnds(problem, margin_)) {
    if (!end.FeasibleUnderLimits(limits)) return false;
  }
  return true;
}

statics::EquilibriumResult PoseChecker::HardestEnd(const Eigen::VectorXd& q, ContactState state,
                                                   const Eigen::VectorXd& limits,
                                                   Slide slide) const {
  const kinematics::Kinematics k(*model_, q);
  statics::EquilibriumResult worst;
  worst.reason = CheckGeometry(k, state);
  if (!worst.reason.empty()) return worst;
  statics::EquilibriumOptions options;
  options.refine = false;
  const statics::StaticsProblem problem(k, ActiveContacts(k, state, slide));
  worst.max_torque_ratio = -1.0;
  for (const statics::StaticsProblem& end : statics::MarginEnds(problem, margin_)) {
    statics::EquilibriumResult r = end.Solve(limits, options);
    if (r.max_torque_ratio > worst.max_torque_ratio) worst = std::move(r);
  }
  return worst;
}

double PoseChecker::Travel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  const std::vector<Eigen::Vector2d> pa = points_.Positions(a), pb = points_.Positions(b);
  double most = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) most = std::max(most, (pa[i] - pb[i]).norm());
  return most;
}

ContactState PoseChecker::Touching(const Eigen::VectorXd& q) const {
  const kinematics::Kinematics k(*model_, q);
  ContactState state = 0;
  for (int c = 0; c < model_->num_contacts(); ++c) {
    if (std::abs(surface_->SignedDistance(k.ContactPosition(c))) <= kContactTolerance)
      state = With(state, c);
  }
  return state;
}

std::vector<double> ArcLengths(const PoseChecker& poses, const Eigen::VectorXd& q,
                               ContactState state) {
  const kinematics::Kinematics k(poses.model(), q);
  std::vector<double> s;
  for (int c : ActiveContacts(state))
    s.push_back(poses.surface().ClosestPoint(k.ContactPosition(c)).s);
  return s;
}

}  // namespace foothold::pim
