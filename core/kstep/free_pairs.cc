#include "core/kstep/free_pairs.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <utility>

#include "core/geometry/free_segment_tester.h"

namespace foothold::kstep {
namespace {

// 1024 pairs: enough to amortise the hand-out, small enough to balance two threads.
constexpr int64_t kWordsPerChunk = 16;

}  // namespace

FreePairs::FreePairs(int num_points)
    : n_(num_points), words_(static_cast<size_t>((NumPairs(num_points) + 63) / 64), 0) {}

int FreePairs::RowOf(int64_t index) const {
  int lo = 0, hi = n_ - 1;  // RowStart(lo) <= index < RowStart(hi)
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    (RowStart(mid) <= index ? lo : hi) = mid;
  }
  return lo;
}

bool FreePairs::Get(int i, int j) const {
  if (i > j) std::swap(i, j);
  const int64_t index = PairIndex(i, j);
  return (words_[static_cast<size_t>(index >> 6)] >> (index & 63)) & 1u;
}

void FreePairs::Set(int i, int j) {
  if (i > j) std::swap(i, j);
  const int64_t index = PairIndex(i, j);
  words_[static_cast<size_t>(index >> 6)] |= uint64_t{1} << (index & 63);
}

int64_t FreePairs::num_free_pairs() const {
  int64_t count = 0;
  for (uint64_t word : words_) count += std::popcount(word);
  return count;
}

bool FreePairs::PaddingIsClear() const {
  const int64_t used = NumPairs(n_);
  if (used % 64 == 0) return true;
  const uint64_t padding_mask = ~uint64_t{0} << (used % 64);
  return (words_.back() & padding_mask) == 0;
}

absl::StatusOr<FreePairs> FindFreePairs(const geometry::Surface& surface,
                                        const std::vector<geometry::SurfacePoint>& points,
                                        WorkerTeam& team, BuildProgress& progress, double begin,
                                        double end) {
  const int n = static_cast<int>(points.size());
  FreePairs pairs(n);
  const geometry::FreeSegmentTester tester(surface);
  std::vector<uint64_t>& words = pairs.mutable_words();
  const int64_t num_pairs = FreePairs::NumPairs(n);
  const int64_t num_words = static_cast<int64_t>(words.size());
  const int64_t num_chunks = (num_words + kWordsPerChunk - 1) / kWordsPerChunk;
  std::atomic<int64_t> chunks_done{0};
  std::atomic<bool> cancelled{false};
  team.Run(num_chunks, [&](int64_t chunk, int) {
    if (cancelled.load(std::memory_order_relaxed) || !progress.CheckStop().ok()) {
      cancelled = true;
      return;
    }
    const int64_t first_word = chunk * kWordsPerChunk;
    const int64_t last_word = std::min(num_words, first_word + kWordsPerChunk);
    int64_t index = 64 * first_word;
    int i = pairs.RowOf(index);
    int j = static_cast<int>(index - pairs.RowStart(i)) + i + 1;
    for (int64_t w = first_word; w < last_word; ++w) {
      uint64_t bits = 0;
      for (int b = 0; b < 64 && index < num_pairs; ++b, ++index) {
        if (tester.Free(points[i].position, points[j].position)) bits |= uint64_t{1} << b;
        if (++j == n) {
          ++i;
          j = i + 1;
        }
      }
      words[static_cast<size_t>(w)] = bits;
    }
    const int64_t done = chunks_done.fetch_add(1) + 1;
    progress.Report(begin, end, static_cast<double>(done) / num_chunks);
  });
  if (cancelled) return progress.CheckStop();
  return pairs;
}

}  // namespace foothold::kstep
