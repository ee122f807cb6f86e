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
#include "core/kstep/query_steps.h"

namespace foothold::kstep::internal {
namespace {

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

Plan FinishPlan(std::vector<Vec2> points) {
  Plan plan;
  plan.feasible = true;
  plan.contacts = static_cast<int>(points.size()) - 2;
  for (size_t i = 1; i < points.size(); ++i) plan.length += (points[i] - points[i - 1]).norm();
  plan.points = std::move(points);
  return plan;
}

// Where the start ray first meets the surface, and the cone of directions it may leave in.
struct FirstContact {
  geometry::SurfacePoint point;
  Vec2 p = Vec2::Zero();
  Vec2 arrival = Vec2::Zero();  // p - start
  double prefix = 0.0;          // |p - start|
  double theta = 0.0;           // the deviation limit at p
  AngleWindow cone;
};

FirstContact ContactOf(const MapData& map, const Vec2& start, const geometry::RayHit& hit) {
  FirstContact contact;
  contact.point = hit.point;
  contact.p = hit.point.position;
  contact.arrival = contact.p - start;
  contact.prefix = contact.arrival.norm();
  contact.theta = map.ThetaOfLoop(hit.point.loop);
  contact.cone =
      ReachWindow(DirectionAngle(contact.arrival), MirrorAngle(hit.point.normal), contact.theta);
  return contact;
}

// The query's checks; the unit heading of `direction`.
absl::StatusOr<Vec2> CheckQuery(const MapData& map, const Vec2& start, const Vec2& direction) {
  if (!IsFinite(start)) return CheckStart(map.surface, start);  // the start first
  const double direction_scale = direction.cwiseAbs().maxCoeff();
  if (!IsFinite(direction) || !(direction_scale > 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "direction must be a finite non-zero vector, got (%g, %g)", direction.x(), direction.y()));
  }
  if (absl::Status status = CheckStart(map.surface, start); !status.ok()) return status;
  // Scaled first so that huge or tiny directions normalise without overflow.
  return (direction / direction_scale).normalized();
}

// The contact is discretised point j: continue on the map straight away.
std::optional<Continuation> FromContactPoint(const MapData& map, const Vec2& start, int j,
                                             int order) {
  const Vec2& xj = map.points[j].position;
  const int32_t id = map.successors.Best(
      j, ReachWindow(DirectionAngle(xj - start), map.bounce.mirror[j], map.bounce.theta[j]));
  if (id < 0) return std::nullopt;
  Continuation c;
  c.contacts = 1 + map.set.trajectories[id].k;
  c.length = (xj - start).norm() + map.cost_to_go[id];
  c.kind = Continuation::Kind::kFromContactPoint;
  c.point = j;
  c.trajectory = id;
  c.order = order;
  return c;
}

// Continuations through discretised points: exact ones (the contact is the point, or the leg
// meets the goal) into `candidates`; the others into `bounds` as lower bounds, (2 + k, length)
// of the point's best departure in any direction, made exact (the best departure inside the
// window) only while they could still beat the best exact candidate. A cheap dot-product
// filter comes before the exact angular test.
void AddThroughPoints(const MapData& map, const Vec2& start, const FirstContact& contact,
                      std::vector<Continuation>& candidates, std::vector<Continuation>& bounds) {
  const Vec2 reflected = Reflect(contact.arrival, contact.point.normal).normalized();
  const double cos_filter = std::cos(std::min(contact.theta + 1e-6, kPi));
  for (int j = 0; j < static_cast<int>(map.points.size()); ++j) {
    const Vec2 leg = map.points[j].position - contact.p;
    const double leg_length = leg.norm();
    if (leg_length <= kSamePoint) {
      if (std::optional<Continuation> c =
              FromContactPoint(map, start, j, static_cast<int>(candidates.size()))) {
        candidates.push_back(*c);
      }
      continue;
    }
    if (leg.dot(reflected) < leg_length * cos_filter) continue;
    const double leg_angle = DirectionAngle(leg);
    if (!InWindow(contact.cone, leg_angle)) continue;
    Continuation c;
    c.point = j;
    c.leg_angle = leg_angle;
    c.leg_length = leg_length;
    if (const std::optional<double> entry =
            SegmentEntryDistance(contact.p, map.points[j].position, map.params.goal)) {
      c.order = static_cast<int>(candidates.size());
      c.contacts = 1;
      c.length = contact.prefix + *entry;
      c.kind = Continuation::Kind::kIntoGoal;
      c.goal_entry = contact.p + *entry * (leg / leg_length);
      candidates.push_back(c);
      continue;
    }
    const int32_t any = map.successors.BestAnyDirection(j);
    if (any < 0) continue;
    c.contacts = 2 + map.set.trajectories[any].k;
    c.length = contact.prefix + leg_length + map.cost_to_go[any];
    c.trajectory = any;  // the bound's departure, replaced when made exact
    c.kind = Continuation::Kind::kViaPoint;
    c.order = static_cast<int>(map.points.size()) + j;
    bounds.push_back(c);
  }
}

// A bound made exact: the best departure from its point inside the window of its leg.
bool MakeExact(const MapData& map, const FirstContact& contact, Continuation& c) {
  const int32_t id = map.successors.Best(
      c.point, ReachWindow(c.leg_angle, map.bounce.mirror[c.point], map.bounce.theta[c.point]));
  if (id < 0) return false;
  c.contacts = 2 + map.set.trajectories[id].k;
  c.length = contact.prefix + c.leg_length + map.cost_to_go[id];
  c.trajectory = id;
  return true;
}

// The contacts and the goal entry of a descent of the map from `id`, appended to `points`.
absl::Status DescendToGoal(const MapData& map, int32_t id, std::vector<Vec2>& points) {
  return Descend(map, map.set.trajectories, id, [&](const Trajectory& t) -> absl::Status {
    const Vec2& from = map.points[t.from].position;
    const Vec2& to = map.points[t.to].position;
    if (t.k != 0) {
      points.push_back(to);
      return absl::OkStatus();
    }
    const std::optional<double> entry = SegmentEntryDistance(from, to, map.params.goal);
    if (!entry) return absl::InternalError("k = 0 trajectory misses the goal");
    points.push_back(from + *entry * (to - from).normalized());
    return absl::OkStatus();
  });
}

// The plan through `c`, or nullopt when its leg from the contact is blocked.
std::optional<absl::StatusOr<Plan>> TryContinuation(const MapData& map, const Vec2& start,
                                                    const FirstContact& contact,
                                                    const Continuation& c) {
  std::vector<Vec2> points = {start};
  switch (c.kind) {
    case Continuation::Kind::kIntoGoal:
      if (!map.surface.SegmentInFreeSpace(contact.p, c.goal_entry)) return std::nullopt;
      return FinishPlan({start, contact.p, c.goal_entry});
    case Continuation::Kind::kFromContactPoint:
      points.push_back(map.points[c.point].position);
      break;
    case Continuation::Kind::kViaPoint:
      if (!map.surface.SegmentInFreeSpace(contact.p, map.points[c.point].position)) {
        return std::nullopt;
      }
      points.push_back(contact.p);
      points.push_back(map.points[c.point].position);
      break;
  }
  if (absl::Status status = DescendToGoal(map, c.trajectory, points); !status.ok()) return status;
  return FinishPlan(std::move(points));
}

}  // namespace

absl::StatusOr<Plan> PlanFromMap(const MapData& map, const Vec2& start, const Vec2& direction) {
  const absl::StatusOr<Vec2> heading = CheckQuery(map, start, direction);
  if (!heading.ok()) return heading.status();
  const std::optional<geometry::RayHit> hit = map.surface.RayCast(start, *heading);
  const std::optional<double> goal_entry = RayEntryDistance(start, *heading, map.params.goal);
  if (goal_entry && (!hit || *goal_entry <= hit->distance)) {
    return FinishPlan({start, start + *goal_entry * *heading});
  }
  if (!hit) {
    return Infeasible<Plan>(absl::StrFormat(
        "the start ray from (%g, %g) along (%g, %g) never meets the surface nor the goal",
        start.x(), start.y(), heading->x(), heading->y()));
  }
  const FirstContact contact = ContactOf(map, start, *hit);
  std::vector<Continuation> candidates, bounds;
  AddIntoGoal(map, contact.point, contact.cone, contact.prefix, candidates);
  AddThroughPoints(map, start, contact, candidates, bounds);
  std::optional<absl::StatusOr<Plan>> plan = FirstUnblocked(
      std::move(candidates), std::move(bounds),
      [&](Continuation& c) { return MakeExact(map, contact, c); },
      [&](const Continuation& c) { return TryContinuation(map, start, contact, c); });
  if (plan) return *std::move(plan);
  return Infeasible<Plan>(absl::StrFormat(
      "no trajectory from the first contact at (%.4g, %.4g) reaches the goal within "
      "theta_max=%g°",
      contact.p.x(), contact.p.y(), contact.theta * 180.0 / kPi));
}

}  // namespace foothold::kstep::internal
