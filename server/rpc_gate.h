// Counts RPCs in flight so that shutdown can drain them. gRPC's own Server::Shutdown(deadline)
// waits for client connections to go away, which idle clients never do, so it always took the
// whole grace period. Instead: close the gate (new RPCs get UNAVAILABLE), wait until the RPCs
// in flight are done or the grace period ends, then shut the server down at once.
//
// Streams that wait on their client (an open plan-batch between items) would hold the drain
// for the whole grace period: they register a callback that the drain calls every
// kSweepInterval with force = false, and once more with force = true when the grace period
// ends. A stream ends itself with ClosedStatus (once its item in flight is answered) when it
// has been idle for kStreamLinger since the gate closed or its last answer, or when forced.
#ifndef FOOTHOLD_SERVER_RPC_GATE_H_
#define FOOTHOLD_SERVER_RPC_GATE_H_

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>

#include "absl/status/status.h"

namespace foothold::server {

class RpcGate {
 public:
  // False once closed; a true Enter must be paired with one Exit.
  bool Enter() {
    std::lock_guard<std::mutex> lock(mu_);
    if (closed_) return false;
    ++in_flight_;
    return true;
  }
  void Exit() {
    std::lock_guard<std::mutex> lock(mu_);
    if (--in_flight_ == 0) idle_.notify_all();
  }
  void Close() {
    std::lock_guard<std::mutex> lock(mu_);
    closed_ = true;
  }
  bool closed() {
    std::lock_guard<std::mutex> lock(mu_);
    return closed_;
  }

  static constexpr std::chrono::milliseconds kSweepInterval{100};
  static constexpr std::chrono::milliseconds kStreamLinger{2000};
  using Sweeper = std::function<void(bool force)>;
  // Registers a stream's sweeper; Forget(token) before the stream goes away.
  int OnSweep(Sweeper sweeper) {
    std::lock_guard<std::mutex> lock(sweepers_mu_);
    sweepers_[next_token_] = std::move(sweeper);
    return next_token_++;
  }
  void Forget(int token) {
    std::lock_guard<std::mutex> lock(sweepers_mu_);
    sweepers_.erase(token);
  }
  void Sweep(bool force) {
    // Held while calling, so that Forget cannot return while a sweeper runs.
    std::lock_guard<std::mutex> lock(sweepers_mu_);
    for (auto& [token, sweeper] : sweepers_) sweeper(force);
  }
  // True if every RPC finished before the deadline.
  bool WaitIdle(std::chrono::steady_clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(mu_);
    return idle_.wait_until(lock, deadline, [&] { return in_flight_ == 0; });
  }
  int in_flight() {
    std::lock_guard<std::mutex> lock(mu_);
    return in_flight_;
  }

  static absl::Status ClosedStatus() {
    return absl::UnavailableError("footholdd is shutting down; retry on another server");
  }

 private:
  std::mutex mu_;
  std::condition_variable idle_;
  bool closed_ = false;
  int in_flight_ = 0;
  std::mutex sweepers_mu_;
  std::map<int, Sweeper> sweepers_;
  int next_token_ = 0;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_RPC_GATE_H_
