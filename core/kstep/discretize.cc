#include "core/kstep/discretize.h"

#include <algorithm>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"

namespace foothold::kstep {

absl::StatusOr<std::vector<int64_t>> CountPointsPerLoop(const geometry::Surface& surface,
                                                        double ds) {
  if (!std::isfinite(ds) || ds <= 0.0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("ds must be a positive finite spacing, got %g", ds));
  }
  std::vector<int64_t> counts(surface.num_loops(), 0);
  bool any_closed = false;
  for (int loop = 0; loop < surface.num_loops(); ++loop) {
    if (!surface.loops()[loop].closed()) continue;
    any_closed = true;
    const double ratio = surface.loop_length(loop) / ds;
    // 2^40 points would need far more memory than any machine has; the memory check
    // downstream reports the size, this only keeps the integer conversion defined.
    if (!(ratio < 0x1p40)) {
      return absl::ResourceExhaustedError(absl::StrFormat(
          "ds=%g is too small: loop %d (length %g) alone would get %.3g points and the map "
          "about %.3g trajectories, beyond any memory",
          ds, loop, surface.loop_length(loop), ratio, ratio * ratio));
    }
    counts[loop] = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(ratio * (1.0 - 1e-12))));
  }
  if (!any_closed) {
    return absl::InvalidArgumentError(
        "the surface has no closed loop: the k-step map discretises closed loops only");
  }
  return counts;
}

std::vector<geometry::SurfacePoint> DiscretizeLoops(const geometry::Surface& surface,
                                                    const std::vector<int64_t>& counts) {
  std::vector<geometry::SurfacePoint> points;
  int64_t total = 0;
  for (int64_t count : counts) total += count;
  points.reserve(static_cast<size_t>(total));
  for (int loop = 0; loop < surface.num_loops(); ++loop) {
    const int64_t n = counts[loop];
    const double length = surface.loop_length(loop);
    for (int64_t m = 0; m < n; ++m) {
      points.push_back(
          surface.PointOnLoop(loop, static_cast<double>(m) * length / static_cast<double>(n)));
    }
  }
  return points;
}

}  // namespace foothold::kstep
