#include "core/geometry/primitives.h"

#include <algorithm>
#include <cmath>

namespace foothold::geometry {

double TwiceSignedArea(const std::vector<Vec2>& polygon) {
  double area = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    area += Cross(polygon[i], polygon[(i + 1) % n]);
  }
  return area;
}

double ClosestParameterOnSegment(const Vec2& p, const Vec2& q, const Vec2& x) {
  const Vec2 d = q - p;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return 0.0;
  return std::clamp((x - p).dot(d) / len2, 0.0, 1.0);
}

namespace {

double PointSegmentDistance(const Vec2& x, const Vec2& p, const Vec2& q) {
  return (p + ClosestParameterOnSegment(p, q, x) * (q - p) - x).norm();
}

// Orientation sign of c relative to the line through a and b.
int Orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = Cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}

}  // namespace

double SegmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& q) {
  // Proper crossing: the endpoints of each segment lie strictly on both sides of the other.
  const int o1 = Orientation(a, b, p), o2 = Orientation(a, b, q);
  const int o3 = Orientation(p, q, a), o4 = Orientation(p, q, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return 0.0;
  // Otherwise the closest pair involves an endpoint (distance is convex along each segment).
  return std::min({PointSegmentDistance(a, p, q), PointSegmentDistance(b, p, q),
                   PointSegmentDistance(p, a, b), PointSegmentDistance(q, a, b)});
}

double SegmentCircleDistance(const Vec2& a, const Vec2& b, const Vec2& c, double r) {
  // |x - c| over the segment spans [nearest, farthest]; the curve is met iff r is in that span.
  const double nearest = PointSegmentDistance(c, a, b);
  const double farthest = std::max((a - c).norm(), (b - c).norm());
  if (nearest <= r && r <= farthest) return 0.0;
  return std::min(std::abs(nearest - r), std::abs(farthest - r));
}

std::optional<double> RayHitsSegment(const Vec2& origin, const Vec2& dir, const Vec2& p,
                                     const Vec2& q, double t_min) {
  const Vec2 e = q - p;
  const double denom = Cross(dir, e);
  if (denom == 0.0) return std::nullopt;
  const Vec2 w = p - origin;
  const double t = Cross(w, e) / denom;
  const double u = Cross(w, dir) / denom;
  if (t <= t_min || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

std::optional<double> RayHitsCircle(const Vec2& origin, const Vec2& dir, const Vec2& c, double r,
                                    double t_min) {
  // |origin + t dir - c|^2 = r^2 with |dir| = 1: t^2 + 2 b t + k = 0.
  const Vec2 w = origin - c;
  const double b = w.dot(dir);
  const double k = w.squaredNorm() - r * r;
  const double disc = b * b - k;
  if (disc < 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  // Stable pair of roots.
  const double t1 = -b - root, t2 = -b + root;
  if (t1 > t_min) return t1;
  if (t2 > t_min) return t2;
  return std::nullopt;
}

bool PointInPolygon(const std::vector<Vec2>& polygon, const Vec2& x) {
  bool inside = false;
  for (std::size_t i = 0, n = polygon.size(), j = n - 1; i < n; j = i++) {
    if (EdgeCrossesRayRight(polygon[i], polygon[j], x)) inside = !inside;
  }
  return inside;
}

}  // namespace foothold::geometry
