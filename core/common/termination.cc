#include "core/common/termination.h"

#include <utility>

namespace foothold {

std::string_view StopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::kNone:
      return "none";
    case StopReason::kDeadline:
      return "deadline";
    case StopReason::kCancelled:
      return "cancelled";
    case StopReason::kPredicate:
      return "predicate";
  }
  return "unknown";
}

const Termination& Termination::Never() {
  static const Termination never;
  return never;
}

Termination& Termination::WithDeadline(Clock::time_point deadline) {
  if (!deadline_ || deadline < *deadline_) deadline_ = deadline;
  return *this;
}

Termination& Termination::WithFlag(const CancelFlag& flag) {
  flag_ = flag.set_;
  return *this;
}

Termination& Termination::WithPredicate(std::function<bool()> stop, std::string what) {
  predicate_ = std::move(stop);
  predicate_what_ = std::move(what);
  return *this;
}

StopReason Termination::Why() const {
  if (deadline_ && Clock::now() >= *deadline_) return StopReason::kDeadline;
  if (flag_ && flag_->load(std::memory_order_relaxed)) return StopReason::kCancelled;
  if (predicate_ && predicate_()) return StopReason::kPredicate;
  return StopReason::kNone;
}

absl::Status Termination::Status(std::string_view work) const {
  switch (Why()) {
    case StopReason::kNone:
      return absl::OkStatus();
    case StopReason::kDeadline:
      return absl::DeadlineExceededError(std::string(work) + " deadline exceeded");
    case StopReason::kCancelled:
      return absl::CancelledError(std::string(work) + " cancelled");
    case StopReason::kPredicate:
      return absl::CancelledError(std::string(work) + " stopped: " + predicate_what_);
  }
  return absl::OkStatus();
}

}  // namespace foothold
