// Anonymous memory in whole 2 MiB pages at 2 MiB boundaries, advised as transparent huge pages
// (internal to core/kstep: the arrays of array.h and the reserve of huge_page_reserve.h).
#ifndef FOOTHOLD_CORE_KSTEP_HUGE_PAGES_H_
#define FOOTHOLD_CORE_KSTEP_HUGE_PAGES_H_

#include <cstddef>

namespace foothold::kstep {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

inline constexpr std::size_t WholeHugePages(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

namespace internal {

// `size` bytes (whole 2 MiB pages), 2 MiB aligned, not yet faulted in; nullptr when the system
// refuses. Freed with munmap, in any whole-page parts.
void* MapFreshHugePages(std::size_t size) noexcept;

}  // namespace internal
}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_HUGE_PAGES_H_
