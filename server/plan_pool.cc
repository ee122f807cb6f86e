#include "server/plan_pool.h"

#include <fmt/format.h>

namespace foothold::server {

PlanPool::PlanPool(int threads, int max_queued) : max_queued_(max_queued) {
  for (int i = 0; i < std::max(1, threads); ++i) workers_.emplace_back([this] { Work(); });
}

PlanPool::~PlanPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  ready_.notify_all();
  for (std::thread& t : workers_) t.join();
}

absl::Status PlanPool::Submit(Job job, Termination stop, bool unbounded) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (stopping_) return absl::UnavailableError("footholdd is shutting down");
    // Jobs beyond the idle workers wait; only those count against the limit.
    const int waiting = static_cast<int>(queue_.size()) - idle_ + 1;
    if (!unbounded && waiting > max_queued_) {
      return absl::ResourceExhaustedError(
          fmt::format("all {} planning threads are busy and {} plan(s) are queued (the limit, "
                      "--max-queued-plans); retry later",
                      workers_.size(), max_queued_));
    }
    queue_.push_back(Item{std::move(job), std::move(stop), std::chrono::steady_clock::now()});
  }
  ready_.notify_one();
  return absl::OkStatus();
}

int PlanPool::queued() const {
  std::lock_guard<std::mutex> lock(mu_);
  return static_cast<int>(queue_.size());
}

void PlanPool::Work() {
  while (true) {
    Item item;
    bool stopping = false;
    {
      std::unique_lock<std::mutex> lock(mu_);
      ++idle_;
      ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      --idle_;
      if (queue_.empty()) return;  // stopping, nothing left
      item = std::move(queue_.front());
      queue_.pop_front();
      stopping = stopping_;
    }
    const auto now = std::chrono::steady_clock::now();
    const double waited_ms =
        std::chrono::duration<double, std::milli>(now - item.queued_at).count();
    const StopReason why = stopping ? StopReason::kNone : item.stop.Why();
    if (stopping) {
      item.job(absl::CancelledError("footholdd is shutting down"));
    } else if (why == StopReason::kDeadline) {
      item.job(absl::DeadlineExceededError(fmt::format(
          "the deadline passed while the plan waited {:.0f} ms for a planning thread", waited_ms)));
    } else if (why != StopReason::kNone) {
      item.job(absl::CancelledError("the client cancelled the plan while it was queued"));
    } else {
      item.job(absl::OkStatus());
    }
  }
}

}  // namespace foothold::server
