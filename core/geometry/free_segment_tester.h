// Many Surface::SegmentInFreeSpace queries against one surface, answered the same, quickly.
//
// The surface's own test measures the segment against every edge of every loop. Here a
// uniform grid over the edges and circles yields only those near the segment, and each of
// those is settled by a cheap certificate (four cross products, no square root) whenever
// rounding cannot change the outcome; otherwise, and only then, the same primitive the
// surface uses (SegmentSegmentDistance, SegmentCircleDistance) decides. The midpoint side
// test counts crossings only over the edges of the grid row the midpoint lies in, with the
// surface's own per-edge term (EdgeCrossesRayRight).
//
// Same answer as Surface::SegmentInFreeSpace, with one exception in principle: a primitive
// farther than margin() from the segment is taken as not touching it, where the surface's
// test could, on a segment collinear to rounding with a distant edge's line, read rounding
// noise as a crossing. Tests compare both on every pair of the test surfaces.
#ifndef FOOTHOLD_CORE_GEOMETRY_FREE_SEGMENT_TESTER_H_
#define FOOTHOLD_CORE_GEOMETRY_FREE_SEGMENT_TESTER_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry/surface.h"

namespace foothold::geometry {

class FreeSegmentTester {
 public:
  // `surface` must outlive the tester. Immutable afterwards: Free() is safe from many threads.
  explicit FreeSegmentTester(const Surface& surface);

  // Surface::SegmentInFreeSpace(a, b).
  bool Free(const Vec2& a, const Vec2& b) const;

  // Primitives farther than this from a segment are not looked at.
  double margin() const { return margin_; }
  int grid_columns() const { return nx_; }
  int grid_rows() const { return ny_; }

 private:
  struct Box {
    double lo_x, lo_y, hi_x, hi_y;
    bool Overlaps(const Box& o) const {
      return lo_x <= o.hi_x && o.lo_x <= hi_x && lo_y <= o.hi_y && o.lo_y <= hi_y;
    }
  };
  struct Edge {
    Vec2 p, q, along;  // along = q - p
    double length;
    Box box;  // grown by margin_
  };
  struct Circle {
    Vec2 center;
    double radius;
    Box box;  // grown by margin_
    int loop;
    bool free_inside;
  };
  // An edge as PointInPolygon sees it: `later` is the vertex after `earlier` in loop order.
  struct RowEdge {
    Vec2 later, earlier;
    int loop;
  };
  enum class Touch { kNo, kYes, kUnsure };

  void SizeGrid(const Box& bounds, int primitives);
  void FillCells();
  void FillRows();
  int Column(double x) const {
    const double c = std::floor((x - x0_) * inv_hx_);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(nx_ - 1)));
  }
  int Row(double y) const {
    const double r = std::floor((y - y0_) * inv_hy_);
    return static_cast<int>(std::clamp(r, 0.0, static_cast<double>(ny_ - 1)));
  }
  // Cells the segment (a, b) passes through, widened by a little more than rounding.
  template <typename Visit>
  bool AnyCell(const Vec2& a, const Vec2& b, Visit visit) const;
  // `length` at least |b - a| (the certificates only need an upper bound).
  bool TouchesAnyLoop(const Vec2& a, const Vec2& b, double length) const;
  bool TouchesInCell(int cell, const Vec2& a, const Vec2& b, const Vec2& d, double length,
                     const Box& box) const;
  Touch EdgeTouch(const Edge& e, const Vec2& a, const Vec2& b, const Vec2& d, double length,
                  const Box& box) const;
  bool EndOnEdge(const Edge& e, const Vec2& x, double cross) const;
  Touch CircleTouch(const Circle& c, const Vec2& a, const Vec2& b, const Vec2& d, double length,
                    const Box& box) const;
  bool MidpointFree(const Vec2& mid) const;
  bool OnFreeSideOfCircle(const Circle& c, const Vec2& p) const;

  const Surface& surface_;
  std::vector<Edge> edges_;
  std::vector<Circle> circles_;
  std::vector<int> profile_loops_;  // side tested by the surface itself
  std::vector<char> free_inside_;   // per loop
  int num_free_inside_polygons_ = 0;
  // Rounding allowances: scale_ bounds every coordinate's magnitude.
  double scale_ = 1.0;
  double margin_ = 0.0;
  double cross_tolerance_ = 0.0;  // bound on the rounding error of a cross product
  double distance_slack_ = 0.0;   // kSegmentTouchEps plus the rounding of a distance
  // Grid: cell (c, r) covers [x0 + c hx, x0 + (c+1) hx) x [y0 + r hy, ...).
  double x0_ = 0.0, y0_ = 0.0, inv_hx_ = 1.0, inv_hy_ = 1.0, hx_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<int32_t> cell_begin_;  // size nx * ny + 1
  std::vector<int32_t> cell_items_;  // edge index, or edges_.size() + circle index
  std::vector<int32_t> row_begin_;   // size ny + 1
  std::vector<RowEdge> row_edges_;   // per row, grouped by loop
};

}  // namespace foothold::geometry

#endif  // FOOTHOLD_CORE_GEOMETRY_FREE_SEGMENT_TESTER_H_
