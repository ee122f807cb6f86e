#include "core/kstep_gravity/flight.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "core/kstep_gravity/ballistic.h"
#include "core/kstep_gravity/polynomial.h"

namespace foothold::kstep_gravity::internal {
namespace {

using Quadratic = std::array<double, 3>;
using Quartic = std::array<double, 5>;

// Calls edge(a, b) for every straight piece of the surface.
void ForEachEdge(const geometry::Surface& surface,
                 const std::function<void(const Vec2&, const Vec2&)>& edge) {
  for (const geometry::Loop& loop : surface.loops()) {
    if (loop.shape == geometry::LoopShape::kCircle) continue;
    const size_t n = loop.vertices.size();
    const size_t edges = loop.shape == geometry::LoopShape::kPolygon ? n : n - 1;
    for (size_t i = 0; i < edges; ++i) edge(loop.vertices[i], loop.vertices[(i + 1) % n]);
  }
}

// a + b t + c t^2 for the projection of the flight relative to `point` onto `axis`.
Quadratic Projection(const Vec2& origin, const Vec2& velocity, const Vec2& gravity,
                     const Vec2& point, const Vec2& axis) {
  return {axis.dot(origin - point), axis.dot(velocity), 0.5 * axis.dot(gravity)};
}

// |x(t) - center|^2 as a quartic in t.
Quartic SquaredDistance(const Vec2& origin, const Vec2& velocity, const Vec2& gravity,
                        const Vec2& center) {
  const Vec2 e = origin - center;
  return {e.squaredNorm(), 2.0 * e.dot(velocity), velocity.squaredNorm() + e.dot(gravity),
          velocity.dot(gravity), 0.25 * gravity.squaredNorm()};
}

// A time after which the flight is outside a disc about the origin holding the whole surface.
double ExitTime(const geometry::Surface& surface, const Vec2& origin, const Vec2& velocity,
                const Vec2& gravity) {
  double reach = 0.0;
  for (const geometry::Loop& loop : surface.loops()) {
    if (loop.shape == geometry::LoopShape::kCircle) {
      reach = std::max(reach, (loop.center - origin).norm() + loop.radius);
    }
    for (const Vec2& v : loop.vertices) reach = std::max(reach, (v - origin).norm());
  }
  // |x(t) - origin| >= |g| t^2 / 2 - |u| t, beyond 2 * reach + 1 from this t on.
  const double g = gravity.norm(), u = velocity.norm(), r = 2.0 * reach + 1.0;
  return (u + std::sqrt(u * u + 2.0 * g * r)) / g;
}

// Smallest range of a quadratic over [lo, hi].
Range QuadraticRange(const Quadratic& q, double lo, double hi) {
  Range range{Evaluate(q, lo), Evaluate(q, lo)};
  Roots ts;
  ts.push_back(hi);
  if (q[2] != 0.0) {
    const double vertex = -q[1] / (2.0 * q[2]);
    if (vertex > lo && vertex < hi) ts.push_back(vertex);
  }
  for (double t : ts) {
    range.min = std::min(range.min, Evaluate(q, t));
    range.max = std::max(range.max, Evaluate(q, t));
  }
  return range;
}

// Whether the flight on [lo, hi] comes within `eps` of the edge [a, b]: inside the band
// |offset| <= eps about the edge's line, with its position along the edge in [-eps, L + eps].
bool TouchesEdge(const Vec2& origin, const Vec2& velocity, const Vec2& gravity, const Vec2& a,
                 const Vec2& b, double lo, double hi, double eps) {
  const double length = (b - a).norm();
  if (!(length > 0.0)) return false;
  const Vec2 along = (b - a) / length;
  const Quadratic offset = Projection(origin, velocity, gravity, a, geometry::LeftOf(along));
  const Quadratic position = Projection(origin, velocity, gravity, a, along);
  Roots cuts;
  cuts.push_back(lo);
  cuts.push_back(hi);
  for (double level : {eps, -eps}) {
    for (double t : QuadraticRoots(offset[0] - level, offset[1], offset[2])) {
      if (t > lo && t < hi) cuts.push_back(t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  for (int i = 0; i + 1 < cuts.size(); ++i) {
    const double t0 = cuts[i], t1 = cuts[i + 1];
    if (std::abs(Evaluate(offset, 0.5 * (t0 + t1))) > eps) continue;
    const Range r = QuadraticRange(position, t0, t1);
    if (r.max >= -eps && r.min <= length + eps) return true;
  }
  return false;
}

}  // namespace

std::optional<FlightHit> FirstContact(const geometry::Surface& surface, const Vec2& origin,
                                      const Vec2& velocity, const Vec2& gravity, double t_min) {
  if (gravity.x() == 0.0 && gravity.y() == 0.0) {
    const double speed = velocity.norm();
    const std::optional<geometry::RayHit> hit =
        surface.RayCast(origin, velocity / speed, t_min * speed);
    if (!hit) return std::nullopt;
    return FlightHit{hit->distance / speed, hit->point};
  }
  const double t_max = ExitTime(surface, origin, velocity, gravity);
  double best = t_max;
  bool found = false;
  ForEachEdge(surface, [&](const Vec2& a, const Vec2& b) {
    const double length = (b - a).norm();
    if (!(length > 0.0)) return;
    const Vec2 along = (b - a) / length;
    const Quadratic offset = Projection(origin, velocity, gravity, a, geometry::LeftOf(along));
    const Quadratic position = Projection(origin, velocity, gravity, a, along);
    const double slack = 1e-12 * (1.0 + length);
    for (double t : QuadraticRoots(offset[0], offset[1], offset[2])) {
      if (t <= t_min || t >= best) continue;
      const double s = Evaluate(position, t);
      if (s >= -slack && s <= length + slack) {
        best = t;
        found = true;
      }
    }
  });
  for (const geometry::Loop& loop : surface.loops()) {
    if (loop.shape != geometry::LoopShape::kCircle) continue;
    const Quartic f = SquaredDistance(origin, velocity, gravity, loop.center);
    const std::optional<double> t = FirstQuarticCrossing(f, loop.radius * loop.radius, t_min, best);
    if (t && *t > t_min && *t < best) {
      best = *t;
      found = true;
    }
  }
  if (!found) return std::nullopt;
  return FlightHit{best, surface.ClosestPoint(PositionAt(origin, velocity, gravity, best))};
}

bool FlightInFreeSpace(const geometry::Surface& surface, const Vec2& origin, const Vec2& velocity,
                       const Vec2& gravity, double duration) {
  const double trim = geometry::Surface::kSegmentEndTrim;
  const double eps = geometry::Surface::kSegmentTouchEps;
  const double start_speed = velocity.norm();
  const double end_speed = VelocityAt(velocity, gravity, duration).norm();
  if (!(start_speed > 0.0) || !(end_speed > 0.0)) return false;
  const double lo = trim / start_speed, hi = duration - trim / end_speed;
  if (!(hi > lo)) return false;
  bool touches = false;
  ForEachEdge(surface, [&](const Vec2& a, const Vec2& b) {
    touches = touches || TouchesEdge(origin, velocity, gravity, a, b, lo, hi, eps);
  });
  if (touches) return false;
  for (const geometry::Loop& loop : surface.loops()) {
    if (loop.shape != geometry::LoopShape::kCircle) continue;
    const Range r = QuarticRange(SquaredDistance(origin, velocity, gravity, loop.center), lo, hi);
    const double outer = loop.radius + eps, inner = std::max(0.0, loop.radius - eps);
    if (loop.free_inside ? r.max >= inner * inner : r.min <= outer * outer) return false;
  }
  const Vec2 middle = PositionAt(origin, velocity, gravity, 0.5 * duration);
  for (int loop = 0; loop < surface.num_loops(); ++loop) {
    if (surface.loops()[loop].closed() && !surface.OnFreeSideOf(loop, middle)) return false;
  }
  return true;
}

std::optional<double> GoalEntryTime(const Vec2& origin, const Vec2& velocity, const Vec2& gravity,
                                    double duration, const kstep::Goal& goal) {
  const Quartic f = SquaredDistance(origin, velocity, gravity, goal.center);
  if (f[0] <= goal.radius * goal.radius) return 0.0;  // starts inside
  return FirstQuarticCrossing(f, goal.radius * goal.radius, 0.0, duration);
}

}  // namespace foothold::kstep_gravity::internal
