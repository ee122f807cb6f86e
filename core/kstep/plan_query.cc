#include "core/kstep/plan_query.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "core/kstep/angles.h"
#include "core/kstep/goal_directions.h"
#include "core/kstep/goal_disc.h"

namespace foothold::kstep::internal {
namespace {

// A first contact this close to a discretised point is taken to be that point.
constexpr double kSamePoint = 1e-10;

bool IsFinite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// One way to continue from the first contact p.
struct Continuation {
  enum class Kind { kIntoGoal, kFromContactPoint, kViaPoint };
  int contacts = 0;
  double length = 0.0;  // of the whole plan, from the start
  Kind kind = Kind::kIntoGoal;
  int point = -1;           // kFromContactPoint, kViaPoint: the discretised point
  int32_t trajectory = -1;  // map trajectory taken from `point`
  double leg_angle = 0.0;   // kViaPoint: direction and length of p -> point
  double leg_length = 0.0;
  Vec2 goal_entry = Vec2::Zero();  // kIntoGoal
  int order = 0;                   // generation order: a deterministic last tie-break

  bool operator<(const Continuation& other) const {
    return std::tie(contacts, length, order) < std::tie(other.contacts, other.length, other.order);
  }
};

// Straight from the contact into the goal (see goal_directions.h).
void AddIntoGoal(const MapData& map, const geometry::SurfacePoint& contact, const AngleWindow& cone,
                 double prefix, std::vector<Continuation>& out) {
  for (double angle : IntoGoalDirections(map.surface, contact, map.params.goal, cone)) {
    const Vec2 direction(std::cos(angle), std::sin(angle));
    const std::optional<double> entry =
        RayEntryDistance(contact.position, direction, map.params.goal);
    if (!entry) continue;  // grazing the disc, lost to rounding
    Continuation c;
    c.contacts = 1;
    c.length = prefix + *entry;
    c.kind = Continuation::Kind::kIntoGoal;
    c.goal_entry = contact.position + *entry * direction;
    c.order = static_cast<int>(out.size());
    out.push_back(c);
  }
}

// Follows best successors from `id` to the goal, appending each contact and the entry point.
absl::Status Descend(const MapData& map, int32_t id, std::vector<Vec2>& points) {
  while (true) {
    const Trajectory& t = map.set.trajectories[id];
    const Vec2& from = map.points[t.from].position;
    const Vec2& to = map.points[t.to].position;
    if (t.k == 0) {
      const std::optional<double> entry = SegmentEntryDistance(from, to, map.params.goal);
      if (!entry) return absl::InternalError("k = 0 trajectory misses the goal");
      points.push_back(from + *entry * (to - from).normalized());
      return absl::OkStatus();
    }
    points.push_back(to);
    const int32_t next = map.BestSuccessor(id);
    if (next < 0 || map.set.trajectories[next].k != t.k - 1) {
      return absl::InternalError(
          absl::StrFormat("map trajectory %d (k = %d) has no successor with k - 1", id, t.k));
    }
    id = next;
  }
}

Plan FinishPlan(std::vector<Vec2> points) {
  Plan plan;
  plan.feasible = true;
  plan.contacts = static_cast<int>(points.size()) - 2;
  for (size_t i = 1; i < points.size(); ++i) plan.length += (points[i] - points[i - 1]).norm();
  plan.points = std::move(points);
  return plan;
}

Plan Infeasible(std::string reason) {
  Plan plan;
  plan.reason = std::move(reason);
  return plan;
}

}  // namespace

absl::StatusOr<Plan> PlanFromMap(const MapData& map, const Vec2& start, const Vec2& direction) {
  if (!IsFinite(start)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("start must be finite, got (%g, %g)", start.x(), start.y()));
  }
  const double direction_scale = direction.cwiseAbs().maxCoeff();
  if (!IsFinite(direction) || !(direction_scale > 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "direction must be a finite non-zero vector, got (%g, %g)", direction.x(), direction.y()));
  }
  if (!map.surface.InFreeSpace(start)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "start (%g, %g) is not in free space: it is inside an obstacle or on the surface",
        start.x(), start.y()));
  }
  // Scaled first so that huge or tiny directions normalise without overflow.
  const Vec2 heading = (direction / direction_scale).normalized();
  const Goal& goal = map.params.goal;

  const std::optional<geometry::RayHit> hit = map.surface.RayCast(start, heading);
  const std::optional<double> goal_entry = RayEntryDistance(start, heading, goal);
  if (goal_entry && (!hit || *goal_entry <= hit->distance)) {
    return FinishPlan({start, start + *goal_entry * heading});
  }
  if (!hit) {
    return Infeasible(absl::StrFormat(
        "the start ray from (%g, %g) along (%g, %g) never meets the surface nor the goal",
        start.x(), start.y(), heading.x(), heading.y()));
  }

  const Vec2 p = hit->point.position;
  const Vec2 arrival = p - start;
  const double prefix = arrival.norm();
  const double theta_p = map.ThetaOfLoop(hit->point.loop);
  const AngleWindow cone =
      ReachWindow(DirectionAngle(arrival), MirrorAngle(hit->point.normal), theta_p);

  std::vector<Continuation> candidates;
  AddIntoGoal(map, hit->point, cone, prefix, candidates);

  // Continuations through discretised points start as lower bounds: (2 + k, length) of the
  // point's best departure in any direction. They are made exact (the best departure inside
  // the window) only while they could still beat the best exact candidate, so a query looks
  // up few windows. A cheap dot-product filter comes before the exact angular test.
  std::vector<Continuation> bounds;
  const Vec2 reflected = Reflect(arrival, hit->point.normal).normalized();
  const double cos_filter = std::cos(std::min(theta_p + 1e-6, kPi));
  for (int j = 0; j < static_cast<int>(map.points.size()); ++j) {
    const Vec2& xj = map.points[j].position;
    const Vec2 leg = xj - p;
    const double leg_length = leg.norm();
    if (leg_length <= kSamePoint) {
      // The contact is this discretised point: continue on the map straight away.
      const int32_t id = map.successors.Best(
          j, ReachWindow(DirectionAngle(xj - start), map.bounce.mirror[j], map.bounce.theta[j]));
      if (id < 0) continue;
      Continuation c;
      c.contacts = 1 + map.set.trajectories[id].k;
      c.length = (xj - start).norm() + map.cost_to_go[id];
      c.kind = Continuation::Kind::kFromContactPoint;
      c.point = j;
      c.trajectory = id;
      c.order = static_cast<int>(candidates.size());
      candidates.push_back(c);
      continue;
    }
    if (leg.dot(reflected) < leg_length * cos_filter) continue;
    const double leg_angle = DirectionAngle(leg);
    if (!InWindow(cone, leg_angle)) continue;
    Continuation c;
    c.point = j;
    c.leg_angle = leg_angle;
    c.leg_length = leg_length;
    if (const std::optional<double> entry = SegmentEntryDistance(p, xj, goal)) {
      c.order = static_cast<int>(candidates.size());
      c.contacts = 1;
      c.length = prefix + *entry;
      c.kind = Continuation::Kind::kIntoGoal;
      c.goal_entry = p + *entry * (leg / leg_length);
      candidates.push_back(c);
      continue;
    }
    const int32_t any = map.successors.BestAnyDirection(j);
    if (any < 0) continue;
    c.contacts = 2 + map.set.trajectories[any].k;
    c.length = prefix + leg_length + map.cost_to_go[any];
    c.trajectory = any;  // the bound's departure, replaced when made exact
    c.kind = Continuation::Kind::kViaPoint;
    c.order = static_cast<int>(map.points.size()) + j;
    bounds.push_back(c);
  }

  // Best first; the first whose leg from p is free wins. `candidates` is a min-heap of exact
  // continuations, refilled from `bounds` while a bound could beat its top: every bound left
  // is then no better than the top, so the top is the true minimum.
  auto worse = [](const Continuation& a, const Continuation& b) { return b < a; };
  std::make_heap(candidates.begin(), candidates.end(), worse);
  std::sort(bounds.begin(), bounds.end());
  size_t next_bound = 0;
  while (true) {
    while (next_bound < bounds.size() &&
           (candidates.empty() || bounds[next_bound] < candidates.front())) {
      Continuation c = bounds[next_bound++];
      const int32_t id = map.successors.Best(
          c.point, ReachWindow(c.leg_angle, map.bounce.mirror[c.point], map.bounce.theta[c.point]));
      if (id < 0) continue;
      c.contacts = 2 + map.set.trajectories[id].k;
      c.length = prefix + c.leg_length + map.cost_to_go[id];
      c.trajectory = id;
      candidates.push_back(c);
      std::push_heap(candidates.begin(), candidates.end(), worse);
    }
    if (candidates.empty()) break;
    std::pop_heap(candidates.begin(), candidates.end(), worse);
    const Continuation c = candidates.back();
    candidates.pop_back();
    std::vector<Vec2> points = {start};
    switch (c.kind) {
      case Continuation::Kind::kIntoGoal:
        if (!map.surface.SegmentInFreeSpace(p, c.goal_entry)) continue;
        return FinishPlan({start, p, c.goal_entry});
      case Continuation::Kind::kFromContactPoint:
        points.push_back(map.points[c.point].position);
        break;
      case Continuation::Kind::kViaPoint:
        if (!map.surface.SegmentInFreeSpace(p, map.points[c.point].position)) continue;
        points.push_back(p);
        points.push_back(map.points[c.point].position);
        break;
    }
    if (absl::Status status = Descend(map, c.trajectory, points); !status.ok()) return status;
    return FinishPlan(std::move(points));
  }
  return Infeasible(absl::StrFormat(
      "no trajectory from the first contact at (%.4g, %.4g) reaches the goal within "
      "theta_max=%g°",
      p.x(), p.y(), theta_p * 180.0 / kPi));
}

}  // namespace foothold::kstep::internal
