// Progress reporting and termination for a map build (BuildOptions), shared by its stages.
#ifndef FOOTHOLD_CORE_KSTEP_BUILD_PROGRESS_H_
#define FOOTHOLD_CORE_KSTEP_BUILD_PROGRESS_H_

#include <algorithm>
#include <mutex>

#include "absl/status/status.h"
#include "core/kstep/map.h"

namespace foothold::kstep {

class BuildProgress {
 public:
  explicit BuildProgress(const BuildOptions& options) : options_(options) {}

  // A stage covering [begin, end] of the whole build reports `fraction` of itself. Any of
  // the build's threads may report; one that finds another reporting skips its report.
  void Report(double begin, double end, double fraction) {
    if (!options_.progress) return;
    std::unique_lock<std::mutex> lock(mu_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    const double overall = std::clamp(begin + (end - begin) * fraction, 0.0, 1.0);
    // "Now and then": at most ~200 calls per build, always increasing.
    if (overall < 1.0 && overall < last_reported_ + 0.005) return;
    if (overall <= last_reported_) return;
    last_reported_ = overall;
    options_.progress(overall);
  }

  // OK, or the status of BuildOptions::stop once it says stop.
  absl::Status CheckStop() const { return options_.stop.Status("k-step map build"); }

 private:
  const BuildOptions& options_;
  std::mutex mu_;  // guards last_reported_ and serialises the callback
  double last_reported_ = -1.0;
};

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_BUILD_PROGRESS_H_
