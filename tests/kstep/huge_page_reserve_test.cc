// The huge-page reserve (map.h): large arrays come from pages it faulted in ahead, freed ones
// go back to it up to its target, and the maps it serves are the same bytes.
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <thread>
#include <vector>

#include "core/kstep/array.h"
#include "core/kstep/map.h"
#include "tests/kstep/test_surfaces.h"

namespace foothold::kstep {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

// Pages of [p, p + bytes) the kernel backs now (mincore), as a fraction.
double ResidentFraction(const void* p, std::size_t bytes) {
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(p) / page * page;
  const std::size_t pages = (reinterpret_cast<std::uintptr_t>(p) + bytes - begin + page - 1) / page;
  std::vector<unsigned char> resident(pages);
  if (mincore(reinterpret_cast<void*>(begin), pages * page, resident.data()) != 0) return -1.0;
  std::size_t in = 0;
  for (unsigned char r : resident) in += r & 1;
  return static_cast<double>(in) / static_cast<double>(pages);
}

// Every test leaves the reserve as the process found it: off.
class HugePageReserveTest : public ::testing::Test {
 protected:
  void TearDown() override { SetHugePageReserveTarget(0); }
};

TEST_F(HugePageReserveTest, IsOffUntilATargetIsSet) {
  EXPECT_EQ(HugePageReserveTarget(), 0u);
  EXPECT_EQ(TopUpHugePageReserve(), 0u);
  Array<int32_t> a;
  a.resize(3 * kMiB / sizeof(int32_t));
  EXPECT_EQ(HugePageReserveBytes(), 0u);
  // Fresh memory: nothing is backed before the array is written.
  EXPECT_LT(ResidentFraction(a.data(), 3 * kMiB), 0.5);
}

TEST_F(HugePageReserveTest, ALargeArrayTakesPagesAlreadyFaultedIn) {
  SetHugePageReserveTarget(7 * kMiB);  // rounded up to whole 2 MiB pages
  EXPECT_EQ(HugePageReserveTarget(), 8 * kMiB);
  EXPECT_EQ(TopUpHugePageReserve(), 8 * kMiB);
  EXPECT_EQ(HugePageReserveBytes(), 8 * kMiB);
  EXPECT_EQ(HugePageReserveLargestPiece(), 8 * kMiB);
  EXPECT_EQ(TopUpHugePageReserve(), 0u);  // full

  const std::size_t before = MappedArrayBytes();
  {
    Array<double> a;
    a.resize(3 * kMiB / sizeof(double));  // 3 MiB: two huge pages
    EXPECT_EQ(HugePageReserveBytes(), 4 * kMiB);
    EXPECT_EQ(MappedArrayBytes(), before + 4 * kMiB);  // counted as an array's, not twice
    EXPECT_EQ(ResidentFraction(a.data(), 3 * kMiB), 1.0);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data()) % (2 * kMiB), 0u);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<double>(i);
    EXPECT_EQ(a.back(), static_cast<double>(a.size() - 1));
  }
  // Freed, its pages go back (the reserve was below its target).
  EXPECT_EQ(HugePageReserveBytes(), 8 * kMiB);
  EXPECT_EQ(MappedArrayBytes(), before);
}

TEST_F(HugePageReserveTest, AnArrayLargerThanAnyPieceIsMappedFreshAndNotKept) {
  SetHugePageReserveTarget(4 * kMiB);
  ASSERT_EQ(TopUpHugePageReserve(), 4 * kMiB);
  {
    Array<char> a;
    a.resize(6 * kMiB);
    EXPECT_EQ(HugePageReserveBytes(), 4 * kMiB);
  }
  // Full already: the freed array's pages are unmapped, not kept beyond the target.
  EXPECT_EQ(HugePageReserveBytes(), 4 * kMiB);
}

TEST_F(HugePageReserveTest, ATakenPieceIsFaultedInAgainByTheNextTopUp) {
  SetHugePageReserveTarget(4 * kMiB);
  ASSERT_EQ(TopUpHugePageReserve(), 4 * kMiB);
  Array<char> kept;  // a map's array: it stays
  kept.resize(3 * kMiB);
  EXPECT_EQ(HugePageReserveBytes(), 0u);
  EXPECT_EQ(TopUpHugePageReserve(), 4 * kMiB);
  EXPECT_EQ(HugePageReserveBytes(), 4 * kMiB);
}

TEST_F(HugePageReserveTest, LoweringTheTargetUnmapsTheExcessAtOnce) {
  SetHugePageReserveTarget(8 * kMiB);
  ASSERT_EQ(TopUpHugePageReserve(), 8 * kMiB);
  SetHugePageReserveTarget(2 * kMiB);
  EXPECT_EQ(HugePageReserveBytes(), 2 * kMiB);
  SetHugePageReserveTarget(0);
  EXPECT_EQ(HugePageReserveBytes(), 0u);
}

TEST_F(HugePageReserveTest, MapsAreTheSameBytesWithAndWithoutIt) {
  const MapParams params = testing::ThesisParams(0.05);  // arrays of 1-4 MiB, and the arena
  absl::StatusOr<Map> fresh = Map::Build(testing::ThesisRoom(), params);
  ASSERT_TRUE(fresh.ok()) << fresh.status();

  SetHugePageReserveTarget(32 * kMiB);
  ASSERT_EQ(TopUpHugePageReserve(), 32 * kMiB);
  // Two builds at once while a third thread tops the reserve up: every function is
  // thread-safe, and a build takes from the reserve while another returns to it.
  std::vector<std::string> bytes(2);
  std::vector<std::size_t> memory(2);
  std::vector<std::thread> threads;
  for (int b = 0; b < 2; ++b) {
    threads.emplace_back([&, b] {
      absl::StatusOr<Map> map = Map::Build(testing::ThesisRoom(), params);
      if (!map.ok()) return;
      bytes[b] = map->Serialize();
      memory[b] = map->memory_bytes();
    });
  }
  for (int i = 0; i < 20; ++i) TopUpHugePageReserve();
  for (std::thread& t : threads) t.join();
  EXPECT_LT(HugePageReserveBytes(), 32 * kMiB + 1);
  for (int b = 0; b < 2; ++b) {
    EXPECT_EQ(bytes[b], fresh->Serialize()) << b;
    EXPECT_EQ(memory[b], fresh->memory_bytes()) << b;
  }
}

}  // namespace
}  // namespace foothold::kstep
