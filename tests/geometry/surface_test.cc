#include "core/geometry/surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/geometry/surface_json.h"

namespace foothold::geometry {
namespace {

constexpr char kRoom[] = R"({
  "name": "thesis-room",
  "loops": [
    {"polygon": [[0,0],[10,0],[10,5],[0,5]], "free": "inside"},
    {"circle": {"center": [5,2.5], "radius": 1.5}, "free": "outside"}
  ],
  "friction": 0.6,
  "theta_max_deg": 15
})";

Surface Room() {
  absl::StatusOr<Surface> s = ParseSurfaceJson(kRoom);
  EXPECT_TRUE(s.ok()) << s.status();
  return *s;
}

void ExpectNear(const Vec2& a, const Vec2& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
}

TEST(Surface, ThesisRoomArcLength) {
  const Surface room = Room();
  ASSERT_EQ(room.num_loops(), 2);
  // Thesis section 5.5: l = 39.42 for this room.
  EXPECT_NEAR(room.total_length(), 30.0 + 3.0 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(room.total_length(), 39.42, 0.005);
  EXPECT_DOUBLE_EQ(room.loop_start(1), 30.0);
}

TEST(Surface, LoopStartsAtFirstListedVertexWhateverTheOrder) {
  for (const char* polygon : {"[[0,0],[10,0],[10,5],[0,5]]", "[[0,0],[0,5],[10,5],[10,0]]"}) {
    const std::string doc =
        std::string(R"({"name":"r","loops":[{"polygon":)") + polygon + R"(,"free":"inside"}]})";
    absl::StatusOr<Surface> s = ParseSurfaceJson(doc);
    ASSERT_TRUE(s.ok()) << s.status();
    ExpectNear(s->PointAt(0.0).position, Vec2(0, 0));
    // Counter-clockwise: the first edge runs along +x.
    ExpectNear(s->PointAt(1.0).position, Vec2(1, 0));
    ExpectNear(s->PointAt(1.0).normal, Vec2(0, 1));
  }
}

TEST(Surface, NormalsPointIntoFreeSpaceEverywhere) {
  const Surface room = Room();
  for (double s = 0.013; s < room.total_length(); s += 0.0731) {
    const SurfacePoint p = room.PointAt(s);
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(p.tangent.dot(p.normal), 0.0, 1e-12);
    EXPECT_TRUE(room.InFreeSpace(p.position + 1e-4 * p.normal)) << "s=" << s;
    EXPECT_FALSE(room.InFreeSpace(p.position - 1e-4 * p.normal)) << "s=" << s;
    EXPECT_NEAR(room.SignedDistance(p.position), 0.0, 1e-9);
  }
}

TEST(Surface, CornerNormalIsNormalisedSumOfEdgeNormals) {
  const Surface room = Room();
  ExpectNear(room.PointAt(0.0).normal, Vec2(1, 1).normalized());
  ExpectNear(room.PointAt(10.0).normal, Vec2(-1, 1).normalized());
  ExpectNear(room.PointAt(15.0).normal, Vec2(-1, -1).normalized());
  ExpectNear(room.PointAt(25.0).normal, Vec2(1, -1).normalized());
}

TEST(Surface, ObstacleRunsClockwiseWithOutwardNormal) {
  const Surface room = Room();
  const SurfacePoint start = room.PointOnLoop(1, 0.0);
  ExpectNear(start.position, Vec2(6.5, 2.5));
  ExpectNear(start.normal, Vec2(1, 0));
  ExpectNear(start.tangent, Vec2(0, -1));  // clockwise
  const SurfacePoint quarter = room.PointOnLoop(1, 1.5 * std::numbers::pi / 2);
  ExpectNear(quarter.position, Vec2(5, 1.0));
  ExpectNear(quarter.normal, Vec2(0, -1));
}

TEST(Surface, RayCastKnownHits) {
  const Surface room = Room();
  auto wall = room.RayCast(Vec2(1, 1), Vec2(-2, 0));
  ASSERT_TRUE(wall.has_value());
  EXPECT_NEAR(wall->distance, 1.0, 1e-12);
  ExpectNear(wall->point.position, Vec2(0, 1));
  ExpectNear(wall->point.normal, Vec2(1, 0));
  EXPECT_EQ(wall->point.loop, 0);

  auto obstacle = room.RayCast(Vec2(1, 2.5), Vec2(1, 0));
  ASSERT_TRUE(obstacle.has_value());
  EXPECT_NEAR(obstacle->distance, 2.5, 1e-12);
  ExpectNear(obstacle->point.normal, Vec2(-1, 0));
  EXPECT_EQ(obstacle->point.loop, 1);

  // From a point on the wall, the wall itself is not hit again.
  auto across = room.RayCast(Vec2(0, 0.5), Vec2(1, 0));
  ASSERT_TRUE(across.has_value());
  ExpectNear(across->point.position, Vec2(10, 0.5));
  EXPECT_FALSE(room.RayCast(Vec2(1, 1), Vec2(0, 0)).has_value());
}

TEST(Surface, RandomRayCastsHitTheSurfaceFirst) {
  const Surface room = Room();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.01, 9.99), y(0.01, 4.99), a(0, 2 * std::numbers::pi);
  int checked = 0;
  while (checked < 2000) {
    const Vec2 origin(x(rng), y(rng));
    if (!room.InFreeSpace(origin, 1e-3)) continue;
    const double angle = a(rng);
    const Vec2 dir(std::cos(angle), std::sin(angle));
    auto hit = room.RayCast(origin, dir);
    ASSERT_TRUE(hit.has_value());  // the room is closed
    EXPECT_NEAR(room.SignedDistance(hit->point.position), 0.0, 1e-9);
    // Independent check: marching along the ray stays free until the hit.
    for (double t = 0.0; t < hit->distance - 1e-6; t += 0.01) {
      ASSERT_GT(room.SignedDistance(origin + t * dir), -1e-12)
          << "origin " << origin.transpose() << " dir " << dir.transpose() << " t " << t << " hit "
          << hit->distance;
    }
    EXPECT_LT(hit->point.normal.dot(dir), 0.0);  // we hit it from the free side
    ++checked;
  }
}

TEST(Surface, SegmentInFreeSpace) {
  const Surface room = Room();
  EXPECT_TRUE(room.SegmentInFreeSpace(Vec2(1, 0.5), Vec2(9, 0.5)));
  EXPECT_FALSE(room.SegmentInFreeSpace(Vec2(1, 2.5), Vec2(9, 2.5)));  // through the obstacle
  EXPECT_FALSE(room.SegmentInFreeSpace(Vec2(1, 1.0), Vec2(9, 1.0)));  // tangent to it: touches
  EXPECT_FALSE(room.SegmentInFreeSpace(Vec2(1, 0), Vec2(4, 0)));      // slides along the wall
  EXPECT_FALSE(room.SegmentInFreeSpace(Vec2(1, 1), Vec2(11, 1)));     // leaves the room
  // Between two wall points, and from a corner.
  EXPECT_TRUE(room.SegmentInFreeSpace(Vec2(0, 0.5), Vec2(10, 0.5)));
  EXPECT_TRUE(room.SegmentInFreeSpace(Vec2(0, 0), Vec2(2, 5)));
  // A chord of the obstacle lies inside it.
  EXPECT_FALSE(room.SegmentInFreeSpace(Vec2(6.5, 2.5), Vec2(3.5, 2.5)));
  // From the obstacle's surface outward.
  EXPECT_TRUE(room.SegmentInFreeSpace(Vec2(6.5, 2.5), Vec2(10, 2.5)));
}

TEST(Surface, SignedDistanceAndClosestPoint) {
  const Surface room = Room();
  EXPECT_NEAR(room.SignedDistance(Vec2(1, 1)), 1.0, 1e-12);
  EXPECT_NEAR(room.SignedDistance(Vec2(5, 2.5)), -1.5, 1e-12);
  EXPECT_NEAR(room.SignedDistance(Vec2(-1, 2)), -1.0, 1e-12);
  const SurfacePoint c = room.ClosestPoint(Vec2(5, 0.3));
  ExpectNear(c.position, Vec2(5, 0.0));
  const SurfacePoint o = room.ClosestPoint(Vec2(5, 4.7));
  ExpectNear(o.position, Vec2(5, 5.0));
  const SurfacePoint d = room.ClosestPoint(Vec2(5, 4.1));
  ExpectNear(d.position, Vec2(5, 4.0));
  EXPECT_EQ(d.loop, 1);
  EXPECT_NEAR(room.PointAt(d.s).position.y(), 4.0, 1e-12);
}

TEST(Surface, GroundProfileHasFreeSpaceAbove) {
  absl::StatusOr<Surface> ground =
      ParseSurfaceJson(R"({"name":"bumpy","loops":[{"profile":[[-5,0],[0,0],[1,0.5],[5,0.5]]}]})");
  ASSERT_TRUE(ground.ok()) << ground.status();
  EXPECT_NEAR(ground->total_length(), 5.0 + std::sqrt(1.25) + 4.0, 1e-12);
  EXPECT_TRUE(ground->InFreeSpace(Vec2(-2, 0.1)));
  EXPECT_FALSE(ground->InFreeSpace(Vec2(-2, -0.1)));
  EXPECT_FALSE(ground->InFreeSpace(Vec2(0.6, 0.2)));  // under the slope
  EXPECT_TRUE(ground->InFreeSpace(Vec2(0.4, 0.3)));
  ExpectNear(ground->PointAt(1.0).normal, Vec2(0, 1));
  // PointAt clamps on an open profile instead of wrapping.
  ExpectNear(ground->PointAt(1e9).position, Vec2(5, 0.5));
  auto hit = ground->RayCast(Vec2(0.5, 2), Vec2(0, -1));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->point.position.y(), 0.25, 1e-12);
}

}  // namespace
}  // namespace foothold::geometry
