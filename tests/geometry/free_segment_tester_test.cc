// FreeSegmentTester against Surface::SegmentInFreeSpace, pair by pair, on surfaces chosen to
// stress it: corners, collinear edges, grazing chords, circles inside and out, an open
// profile, and rooms with enough edges that the grid has many cells.
#include "core/geometry/free_segment_tester.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "absl/strings/str_format.h"
#include "core/geometry/surface_json.h"

namespace foothold::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

Surface Parse(const std::string& json) {
  absl::StatusOr<Surface> s = ParseSurfaceJson(json);
  EXPECT_TRUE(s.ok()) << s.status() << "\n" << json;
  return *s;
}

std::string Polygon(const std::vector<Vec2>& vertices) {
  std::string out;
  for (const Vec2& v : vertices) {
    out += absl::StrFormat("%s[%.17g,%.17g]", out.empty() ? "" : ",", v.x(), v.y());
  }
  return "[" + out + "]";
}

// A wobbly ellipse with `corners` vertices: many edges, none collinear.
std::vector<Vec2> Wobbly(int corners, Vec2 centre, double rx, double ry, double wobble) {
  std::vector<Vec2> out;
  for (int c = 0; c < corners; ++c) {
    const double a = 2 * kPi * c / corners;
    const double r = 1.0 + wobble * std::sin(7 * a) * std::cos(3 * a);
    out.push_back(centre + Vec2(rx * r * std::cos(a), ry * r * std::sin(a)));
  }
  return out;
}

std::vector<std::pair<std::string, Surface>> Surfaces() {
  std::vector<std::pair<std::string, Surface>> out;
  out.emplace_back("thesis room", Parse(R"({"name": "thesis", "loops": [
      {"polygon": [[0,0],[10,0],[10,5],[0,5]], "free": "inside"},
      {"circle": {"center": [5,2.5], "radius": 1.5}, "free": "outside"}]})"));
  out.emplace_back("l-room", Parse(R"({"name": "l", "loops": [
      {"polygon": [[0,0],[0,6],[4,6],[4,3],[8,3],[8,0]], "free": "inside"},
      {"polygon": [[1.5,1],[3,1.2],[2.1,2.4]], "free": "outside"}]})"));
  // Bumps on the floor: bottom edges on one line, separated by the bumps.
  out.emplace_back("comb", Parse(R"({"name": "comb", "loops": [
      {"polygon": [[0,0],[3,0],[3,1],[4,1],[4,0],[5,0],[5,1],[6,1],[6,0],[9,0],[9,4],[0,4]],
       "free": "inside"},
      {"polygon": [[1,2],[2,2],[2,3],[1,3]], "free": "outside"},
      {"polygon": [[7,2],[8,2],[8,3],[7,3]], "free": "outside"}]})"));
  out.emplace_back("round room", Parse(R"({"name": "round", "loops": [
      {"circle": {"center": [0,0], "radius": 4}, "free": "inside"},
      {"polygon": [[-1,-1],[1,-1],[0,1.5]], "free": "outside"},
      {"circle": {"center": [2,1], "radius": 0.5}, "free": "outside"}]})"));
  out.emplace_back("ground and box", Parse(R"({"name": "ground", "loops": [
      {"profile": [[-6,0],[-1,0],[0,0.5],[6,0.5]]},
      {"polygon": [[-3,2],[-1,2],[-1,3],[-3,3]], "free": "outside"}]})"));
  out.emplace_back("many edges",
                   Parse(R"({"name": "many", "loops": [{"polygon": )" +
                         Polygon(Wobbly(180, Vec2(0.3, -0.2), 9.0, 5.0, 0.08)) +
                         R"(, "free": "inside"}, {"polygon": )" +
                         Polygon(Wobbly(40, Vec2(-3.0, 0.5), 1.2, 1.0, 0.15)) +
                         R"(, "free": "outside"}, {"polygon": )" +
                         Polygon(Wobbly(25, Vec2(3.5, -1.0), 0.8, 1.4, 0.1)) +
                         R"(, "free": "outside"}, {"circle": {"center": [0.5, 2.5], "radius": 0.7},
                           "free": "outside"}]})"));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int room = 0; room < 4; ++room) {
    std::vector<Vec2> outer;
    const int corners = 5 + static_cast<int>(unit(rng) * 12);
    for (int c = 0; c < corners; ++c) {
      const double a = 2 * kPi * (c + 0.4 * unit(rng)) / corners;
      outer.push_back((3.0 + 2.5 * unit(rng)) * Vec2(std::cos(a), std::sin(a)));
    }
    std::vector<Vec2> obstacle;
    for (int c = 0; c < 3; ++c) {
      const double a = 2 * kPi * (c + 0.2 * unit(rng)) / 3;
      obstacle.push_back(Vec2(0.3, -0.2) +
                         (0.5 + 0.5 * unit(rng)) * Vec2(std::cos(a), std::sin(a)));
    }
    out.emplace_back("random room " + std::to_string(room),
                     Parse(R"({"name": "random", "loops": [{"polygon": )" + Polygon(outer) +
                           R"(, "free": "inside"}, {"polygon": )" + Polygon(obstacle) +
                           R"(, "free": "outside"}]})"));
  }
  return out;
}

// Points on every loop (vertices, and evenly spaced like a discretisation) and a few anywhere
// in the bounding box.
std::vector<Vec2> TestPoints(const Surface& surface, int per_loop, uint32_t seed) {
  std::vector<Vec2> points;
  Vec2 lo(1e9, 1e9), hi(-1e9, -1e9);
  for (int l = 0; l < surface.num_loops(); ++l) {
    const Loop& loop = surface.loops()[l];
    // Vertices exactly (about 30 of a long loop's, to keep the pair count down).
    const size_t stride = 1 + loop.vertices.size() / 30;
    for (size_t v = 0; v < loop.vertices.size(); v += stride) points.push_back(loop.vertices[v]);
    for (int m = 0; m < per_loop; ++m) {
      const Vec2 p = surface.PointOnLoop(l, m * surface.loop_length(l) / per_loop).position;
      points.push_back(p);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(lo.x() - 0.5, hi.x() + 0.5),
      y(lo.y() - 0.5, hi.y() + 0.5);
  for (int r = 0; r < per_loop / 2; ++r) points.emplace_back(x(rng), y(rng));
  return points;
}

TEST(FreeSegmentTester, AgreesWithTheSurfaceOnEveryPair) {
  for (const auto& [name, surface] : Surfaces()) {
    SCOPED_TRACE(name);
    const FreeSegmentTester tester(surface);
    for (int per_loop : {23, 61}) {
      const std::vector<Vec2> points = TestPoints(surface, per_loop, 11 + per_loop);
      int free = 0, blocked = 0;
      for (size_t i = 0; i < points.size(); ++i) {
        for (size_t j = 0; j < points.size(); ++j) {
          const bool expected = surface.SegmentInFreeSpace(points[i], points[j]);
          ASSERT_EQ(tester.Free(points[i], points[j]), expected)
              << "(" << points[i].transpose() << ") -> (" << points[j].transpose() << ")";
          (expected ? free : blocked) += 1;
        }
      }
      EXPECT_GT(free, 100);
      EXPECT_GT(blocked, 100);
    }
  }
}

TEST(FreeSegmentTester, ManyEdgesGetAGridAFewGetOneCell) {
  for (const auto& [name, surface] : Surfaces()) {
    const FreeSegmentTester tester(surface);
    if (name == "many edges") {
      EXPECT_GT(tester.grid_columns() * tester.grid_rows(), 100) << name;
    } else if (name == "thesis room") {
      EXPECT_EQ(tester.grid_columns() * tester.grid_rows(), 1) << name;
    }
  }
}

TEST(FreeSegmentTester, GrazingAndDegenerateSegments) {
  const Surface room = Surfaces()[0].second;
  const FreeSegmentTester tester(room);
  const std::vector<std::pair<Vec2, Vec2>> cases = {
      {Vec2(1, 1.0), Vec2(9, 1.0)},                  // tangent to the circle
      {Vec2(1, 1.0 - 1e-10), Vec2(9, 1.0 - 1e-10)},  // within the touch distance
      {Vec2(1, 1.0 - 2e-9), Vec2(9, 1.0 - 2e-9)},    // just beyond it
      {Vec2(1, 0), Vec2(4, 0)},                      // along the wall
      {Vec2(0, 0), Vec2(10, 5)},                     // corner to corner through the circle
      {Vec2(0, 0), Vec2(10, 0.5)},                   // from a corner, grazing the floor
      {Vec2(2, 2), Vec2(2, 2)},                      // a point
      {Vec2(2, 2), Vec2(2 + 1e-6, 2)},               // too short to trim
      {Vec2(2, 0), Vec2(2, 5)},                      // vertical, wall to wall
      {Vec2(std::nan(""), 1), Vec2(2, 2)},
      {Vec2(1, 1), Vec2(INFINITY, 2)},
  };
  for (const auto& [a, b] : cases) {
    EXPECT_EQ(tester.Free(a, b), room.SegmentInFreeSpace(a, b))
        << a.transpose() << " -> " << b.transpose();
    EXPECT_EQ(tester.Free(b, a), room.SegmentInFreeSpace(b, a));
  }
}

}  // namespace
}  // namespace foothold::geometry
