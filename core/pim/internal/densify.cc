#include "core/pim/internal/densify.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/pim/internal/placement.h"
#include "core/pim/internal/reachable.h"

namespace foothold::pim {
namespace {

bool AddWaypoint(const PoseChecker& poses, const Step& s, std::vector<Waypoint>& out) {
  const PoseStatics statics = poses.Solve(s.q, s.state, poses.build_limits(), s.slide);
  if (!statics.feasible) return false;
  const statics::EquilibriumResult& eq = statics.equilibrium;
  Waypoint w;
  w.q = s.q;
  // The base pitch is an angle: map poses carry it modulo a turn, a motion turns it the short
  // way (so an animation or a controller interpolating q never spins the robot).
  if (!out.empty())
    w.q[2] = out.back().q[2] + std::remainder(w.q[2] - out.back().q[2], 2.0 * std::numbers::pi);
  w.state = s.state;
  w.torque = eq.torque;
  w.contacts = ActiveContacts(s.state);
  w.forces = eq.forces;
  w.torque_ratio = eq.max_torque_ratio;
  w.slide = s.slide;
  w.margin = statics.margin;
  out.push_back(std::move(w));
  return true;
}

}  // namespace

Densified Densify(const std::vector<Step>& steps, const PoseChecker& poses,
                  const ContactGeometry& geometry, double resolution, const Termination& stop) {
  const MotionChecker dense(poses, ReachParams{resolution, 0.9, 12, false}, stop);
  Densified out;
  // A steering step (edge -1) that fails is the start's failure, as its first pose is.
  auto fail = [&](int edge) {
    if (stop.ShouldStop()) {
      out.outcome = Densified::Outcome::kStopped;
    } else {
      out.outcome = edge >= 0 ? Densified::Outcome::kEdgeFails : Densified::Outcome::kStartFails;
      out.failed_edge = edge;
    }
    return out;
  };
  if (steps.empty()) return out;
  if (!AddWaypoint(poses, steps[0], out.waypoints)) return fail(-1);
  for (std::size_t i = 1; i < steps.size(); ++i) {
    if (stop.ShouldStop()) return fail(-1);
    const Step& a = steps[i - 1];
    const Step& b = steps[i];
    // A start that is already a vertex's pose, or a goal already reached: one waypoint, not two
    // (whose contact forces, not unique, could differ).
    if (a.state == b.state && poses.Travel(a.q, b.q) < 1e-12) continue;
    if (a.state == b.state && poses.Travel(a.q, b.q) > resolution) {
      Motion motion;
      const Placement pa = PlacementAt(a.state, ArcLengths(poses, a.q, a.state), geometry);
      const Placement pb = PlacementAt(a.state, ArcLengths(poses, b.q, a.state), geometry);
      if (!dense.Reachable(pa, pb, a.q, b.q, b.slide, &motion)) return fail(b.edge);
      for (const Eigen::VectorXd& q : motion.path) {
        if (!AddWaypoint(poses, {q, a.state, b.slide, b.edge}, out.waypoints)) return fail(b.edge);
      }
    }
    if (!AddWaypoint(poses, b, out.waypoints)) return fail(b.edge);
  }
  return out;
}

void Summarize(const PoseChecker& poses, const Eigen::VectorXd& limits, RecoveryPlan& plan) {
  const int nj = static_cast<int>(limits.size());
  plan.states.clear();
  plan.contact_changes = 0;
  plan.length = 0.0;
  plan.peak_ratio = Eigen::VectorXd::Zero(nj);
  plan.min_margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    const Waypoint& w = plan.waypoints[i];
    plan.min_margin = std::min(plan.min_margin, w.margin);
    if (plan.states.empty() || plan.states.back() != w.state) {
      if (!plan.states.empty()) ++plan.contact_changes;
      plan.states.push_back(w.state);
    }
    if (i > 0) plan.length += poses.Travel(plan.waypoints[i - 1].q, w.q);
    for (int j = 0; j < nj; ++j) {
      const double r = limits[j] > 0.0
                           ? std::abs(w.torque[j]) / limits[j]
                           : (w.torque[j] == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
      plan.peak_ratio[j] = std::max(plan.peak_ratio[j], r);
    }
  }
}

}  // namespace foothold::pim
