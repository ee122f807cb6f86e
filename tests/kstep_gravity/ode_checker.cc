#include "tests/kstep_gravity/ode_checker.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "absl/strings/str_format.h"

namespace foothold::kstep_gravity::testing {
namespace {

using geometry::Vec2;

struct State {
  Vec2 x = Vec2::Zero();
  Vec2 v = Vec2::Zero();
};

// One classical RK4 step of x' = v, v' = g.
State Rk4Step(const State& s, const Vec2& g, double h) {
  auto f = [&](const State& y) { return State{y.v, g}; };
  auto add = [](const State& y, const State& k, double a) {
    return State{y.x + a * k.x, y.v + a * k.v};
  };
  const State k1 = f(s), k2 = f(add(s, k1, h / 2)), k3 = f(add(s, k2, h / 2)),
              k4 = f(add(s, k3, h));
  return State{s.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
               s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
}

constexpr double kStep = 2e-4;  // s

// Integrates to time t from (x0, v0) in steps of at most kStep.
State StateAt(const State& s0, const Vec2& g, double t) {
  State s = s0;
  const int steps = std::max(1, static_cast<int>(std::ceil(t / kStep)));
  for (int i = 0; i < steps; ++i) s = Rk4Step(s, g, t / steps);
  return s;
}

// First time in [t0, t1] where event(x) <= 0, knowing event > 0 at t0 and <= 0 at t1.
double Locate(const State& s0, double t0, double t1, const Vec2& g,
              const std::function<double(const Vec2&)>& event) {
  const State base = s0;  // the state at t0
  double lo = 0.0, hi = t1 - t0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (event(StateAt(base, g, mid).x) <= 0.0 ? hi : lo) = mid;
  }
  return t0 + hi;
}

}  // namespace

OdeFlight Integrate(const geometry::Surface& surface, const MapParams& params, const Vec2& origin,
                    const Vec2& velocity, double duration) {
  OdeFlight out;
  out.min_clearance = INFINITY;
  const Vec2& g = params.gravity;
  auto clearance = [&](const Vec2& x) { return surface.SignedDistance(x); };
  auto goal = [&](const Vec2& x) { return (x - params.goal.center).norm() - params.goal.radius; };
  // Events count once the flight is clear of its launch point by 1e-5 of path (the start lies
  // on the surface); the clearance is read between the ends' trims of 1e-5.
  const double speed = std::max(velocity.norm(), 1e-9);
  const double ignore = 1e-5 / speed;
  const int steps = std::max(8, static_cast<int>(std::ceil(duration / kStep)));
  const double h = duration / steps;
  State s{origin, velocity};
  if (goal(origin) <= 0.0) out.goal_time = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double t0 = i * h;
    const State next = Rk4Step(s, g, h);
    const double t1 = t0 + h;
    if (out.goal_time < 0.0 && goal(next.x) <= 0.0) out.goal_time = Locate(s, t0, t1, g, goal);
    if (out.contact_time < 0.0 && t1 > ignore && clearance(next.x) < 0.0 && clearance(s.x) >= 0.0) {
      out.contact_time = Locate(s, t0, t1, g, [&](const Vec2& x) { return clearance(x); });
    }
    const double end_speed = std::max(next.v.norm(), 1e-9);
    if (t1 > ignore && t1 < duration - 1e-5 / end_speed) {
      out.min_clearance = std::min(out.min_clearance, clearance(next.x));
    }
    s = next;
  }
  out.end = s.x;
  out.end_velocity = s.v;
  // A flight that ends entering the goal ends on the disc's edge: look 1e-6 s further.
  const State beyond = Rk4Step(s, g, 1e-6);
  if (out.goal_time < 0.0 && goal(beyond.x) <= 0.0) {
    out.goal_time = Locate(s, duration, duration + 1e-6, g, goal);
  }
  return out;
}

namespace {

// The normal the map uses at a contact: a discretised point's own, else the closest point's.
Vec2 NormalAt(const Map& map, const Vec2& x) {
  for (const geometry::SurfacePoint& p : map.points()) {
    if ((p.position - x).norm() < 1e-9) return p.normal;
  }
  return map.surface().ClosestPoint(x).normal;
}

double AngleBetween(const Vec2& a, const Vec2& b) {
  return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
}

std::string CheckContact(const Map& map, const Vec2& where, const Vec2& arrival, const Vec2& launch,
                         int index) {
  const MapParams& p = map.params();
  const Vec2 n = NormalAt(map, where);
  const Vec2 reflected = arrival - 2.0 * arrival.dot(n) * n;
  int loop = map.surface().ClosestPoint(where).loop;
  const double theta = p.theta_max_rad ? *p.theta_max_rad : map.surface().theta_max_rad(loop);
  if (AngleBetween(reflected, launch) > theta + 1e-7) {
    return absl::StrFormat("contact %d turns %.9g rad off the reflection, theta_max %.9g", index,
                           AngleBetween(reflected, launch), theta);
  }
  if (std::abs(launch.norm() - arrival.norm()) > p.dv_max + 1e-6) {
    return absl::StrFormat("contact %d changes speed %g -> %g, dv_max %g", index, arrival.norm(),
                           launch.norm(), p.dv_max);
  }
  bool on_bin = false;
  for (int b = 0; b < p.speed_bins; ++b) {
    on_bin = on_bin || std::abs(launch.norm() - map.speed(b)) <= 1e-9 * (1.0 + map.speed(b));
  }
  if (!on_bin)
    return absl::StrFormat("contact %d launches at %g, not a bin speed", index, launch.norm());
  if (launch.dot(n) <= 0.0) return absl::StrFormat("contact %d launches into the wall", index);
  if (std::abs(map.surface().SignedDistance(where)) > 1e-7) {
    return absl::StrFormat("contact %d at (%g, %g) is not on the surface", index, where.x(),
                           where.y());
  }
  return "";
}

std::string CheckFlight(const Map& map, const Flight& f, bool last, int index) {
  const OdeFlight ode =
      Integrate(map.surface(), map.params(), f.from, f.launch_velocity, f.duration);
  const double scale = 1.0 + f.launch_velocity.norm() * f.duration;
  if ((ode.end - f.to).norm() > 1e-6 * scale) {
    return absl::StrFormat("flight %d ends at (%.9g, %.9g) by RK4, the plan says (%.9g, %.9g)",
                           index, ode.end.x(), ode.end.y(), f.to.x(), f.to.y());
  }
  if ((ode.end_velocity - f.arrival_velocity).norm() > 1e-6 * (1.0 + f.arrival_velocity.norm())) {
    return absl::StrFormat("flight %d arrives with another velocity by RK4", index);
  }
  if (ode.contact_time >= 0.0 && ode.contact_time < f.duration - 1e-6) {
    return absl::StrFormat("flight %d leaves free space at t = %.9g of %.9g", index,
                           ode.contact_time, f.duration);
  }
  if (ode.min_clearance < -1e-9) {
    return absl::StrFormat("flight %d penetrates the surface by %g", index, -ode.min_clearance);
  }
  if (last) {
    if (ode.goal_time < 0.0 || std::abs(ode.goal_time - f.duration) > 1e-6) {
      return absl::StrFormat("last flight meets the goal at t = %.9g by RK4, the plan says %.9g",
                             ode.goal_time, f.duration);
    }
  } else if (ode.goal_time >= 0.0 && ode.goal_time < f.duration - 1e-6) {
    return absl::StrFormat("flight %d passes through the goal before its contact", index);
  }
  return "";
}

}  // namespace

std::string CheckPlanByOde(const Map& map, const Vec2& start, const Vec2& velocity,
                           const Plan& plan) {
  if (!plan.feasible) return "plan is infeasible";
  if (plan.flights.empty()) return "no flights";
  if (plan.contacts != static_cast<int>(plan.flights.size()) - 1) return "contacts miscounted";
  if ((plan.flights[0].from - start).norm() > 0.0 ||
      (plan.flights[0].launch_velocity - velocity).norm() > 0.0) {
    return "the first flight is not the start state";
  }
  double time = 0.0;
  for (size_t i = 0; i < plan.flights.size(); ++i) {
    const Flight& f = plan.flights[i];
    time += f.duration;
    if (std::string e = CheckFlight(map, f, i + 1 == plan.flights.size(), static_cast<int>(i));
        !e.empty()) {
      return e;
    }
    if (i == 0) continue;
    const Flight& before = plan.flights[i - 1];
    if ((before.to - f.from).norm() > 1e-9) return absl::StrFormat("flight %d does not chain", i);
    if (std::string e = CheckContact(map, f.from, before.arrival_velocity, f.launch_velocity,
                                     static_cast<int>(i));
        !e.empty()) {
      return e;
    }
  }
  if (std::abs(time - plan.time) > 1e-9 * (1.0 + time)) return "total time differs";
  return "";
}

std::string CheckTrajectoryByOde(const Map& map, int id) {
  const Trajectory& t = map.trajectories()[static_cast<size_t>(id)];
  const Vec2& from = map.points()[t.from].position;
  const Vec2& to = map.points()[t.to].position;
  if (std::abs(t.launch_velocity.norm() - map.speed(t.speed_bin)) > 1e-9 * map.speed(t.speed_bin)) {
    return absl::StrFormat("trajectory %d launches off its bin speed", id);
  }
  const OdeFlight ode =
      Integrate(map.surface(), map.params(), from, t.launch_velocity, t.flight_time);
  if ((ode.end - to).norm() > 1e-6) return absl::StrFormat("trajectory %d misses its target", id);
  if ((ode.end_velocity - t.arrival_velocity).norm() > 1e-6 * (1.0 + t.arrival_velocity.norm())) {
    return absl::StrFormat("trajectory %d arrives with another velocity by RK4", id);
  }
  if (ode.contact_time >= 0.0 && ode.contact_time < t.flight_time - 1e-6) {
    return absl::StrFormat("trajectory %d leaves free space at %.9g of %.9g", id, ode.contact_time,
                           t.flight_time);
  }
  if (ode.min_clearance < -1e-9) return absl::StrFormat("trajectory %d penetrates", id);
  const bool meets_goal = ode.goal_time >= 0.0 && ode.goal_time <= t.flight_time;
  if ((t.k == 0) != meets_goal) {
    return absl::StrFormat("trajectory %d has k = %d but RK4 says it %s the goal", id, t.k,
                           meets_goal ? "meets" : "misses");
  }
  if (t.k == 0 && std::abs(ode.goal_time - t.cost_to_go) > 1e-6) {
    return absl::StrFormat("trajectory %d enters the goal at %.9g by RK4, cost says %.9g", id,
                           ode.goal_time, t.cost_to_go);
  }
  return "";
}

}  // namespace foothold::kstep_gravity::testing
