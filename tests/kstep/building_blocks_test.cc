// The build's threads (WorkerTeam) and its run-merging sort (SortRuns).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <numeric>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/kstep/free_pairs.h"
#include "core/kstep/run_sort.h"
#include "core/kstep/worker_team.h"

namespace foothold::kstep {
namespace {

TEST(kstepWorkerTeam, EveryChunkRunsOnceOnSomeWorker) {
  for (int threads : {1, 2, 5}) {
    WorkerTeam team(threads);
    EXPECT_EQ(team.size(), threads);
    for (int64_t chunks : {0, 1, 7, 1000}) {
      std::vector<std::atomic<int>> runs(chunks);
      std::vector<int> worker_of(chunks, -1);
      team.Run(chunks, [&](int64_t chunk, int worker) {
        ++runs[chunk];
        worker_of[chunk] = worker;
      });
      for (int64_t c = 0; c < chunks; ++c) {
        ASSERT_EQ(runs[c].load(), 1) << threads << " threads, chunk " << c;
        ASSERT_GE(worker_of[c], 0);
        ASSERT_LT(worker_of[c], threads);
      }
    }
  }
}

TEST(kstepWorkerTeam, ATaskExceptionReachesTheCallerAndTheTeamGoesOn) {
  WorkerTeam team(3);
  EXPECT_THROW(team.Run(100,
                        [](int64_t chunk, int) {
                          if (chunk == 37) throw std::runtime_error("chunk 37");
                        }),
               std::runtime_error);
  std::atomic<int64_t> sum{0};
  team.Run(100, [&](int64_t chunk, int) { sum += chunk; });
  EXPECT_EQ(sum.load(), 99 * 100 / 2);
}

TEST(kstepWorkerTeam, ThreadsForSmallWorkIsOne) {
  EXPECT_EQ(WorkerTeam::ThreadsFor(4, 100), 1);
  // The thesis room: ds 0.25 (158 points) on one thread, ds 0.1 (395) on two (worker_team.cc).
  EXPECT_EQ(WorkerTeam::ThreadsFor(2, FreePairs::NumPairs(158)), 1);
  EXPECT_EQ(WorkerTeam::ThreadsFor(2, FreePairs::NumPairs(395)), 2);
  EXPECT_EQ(WorkerTeam::ThreadsFor(4, 1 << 30), 4);
  EXPECT_EQ(WorkerTeam::ThreadsFor(1, 1 << 30), 1);
  EXPECT_GE(WorkerTeam::ThreadsFor(0, 1 << 30), 1);  // one per hardware thread
  EXPECT_GE(WorkerTeam::ThreadsFor(-3, 1 << 30), 1);
  EXPECT_EQ(WorkerTeam::ThreadsFor(1 << 30, int64_t{1} << 40), WorkerTeam::kMaxThreads);
}

// Sorted by SortRuns and by std::sort: the same sequence.
void ExpectSortsLikeStdSort(std::vector<std::pair<double, int>> values) {
  std::vector<std::pair<double, int>> expected = values, scratch;
  std::vector<std::size_t> bounds;
  std::sort(expected.begin(), expected.end());
  SortRuns(values, scratch, bounds, std::less<>());
  ASSERT_EQ(values, expected);
}

TEST(kstepSortRuns, SortsRunsWrapsDescentsAndNoise) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int size : {0, 1, 2, 3, 10, 257}) {
    std::vector<std::pair<double, int>> rising, rotated, falling, random, ties;
    for (int i = 0; i < size; ++i) {
      rising.push_back({i * 0.1, i});
      falling.push_back({-i * 0.1, i});
      random.push_back({unit(rng), i});
      ties.push_back({static_cast<double>(i % 3), i});
    }
    rotated = rising;
    std::rotate(rotated.begin(), rotated.begin() + size / 3, rotated.end());
    for (const auto& values : {rising, rotated, falling, random, ties}) {
      ExpectSortsLikeStdSort(values);
    }
    // Three rising runs with a few neighbours swapped (rounding noise).
    std::vector<std::pair<double, int>> noisy = rotated;
    for (int i = 1; i + 1 < size; i += 17) std::swap(noisy[i], noisy[i + 1]);
    ExpectSortsLikeStdSort(noisy);
  }
}

}  // namespace
}  // namespace foothold::kstep
