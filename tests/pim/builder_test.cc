#include "core/pim/internal/builder.h"

#include <gtest/gtest.h>

#include <atomic>

#include "tests/pim/test_data.h"

namespace foothold::pim {
namespace {

TEST(Builder, RejectsWhatItCannotBuild) {
  const robot::RobotModel model = LoadSkeleton5();
  absl::StatusOr<geometry::Surface> room = geometry::ParseSurfaceJson(
      R"({"name":"box","loops":[{"polygon":[[0,0],[4,0],[4,3],[0,3]],"free":"inside"}]})");
  ASSERT_TRUE(room.ok());
  EXPECT_EQ(BuildRoadmap(model, *room, {}).status().code(), absl::StatusCode::kInvalidArgument);
  const geometry::Surface flat = LoadGround("flat");
  RecoveryBuildParams params;
  params.sampling.step = 0.0;
  EXPECT_EQ(BuildRoadmap(model, flat, params).status().code(), absl::StatusCode::kInvalidArgument);
  params.sampling.step = std::nan("");
  EXPECT_EQ(BuildRoadmap(model, flat, params).status().code(), absl::StatusCode::kInvalidArgument);
  params = {};
  params.build_limits = Eigen::VectorXd::Constant(3, 100.0);
  EXPECT_EQ(BuildRoadmap(model, flat, params).status().code(), absl::StatusCode::kInvalidArgument);
  params.build_limits = Eigen::VectorXd::Constant(4, -1.0);
  EXPECT_EQ(BuildRoadmap(model, flat, params).status().code(), absl::StatusCode::kInvalidArgument);
}

// A coarse, quick build: lattice step 0.4, one posture per sample, two threads.
RecoveryBuildParams CoarseParams() {
  RecoveryBuildParams params;
  params.sampling.step = 0.4;
  params.select.per_sample = 1;
  params.threads = 2;
  return params;
}

TEST(Builder, ReportsProgressAndCanBeCancelled) {
  const robot::RobotModel model = LoadSkeleton5();
  const geometry::Surface flat = LoadGround("flat");
  const RecoveryBuildParams params = CoarseParams();
  double last = -1.0;
  bool monotone = true;
  RecoveryBuildOptions options;
  options.progress = [&](double f, const std::string&) {
    monotone = monotone && f >= last;
    last = f;
  };
  ASSERT_TRUE(BuildRoadmap(model, flat, params, options).ok());
  EXPECT_TRUE(monotone);
  EXPECT_DOUBLE_EQ(last, 1.0);

  const CancelFlag cancel;
  options.stop.WithFlag(cancel);
  options.progress = [&](double f, const std::string&) {
    if (f > 0.1) cancel.Cancel();
  };
  EXPECT_EQ(BuildRoadmap(model, flat, params, options).status().code(),
            absl::StatusCode::kCancelled);
}

// The memory limit holds the build itself: a map bigger than it stops while its states are
// solved, with RESOURCE_EXHAUSTED naming the limit; under a limit it would not reach the map is
// the same bytes as without one, and a deadline still reads as a deadline.
TEST(Builder, StopsOnceWhatItBuiltPassesItsMemoryLimit) {
  const robot::RobotModel model = LoadSkeleton5();
  const geometry::Surface flat = LoadGround("flat");
  const RecoveryBuildParams params = CoarseParams();
  absl::StatusOr<Roadmap> free = BuildRoadmap(model, flat, params);
  ASSERT_TRUE(free.ok()) << free.status();
  ASSERT_GT(free->memory_bytes(), std::size_t{1} << 20);

  RecoveryBuildOptions options;
  options.max_bytes = std::size_t{1} << 20;
  const absl::Status over = BuildRoadmap(model, flat, params, options).status();
  EXPECT_EQ(over.code(), absl::StatusCode::kResourceExhausted) << over;
  EXPECT_NE(over.message().find("limit of 1.0 MiB"), std::string_view::npos) << over;

  options.max_bytes = 4 * free->memory_bytes();
  absl::StatusOr<Roadmap> held = BuildRoadmap(model, flat, params, options);
  ASSERT_TRUE(held.ok()) << held.status();
  EXPECT_EQ(held->Serialize(), free->Serialize());

  options.stop = Termination().WithDeadline(Termination::Clock::now());
  EXPECT_EQ(BuildRoadmap(model, flat, params, options).status().code(),
            absl::StatusCode::kDeadlineExceeded);
}

}  // namespace
}  // namespace foothold::pim
