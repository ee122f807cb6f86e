#include "core/geometry/surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "core/geometry/primitives.h"

namespace foothold::geometry {
namespace {

// Arc-length distance within which a point counts as sitting on a polygon corner.
constexpr double kCornerEps = 1e-9;

int NumEdges(const Loop& loop) {
  const int n = static_cast<int>(loop.vertices.size());
  return loop.closed() ? n : n - 1;
}

const Vec2& EdgeEnd(const Loop& loop, int edge) {
  return loop.vertices[(edge + 1) % loop.vertices.size()];
}

Vec2 EdgeNormal(const Loop& loop, int edge) {
  return LeftOf((EdgeEnd(loop, edge) - loop.vertices[edge]).normalized());
}

// Orient a closed loop so that free space is on its left (see surface.h).
void Orient(Loop& loop) {
  if (loop.shape != LoopShape::kPolygon) return;
  const bool ccw = TwiceSignedArea(loop.vertices) > 0.0;
  if (ccw != loop.free_inside) {
    // Reverse the traversal but keep the first listed vertex as the start of the loop.
    std::reverse(loop.vertices.begin() + 1, loop.vertices.end());
  }
}

double DistanceToLoop(const Loop& loop, const Vec2& p) {
  if (loop.shape == LoopShape::kCircle) return std::abs((p - loop.center).norm() - loop.radius);
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < NumEdges(loop); ++e) {
    const Vec2& a = loop.vertices[e];
    const Vec2& b = EdgeEnd(loop, e);
    best = std::min(best, (a + ClosestParameterOnSegment(a, b, p) * (b - a) - p).norm());
  }
  return best;
}

double SegmentDistanceToLoop(const Loop& loop, const Vec2& a, const Vec2& b) {
  if (loop.shape == LoopShape::kCircle)
    return SegmentCircleDistance(a, b, loop.center, loop.radius);
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < NumEdges(loop); ++e) {
    best = std::min(best, SegmentSegmentDistance(a, b, loop.vertices[e], EdgeEnd(loop, e)));
  }
  return best;
}

}  // namespace

Surface::Surface(std::string name, std::vector<Loop> loops)
    : name_(std::move(name)), loops_(std::move(loops)) {
  loop_start_.assign(1, 0.0);
  vertex_s_.resize(loops_.size());
  for (std::size_t i = 0; i < loops_.size(); ++i) {
    Loop& loop = loops_[i];
    Orient(loop);
    double length = 0.0;
    if (loop.shape == LoopShape::kCircle) {
      length = 2.0 * std::numbers::pi * loop.radius;
    } else {
      std::vector<double>& vs = vertex_s_[i];
      vs.assign(1, 0.0);
      for (int e = 0; e < NumEdges(loop); ++e) {
        vs.push_back(vs.back() + (EdgeEnd(loop, e) - loop.vertices[e]).norm());
      }
      length = vs.back();
    }
    loop_start_.push_back(loop_start_.back() + length);
  }
}

double Surface::theta_max_rad(int loop) const {
  return loops_[loop].theta_max_deg * std::numbers::pi / 180.0;
}

SurfacePoint Surface::PointAt(double s) const {
  s = std::clamp(s, 0.0, total_length());
  int loop = static_cast<int>(std::upper_bound(loop_start_.begin(), loop_start_.end(), s) -
                              loop_start_.begin()) -
             1;
  loop = std::clamp(loop, 0, num_loops() - 1);
  return PointOnLoop(loop, s - loop_start_[loop]);
}

SurfacePoint Surface::PointOnLoop(int loop_index, double local_s) const {
  const Loop& loop = loops_[loop_index];
  const double length = loop_length(loop_index);
  if (loop.closed()) {
    local_s = std::fmod(local_s, length);
    if (local_s < 0.0) local_s += length;
  } else {
    local_s = std::clamp(local_s, 0.0, length);
  }

  SurfacePoint out;
  out.loop = loop_index;
  out.s = loop_start_[loop_index] + local_s;

  if (loop.shape == LoopShape::kCircle) {
    const double theta = local_s / loop.radius;
    const double c = std::cos(theta), s = std::sin(theta);
    // Counter-clockwise when the inside is free, clockwise around an obstacle.
    const double turn = loop.free_inside ? 1.0 : -1.0;
    out.position = loop.center + loop.radius * Vec2(c, turn * s);
    out.tangent = Vec2(-s, turn * c);
    out.normal = LeftOf(out.tangent);
    return out;
  }

  const std::vector<double>& vs = vertex_s_[loop_index];
  const int edges = NumEdges(loop);
  int e = static_cast<int>(std::upper_bound(vs.begin(), vs.end(), local_s) - vs.begin()) - 1;
  e = std::clamp(e, 0, edges - 1);
  const Vec2& a = loop.vertices[e];
  const Vec2& b = EdgeEnd(loop, e);
  const double u = std::clamp((local_s - vs[e]) / (vs[e + 1] - vs[e]), 0.0, 1.0);
  out.position = a + u * (b - a);
  out.normal = EdgeNormal(loop, e);

  // At a corner the normal is the normalised sum of the two edge normals.
  const bool at_start = local_s - vs[e] < kCornerEps && (loop.closed() || e > 0);
  const bool at_end = vs[e + 1] - local_s < kCornerEps && (loop.closed() || e + 1 < edges);
  if (at_start) {
    out.position = a;
    out.normal = (out.normal + EdgeNormal(loop, (e + edges - 1) % edges)).normalized();
  } else if (at_end) {
    out.position = b;
    out.normal = (out.normal + EdgeNormal(loop, (e + 1) % edges)).normalized();
  }
  out.tangent = Vec2(out.normal.y(), -out.normal.x());
  return out;
}

bool Surface::OnFreeSideOf(int index, const Vec2& p) const {
  const Loop& loop = loops_[index];
  switch (loop.shape) {
    case LoopShape::kCircle:
      return ((p - loop.center).norm() < loop.radius) == loop.free_inside;
    case LoopShape::kPolygon:
      return PointInPolygon(loop.vertices, p) == loop.free_inside;
    case LoopShape::kProfile:
      break;
  }
  // Open profile: the side of the closest point's normal. In 2-D the corner normal (the
  // bisector) classifies correctly even when the closest point is a vertex.
  double distance = 0.0;
  const SurfacePoint closest = ClosestOnLoop(index, p, &distance);
  return (p - closest.position).dot(closest.normal) > 0.0;
}

SurfacePoint Surface::ClosestOnLoop(int index, const Vec2& p, double* distance) const {
  const Loop& loop = loops_[index];
  if (loop.shape == LoopShape::kCircle) {
    const Vec2 w = p - loop.center;
    *distance = std::abs(w.norm() - loop.radius);
    double theta = std::atan2(loop.free_inside ? w.y() : -w.y(), w.x());
    if (theta < 0.0) theta += 2.0 * std::numbers::pi;
    return PointOnLoop(index, theta * loop.radius);
  }
  double best = std::numeric_limits<double>::infinity();
  double best_local = 0.0;
  for (int e = 0; e < NumEdges(loop); ++e) {
    const Vec2& a = loop.vertices[e];
    const Vec2& b = EdgeEnd(loop, e);
    const double u = ClosestParameterOnSegment(a, b, p);
    const double d = (a + u * (b - a) - p).norm();
    if (d < best) {
      best = d;
      best_local = vertex_s_[index][e] + u * (vertex_s_[index][e + 1] - vertex_s_[index][e]);
    }
  }
  *distance = best;
  return PointOnLoop(index, best_local);
}

bool Surface::InFreeSpace(const Vec2& p, double margin) const {
  if (!p.allFinite()) return false;
  for (int i = 0; i < num_loops(); ++i) {
    if (!OnFreeSideOf(i, p)) return false;
    if (DistanceToLoop(loops_[i], p) <= margin) return false;
  }
  return true;
}

double Surface::SignedDistance(const Vec2& p) const {
  double nearest = std::numeric_limits<double>::infinity();
  bool free = true;
  for (int i = 0; i < num_loops(); ++i) {
    nearest = std::min(nearest, DistanceToLoop(loops_[i], p));
    free = free && OnFreeSideOf(i, p);
  }
  return free ? nearest : -nearest;
}

SurfacePoint Surface::ClosestPoint(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  SurfacePoint closest;
  for (int i = 0; i < num_loops(); ++i) {
    double d = 0.0;
    SurfacePoint candidate = ClosestOnLoop(i, p, &d);
    if (d < best) {
      best = d;
      closest = candidate;
    }
  }
  return closest;
}

bool Surface::TrimSegment(const Vec2& a, const Vec2& b, Vec2* inner_a, Vec2* inner_b,
                          double* length) {
  if (!a.allFinite() || !b.allFinite()) return false;
  const double full = (b - a).norm();
  if (full <= 2.0 * kSegmentEndTrim) return false;
  const Vec2 step = (b - a) * (kSegmentEndTrim / full);
  *inner_a = a + step;
  *inner_b = b - step;
  if (length != nullptr) *length = full;
  return true;
}

bool Surface::SegmentInFreeSpace(const Vec2& a, const Vec2& b) const {
  Vec2 inner_a, inner_b;
  if (!TrimSegment(a, b, &inner_a, &inner_b)) return false;
  for (const Loop& loop : loops_) {
    if (SegmentDistanceToLoop(loop, inner_a, inner_b) <= kSegmentTouchEps) return false;
  }
  // The open segment meets no loop, so it lies wholly on one side of each: test its midpoint.
  const Vec2 mid = 0.5 * (a + b);
  for (int i = 0; i < num_loops(); ++i) {
    if (!OnFreeSideOf(i, mid)) return false;
  }
  return true;
}

std::optional<RayHit> Surface::RayCast(const Vec2& origin, const Vec2& direction,
                                       double min_distance) const {
  const double norm = direction.norm();
  if (!origin.allFinite() || !direction.allFinite() || norm == 0.0) return std::nullopt;
  const Vec2 dir = direction / norm;
  double best = std::numeric_limits<double>::infinity();
  int best_loop = -1;
  double best_local = 0.0;
  for (int i = 0; i < num_loops(); ++i) {
    const Loop& loop = loops_[i];
    if (loop.shape == LoopShape::kCircle) {
      if (auto t = RayHitsCircle(origin, dir, loop.center, loop.radius, min_distance);
          t && *t < best) {
        best = *t;
        best_loop = i;
        const Vec2 w = origin + *t * dir - loop.center;
        double theta = std::atan2(loop.free_inside ? w.y() : -w.y(), w.x());
        if (theta < 0.0) theta += 2.0 * std::numbers::pi;
        best_local = theta * loop.radius;
      }
      continue;
    }
    for (int e = 0; e < NumEdges(loop); ++e) {
      const Vec2& a = loop.vertices[e];
      const Vec2& b = EdgeEnd(loop, e);
      if (auto t = RayHitsSegment(origin, dir, a, b, min_distance); t && *t < best) {
        best = *t;
        best_loop = i;
        const double u = ClosestParameterOnSegment(a, b, origin + *t * dir);
        best_local = vertex_s_[i][e] + u * (vertex_s_[i][e + 1] - vertex_s_[i][e]);
      }
    }
  }
  if (best_loop < 0) return std::nullopt;
  RayHit hit;
  hit.distance = best;
  hit.point = PointOnLoop(best_loop, best_local);
  hit.point.position = origin + best * dir;
  return hit;
}

}  // namespace foothold::geometry
