// The map cache charges maps what they say they occupy: memory_bytes() against the memory they
// really take (glibc's mallinfo2, the blocks in use and those malloc mapped on its own, before
// and after a map is read back, plus the K-step arrays' own 2 MiB pages, which malloc does not
// see). Recovery maps undercounted by 12 % (malloc's per-block cost left out); issue 15.
#include <malloc.h>

#include <iostream>
#include <memory>
#include <string>

#include "core/kstep/array.h"
#include "core/kstep/map.h"
#include "core/pim/internal/builder.h"
#include "gtest/gtest.h"
#include "test_data.h"

namespace foothold::pim {
namespace {

std::size_t InUse() {
  malloc_trim(0);
  const struct mallinfo2 heap = mallinfo2();
  // Blocks in use, those malloc mapped on their own, and the K-step arrays' own pages.
  return heap.uordblks + heap.hblkhd + kstep::MappedArrayBytes();
}

template <typename Load>
double Ratio(const char* what, std::size_t claimed, const Load& load) {
  const std::size_t before = InUse();
  auto map = load();
  const std::size_t after = InUse();
  const double ratio = static_cast<double>(after - before) / static_cast<double>(claimed);
  std::cout << what << ": in use " << after - before << " bytes, memory_bytes " << claimed
            << " (ratio " << ratio << ")\n";
  return ratio;
}

TEST(MapMemory, RecoveryMapsCountWhatTheyOccupy) {
  const robot::RobotModel model = LoadSkeleton5();
  const geometry::Surface flat = LoadGround("flat");
  RecoveryBuildParams params;
  params.sampling.step = 1.0;
  absl::StatusOr<Roadmap> built = BuildRoadmap(model, flat, params);
  ASSERT_TRUE(built.ok()) << built.status();
  const std::string blob = built->Serialize();
  const double ratio = Ratio("recovery map, step 1.0", built->memory_bytes(), [&] {
    return std::make_unique<Roadmap>(*Roadmap::Deserialize(blob));
  });
  EXPECT_GT(ratio, 0.95);
  EXPECT_LT(ratio, 1.05);
}

TEST(MapMemory, KStepMapsCountWhatTheyOccupy) {
  const geometry::Surface room = LoadGround("thesis-room");
  // ds 0.1: the trajectories (990 KB) have 2 MiB pages of their own, the other arrays are
  // under 512 KiB, on the heap; ds 0.05: every large array has pages of its own.
  for (const double ds : {0.1, 0.05}) {
    kstep::MapParams params;
    params.ds = ds;
    params.goal.center = geometry::Vec2(8.5, 1.0);
    params.goal.radius = 0.5;
    absl::StatusOr<kstep::Map> built = kstep::Map::Build(room, params);
    ASSERT_TRUE(built.ok()) << built.status();
    const std::string blob = built->Serialize();
    const std::string what = "k-step map, ds " + std::to_string(ds);
    const double ratio = Ratio(what.c_str(), built->memory_bytes(), [&] {
      return std::make_unique<kstep::Map>(*kstep::Map::Deserialize(blob, room));
    });
    EXPECT_GT(ratio, 0.95) << what;
    EXPECT_LT(ratio, 1.05) << what;
  }
}

}  // namespace
}  // namespace foothold::pim
