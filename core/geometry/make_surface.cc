// Validation of loops into a Surface: every check that makes the planners' geometry sound.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include "absl/strings/str_cat.h"
#include "core/geometry/primitives.h"
#include "core/geometry/surface_json.h"
#include "text/quote.h"

namespace foothold::geometry {
namespace {

constexpr int kMaxLoops = 1000;
// Over all loops. The simplicity checks are quadratic in it: 20 000 vertices took 16 s (one
// surfaces-add RPC), 4 000 take under a second.
constexpr int kMaxVertices = 4000;
constexpr double kMaxCoordinate = 1e6;  // metres; beyond this doubles lose the precision we need
constexpr double kMinFeature = 1e-6;    // shortest edge, smallest radius, narrowest gap
constexpr double kMaxFriction = 10.0;   // a Coulomb coefficient; rubber on rubber is about 1-2

std::string Where(int i) { return absl::StrCat("loops[", i, "]"); }

const char* ShapeName(LoopShape shape) {
  switch (shape) {
    case LoopShape::kPolygon:
      return "polygon";
    case LoopShape::kCircle:
      return "circle";
    case LoopShape::kProfile:
      return "profile";
  }
  return "loop";
}

int EdgeCount(const Loop& loop) {
  const int n = static_cast<int>(loop.vertices.size());
  return loop.closed() ? n : n - 1;
}
Vec2 EdgeA(const Loop& loop, int e) { return loop.vertices[e]; }
Vec2 EdgeB(const Loop& loop, int e) { return loop.vertices[(e + 1) % loop.vertices.size()]; }

absl::Status CheckPoint(const Vec2& p, const std::string& where) {
  if (!p.allFinite()) return absl::InvalidArgumentError(absl::StrCat(where, " is not finite"));
  if (p.cwiseAbs().maxCoeff() > kMaxCoordinate) {
    return absl::InvalidArgumentError(
        absl::StrCat(where, " is farther than ", kMaxCoordinate, " m from the origin"));
  }
  return absl::OkStatus();
}

// A polyline (closed polygon or open profile) must be simple: no zero-length edge, no edge
// folding back onto its neighbour, no two other edges touching.
absl::Status CheckPolyline(const Loop& loop, const std::string& where) {
  const int n = static_cast<int>(loop.vertices.size());
  const int min_points = loop.closed() ? 3 : 2;
  if (n < min_points) {
    return absl::InvalidArgumentError(absl::StrCat(
        where, ".", ShapeName(loop.shape), " needs at least ", min_points, " points, got ", n));
  }
  for (int i = 0; i < n; ++i) {
    absl::Status s =
        CheckPoint(loop.vertices[i], absl::StrCat(where, ".", ShapeName(loop.shape), "[", i, "]"));
    if (!s.ok()) return s;
  }
  const int edges = EdgeCount(loop);
  for (int e = 0; e < edges; ++e) {
    if ((EdgeB(loop, e) - EdgeA(loop, e)).norm() < kMinFeature) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, " is degenerate: edge ", e, " has zero length (repeated point)"));
    }
  }
  for (int e = 0; e < edges; ++e) {
    for (int f = e + 1; f < edges; ++f) {
      const bool adjacent = f == e + 1 || (loop.closed() && e == 0 && f == edges - 1);
      if (adjacent) {
        // Neighbours share a vertex; they are wrong only if one folds back along the other.
        const bool e_then_f = f == e + 1;
        const Vec2 shared = e_then_f ? EdgeB(loop, e) : EdgeA(loop, e);
        const Vec2 u = ((e_then_f ? EdgeA(loop, e) : EdgeB(loop, e)) - shared).normalized();
        const Vec2 v = ((e_then_f ? EdgeB(loop, f) : EdgeA(loop, f)) - shared).normalized();
        if (std::abs(Cross(u, v)) < 1e-12 && u.dot(v) > 0.0) {
          return absl::InvalidArgumentError(absl::StrCat(where, " is self-intersecting: edges ", e,
                                                         " and ", f, " fold back onto each other"));
        }
        continue;
      }
      if (SegmentSegmentDistance(EdgeA(loop, e), EdgeB(loop, e), EdgeA(loop, f), EdgeB(loop, f)) <
          kMinFeature) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, " is self-intersecting: edges ", e, " and ", f, " meet"));
      }
    }
  }
  if (loop.closed() && std::abs(TwiceSignedArea(loop.vertices)) < kMinFeature * kMinFeature) {
    return absl::InvalidArgumentError(absl::StrCat(where, " is degenerate: it encloses no area"));
  }
  return absl::OkStatus();
}

absl::Status CheckLoop(const Loop& loop, int i) {
  const std::string where = Where(i);
  if (!(loop.friction >= 0.0 && loop.friction <= kMaxFriction)) {
    return absl::InvalidArgumentError(
        absl::StrCat(where, ".friction must be in [0, ", kMaxFriction, "], got ", loop.friction));
  }
  if (!std::isfinite(loop.theta_max_deg) || loop.theta_max_deg < 0.0 ||
      loop.theta_max_deg >= 90.0) {
    return absl::InvalidArgumentError(
        absl::StrCat(where, ".theta_max_deg must be in [0, 90), got ", loop.theta_max_deg));
  }
  if (loop.shape != LoopShape::kCircle) return CheckPolyline(loop, where);
  absl::Status s = CheckPoint(loop.center, absl::StrCat(where, ".circle.center"));
  if (!s.ok()) return s;
  if (!std::isfinite(loop.radius) || loop.radius < kMinFeature || loop.radius > kMaxCoordinate) {
    return absl::InvalidArgumentError(
        absl::StrCat(where, ".circle.radius must be positive and finite, got ", loop.radius));
  }
  return absl::OkStatus();
}

// Distance between two loops' curves (0 when they cross or touch).
double LoopDistance(const Loop& a, const Loop& b) {
  if (a.shape == LoopShape::kCircle && b.shape == LoopShape::kCircle) {
    const double d = (a.center - b.center).norm();
    if (d >= a.radius + b.radius) return d - a.radius - b.radius;
    if (d <= std::abs(a.radius - b.radius)) return std::abs(a.radius - b.radius) - d;
    return 0.0;
  }
  if (a.shape == LoopShape::kCircle) return LoopDistance(b, a);
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < EdgeCount(a); ++e) {
    if (b.shape == LoopShape::kCircle) {
      best = std::min(best, SegmentCircleDistance(EdgeA(a, e), EdgeB(a, e), b.center, b.radius));
      continue;
    }
    for (int f = 0; f < EdgeCount(b); ++f) {
      best = std::min(best,
                      SegmentSegmentDistance(EdgeA(a, e), EdgeB(a, e), EdgeA(b, f), EdgeB(b, f)));
    }
  }
  return best;
}

std::string SideName(const Loop& loop) {
  if (loop.shape == LoopShape::kProfile) return "below the ground profile";
  return loop.free_inside ? "outside the room" : "inside the obstacle";
}

}  // namespace

absl::StatusOr<Surface> MakeSurface(std::string name, std::vector<Loop> loops) {
  if (name.empty() || name.size() > 64 ||
      !std::all_of(name.begin(), name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '-' || c == '_' || c == '.';
      })) {
    return absl::InvalidArgumentError(absl::StrCat(
        "name must be 1-64 characters of letters, digits, '-', '_' or '.', got ", QuoteText(name)));
  }
  if (loops.empty()) return absl::InvalidArgumentError("loops must not be empty");
  if (loops.size() > kMaxLoops) {
    return absl::InvalidArgumentError(absl::StrCat("loops has ", loops.size(), " entries; at most ",
                                                   kMaxLoops, " are supported"));
  }
  std::size_t vertices = 0;
  for (const Loop& loop : loops) vertices += loop.vertices.size();
  if (vertices > kMaxVertices) {
    return absl::InvalidArgumentError(absl::StrCat(
        "the surface has ", vertices, " vertices; at most ", kMaxVertices, " are supported"));
  }
  for (int i = 0; i < static_cast<int>(loops.size()); ++i) {
    absl::Status s = CheckLoop(loops[i], i);
    if (!s.ok()) return s;
  }
  double min_gap = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(loops.size()); ++i) {
    for (int j = i + 1; j < static_cast<int>(loops.size()); ++j) {
      const double gap = LoopDistance(loops[i], loops[j]);
      if (gap < kMinFeature) {
        return absl::InvalidArgumentError(
            absl::StrCat(Where(i), " and ", Where(j), " cross or touch each other"));
      }
      min_gap = std::min(min_gap, gap);
    }
  }

  Surface surface(std::move(name), std::move(loops));
  // Free space is the set of points on the free side of every loop. It is non-empty, and every
  // loop is part of its boundary, iff just off each loop on its free side lies free space.
  const double offset = std::min(1e-7, 0.25 * min_gap);
  for (int i = 0; i < surface.num_loops(); ++i) {
    const Loop& loop = surface.loops()[i];
    const double probe_s =
        loop.shape == LoopShape::kCircle ? 0.0 : 0.5 * (EdgeB(loop, 0) - EdgeA(loop, 0)).norm();
    const SurfacePoint p = surface.PointOnLoop(i, probe_s);
    const Vec2 probe = p.position + offset * p.normal;
    for (int j = 0; j < surface.num_loops(); ++j) {
      if (j != i && !surface.OnFreeSideOf(j, probe)) {
        return absl::InvalidArgumentError(
            absl::StrCat(Where(i), " does not border the free space: it lies ",
                         SideName(surface.loops()[j]), " ", Where(j)));
      }
    }
  }
  return surface;
}

}  // namespace foothold::geometry
