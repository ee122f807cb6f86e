#include "server/build_job.h"

#include <algorithm>
#include <utility>

namespace foothold::server {

BuildJob::BuildJob(v1::MapRecord queued, std::shared_ptr<const geometry::Surface> surface,
                   storage::MapSpec spec)
    : id_(queued.id()),
      name_(queued.name()),
      surface_(std::move(surface)),
      spec_(std::move(spec)),
      record_(std::move(queued)) {
  record_.set_state(v1::MAP_STATE_QUEUED);
}

BuildJob::Snapshot BuildJob::snapshot() const {
  std::lock_guard<std::mutex> lock(mu_);
  return Snapshot{record_, done_, status_};
}

int BuildJob::Subscribe(std::function<void()> watcher) {
  std::lock_guard<std::mutex> lock(watchers_mu_);
  watchers_[next_token_] = std::move(watcher);
  return next_token_++;
}

void BuildJob::Unsubscribe(int token) {
  std::lock_guard<std::mutex> lock(watchers_mu_);
  watchers_.erase(token);
}

void BuildJob::Notify() {
  // Held while calling, so that Unsubscribe cannot return while a watcher runs.
  std::lock_guard<std::mutex> lock(watchers_mu_);
  for (auto& [token, watcher] : watchers_) watcher();
}

void BuildJob::SetBuilding() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    record_.set_state(v1::MAP_STATE_BUILDING);
    notified_at_ = std::chrono::steady_clock::now();
  }
  Notify();
}

void BuildJob::SetProgress(double fraction) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  {
    std::lock_guard<std::mutex> lock(mu_);
    record_.set_progress(fraction);
    if (fraction < 1.0) {
      if (fraction - notified_progress_ < 0.01) return;
      const auto now = std::chrono::steady_clock::now();
      if (now - notified_at_ < kProgressInterval) return;
      notified_at_ = now;
    }
    notified_progress_ = fraction;
  }
  Notify();
}

void BuildJob::Finish(v1::MapRecord record, absl::Status status) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    record_ = std::move(record);
    status_ = std::move(status);
    done_ = true;
  }
  Notify();
}

void BuildJob::RequestCancel(std::string reason) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (cancel_reason_.empty()) cancel_reason_ = std::move(reason);
  }
  cancel_.Cancel();
}

std::string BuildJob::cancel_reason() const {
  std::lock_guard<std::mutex> lock(mu_);
  return cancel_reason_;
}

}  // namespace foothold::server
