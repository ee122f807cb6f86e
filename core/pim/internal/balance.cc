#include "core/pim/internal/balance.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/kinematics/kinematics.h"

namespace foothold::pim {

std::optional<std::pair<double, double>> BalanceWindow(double lo, double hi, double margin) {
  const double width = hi - lo;
  if (!(width > 2.0 * margin)) return std::nullopt;
  const double clear = std::max(0.1 * width, margin + 0.1 * (width - 2.0 * margin));
  return std::make_pair(lo + clear, hi - clear);
}

std::optional<Eigen::VectorXd> BalanceOver(const robot::RobotModel& model,
                                           const std::vector<ik::PointTarget>& targets,
                                           const Eigen::VectorXd& q0, double lo_x, double hi_x) {
  const double com_x = 0.5 * (lo_x + hi_x);
  const int n = model.num_dofs();
  const int m = 2 * static_cast<int>(targets.size());
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  Eigen::VectorXd q = q0;
  kinematics::Kinematics k(model, q);
  Eigen::MatrixXd jc(m, n);
  Eigen::VectorXd ec(m);
  constexpr double kDamping = 1e-6;
  for (int iteration = 0; iteration < 60; ++iteration) {
    for (std::size_t i = 0; i < targets.size(); ++i) {
      jc.middleRows(2 * i, 2) = k.ContactJacobian(targets[i].contact);
      ec.segment(2 * i, 2) = targets[i].position - k.ContactPosition(targets[i].contact);
    }
    const double ex = com_x - k.CenterOfMass().x();
    const double x = k.CenterOfMass().x();
    if (x >= lo_x && x <= hi_x && ec.cwiseAbs().maxCoeff() <= 1e-9) return q;
    // Primary: hold the contacts (damped pseudo-inverse); secondary: the centre of mass, in
    // the primary's null space.
    const Eigen::MatrixXd jjt = jc * jc.transpose() + kDamping * Eigen::MatrixXd::Identity(m, m);
    const Eigen::MatrixXd pinv = jc.transpose() * jjt.ldlt().solve(Eigen::MatrixXd::Identity(m, m));
    const Eigen::VectorXd dq1 = pinv * ec;
    const Eigen::MatrixXd null = Eigen::MatrixXd::Identity(n, n) - pinv * jc;
    const Eigen::RowVectorXd jx = k.CenterOfMassJacobian().row(0) * null;
    const double norm2 = jx.squaredNorm();
    if (norm2 < 1e-12) return std::nullopt;  // the contacts leave the centre of mass no freedom
    Eigen::VectorXd dq =
        dq1 + null * (jx.transpose() * ((ex - k.CenterOfMassJacobian().row(0).dot(dq1)) / norm2));
    const double size = dq.cwiseAbs().maxCoeff();
    if (size > 0.2) dq *= 0.2 / size;
    q += dq;
    for (int d = robot::kBaseDofs; d < n; ++d) q[d] = std::clamp(q[d], lo[d], hi[d]);
    k.Update(q);
  }
  return std::nullopt;
}

}  // namespace foothold::pim
