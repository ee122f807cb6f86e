// Counts RPCs in flight so that shutdown can drain them. gRPC's own Server::Shutdown(deadline)
// waits for client connections to go away, which idle clients never do, so it always took the
// whole grace period. Instead: close the gate (new RPCs get UNAVAILABLE), wait until the RPCs
// in flight are done or the grace period ends, then shut the server down at once.
//
// Streams that wait on their client (an open plan-batch between items) would hold the drain
// for the whole grace period: they register a callback that Close calls, and end themselves
// with ClosedStatus once the item in flight, if any, is answered.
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
    {
      std::lock_guard<std::mutex> lock(mu_);
      closed_ = true;
    }
    // Held while calling, so that Forget cannot return while a callback runs.
    std::lock_guard<std::mutex> lock(callbacks_mu_);
    for (auto& [token, callback] : on_close_) callback();
  }
  // `callback` runs once when the gate closes (at once if it is closed already); Forget(token)
  // before the object it refers to goes away.
  int OnClose(std::function<void()> callback) {
    std::unique_lock<std::mutex> lock(callbacks_mu_);
    {
      std::lock_guard<std::mutex> state(mu_);
      if (closed_) {
        lock.unlock();
        callback();
        return -1;
      }
    }
    on_close_[next_token_] = std::move(callback);
    return next_token_++;
  }
  void Forget(int token) {
    std::lock_guard<std::mutex> lock(callbacks_mu_);
    on_close_.erase(token);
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
  std::mutex callbacks_mu_;  // before mu_ when both are held
  std::map<int, std::function<void()>> on_close_;
  int next_token_ = 0;
};

// Scoped Enter/Exit for a handler that finishes before it returns.
class GatePass {
 public:
  explicit GatePass(RpcGate& gate) : gate_(gate), entered_(gate.Enter()) {}
  ~GatePass() {
    if (entered_) gate_.Exit();
  }
  bool entered() const { return entered_; }
  GatePass(const GatePass&) = delete;
  GatePass& operator=(const GatePass&) = delete;

 private:
  RpcGate& gate_;
  const bool entered_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_RPC_GATE_H_
