// One map build in flight: its live record (state, progress), its cancel flag, and the
// watchers (BuildMap/WatchMap streams) to tell about changes. Shared between the build
// thread, the manager and the watching RPCs.
#ifndef FOOTHOLD_SERVER_BUILD_JOB_H_
#define FOOTHOLD_SERVER_BUILD_JOB_H_

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "absl/status/status.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "foothold/v1/maps.pb.h"
#include "storage/map_spec.h"

namespace foothold::server {

class BuildJob {
 public:
  BuildJob(v1::MapRecord queued, std::shared_ptr<const geometry::Surface> surface,
           storage::MapSpec spec);

  struct Snapshot {
    v1::MapRecord record;
    bool done = false;
    absl::Status status;  // when done: OK (ready), or why not
  };
  Snapshot snapshot() const;
  int64_t id() const { return id_; }
  const std::string& name() const { return name_; }
  const geometry::Surface& surface() const { return *surface_; }
  std::shared_ptr<const geometry::Surface> surface_ptr() const { return surface_; }
  const storage::MapSpec& spec() const { return spec_; }

  // Watchers are called (from a build thread, one call at a time) after every visible
  // change; they must not call Subscribe/Unsubscribe from inside the call. Unsubscribe waits
  // out a running call, so after it returns the watcher is never called again.
  int Subscribe(std::function<void()> watcher);
  void Unsubscribe(int token);

  void SetBuilding();
  // Progress in [0, 1]; watchers hear about it in steps of at least 1% and at most every
  // kProgressInterval (each hearing writes to their streams: a build of milliseconds should
  // not pay for a hundred writes).
  void SetProgress(double fraction);
  static constexpr std::chrono::milliseconds kProgressInterval{50};
  void Finish(v1::MapRecord record, absl::Status status);

  void RequestCancel(std::string reason);
  bool cancel_requested() const { return cancel_.cancelled(); }
  const CancelFlag& cancel_flag() const { return cancel_; }
  std::string cancel_reason() const;

 private:
  void Notify();

  const int64_t id_;
  const std::string name_;
  const std::shared_ptr<const geometry::Surface> surface_;
  const storage::MapSpec spec_;
  CancelFlag cancel_;

  mutable std::mutex mu_;
  v1::MapRecord record_;
  bool done_ = false;
  absl::Status status_;
  std::string cancel_reason_;
  double notified_progress_ = -1.0;
  std::chrono::steady_clock::time_point notified_at_;

  std::mutex watchers_mu_;
  std::map<int, std::function<void()>> watchers_;
  int next_token_ = 0;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_BUILD_JOB_H_
