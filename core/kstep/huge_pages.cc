#include "core/kstep/huge_pages.h"

#include <sys/mman.h>

#include <cstdint>

namespace foothold::kstep::internal {

// One page more is mapped and only its 2 MiB-aligned part kept: a huge page must be aligned to
// its size.
void* MapFreshHugePages(std::size_t size) noexcept {
  void* mapped =
      mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED) return nullptr;
  const auto begin = reinterpret_cast<std::uintptr_t>(mapped);
  const std::uintptr_t aligned = (begin + kHugePage - 1) / kHugePage * kHugePage;
  if (aligned > begin) munmap(mapped, aligned - begin);
  munmap(reinterpret_cast<void*>(aligned + size), begin + kHugePage - aligned);  // > 0
  void* p = reinterpret_cast<void*>(aligned);
#ifdef MADV_HUGEPAGE
  madvise(p, size, MADV_HUGEPAGE);  // advice only: without it, 4 KiB pages
#endif
  return p;
}

}  // namespace foothold::kstep::internal
