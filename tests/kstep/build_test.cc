// Build parameters, errors, memory bound, progress and cancellation.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "core/kstep/angles.h"
#include "core/kstep/map.h"
#include "tests/kstep/test_surfaces.h"

namespace foothold::kstep {
namespace {

using geometry::Vec2;

absl::Status BuildStatus(const MapParams& params, const BuildOptions& options = {}) {
  return Map::Build(testing::ThesisRoom(), params, options).status();
}

TEST(kstepBuild, ThesisRoomMapShape) {
  absl::StatusOr<Map> map = Map::Build(testing::ThesisRoom(), testing::ThesisParams(0.25));
  ASSERT_TRUE(map.ok()) << map.status();
  EXPECT_EQ(map->points().size(), 158u);
  EXPECT_GT(map->trajectories().size(), 8000u);
  EXPECT_GE(map->k_max(), 2);
  EXPECT_GE(map->num_unreachable(), 0);
  EXPECT_GT(map->memory_bytes(), map->trajectories().size() * sizeof(Trajectory));
}

TEST(kstepBuild, RejectsBadSpacing) {
  for (double ds : {0.0, -0.5, std::nan(""), double{INFINITY}}) {
    const absl::Status status = BuildStatus(testing::ThesisParams(ds));
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << ds;
    EXPECT_NE(status.message().find("ds"), std::string::npos) << status;
  }
}

TEST(kstepBuild, TooFineSpacingSaysHowMuchItWouldNeed) {
  const absl::Status status = BuildStatus(testing::ThesisParams(1e-4));
  ASSERT_EQ(status.code(), absl::StatusCode::kResourceExhausted) << status;
  EXPECT_NE(status.message().find("would need"), std::string::npos) << status;
  EXPECT_NE(status.message().find("TiB"), std::string::npos) << status;
  // A tight max_bytes refuses a map that would otherwise build.
  BuildOptions tight;
  tight.max_bytes = 1 << 20;
  const absl::Status small = BuildStatus(testing::ThesisParams(0.1), tight);
  EXPECT_EQ(small.code(), absl::StatusCode::kResourceExhausted) << small;
  EXPECT_NE(small.message().find("max_bytes"), std::string::npos) << small;
  // Absurd spacing does not overflow anything.
  const absl::Status absurd = BuildStatus(testing::ThesisParams(1e-300));
  EXPECT_EQ(absurd.code(), absl::StatusCode::kResourceExhausted) << absurd;
  EXPECT_NE(absurd.message().find("beyond any memory"), std::string::npos) << absurd;
}

TEST(kstepBuild, RejectsBadGoals) {
  struct Case {
    Goal goal;
    std::string mention;
  };
  const std::vector<Case> cases = {
      {{Vec2(5, 2.5), 0.3}, "free space"},    // inside the obstacle
      {{Vec2(5, 0.9), 0.3}, "free space"},    // overlapping the obstacle
      {{Vec2(0.2, 2.5), 0.3}, "free space"},  // overlapping the wall
      {{Vec2(12, 2.5), 0.3}, "free space"},   // outside the room
      {{Vec2(8, 1), 0.0}, "goal.radius"},          {{Vec2(8, 1), -1.0}, "goal.radius"},
      {{Vec2(8, 1), std::nan("")}, "goal.radius"}, {{Vec2(std::nan(""), 1), 0.3}, "goal.center"},
  };
  for (const Case& c : cases) {
    MapParams params = testing::ThesisParams(1.0);
    params.goal = c.goal;
    const absl::Status status = BuildStatus(params);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << c.goal.center.transpose();
    EXPECT_NE(status.message().find(c.mention), std::string::npos) << status;
  }
}

TEST(kstepBuild, RejectsBadTheta) {
  for (double theta : {-0.1, kPi / 2, 3.0, std::nan("")}) {
    MapParams params = testing::ThesisParams(1.0);
    params.theta_max_rad = theta;
    const absl::Status status = BuildStatus(params);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << theta;
    EXPECT_NE(status.message().find("theta_max_rad"), std::string::npos) << status;
  }
}

TEST(kstepBuild, RejectsASurfaceWithoutClosedLoops) {
  const geometry::Surface ground = testing::ParseOrDie(R"({
    "name": "ground", "theta_max_deg": 10, "friction": 0.5,
    "loops": [{"profile": [[-5,0],[5,0]]}]})");
  MapParams params;
  params.ds = 0.5;
  params.goal = Goal{Vec2(0, 2), 0.5};
  const absl::Status status = Map::Build(ground, params).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("closed loop"), std::string::npos) << status;
}

TEST(kstepBuild, ProgressIsMonotoneAndEndsAtOne) {
  std::vector<double> seen;
  BuildOptions options;
  options.progress = [&](double f) { seen.push_back(f); };
  ASSERT_TRUE(BuildStatus(testing::ThesisParams(0.25), options).ok());
  ASSERT_GE(seen.size(), 10u);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GT(seen[i], seen[i - 1]);
}

TEST(kstepBuild, CancellationStopsTheBuild) {
  const CancelFlag cancel;
  cancel.Cancel();
  BuildOptions before;
  before.stop.WithFlag(cancel);
  EXPECT_EQ(BuildStatus(testing::ThesisParams(0.25), before).code(), absl::StatusCode::kCancelled);

  // Cancelled from the progress callback part way through.
  const CancelFlag midway;
  double last = 0.0;
  BuildOptions during;
  during.stop.WithFlag(midway);
  during.progress = [&](double f) {
    last = f;
    if (f > 0.3) midway.Cancel();
  };
  EXPECT_EQ(BuildStatus(testing::ThesisParams(0.1), during).code(), absl::StatusCode::kCancelled);
  EXPECT_LT(last, 0.5);

  // A deadline that passed is DEADLINE_EXCEEDED.
  BuildOptions late;
  late.stop.WithDeadline(std::chrono::steady_clock::now());
  EXPECT_EQ(BuildStatus(testing::ThesisParams(0.25), late).code(),
            absl::StatusCode::kDeadlineExceeded);
}

}  // namespace
}  // namespace foothold::kstep
