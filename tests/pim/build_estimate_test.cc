// The pre-build size estimate of a recovery map (core/pim/internal/build_estimate.h) against the maps
// the builder really makes: it stays above their vertices, edges and memory but within 20x of
// the memory, and it grows as the lattice gets finer.
#include "core/pim/internal/build_estimate.h"

#include <iostream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "test_data.h"

namespace foothold::pim {
namespace {

using ::testing::HasSubstr;

RecoveryBuildParams Params(double step) {
  RecoveryBuildParams p;
  p.sampling.step = step;
  p.threads = 2;
  return p;
}

TEST(BuildEstimateTest, BoundsTheMapsTheBuilderMakes) {
  const robot::RobotModel model = LoadSkeleton5();
  const geometry::Surface flat = LoadGround("flat");
  for (double step : {0.4, 0.3}) {
    const BuildEstimate e = EstimateBuild(model, flat, Params(step));
    absl::StatusOr<Roadmap> map = BuildRoadmap(model, flat, Params(step));
    ASSERT_TRUE(map.ok()) << map.status();
    std::cout << "step " << step << ": " << e.samples << " samples in " << e.states
              << " states; vertices " << map->vertices().size() << " <= " << e.vertices
              << ", edges " << map->edges().size() << " <= " << e.edges << ", bytes "
              << map->memory_bytes() << " <= " << e.bytes << "\n";
    EXPECT_GT(e.states, 0u);
    EXPECT_LE(map->vertices().size(), e.vertices);
    EXPECT_LE(map->edges().size(), e.edges);
    EXPECT_LE(map->memory_bytes(), e.bytes);
    // Not so far above that it refuses maps that fit.
    EXPECT_LT(e.bytes, 20 * map->memory_bytes());
  }
}

TEST(BuildEstimateTest, GrowsWithAFinerLatticeAndChecksALimit) {
  const robot::RobotModel model = LoadSkeleton5();
  const geometry::Surface flat = LoadGround("flat");
  const BuildEstimate coarse = EstimateBuild(model, flat, Params(0.3));
  const BuildEstimate fine = EstimateBuild(model, flat, Params(0.05));
  std::cout << "step 0.05: " << fine.samples << " samples, estimate " << fine.bytes / 1048576.0
            << " MiB (the built map: 42 MB)\n";
  EXPECT_GT(fine.samples, coarse.samples);
  EXPECT_GT(fine.bytes, coarse.bytes);
  EXPECT_TRUE(CheckBuildSize(model, flat, Params(0.05), 0).ok());  // 0: no limit
  EXPECT_TRUE(CheckBuildSize(model, flat, Params(0.05), fine.bytes).ok());
  absl::Status over = CheckBuildSize(model, flat, Params(0.05), fine.bytes - 1);
  EXPECT_EQ(over.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(std::string(over.message()), HasSubstr("lattice step 0.05 m on 'flat'"));
  EXPECT_THAT(std::string(over.message()), HasSubstr("use a larger lattice step"));
}

}  // namespace
}  // namespace foothold::pim
