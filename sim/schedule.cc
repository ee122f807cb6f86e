#include "sim/schedule.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/kinematics/named_points.h"

namespace foothold::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Fraction of a leg's length covered at fraction u of its time, and its derivative.
double Cycloid(double u) { return u - std::sin(kTwoPi * u) / kTwoPi; }
double CycloidRate(double u) { return 1.0 - std::cos(kTwoPi * u); }

// The u at which Cycloid(u) = f, by bisection (Cycloid is increasing on [0, 1]).
double InverseCycloid(double f) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (Cycloid(mid) < f ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The waypoints' configurations with every wrapping angle made continuous along the plan.
std::vector<Eigen::VectorXd> Unwrapped(const robot::RobotModel& model,
                                       const std::vector<pim::Waypoint>& waypoints) {
  std::vector<int> wrapping = {2};  // the base pitch
  for (int j = 0; j < model.num_joints(); ++j) {
    const robot::Joint& joint = model.joints()[j];
    if (std::isinf(joint.lower) && std::isinf(joint.upper))
      wrapping.push_back(robot::kBaseDofs + j);
  }
  std::vector<Eigen::VectorXd> q;
  for (const pim::Waypoint& w : waypoints) {
    q.push_back(w.q);
    if (q.size() == 1) continue;
    const Eigen::VectorXd& before = q[q.size() - 2];
    for (int i : wrapping) q.back()[i] = before[i] + std::remainder(w.q[i] - before[i], kTwoPi);
  }
  return q;
}

}  // namespace

std::vector<double> CumulativeTravel(const robot::RobotModel& model,
                                     const std::vector<pim::Waypoint>& waypoints) {
  const kinematics::NamedPoints points(model);
  std::vector<double> out(waypoints.size(), 0.0);
  std::vector<Eigen::Vector2d> before;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const std::vector<Eigen::Vector2d> at = points.Positions(waypoints[i].q);
    double most = 0.0;
    for (std::size_t p = 0; i > 0 && p < at.size(); ++p)
      most = std::max(most, (at[p] - before[p]).norm());
    out[i] = i == 0 ? 0.0 : out[i - 1] + most;
    before = at;
  }
  return out;
}

Schedule::Schedule(const robot::RobotModel& model, const std::vector<pim::Waypoint>& waypoints,
                   const ScheduleOptions& options)
    : waypoints_(&waypoints),
      q_(Unwrapped(model, waypoints)),
      options_(options),
      travel_(CumulativeTravel(model, waypoints)),
      waypoint_times_(waypoints.size(), 0.0) {
  pieces_.push_back({Kind::kHold, 0.0, options_.settle, 0, 0});
  plan_end_ = options_.settle;
  const int n = static_cast<int>(waypoints.size());
  int leg_start = 0;
  for (int i = 1; i <= n; ++i) {
    if (i < n && waypoints[i].state == waypoints[i - 1].state) continue;
    AddLeg(leg_start, i - 1);
    if (i < n) {
      pieces_.push_back({Kind::kDwell, plan_end_, options_.dwell, i - 1, i});
      plan_end_ += options_.dwell;
      waypoint_times_[i] = plan_end_;
    }
    leg_start = i;
  }
  pieces_.push_back({Kind::kHold, plan_end_, options_.hold, n - 1, n - 1});
}

void Schedule::AddLeg(int first, int last) {
  const double length = travel_[last] - travel_[first];
  const double duration = length / options_.point_speed;
  waypoint_times_[first] = plan_end_;
  for (int k = first + 1; k < last; ++k) {
    waypoint_times_[k] =
        plan_end_ + duration * InverseCycloid((travel_[k] - travel_[first]) / length);
  }
  waypoint_times_[last] = plan_end_ + duration;
  if (duration > 0.0) pieces_.push_back({Kind::kLeg, plan_end_, duration, first, last});
  plan_end_ += duration;
}

void Schedule::Fill(int waypoint, Target& out) const {
  const pim::Waypoint& w = (*waypoints_)[waypoint];
  out.q = q_[waypoint];
  out.qd.setZero(w.q.size());
  out.torque = w.torque;
  out.waypoint = waypoint;
  out.loaded = out.planned = w.state;
}

void Schedule::LegAt(const Piece& p, double tau, Target& out) const {
  const double length = travel_[p.last] - travel_[p.first];
  const double u = std::clamp(tau / p.duration, 0.0, 1.0);
  const double s = travel_[p.first] + length * Cycloid(u);
  const double ds_dt = length / p.duration * CycloidRate(u);
  // The waypoint step [k, k + 1] that holds s (steps of zero length are passed over).
  const auto after = std::upper_bound(travel_.begin() + p.first, travel_.begin() + p.last + 1, s);
  const int k = std::clamp(static_cast<int>(after - travel_.begin()) - 1, p.first, p.last - 1);
  const pim::Waypoint &a = (*waypoints_)[k], &b = (*waypoints_)[k + 1];
  const double step = travel_[k + 1] - travel_[k];
  const double lambda = step > 0.0 ? std::clamp((s - travel_[k]) / step, 0.0, 1.0) : 1.0;
  Fill(lambda < 0.5 ? k : k + 1, out);
  out.q = q_[k] + lambda * (q_[k + 1] - q_[k]);
  out.torque = a.torque + lambda * (b.torque - a.torque);
  if (step > 0.0) out.qd = (q_[k + 1] - q_[k]) * (ds_dt / step);
}

void Schedule::At(double t, Target& out) const {
  t = std::clamp(t, 0.0, end());
  // The last piece that starts at or before t.
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                   [](double time, const Piece& p) { return time < p.start; });
  const Piece& p = *(it == pieces_.begin() ? it : it - 1);
  const double tau = t - p.start;
  switch (p.kind) {
    case Kind::kHold:
      Fill(p.first, out);
      out.holding = &p == &pieces_.back();
      return;
    case Kind::kLeg:
      LegAt(p, tau, out);
      out.holding = false;
      return;
    case Kind::kDwell: {
      const double f = p.duration > 0.0 ? std::clamp(tau / p.duration, 0.0, 1.0) : 1.0;
      const pim::Waypoint &a = (*waypoints_)[p.first], &b = (*waypoints_)[p.last];
      Fill(f < 0.5 ? p.first : p.last, out);
      out.torque = a.torque + f * (b.torque - a.torque);
      out.loaded = a.state & b.state;
      out.planned = a.state | b.state;
      out.holding = false;
      return;
    }
  }
}

}  // namespace foothold::sim
