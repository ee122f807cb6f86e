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
#include "core/kstep/worker_team.h"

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
  // Index of pair (i, j), i < j, in the triangle; the first pair of row i is RowStart(i).
  int64_t PairIndex(int i, int j) const { return RowStart(i) + (j - i - 1); }
  int64_t RowStart(int i) const {
    // Rows 0..i-1 hold (n-1) + (n-2) + ... + (n-i) pairs.
    return static_cast<int64_t>(i) * (2 * int64_t{n_} - i - 1) / 2;
  }
  // The row holding pair index `index` (< NumPairs(n)).
  int RowOf(int64_t index) const;

 private:
  int n_ = 0;
  std::vector<uint64_t> words_;
};

// Every pair through geometry::FreeSegmentTester (the same answer as
// Surface::SegmentInFreeSpace), on the whole team: chunks of whole words of the triangle, so
// the bits do not depend on the team size. Cancellable; reports progress over [begin, end].
absl::StatusOr<FreePairs> FindFreePairs(const geometry::Surface& surface,
                                        const std::vector<geometry::SurfacePoint>& points,
                                        WorkerTeam& team, BuildProgress& progress, double begin,
                                        double end);

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_FREE_PAIRS_H_
