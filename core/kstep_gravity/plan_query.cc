#include "core/kstep_gravity/plan_query.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "core/kstep/goal_directions.h"
#include "core/kstep/goal_disc.h"
#include "core/kstep/query_steps.h"
#include "core/kstep_gravity/ballistic.h"
#include "core/kstep_gravity/flight.h"

namespace foothold::kstep_gravity::internal {
namespace {

using kstep::internal::IsFinite;
using kstep::internal::kSamePoint;

struct Continuation {
  enum class Kind { kIntoGoal, kFromContactPoint, kViaPoint };
  int contacts = 0;
  double time = 0.0;  // of the whole plan
  Kind kind = Kind::kIntoGoal;
  int point = -1;
  int32_t trajectory = -1;
  Launch leg;  // kIntoGoal (to the entry), kViaPoint (to the point)
  double leg_arrival_angle = 0.0;
  double leg_arrival_speed = 0.0;
  int order = 0;

  bool operator<(const Continuation& o) const {
    return std::tie(contacts, time, order) < std::tie(o.contacts, o.time, o.order);
  }
};

// The first flight and its contact.
struct Arrival {
  Vec2 p = Vec2::Zero();
  geometry::SurfacePoint point;
  double time = 0.0;  // of the start's flight
  double angle = 0.0;
  double speed = 0.0;
  Vec2 velocity = Vec2::Zero();
};

Flight MakeFlight(const Vec2& from, const Vec2& u, const Vec2& g, double duration) {
  return Flight{from, u, duration, PositionAt(from, u, g, duration), VelocityAt(u, g, duration)};
}

void AddIntoGoal(const MapData& map, const Arrival& a, const kstep::AngleWindow& cone,
                 std::vector<Continuation>& out) {
  const auto [first, last] = map.BinsWithin(a.speed);
  if (first == last) return;
  const kstep::Goal& goal = map.params.goal;
  auto add = [&](const Launch& leg) {
    Continuation c;
    c.contacts = 1;
    c.time = a.time + leg.time;
    c.leg = leg;
    c.order = static_cast<int>(out.size());
    out.push_back(c);
  };
  if (map.zero_gravity()) {
    const double v = map.speeds[last - 1];  // the fastest allowed speed: the least time
    for (double angle : kstep::IntoGoalDirections(map.surface, a.point, goal, cone)) {
      const Vec2 direction(std::cos(angle), std::sin(angle));
      const std::optional<double> entry = kstep::RayEntryDistance(a.p, direction, goal);
      if (entry) add(Launch{direction * v, *entry / v});
    }
    return;
  }
  for (int b = first; b < last; ++b) {
    const Launches launches = LaunchesThrough(a.p, goal.center, map.speeds[b], map.params.gravity);
    for (int h = 0; h < launches.size; ++h) {
      const Launch& launch = launches.launch[h];
      if (launch.velocity.dot(a.point.normal) <= 0.0) continue;
      if (!kstep::InWindow(cone, kstep::DirectionAngle(launch.velocity))) continue;
      const std::optional<double> entry =
          GoalEntryTime(a.p, launch.velocity, map.params.gravity, launch.time, goal);
      if (entry) add(Launch{launch.velocity, *entry});
    }
  }
}

// A flight per trajectory of a descent of the map from `id`, appended to `flights`.
absl::Status DescendToGoal(const MapData& map, int32_t id, std::vector<Flight>& flights) {
  const Vec2& g = map.params.gravity;
  return kstep::internal::Descend(map, map.trajectories, id, [&](const Trajectory& t) {
    const Vec2& from = map.points[t.from].position;
    if (t.k == 0) {
      flights.push_back(MakeFlight(from, t.launch_velocity, g, t.cost_to_go));
    } else {
      Flight f = MakeFlight(from, t.launch_velocity, g, t.flight_time);
      f.to = map.points[t.to].position;  // exactly the point the flight was solved for
      flights.push_back(f);
    }
    return absl::OkStatus();
  });
}

Plan Finish(std::vector<Flight> flights) {
  Plan plan;
  plan.feasible = true;
  plan.contacts = static_cast<int>(flights.size()) - 1;
  for (const Flight& f : flights) plan.time += f.duration;
  plan.flights = std::move(flights);
  return plan;
}

absl::Status CheckInput(const MapData& map, const Vec2& start, const Vec2& velocity) {
  if (!IsFinite(start)) return kstep::internal::CheckStart(map.surface, start);  // the start first
  if (!IsFinite(velocity) || !std::isfinite(velocity.squaredNorm()) ||
      !(velocity.squaredNorm() > 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "velocity must be a finite non-zero vector, got (%g, %g)", velocity.x(), velocity.y()));
  }
  return kstep::internal::CheckStart(map.surface, start);
}

// Candidates through the discretised points, as exact continuations (the contact is a point)
// or lower bounds to be made exact on demand.
void AddThroughPoints(const MapData& map, const Vec2& start, const Arrival& a,
                      const kstep::AngleWindow& cone, std::vector<Continuation>& candidates,
                      std::vector<Continuation>& bounds) {
  const Vec2& g = map.params.gravity;
  const int n = static_cast<int>(map.points.size());
  const auto [first, last] = map.BinsWithin(a.speed);
  const Vec2 reflected =
      (a.velocity - 2.0 * a.velocity.dot(a.point.normal) * a.point.normal).normalized();
  const double cos_filter = std::cos(std::min(map.ThetaOfLoop(a.point.loop) + 1e-6, kstep::kPi));
  for (int j = 0; j < n; ++j) {
    const Vec2& xj = map.points[j].position;
    if ((xj - a.p).norm() <= kSamePoint) {
      const double angle = map.zero_gravity() ? kstep::DirectionAngle(xj - start) : a.angle;
      const Label best = map.BestDeparture(j, angle, a.speed);
      if (!best.assigned()) continue;
      Continuation c;
      c.contacts = 1 + best.k;
      c.time = (map.zero_gravity() ? (xj - start).norm() / a.velocity.norm() : a.time) + best.cost;
      c.kind = Continuation::Kind::kFromContactPoint;
      c.point = j;
      c.trajectory = best.id;
      c.order = static_cast<int>(candidates.size());
      candidates.push_back(c);
      continue;
    }
    for (int b = first; b < last; ++b) {
      const Launches launches = LaunchesThrough(a.p, xj, map.speeds[b], g);
      for (size_t h = 0;
           h < static_cast<size_t>(launches.size) && h < static_cast<size_t>(map.branches); ++h) {
        const Launch& leg = launches.launch[h];
        // A cheap filter before the exact angular test (as core/kstep's query).
        if (leg.velocity.dot(reflected) < leg.velocity.norm() * cos_filter) continue;
        const double angle = map.zero_gravity() ? kstep::DirectionAngle(xj - a.p)
                                                : kstep::DirectionAngle(leg.velocity);
        if (!kstep::InWindow(cone, angle)) continue;
        if (!map.zero_gravity() && leg.velocity.dot(a.point.normal) <= 0.0) continue;
        Continuation c;
        c.point = j;
        c.leg = leg;
        const std::optional<double> entry =
            map.zero_gravity() ? kstep::SegmentEntryDistance(a.p, xj, map.params.goal)
                               : GoalEntryTime(a.p, leg.velocity, g, leg.time, map.params.goal);
        if (entry) {
          c.contacts = 1;
          c.leg.time = map.zero_gravity() ? *entry / map.speeds[b] : *entry;
          c.time = a.time + c.leg.time;
          c.order = static_cast<int>(candidates.size());
          candidates.push_back(c);
          continue;
        }
        c.leg_arrival_angle = map.zero_gravity()
                                  ? angle
                                  : kstep::DirectionAngle(VelocityAt(leg.velocity, g, leg.time));
        const double v = map.speeds[b];
        c.leg_arrival_speed = std::sqrt(std::max(0.0, v * v + 2.0 * g.dot(xj - a.p)));
        const auto [bin_lo, bin_hi] = map.BinsWithin(c.leg_arrival_speed);
        Label any;
        for (int nb = bin_lo; nb < bin_hi; ++nb) {
          any = std::min(any, map.departures.BestAnyDirection(j * map.num_bins() + nb));
        }
        if (!any.assigned()) continue;
        c.contacts = 2 + any.k;
        c.time = a.time + leg.time + any.cost;
        c.trajectory = any.id;
        c.kind = Continuation::Kind::kViaPoint;
        c.order = n + static_cast<int>((j * map.num_bins() + b) * map.branches + h);
        bounds.push_back(c);
      }
    }
  }
}

// The start's flight into the goal when it gets there before meeting the surface.
std::optional<Plan> StraightIntoGoal(const MapData& map, const Vec2& start, const Vec2& velocity,
                                     const std::optional<FlightHit>& hit) {
  const Vec2& g = map.params.gravity;
  const double speed = velocity.norm();
  std::optional<double> goal_time;
  if (map.zero_gravity()) {
    if (const auto entry = kstep::RayEntryDistance(start, velocity / speed, map.params.goal)) {
      goal_time = *entry / speed;
    }
  } else if (hit) {
    goal_time = GoalEntryTime(start, velocity, g, hit->time, map.params.goal);
  }
  if (goal_time && (!hit || *goal_time <= hit->time)) {
    return Finish({MakeFlight(start, velocity, g, *goal_time)});
  }
  return std::nullopt;
}

// Where and how the start's flight meets the surface.
Arrival ArrivalOf(const MapData& map, const Vec2& start, const Vec2& velocity,
                  const FlightHit& hit) {
  const Vec2& g = map.params.gravity;
  Arrival a;
  a.point = hit.point;
  a.p = map.zero_gravity() ? hit.point.position : PositionAt(start, velocity, g, hit.time);
  a.time = hit.time;
  a.velocity = VelocityAt(velocity, g, hit.time);
  a.angle =
      map.zero_gravity() ? kstep::DirectionAngle(a.p - start) : kstep::DirectionAngle(a.velocity);
  a.speed = std::sqrt(std::max(0.0, velocity.squaredNorm() + 2.0 * g.dot(a.p - start)));
  return a;
}

// A bound made exact: the best departure from its point after the leg's arrival.
bool MakeExact(const MapData& map, const Arrival& a, Continuation& c) {
  const Label best = map.BestDeparture(c.point, c.leg_arrival_angle, c.leg_arrival_speed);
  if (!best.assigned()) return false;
  c.contacts = 2 + best.k;
  c.time = a.time + c.leg.time + best.cost;
  c.trajectory = best.id;
  return true;
}

// The plan through `c` after `first_flight`, or nullopt when its leg from the contact is
// blocked.
std::optional<absl::StatusOr<Plan>> TryContinuation(const MapData& map, const Arrival& a,
                                                    const Flight& first_flight,
                                                    const Continuation& c) {
  const Vec2& g = map.params.gravity;
  std::vector<Flight> flights = {first_flight};
  flights.back().to = a.p;
  auto leg_free = [&](const Vec2& to) {
    return map.zero_gravity() ? map.surface.SegmentInFreeSpace(a.p, to)
                              : FlightInFreeSpace(map.surface, a.p, c.leg.velocity, g, c.leg.time);
  };
  switch (c.kind) {
    case Continuation::Kind::kIntoGoal: {
      const Flight leg = MakeFlight(a.p, c.leg.velocity, g, c.leg.time);
      if (!leg_free(leg.to)) return std::nullopt;
      flights.push_back(leg);
      return Finish(std::move(flights));
    }
    case Continuation::Kind::kFromContactPoint:
      flights.back().to = map.points[c.point].position;
      break;
    case Continuation::Kind::kViaPoint: {
      const Vec2& xj = map.points[c.point].position;
      if (!leg_free(xj)) return std::nullopt;
      Flight leg = MakeFlight(a.p, c.leg.velocity, g, c.leg.time);
      leg.to = xj;
      flights.push_back(leg);
      break;
    }
  }
  if (absl::Status status = DescendToGoal(map, c.trajectory, flights); !status.ok()) return status;
  return Finish(std::move(flights));
}

}  // namespace

absl::StatusOr<Plan> PlanFromMap(const MapData& map, const Vec2& start, const Vec2& velocity) {
  if (absl::Status status = CheckInput(map, start, velocity); !status.ok()) return status;
  const Vec2& g = map.params.gravity;
  const std::optional<FlightHit> hit =
      FirstContact(map.surface, start, velocity, g, 1e-9 / velocity.norm());
  if (std::optional<Plan> direct = StraightIntoGoal(map, start, velocity, hit)) return *direct;
  if (!hit) {
    return kstep::internal::Infeasible<Plan>(absl::StrFormat(
        "the start flight from (%g, %g) with velocity (%g, %g) never meets the surface nor the "
        "goal",
        start.x(), start.y(), velocity.x(), velocity.y()));
  }
  const Arrival a = ArrivalOf(map, start, velocity, *hit);
  const double theta_p = map.ThetaOfLoop(hit->point.loop);
  const kstep::AngleWindow cone =
      kstep::ReachWindow(a.angle, kstep::MirrorAngle(hit->point.normal), theta_p);
  std::vector<Continuation> candidates, bounds;
  AddIntoGoal(map, a, cone, candidates);
  AddThroughPoints(map, start, a, cone, candidates, bounds);
  const Flight first_flight = MakeFlight(start, velocity, g, hit->time);
  std::optional<absl::StatusOr<Plan>> plan = kstep::internal::FirstUnblocked(
      std::move(candidates), std::move(bounds),
      [&](Continuation& c) { return MakeExact(map, a, c); },
      [&](const Continuation& c) { return TryContinuation(map, a, first_flight, c); });
  if (plan) return *std::move(plan);
  return kstep::internal::Infeasible<Plan>(absl::StrFormat(
      "no flight from the first contact at (%.4g, %.4g) (arriving at speed %.4g) reaches the "
      "goal within theta_max=%g° and dv_max=%g",
      a.p.x(), a.p.y(), a.speed, theta_p * 180.0 / kstep::kPi, map.params.dv_max));
}

}  // namespace foothold::kstep_gravity::internal
