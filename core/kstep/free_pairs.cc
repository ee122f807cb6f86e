#include "core/kstep/free_pairs.h"

#include <bit>
#include <utility>

namespace foothold::kstep {

FreePairs::FreePairs(int num_points)
    : n_(num_points), words_(static_cast<size_t>((NumPairs(num_points) + 63) / 64), 0) {}

int64_t FreePairs::PairIndex(int i, int j) const {
  // Rows 0..i-1 hold (n-1) + (n-2) + ... + (n-i) pairs.
  const int64_t row_start = static_cast<int64_t>(i) * (2 * int64_t{n_} - i - 1) / 2;
  return row_start + (j - i - 1);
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
                                        BuildProgress& progress, double begin, double end) {
  const int n = static_cast<int>(points.size());
  FreePairs pairs(n);
  const double total = static_cast<double>(FreePairs::NumPairs(n));
  int64_t done = 0;
  for (int i = 0; i < n; ++i) {
    if (absl::Status status = progress.CheckCancelled(); !status.ok()) return status;
    for (int j = i + 1; j < n; ++j) {
      if (surface.SegmentInFreeSpace(points[i].position, points[j].position)) pairs.Set(i, j);
    }
    done += n - 1 - i;
    progress.Report(begin, end, total > 0 ? static_cast<double>(done) / total : 1.0);
  }
  return pairs;
}

}  // namespace foothold::kstep
