// When a long computation must stop (after OMPL's PlannerTerminationCondition): a map build, a
// recovery query, its steering and densification, a replay. One value carries up to three
// conditions, any of which ends the work:
//  - a deadline on the steady clock (the caller's gRPC deadline, an onboard time budget);
//  - a cancel flag the caller owns and sets from any thread (`maps cancel`, a client that went
//    away, shutdown);
//  - a predicate of the caller's (e.g. "the progress callback asked to stop").
// Long loops poll ShouldStop(); once it is true they return Status(), which says why.
//
// Threading: build a Termination on one thread (the With* setters are not synchronised), then
// share it read-only. ShouldStop(), Why() and Status() are const and safe to call from any
// number of threads at once, concurrently with the owner setting the flag (CancelFlag::Cancel
// is a relaxed atomic store, ShouldStop a relaxed load: a cancel is seen within a poll or two,
// it orders nothing else). The predicate is called on every poll from the polling thread(s):
// it must be cheap and, if the work is shared by a team of threads, thread-safe.
#ifndef FOOTHOLD_CORE_COMMON_TERMINATION_H_
#define FOOTHOLD_CORE_COMMON_TERMINATION_H_

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/status.h"

namespace foothold {

// The flag a caller keeps to cancel work it started; copies share one flag.
class CancelFlag {
 public:
  CancelFlag() : set_(std::make_shared<std::atomic<bool>>(false)) {}
  void Cancel() const { set_->store(true, std::memory_order_relaxed); }
  bool cancelled() const { return set_->load(std::memory_order_relaxed); }

 private:
  friend class Termination;
  std::shared_ptr<std::atomic<bool>> set_;
};

enum class StopReason { kNone, kDeadline, kCancelled, kPredicate };

// "none", "deadline", "cancelled", "predicate".
std::string_view StopReasonName(StopReason reason);

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  // Never stops.
  Termination() = default;
  // A shared instance of the default, for parameters that take one by reference.
  static const Termination& Never();

  // Each setter returns *this, so that a condition reads as one expression:
  //   Termination().WithDeadline(t).WithFlag(flag)
  // A second deadline keeps the earlier of the two.
  Termination& WithDeadline(Clock::time_point deadline);
  Termination& WithTimeout(Clock::duration timeout) { return WithDeadline(Clock::now() + timeout); }
  Termination& WithFlag(const CancelFlag& flag);
  // `what` says what the predicate stands for in the status ("the progress callback").
  Termination& WithPredicate(std::function<bool()> stop, std::string what);

  // Cheap: one relaxed load, one clock read if there is a deadline, the predicate if any.
  bool ShouldStop() const { return Why() != StopReason::kNone; }
  // Why it should stop now; when several hold: the deadline, then the flag, then the predicate
  // (a client whose deadline passed is also cancelled by gRPC: it is told DEADLINE_EXCEEDED).
  StopReason Why() const;
  // OK while it need not stop; else DEADLINE_EXCEEDED ("<work> deadline exceeded") or
  // CANCELLED ("<work> cancelled" / "<work> stopped: <predicate's what>"). `work` names what
  // stopped, e.g. "recovery query".
  absl::Status Status(std::string_view work) const;

  const std::optional<Clock::time_point>& deadline() const { return deadline_; }

 private:
  std::optional<Clock::time_point> deadline_;
  std::shared_ptr<const std::atomic<bool>> flag_;
  std::function<bool()> predicate_;
  std::string predicate_what_;
};

}  // namespace foothold

#endif  // FOOTHOLD_CORE_COMMON_TERMINATION_H_
