#include "core/geometry/free_segment_tester.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/primitives.h"

namespace foothold::geometry {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
// Below this many primitives one cell holds them all: walking a grid would cost more.
constexpr int kGridThreshold = 8;
constexpr int kMaxCellsPerAxis = 256;
// A segment steeper than this (|dy| > ratio |dx|) is treated as vertical when walking the
// grid, so the slope never amplifies rounding.
constexpr double kSteepRatio = 1e4;

}  // namespace

FreeSegmentTester::FreeSegmentTester(const Surface& surface) : surface_(surface) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Box bounds{kInf, kInf, -kInf, -kInf};
  auto grow = [&](const Vec2& p, double r) {
    bounds = {std::min(bounds.lo_x, p.x() - r), std::min(bounds.lo_y, p.y() - r),
              std::max(bounds.hi_x, p.x() + r), std::max(bounds.hi_y, p.y() + r)};
  };
  free_inside_.assign(surface.loops().size(), 0);
  for (int l = 0; l < surface.num_loops(); ++l) {
    const Loop& loop = surface.loops()[l];
    free_inside_[l] = loop.free_inside;
    if (loop.shape == LoopShape::kCircle) {
      circles_.push_back({loop.center, loop.radius, {}, l, loop.free_inside});
      grow(loop.center, loop.radius);
      continue;
    }
    if (loop.shape == LoopShape::kProfile) profile_loops_.push_back(l);
    if (loop.shape == LoopShape::kPolygon && loop.free_inside) ++num_free_inside_polygons_;
    const int n = static_cast<int>(loop.vertices.size());
    for (int e = 0; e < (loop.closed() ? n : n - 1); ++e) {
      const Vec2& p = loop.vertices[e];
      const Vec2& q = loop.vertices[(e + 1) % n];
      edges_.push_back({p, q, q - p, (q - p).norm(), {}});
      grow(p, 0.0);
    }
  }
  if (!(bounds.lo_x <= bounds.hi_x)) bounds = {0.0, 0.0, 0.0, 0.0};  // no loops
  scale_ = std::max({1.0, std::abs(bounds.lo_x), std::abs(bounds.lo_y), std::abs(bounds.hi_x),
                     std::abs(bounds.hi_y)});
  // Far above any rounding of coordinates this size, far below any feature worth a cell.
  margin_ = 1e-7 + 1e-9 * scale_;
  cross_tolerance_ = 64.0 * kEpsilon * scale_ * scale_;
  distance_slack_ = 1.01 * Surface::kSegmentTouchEps + 32.0 * kEpsilon * scale_;
  for (Edge& e : edges_) {
    e.box = {std::min(e.p.x(), e.q.x()) - margin_, std::min(e.p.y(), e.q.y()) - margin_,
             std::max(e.p.x(), e.q.x()) + margin_, std::max(e.p.y(), e.q.y()) + margin_};
  }
  for (Circle& c : circles_) {
    const double r = c.radius + margin_;
    c.box = {c.center.x() - r, c.center.y() - r, c.center.x() + r, c.center.y() + r};
  }
  SizeGrid(bounds, static_cast<int>(edges_.size() + circles_.size()));
  FillCells();
  FillRows();
}

void FreeSegmentTester::SizeGrid(const Box& bounds, int primitives) {
  const double width = std::max(bounds.hi_x - bounds.lo_x, 1e-3 * scale_);
  const double height = std::max(bounds.hi_y - bounds.lo_y, 1e-3 * scale_);
  if (primitives > kGridThreshold) {
    // About one cell per primitive, square cells.
    const double columns = std::sqrt(primitives * width / height);
    nx_ = std::clamp(static_cast<int>(std::lround(columns)), 1, kMaxCellsPerAxis);
    ny_ = std::clamp(static_cast<int>(std::lround(primitives / static_cast<double>(nx_))), 1,
                     kMaxCellsPerAxis);
  }
  x0_ = bounds.lo_x;
  y0_ = bounds.lo_y;
  hx_ = width / nx_;
  inv_hx_ = nx_ / width;
  inv_hy_ = ny_ / height;
}

void FreeSegmentTester::FillCells() {
  const int num_edges = static_cast<int>(edges_.size());
  std::vector<std::vector<int32_t>> cells(static_cast<size_t>(nx_) * ny_);
  auto add = [&](const Box& box, int32_t item) {
    for (int r = Row(box.lo_y); r <= Row(box.hi_y); ++r) {
      for (int c = Column(box.lo_x); c <= Column(box.hi_x); ++c) {
        cells[static_cast<size_t>(r) * nx_ + c].push_back(item);
      }
    }
  };
  // Circles first: a segment through an obstacle is then refused before the edges are tried.
  for (int c = 0; c < static_cast<int>(circles_.size()); ++c) add(circles_[c].box, num_edges + c);
  for (int e = 0; e < num_edges; ++e) add(edges_[e].box, e);
  cell_begin_.assign(1, 0);
  for (const std::vector<int32_t>& cell : cells) {
    cell_items_.insert(cell_items_.end(), cell.begin(), cell.end());
    cell_begin_.push_back(static_cast<int32_t>(cell_items_.size()));
  }
}

void FreeSegmentTester::FillRows() {
  std::vector<std::vector<RowEdge>> rows(ny_);
  for (int l = 0; l < surface_.num_loops(); ++l) {
    const Loop& loop = surface_.loops()[l];
    if (loop.shape != LoopShape::kPolygon) continue;
    const int n = static_cast<int>(loop.vertices.size());
    for (int i = 0, j = n - 1; i < n; j = i++) {
      const Vec2& later = loop.vertices[i];
      const Vec2& earlier = loop.vertices[j];
      // The edge counts for a point only if the point's y lies within the edge's y-range.
      const int first = Row(std::min(later.y(), earlier.y()) - margin_);
      const int last = Row(std::max(later.y(), earlier.y()) + margin_);
      for (int r = first; r <= last; ++r) rows[r].push_back({later, earlier, l});
    }
  }
  row_begin_.assign(1, 0);
  for (const std::vector<RowEdge>& row : rows) {  // loops were visited in order: grouped
    row_edges_.insert(row_edges_.end(), row.begin(), row.end());
    row_begin_.push_back(static_cast<int32_t>(row_edges_.size()));
  }
}

template <typename Visit>
bool FreeSegmentTester::AnyCell(const Vec2& a, const Vec2& b, Visit visit) const {
  const double slack = 0.25 * margin_;
  const double lo_x = std::min(a.x(), b.x()), hi_x = std::max(a.x(), b.x());
  const double lo_y = std::min(a.y(), b.y()), hi_y = std::max(a.y(), b.y());
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const bool steep = std::abs(dy) >= kSteepRatio * std::abs(dx);  // also a point
  const int first_column = Column(lo_x - slack), last_column = Column(hi_x + slack);
  for (int c = first_column; c <= last_column; ++c) {
    double y_lo = lo_y, y_hi = hi_y;
    if (!steep && first_column != last_column) {
      // The segment's y over this column's slab of x (clamped to the segment).
      const double x_left = std::max(lo_x, x0_ + c * hx_);
      const double x_right = std::min(hi_x, x0_ + (c + 1) * hx_);
      const double t_left = std::clamp((x_left - a.x()) / dx, 0.0, 1.0);
      const double t_right = std::clamp((x_right - a.x()) / dx, 0.0, 1.0);
      const double y_at_left = a.y() + t_left * dy, y_at_right = a.y() + t_right * dy;
      y_lo = std::max(lo_y, std::min(y_at_left, y_at_right));
      y_hi = std::min(hi_y, std::max(y_at_left, y_at_right));
    }
    for (int r = Row(y_lo - slack); r <= Row(y_hi + slack); ++r) {
      if (visit(r * nx_ + c)) return true;
    }
  }
  return false;
}

FreeSegmentTester::Touch FreeSegmentTester::EdgeTouch(const Edge& e, const Vec2& a, const Vec2& b,
                                                      const Vec2& d, double length,
                                                      const Box& box) const {
  if (!e.box.Overlaps(box)) return Touch::kNo;  // farther apart than margin_
  // Orientation of each segment's ends about the other's line (times that line's length).
  const double c1 = Cross(d, e.p - a), c2 = Cross(d, e.q - a);
  const double c3 = Cross(e.along, a - e.p), c4 = Cross(e.along, b - e.p);
  const double m1 = std::abs(c1), m2 = std::abs(c2), m3 = std::abs(c3), m4 = std::abs(c4);
  if (std::min({m1, m2, m3, m4}) <= cross_tolerance_) {
    // An end of the segment on the edge (the segment runs along it): touching for sure.
    return EndOnEdge(e, a, m3) || EndOnEdge(e, b, m4) ? Touch::kYes : Touch::kUnsure;
  }
  // Every sign is beyond rounding, so SegmentSegmentDistance sees the same crossing (0).
  if ((c1 < 0.0) != (c2 < 0.0) && (c3 < 0.0) != (c4 < 0.0)) return Touch::kYes;
  // No crossing; each end is farther from the other's line than the touch distance, so
  // every endpoint-to-segment distance it takes the minimum of is too.
  const double seg_bound = cross_tolerance_ + length * distance_slack_;
  const double edge_bound = cross_tolerance_ + e.length * distance_slack_;
  if (m1 > seg_bound && m2 > seg_bound && m3 > edge_bound && m4 > edge_bound) return Touch::kNo;
  return Touch::kUnsure;
}

bool FreeSegmentTester::EndOnEdge(const Edge& e, const Vec2& x, double cross) const {
  // Within half the touch distance of the edge's line, and projecting well inside the edge:
  // then its distance to the edge, which SegmentSegmentDistance takes a minimum over, is
  // under the touch distance whatever the rounding.
  if (!(cross + cross_tolerance_ < 0.5 * Surface::kSegmentTouchEps * e.length)) return false;
  const double along = (x - e.p).dot(e.along);
  const double length2 = e.length * e.length;
  return along > 1e-6 * length2 && along < (1.0 - 1e-6) * length2;
}

FreeSegmentTester::Touch FreeSegmentTester::CircleTouch(const Circle& c, const Vec2& a,
                                                        const Vec2& b, const Vec2& d, double length,
                                                        const Box& box) const {
  if (!c.box.Overlaps(box)) return Touch::kNo;
  // The line passes clear outside: every point of the segment is beyond r + touch distance.
  const double line = std::abs(Cross(d, c.center - a));
  if (line > cross_tolerance_ + length * (c.radius + distance_slack_)) return Touch::kNo;
  const double inner = c.radius - distance_slack_;
  const double outer = c.radius + distance_slack_;
  const double a2 = (a - c.center).squaredNorm(), b2 = (b - c.center).squaredNorm();
  // Running away from the centre from an end clearly outside (a segment leaving the curve):
  // every point is farther out than that end.
  const double toward = (c.center - a).dot(d);
  if (toward < -cross_tolerance_ && a2 > outer * outer + cross_tolerance_) return Touch::kNo;
  if (toward - d.squaredNorm() > cross_tolerance_ && b2 > outer * outer + cross_tolerance_) {
    return Touch::kNo;
  }
  // Both ends (so the whole segment) clearly inside the circle.
  const double far2 = std::max(a2, b2);
  if (inner > 0.0 && far2 + cross_tolerance_ < inner * inner) return Touch::kNo;
  // An end clearly outside and the point of the segment nearest the centre clearly inside:
  // the segment crosses the curve (SegmentCircleDistance gives 0).
  if (inner > 0.0 && far2 > outer * outer + cross_tolerance_) {
    const double u = std::clamp((c.center - a).dot(d) / (length * length), 0.0, 1.0);
    if ((a + u * d - c.center).squaredNorm() + cross_tolerance_ < inner * inner) {
      return Touch::kYes;
    }
  }
  return Touch::kUnsure;
}

bool FreeSegmentTester::TouchesInCell(int cell, const Vec2& a, const Vec2& b, const Vec2& d,
                                      double length, const Box& box) const {
  const int32_t num_edges = static_cast<int32_t>(edges_.size());
  for (int32_t x = cell_begin_[cell]; x < cell_begin_[cell + 1]; ++x) {
    const int32_t item = cell_items_[x];
    if (item < num_edges) {
      const Edge& e = edges_[item];
      const Touch touch = EdgeTouch(e, a, b, d, length, box);
      if (touch == Touch::kYes) return true;
      if (touch == Touch::kUnsure &&
          SegmentSegmentDistance(a, b, e.p, e.q) <= Surface::kSegmentTouchEps) {
        return true;
      }
    } else {
      const Circle& c = circles_[item - num_edges];
      const Touch touch = CircleTouch(c, a, b, d, length, box);
      if (touch == Touch::kYes) return true;
      if (touch == Touch::kUnsure &&
          SegmentCircleDistance(a, b, c.center, c.radius) <= Surface::kSegmentTouchEps) {
        return true;
      }
    }
  }
  return false;
}

bool FreeSegmentTester::TouchesAnyLoop(const Vec2& a, const Vec2& b, double length) const {
  const Vec2 d = b - a;
  const Box box{std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()),
                std::max(a.y(), b.y())};
  if (nx_ == 1 && ny_ == 1) return TouchesInCell(0, a, b, d, length, box);
  return AnyCell(a, b, [&](int cell) { return TouchesInCell(cell, a, b, d, length, box); });
}

bool FreeSegmentTester::OnFreeSideOfCircle(const Circle& c, const Vec2& p) const {
  // Surface::OnFreeSideOf compares |p - c| < r; away from the curve the squares decide it.
  const double d2 = (p - c.center).squaredNorm();
  const double r2 = c.radius * c.radius;
  if (d2 < r2 * (1.0 - 1e-12)) return c.free_inside;
  if (d2 > r2 * (1.0 + 1e-12)) return !c.free_inside;
  return surface_.OnFreeSideOf(c.loop, p);
}

bool FreeSegmentTester::MidpointFree(const Vec2& mid) const {
  for (const Circle& c : circles_) {
    if (!OnFreeSideOfCircle(c, mid)) return false;
  }
  for (int loop : profile_loops_) {
    if (!surface_.OnFreeSideOf(loop, mid)) return false;
  }
  // Crossing parity per polygon loop; a loop with no edge in this row has parity 0.
  const int row = Row(mid.y());
  int rooms_containing = 0;
  for (int32_t x = row_begin_[row]; x < row_begin_[row + 1];) {
    const int loop = row_edges_[x].loop;
    bool inside = false;
    for (; x < row_begin_[row + 1] && row_edges_[x].loop == loop; ++x) {
      if (EdgeCrossesRayRight(row_edges_[x].later, row_edges_[x].earlier, mid)) inside = !inside;
    }
    if (inside != static_cast<bool>(free_inside_[loop])) return false;
    rooms_containing += inside;
  }
  return rooms_containing == num_free_inside_polygons_;
}

bool FreeSegmentTester::Free(const Vec2& a, const Vec2& b) const {
  Vec2 inner_a, inner_b;
  double length = 0.0;  // of (a, b): at least the trimmed segment's
  if (!Surface::TrimSegment(a, b, &inner_a, &inner_b, &length)) return false;
  if (TouchesAnyLoop(inner_a, inner_b, length)) return false;
  return MidpointFree(0.5 * (a + b));
}

}  // namespace foothold::geometry
