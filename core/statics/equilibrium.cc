#include "core/statics/equilibrium.h"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace foothold::statics {
namespace {

constexpr double kRatioTolerance = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 Tangent(const Vec2& n) { return Vec2(n.y(), -n.x()); }

}  // namespace

StaticsProblem::StaticsProblem(const kinematics::Kinematics& k, std::vector<ActiveContact> contacts)
    : model_(&k.model()),
      contacts_(std::move(contacts)),
      gravity_(k.GravityVector()),
      shift_rate_(k.GravityShiftRate()) {
  const int n = model_->num_dofs();
  half_plane_.resize(n, 2 * contacts_.size());
  kinematics::Matrix2X J(2, n);
  for (size_t i = 0; i < contacts_.size(); ++i) {
    ActiveContact& c = contacts_[i];
    c.normal.normalize();
    const robot::ContactPoint& p = model_->contacts()[c.contact];
    k.PointJacobian(p.link, p.local, J);
    half_plane_.col(2 * i) = J.transpose() * c.normal;
    half_plane_.col(2 * i + 1) = J.transpose() * Tangent(c.normal);
    const Vec2 t = Tangent(c.normal);
    if (c.slide != 0) {
      edges_.push_back(
          {static_cast<int>(i), c.normal - (c.slide > 0 ? 1.0 : -1.0) * c.friction * t});
    } else if (c.friction > 0.0) {
      edges_.push_back({static_cast<int>(i), c.normal + c.friction * t});
      edges_.push_back({static_cast<int>(i), c.normal - c.friction * t});
    } else {
      edges_.push_back({static_cast<int>(i), c.normal});
    }
  }
  generalized_.resize(n, edges_.size());
  for (size_t e = 0; e < edges_.size(); ++e) {
    const int i = edges_[e].active;
    const Vec2& d = edges_[e].direction;
    // d = a n + b t in the contact's (n, t) basis.
    const double a = d.dot(contacts_[i].normal), b = d.dot(Tangent(contacts_[i].normal));
    generalized_.col(e) = a * half_plane_.col(2 * i) + b * half_plane_.col(2 * i + 1);
  }
}

std::string StaticsProblem::JointName(int j) const { return model_->joints()[j].name; }

StaticsProblem StaticsProblem::WithComShift(double delta) const {
  StaticsProblem shifted = *this;
  shifted.gravity_ += delta * shift_rate_;
  return shifted;
}

DenseLp StaticsProblem::BuildLp(const Eigen::VectorXd& limits, bool torque_rows,
                                bool infinite_friction) const {
  const int nb = robot::kBaseDofs;
  const int nj = num_joints();
  // Force variables: cone edges, or (n, +t, -t) per contact when friction is unlimited.
  Eigen::MatrixXd h;
  if (infinite_friction) {
    const int nc = static_cast<int>(contacts_.size());
    h.resize(gravity_.size(), 3 * nc);
    for (int i = 0; i < nc; ++i) {
      h.col(3 * i) = half_plane_.col(2 * i);
      h.col(3 * i + 1) = half_plane_.col(2 * i + 1);
      h.col(3 * i + 2) = -half_plane_.col(2 * i + 1);
    }
  } else {
    h = generalized_;
  }
  const int nf = static_cast<int>(h.cols());
  DenseLp lp;
  lp.c = Eigen::VectorXd::Zero(nf + 1);
  lp.c[nf] = 1.0;  // the worst torque ratio r
  lp.a_eq = Eigen::MatrixXd::Zero(nb, nf + 1);
  lp.a_eq.leftCols(nf) = h.topRows(nb);
  lp.b_eq = gravity_.head(nb);
  int rows = 0;
  if (torque_rows) {
    for (int j = 0; j < nj; ++j) rows += std::isfinite(limits[j]) ? 2 : 0;
  }
  lp.a_ub = Eigen::MatrixXd::Zero(rows, nf + 1);
  lp.b_ub = Eigen::VectorXd::Zero(rows);
  int r = 0;
  for (int j = 0; torque_rows && j < nj; ++j) {
    if (!std::isfinite(limits[j])) continue;
    // tau_j = G_j - h_j lambda;  tau_j <= L r  and  -tau_j <= L r.
    lp.a_ub.row(r).head(nf) = -h.row(nb + j);
    lp.a_ub(r, nf) = -limits[j];
    lp.b_ub[r] = -gravity_[nb + j];
    ++r;
    lp.a_ub.row(r).head(nf) = h.row(nb + j);
    lp.a_ub(r, nf) = -limits[j];
    lp.b_ub[r] = gravity_[nb + j];
    ++r;
  }
  return lp;
}

DenseLp StaticsProblem::BuildRefineLp(const Eigen::VectorXd& limits, double max_ratio) const {
  const int nb = robot::kBaseDofs;
  const int nj = num_joints();
  const int nf = num_force_vars();
  const Eigen::MatrixXd& h = generalized_;
  std::vector<int> ratio_joint(nj, -1);  // column offset of s_j, for joints with 0 < L < inf
  int ns = 0, rows = 0;
  for (int j = 0; j < nj; ++j) {
    if (!std::isfinite(limits[j])) continue;
    rows += 2;
    if (limits[j] > 0.0) {
      ratio_joint[j] = ns++;
      ++rows;
    }
  }
  DenseLp lp;
  lp.c = Eigen::VectorXd::Zero(nf + ns);
  // A force weight far below any torque-ratio difference: it only breaks ties (squeezing).
  const double force_weight = 1e-9 / std::max(1.0, gravity_[1]);
  lp.c.head(nf).setConstant(force_weight);
  lp.c.tail(ns).setOnes();
  lp.a_eq = Eigen::MatrixXd::Zero(nb, nf + ns);
  lp.a_eq.leftCols(nf) = h.topRows(nb);
  lp.b_eq = gravity_.head(nb);
  lp.a_ub = Eigen::MatrixXd::Zero(rows, nf + ns);
  lp.b_ub = Eigen::VectorXd::Zero(rows);
  const double cap = max_ratio * (1.0 + 1e-9) + 1e-12;
  int r = 0;
  for (int j = 0; j < nj; ++j) {
    if (!std::isfinite(limits[j])) continue;
    const int sj = ratio_joint[j];
    // tau_j = G_j - h_j lambda;  +-tau_j <= L_j s_j  (tau_j = 0 when L_j = 0).
    lp.a_ub.row(r).head(nf) = -h.row(nb + j);
    lp.b_ub[r] = -gravity_[nb + j];
    if (sj >= 0) lp.a_ub(r, nf + sj) = -limits[j];
    ++r;
    lp.a_ub.row(r).head(nf) = h.row(nb + j);
    lp.b_ub[r] = gravity_[nb + j];
    if (sj >= 0) lp.a_ub(r, nf + sj) = -limits[j];
    ++r;
    if (sj >= 0) {
      lp.a_ub(r, nf + sj) = 1.0;
      lp.b_ub[r] = cap;
      ++r;
    }
  }
  return lp;
}

EquilibriumResult StaticsProblem::Solve(const Eigen::VectorXd& limits,
                                        const EquilibriumOptions& options) const {
  EquilibriumResult out;
  if (contacts_.empty()) {
    out.verdict = Verdict::kNoContacts;
    out.reason = "no contact supports the robot";
    out.max_torque_ratio = kInf;
    return out;
  }
  const int nj = num_joints();
  const LpSolution sol = SolveLp(BuildLp(limits, true, false), options.backend);
  if (sol.status == LpStatus::kOptimal) {
    Eigen::VectorXd lambda = sol.x.head(num_force_vars());
    if (options.refine) {
      const LpSolution fine = SolveLp(BuildRefineLp(limits, sol.objective), options.backend);
      if (fine.status == LpStatus::kOptimal) lambda = fine.x.head(num_force_vars());
    }
    out.torque = gravity_.tail(nj) - generalized_.bottomRows(nj) * lambda;
    out.required_torque = out.torque.cwiseAbs();
    out.forces.assign(contacts_.size(), Vec2::Zero());
    for (int e = 0; e < num_force_vars(); ++e) {
      out.forces[edges_[e].active] += lambda[e] * edges_[e].direction;
    }
    out.max_torque_ratio = 0.0;
    for (int j = 0; j < nj; ++j) {
      if (!(limits[j] > 0.0) || !std::isfinite(limits[j])) continue;
      const double ratio = out.required_torque[j] / limits[j];
      if (ratio > out.max_torque_ratio) {
        out.max_torque_ratio = ratio;
        out.limiting_joint = j;
      }
    }
    // Decide on the primary optimum; the refined torques match it to within the refine slack.
    out.feasible = sol.objective <= 1.0 + kRatioTolerance;
    if (out.feasible) {
      out.verdict = Verdict::kFeasible;
    } else if (out.limiting_joint >= 0) {
      out.verdict = Verdict::kTorque;
      out.reason = absl::StrFormat(
          "torque limit of %s exceeded: the best balance needs %.1f Nm against its %.1f Nm limit",
          JointName(out.limiting_joint), out.required_torque[out.limiting_joint],
          limits[out.limiting_joint]);
    } else {
      // No joint's ratio is a number (non-finite model data): say so rather than guess one.
      out.verdict = Verdict::kInvalid;
      out.reason =
          absl::StrFormat("no joint's torque ratio is finite (worst ratio %g)", sol.objective);
    }
    return out;
  }
  out.max_torque_ratio = kInf;
  if (!options.explain) {
    out.verdict = Verdict::kNoBalance;
    out.reason = "no balance within the friction cones and the zero-torque joints";
    return out;
  }
  if (SolveLp(BuildLp(limits, false, false), options.backend).status == LpStatus::kOptimal) {
    // Forces can balance the base: the zero-limit joints are what forbids it.
    std::string names;
    for (int j = 0; j < nj; ++j) {
      if (limits[j] == 0.0) names += (names.empty() ? "" : ", ") + JointName(j);
    }
    out.verdict = Verdict::kTorque;
    out.reason = absl::StrCat("torque limit exceeded: the pose needs torque at ", names,
                              ", which has none available");
    return out;
  }
  if (SolveLp(BuildLp(limits, false, true), options.backend).status == LpStatus::kOptimal) {
    out.verdict = Verdict::kFriction;
    out.reason =
        "friction cone exceeded: holding the pose needs more friction than the surface gives";
    return out;
  }
  out.verdict = Verdict::kSupport;
  out.reason = "centre of mass outside support: no contact forces can balance gravity";
  return out;
}

bool StaticsProblem::FeasibleUnderLimits(const Eigen::VectorXd& limits, LpBackend backend) const {
  if (contacts_.empty()) return false;
  const LpSolution sol = SolveLp(BuildLp(limits, true, false), backend);
  return sol.status == LpStatus::kOptimal && sol.objective <= 1.0 + kRatioTolerance;
}

EquilibriumResult CheckEquilibrium(const kinematics::Kinematics& k,
                                   const std::vector<ActiveContact>& contacts,
                                   const Eigen::VectorXd& limits,
                                   const EquilibriumOptions& options) {
  return StaticsProblem(k, contacts).Solve(limits, options);
}

EquilibriumResult CheckSlidable(const kinematics::Kinematics& k,
                                std::vector<ActiveContact> contacts, int sliding,
                                const Vec2& direction, const Eigen::VectorXd& limits,
                                const EquilibriumOptions& options) {
  EquilibriumResult out;
  if (sliding < 0 || sliding >= static_cast<int>(contacts.size())) {
    out.verdict = Verdict::kInvalid;
    out.reason = "the sliding contact is not among the active contacts";
    out.max_torque_ratio = kInf;
    return out;
  }
  ActiveContact& c = contacts[sliding];
  const Vec2 n = c.normal.normalized();
  const double along = direction.dot(Tangent(n));
  if (!(std::abs(along) > 1e-12 * std::max(1.0, direction.norm()))) {
    out.verdict = Verdict::kInvalid;
    out.reason = "the slide direction has no component along the surface";
    out.max_torque_ratio = kInf;
    return out;
  }
  c.slide = along > 0.0 ? 1 : -1;
  return StaticsProblem(k, std::move(contacts)).Solve(limits, options);
}

}  // namespace foothold::statics
