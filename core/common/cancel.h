// Cancellation of long computations: a flag the caller owns and sets, polled by every long
// loop (a build must stop within a second of `maps cancel` or shutdown, whatever its input).
// nullptr means "never cancelled".
#ifndef FOOTHOLD_CORE_COMMON_CANCEL_H_
#define FOOTHOLD_CORE_COMMON_CANCEL_H_

#include <atomic>

namespace foothold {

using CancelFlag = const std::atomic<bool>*;

inline bool Cancelled(CancelFlag flag) {
  return flag != nullptr && flag->load(std::memory_order_relaxed);
}

}  // namespace foothold

#endif  // FOOTHOLD_CORE_COMMON_CANCEL_H_
