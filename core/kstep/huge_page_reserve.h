// The huge-page reserve's side that array.cc uses (internal to core/kstep; the public side,
// what the reserve is for and how to keep it, is in map.h).
#ifndef FOOTHOLD_CORE_KSTEP_HUGE_PAGE_RESERVE_H_
#define FOOTHOLD_CORE_KSTEP_HUGE_PAGE_RESERVE_H_

#include <cstddef>

namespace foothold::kstep::internal {

// `size` bytes (whole 2 MiB pages, 2 MiB aligned, faulted in) from the reserve, or nullptr
// when no piece of it is that large. Thread-safe.
void* TakeFromHugePageReserve(std::size_t size) noexcept;
// Keeps [p, p + size) (whole 2 MiB pages of an array being freed) in the reserve when that
// stays within its target; false: the caller unmaps them. Thread-safe.
bool ReturnToHugePageReserve(void* p, std::size_t size) noexcept;

}  // namespace foothold::kstep::internal

#endif  // FOOTHOLD_CORE_KSTEP_HUGE_PAGE_RESERVE_H_
