// Which pairs of discretised points see each other: the open segment between them lies in
// free space (Surface::SegmentInFreeSpace), so neither crossing nor sliding along a wall.
// The relation is symmetric, so only i < j is tested and stored: N(N-1)/2 bits.
#ifndef FOOTHOLD_CORE_KSTEP_FREE_PAIRS_H_
#define FOOTHOLD_CORE_KSTEP_FREE_PAIRS_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/kstep/build_progress.h"

namespace foothold::kstep {

class FreePairs {
 public:
  explicit FreePairs(int num_points = 0);

  int num_points() const { return n_; }
  bool Get(int i, int j) const;  // any i != j
  void Set(int i, int j);        // i != j
  int64_t num_free_pairs() const;

  // Upper triangle in row-major order (i < j), bit b of word w is pair index 64 w + b.
  const std::vector<uint64_t>& words() const { return words_; }
  std::vector<uint64_t>& mutable_words() { return words_; }
  // Bits past the last pair must be zero; false if not (a corrupt serialisation).
  bool PaddingIsClear() const;

  static int64_t NumPairs(int64_t n) { return n * (n - 1) / 2; }

 private:
  int64_t PairIndex(int i, int j) const;  // i < j
  int n_ = 0;
  std::vector<uint64_t> words_;
};

// Tests every pair; cancellable; reports progress over [begin, end] of the build.
absl::StatusOr<FreePairs> FindFreePairs(const geometry::Surface& surface,
                                        const std::vector<geometry::SurfacePoint>& points,
                                        BuildProgress& progress, double begin, double end);

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_FREE_PAIRS_H_
