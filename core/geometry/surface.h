// A contact surface: the boundary of free space, as a set of planar curves ("loops").
//
// Conventions (shared by both planners):
//  * Every loop is traversed so that free space lies on its LEFT. The unit normal at a point is
//    the tangent turned +90 degrees, so it always points into free space. A room whose inside is
//    free therefore runs counter-clockwise and an obstacle runs clockwise (the thesis's
//    "negatively oriented for the obstacles"), whatever vertex order the input used.
//  * Arc length s is global: loop 0 occupies [0, L0), loop 1 [L0, L0 + L1), and so on, in input
//    order. A polygon loop starts at its first listed vertex, a circle at centre + (r, 0), an
//    open profile at its first point.
//  * At a polygon corner the normal is the normalised sum of the two edge normals.
#ifndef FOOTHOLD_CORE_GEOMETRY_SURFACE_H_
#define FOOTHOLD_CORE_GEOMETRY_SURFACE_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace foothold::geometry {

using Vec2 = Eigen::Vector2d;

enum class LoopShape { kPolygon, kCircle, kProfile };

// One curve of the surface, already validated and oriented (free space on the left).
struct Loop {
  LoopShape shape = LoopShape::kPolygon;
  // kPolygon: the corners, in traversal order (the closing edge back to vertices[0] is implied).
  // kProfile: the polyline, in traversal order (open; free space on the left).
  std::vector<Vec2> vertices;
  // kCircle only.
  Vec2 center = Vec2::Zero();
  double radius = 0.0;
  // Closed loops: true if free space is the inside of the loop (a room), false if it is the
  // outside (an obstacle). Profiles: unused.
  bool free_inside = true;
  // Per-loop physics; the surface defaults are copied in when the input gave none.
  double friction = 0.0;
  double theta_max_deg = 0.0;  // degrees, as written in the surface file (kept exact for hashing)

  bool closed() const { return shape != LoopShape::kProfile; }
};

// A point on the surface with everything a planner needs about it.
struct SurfacePoint {
  Vec2 position = Vec2::Zero();
  Vec2 tangent = Vec2::UnitX();  // direction of increasing s
  Vec2 normal = Vec2::UnitY();   // into free space
  double s = 0.0;                // global arc length
  int loop = 0;
};

struct RayHit {
  double distance = 0.0;  // along the unit ray direction
  SurfacePoint point;
};

class Surface {
 public:
  // Build from loops that the caller has already validated (ParseSurfaceJson and
  // MakeSurface do that); orientation is fixed here.
  Surface(std::string name, std::vector<Loop> loops);

  const std::string& name() const { return name_; }
  const std::vector<Loop>& loops() const { return loops_; }
  int num_loops() const { return static_cast<int>(loops_.size()); }

  double total_length() const { return loop_start_.back(); }
  double loop_length(int loop) const { return loop_start_[loop + 1] - loop_start_[loop]; }
  double loop_start(int loop) const { return loop_start_[loop]; }

  // Point at global arc length s, in [0, total_length()). s of a closed loop wraps within the
  // loop it falls in; s outside [0, total_length()) is clamped.
  SurfacePoint PointAt(double s) const;
  // Point at arc length `local_s` from the start of `loop` (wraps for closed loops, clamped
  // for profiles).
  SurfacePoint PointOnLoop(int loop, double local_s) const;

  // True if p lies strictly in free space (farther than `margin` from every loop).
  bool InFreeSpace(const Vec2& p, double margin = 1e-9) const;
  // Whether p is on the free side of one loop, ignoring the others.
  bool OnFreeSideOf(int loop, const Vec2& p) const;
  // Signed distance to the surface: positive in free space, negative inside obstacles.
  double SignedDistance(const Vec2& p) const;
  // The surface point closest to p.
  SurfacePoint ClosestPoint(const Vec2& p) const;

  // True if the open segment (a, b) lies in free space: it neither crosses nor touches any loop
  // (so a segment sliding along a wall is not free), and its midpoint is free. Endpoints may lie
  // on the surface. Precisely: TrimSegment succeeds, the trimmed segment keeps farther than
  // kSegmentTouchEps from every loop, and the midpoint of (a, b) is on the free side of each.
  bool SegmentInFreeSpace(const Vec2& a, const Vec2& b) const;
  // The part of (a, b) that SegmentInFreeSpace keeps off the loops: kSegmentEndTrim shorter at
  // each end, so that a segment may start and end on the surface. False when a or b is not
  // finite or the segment is too short to trim. `length` (optional) receives |b - a|. One
  // definition, shared with FreeSegmentTester, so both see the same bits.
  static bool TrimSegment(const Vec2& a, const Vec2& b, Vec2* inner_a, Vec2* inner_b,
                          double* length = nullptr);
  static constexpr double kSegmentEndTrim = 1e-6;
  static constexpr double kSegmentTouchEps = 1e-9;

  // First intersection of the ray origin + t * direction, t > min_distance, with the surface.
  // `direction` need not be unit; the returned distance is in units of |direction| = 1.
  std::optional<RayHit> RayCast(const Vec2& origin, const Vec2& direction,
                                double min_distance = 1e-9) const;

  // Friction and deviation limit of the loop a point lies on.
  double friction(int loop) const { return loops_[loop].friction; }
  double theta_max_rad(int loop) const;

 private:
  // Closest point of one loop to p, and its distance.
  SurfacePoint ClosestOnLoop(int loop, const Vec2& p, double* distance) const;

  std::string name_;
  std::vector<Loop> loops_;
  std::vector<double> loop_start_;  // size num_loops + 1: cumulative arc length
  // Polygon/profile: cumulative arc length at each vertex within the loop (size = edges + 1).
  std::vector<std::vector<double>> vertex_s_;
};

}  // namespace foothold::geometry

#endif  // FOOTHOLD_CORE_GEOMETRY_SURFACE_H_
