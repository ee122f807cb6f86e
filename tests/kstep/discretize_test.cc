#include "core/kstep/discretize.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/kstep/test_surfaces.h"

namespace foothold::kstep {
namespace {

using testing::ThesisRoom;

int64_t Total(const std::vector<int64_t>& counts) {
  int64_t total = 0;
  for (int64_t c : counts) total += c;
  return total;
}

TEST(kstepDiscretize, ThesisRoomCountsMatchTheThesis) {
  // Thesis 5.5: N = ceil(l / ds) = 40, 79, 158 for ds = 1, 0.5, 0.25 (per loop here).
  EXPECT_EQ(Total(*CountPointsPerLoop(ThesisRoom(), 1.0)), 40);
  EXPECT_EQ(Total(*CountPointsPerLoop(ThesisRoom(), 0.5)), 79);
  EXPECT_EQ(Total(*CountPointsPerLoop(ThesisRoom(), 0.25)), 158);
  EXPECT_EQ(Total(*CountPointsPerLoop(ThesisRoom(), 0.1)), 300 + 95);
  EXPECT_EQ(Total(*CountPointsPerLoop(ThesisRoom(), 0.05)), 600 + 189);
}

TEST(kstepDiscretize, EvenSpacingFromEachLoopStart) {
  const geometry::Surface& room = ThesisRoom();
  const std::vector<int64_t> counts = *CountPointsPerLoop(room, 0.3);
  const auto points = DiscretizeLoops(room, counts);
  ASSERT_EQ(static_cast<int64_t>(points.size()), Total(counts));
  size_t index = 0;
  for (int loop = 0; loop < room.num_loops(); ++loop) {
    const double spacing = room.loop_length(loop) / static_cast<double>(counts[loop]);
    EXPECT_LE(spacing, 0.3 + 1e-12);
    for (int64_t m = 0; m < counts[loop]; ++m, ++index) {
      EXPECT_EQ(points[index].loop, loop);
      EXPECT_NEAR(points[index].s, room.loop_start(loop) + m * spacing, 1e-9);
      // Consecutive points (and the closing gap) are one spacing apart along the curve; on
      // the circle the chord is slightly shorter.
      const auto& next = points[index + 1 < points.size() && m + 1 < counts[loop]
                                    ? index + 1
                                    : index - static_cast<size_t>(m)];
      EXPECT_LE((next.position - points[index].position).norm(), spacing + 1e-9);
    }
  }
  // The room starts at its first vertex, the circle at centre + (r, 0).
  EXPECT_NEAR((points[0].position - geometry::Vec2(0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((points[counts[0]].position - geometry::Vec2(6.5, 2.5)).norm(), 0.0, 1e-12);
}

TEST(kstepDiscretize, IntegerRatiosDoNotGainAPoint) {
  // 30 / 0.1 is 300 only up to rounding.
  EXPECT_EQ((*CountPointsPerLoop(ThesisRoom(), 0.1))[0], 300);
  EXPECT_EQ((*CountPointsPerLoop(ThesisRoom(), 0.3))[0], 100);
}

TEST(kstepDiscretize, OpenProfilesGetNoPoints) {
  const geometry::Surface surface = testing::ParseOrDie(R"({
    "name": "boulder-on-ground", "theta_max_deg": 10, "friction": 0.5,
    "loops": [{"profile": [[-5,0],[5,0]]},
              {"circle": {"center": [0,3], "radius": 1}, "free": "outside"}]})");
  const std::vector<int64_t> counts = *CountPointsPerLoop(surface, 1.0);
  EXPECT_EQ(counts[0], 0);
  EXPECT_EQ(counts[1], 7);
  const auto points = DiscretizeLoops(surface, counts);
  ASSERT_EQ(points.size(), 7u);
  for (const auto& point : points) EXPECT_EQ(point.loop, 1);
}

TEST(kstepDiscretize, RejectsBadSpacing) {
  for (double ds : {0.0, -1.0, std::nan(""), double{INFINITY}}) {
    absl::StatusOr<std::vector<int64_t>> counts = CountPointsPerLoop(ThesisRoom(), ds);
    ASSERT_FALSE(counts.ok()) << ds;
    EXPECT_EQ(counts.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(counts.status().message().find("ds"), std::string::npos);
  }
}

}  // namespace
}  // namespace foothold::kstep
