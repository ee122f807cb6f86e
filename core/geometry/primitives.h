// Small planar primitives used by Surface and its validation.
#ifndef FOOTHOLD_CORE_GEOMETRY_PRIMITIVES_H_
#define FOOTHOLD_CORE_GEOMETRY_PRIMITIVES_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace foothold::geometry {

using Vec2 = Eigen::Vector2d;

// z-component of the 3-D cross product.
inline double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// The vector turned +90 degrees (to the left of the direction of travel).
inline Vec2 LeftOf(const Vec2& v) { return Vec2(-v.y(), v.x()); }

// Twice the signed area of a closed polygon (positive when counter-clockwise).
double TwiceSignedArea(const std::vector<Vec2>& polygon);

// Closest point on segment [p, q] to x, as the parameter u in [0, 1].
double ClosestParameterOnSegment(const Vec2& p, const Vec2& q, const Vec2& x);

// Distance between segments [a, b] and [p, q] (0 when they cross or touch).
double SegmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& q);

// Distance between segment [a, b] and the circle curve (centre c, radius r).
double SegmentCircleDistance(const Vec2& a, const Vec2& b, const Vec2& c, double r);

// Smallest t > t_min with origin + t * dir on segment [p, q]; dir must be unit. Rays parallel to
// the segment never hit it (a ray grazing along a wall is not a contact).
std::optional<double> RayHitsSegment(const Vec2& origin, const Vec2& dir, const Vec2& p,
                                     const Vec2& q, double t_min);
// Smallest t > t_min with origin + t * dir on the circle; dir must be unit.
std::optional<double> RayHitsCircle(const Vec2& origin, const Vec2& dir, const Vec2& c, double r,
                                    double t_min);

// Whether x is strictly inside the closed polygon (crossing-number test).
bool PointInPolygon(const std::vector<Vec2>& polygon, const Vec2& x);
// One edge's term of that test: whether edge (a, b) (a the later vertex in polygon order)
// crosses the horizontal ray from x to +infinity. (Inline for FreeSegmentTester's loop; no
// multiply-add in it, so every caller rounds it alike.)
inline bool EdgeCrossesRayRight(const Vec2& a, const Vec2& b, const Vec2& x) {
  if ((a.y() > x.y()) == (b.y() > x.y())) return false;
  const double cross_x = a.x() + (x.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
  return x.x() < cross_x;
}

}  // namespace foothold::geometry

#endif  // FOOTHOLD_CORE_GEOMETRY_PRIMITIVES_H_
