// Where recovery plans run. A recovery plan is milliseconds of CPU; run inline on gRPC's
// callback threads, a burst of them occupies the threads that also poll the sockets, so under
// CPU load every other call (health checks, K-step plans, the next read) waits behind them and
// latency grows without bound. Instead: a fixed number of worker threads (about the cores:
// more cannot plan faster) and a bounded queue in front of them. A full queue refuses at once
// with RESOURCE_EXHAUSTED (the client can back off or go elsewhere); a job whose termination
// says stop while it is queued (its deadline passed, its client went away) is answered without
// planning, and one that is running polls the same termination (core/common/termination.h).
#ifndef FOOTHOLD_SERVER_PLAN_POOL_H_
#define FOOTHOLD_SERVER_PLAN_POOL_H_

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "absl/status/status.h"
#include "core/common/termination.h"

namespace foothold::server {

class PlanPool {
 public:
  // Runs on a worker: `admitted` is OK to plan, or DEADLINE_EXCEEDED / CANCELLED (say so and
  // do not plan).
  using Job = std::function<void(absl::Status admitted)>;

  // threads >= 1; at most `max_queued` jobs wait (0: none wait, a busy pool refuses).
  PlanPool(int threads, int max_queued);
  ~PlanPool();  // runs what is queued (each told CANCELLED), then joins
  PlanPool(const PlanPool&) = delete;
  PlanPool& operator=(const PlanPool&) = delete;

  // Queues `job`, or RESOURCE_EXHAUSTED naming the limit when the queue is full (`job` is
  // then not run). `unbounded` jobs skip the limit: a batch stream has at most one item in
  // flight and should wait its turn, not fail. `stop` is polled when the job comes up.
  absl::Status Submit(Job job, Termination stop, bool unbounded = false);

  int threads() const { return static_cast<int>(workers_.size()); }
  int max_queued() const { return max_queued_; }
  int queued() const;

 private:
  struct Item {
    Job job;
    Termination stop;
    std::chrono::steady_clock::time_point queued_at;
  };
  void Work();

  const int max_queued_;
  mutable std::mutex mu_;
  std::condition_variable ready_;
  std::deque<Item> queue_;
  int idle_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_PLAN_POOL_H_
