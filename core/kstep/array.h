// Large arrays of a build that their stage fills on its threads.
//
// std::vector's resize() value-initialises: one thread writes every byte, and takes every
// page fault of a fresh allocation, before the parallel stage writes the bytes again. An
// Array default-initialises instead (for the trivial types used here: leaves the memory
// as it is), so the first touch happens in the stage, on all its threads. Every element
// must be written before it is read.
//
// Faulting fresh memory in is the other cost: on the 2-core VM a 4 KiB page fault costs
// microseconds, and a build at ds 0.05 touches about 20 MB, so 4 KiB pages took more than
// half of its time (bench_kstep, page-faults in the profile). Arrays of at least
// kLargeArrayBytes therefore get whole 2 MiB pages of their own, advised as transparent huge
// pages: one fault per 2 MiB. Where the kernel gives no huge pages they fault as before.
#ifndef FOOTHOLD_CORE_KSTEP_ARRAY_H_
#define FOOTHOLD_CORE_KSTEP_ARRAY_H_

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace foothold::kstep {

// From this size an array is rounded up to whole 2 MiB pages; below it, operator new. The
// rounding is memory held but not used, up to 3/4 of the smallest (at ds 0.05 the 4-byte
// arrays are 0.95 MiB), under a tenth of those at ds 0.02.
inline constexpr std::size_t kLargeArrayBytes = std::size_t{512} << 10;

// Memory for an Array: operator new, or huge-page-advised anonymous memory from
// kLargeArrayBytes on; freed with the same byte count. Throws std::bad_alloc.
void* AllocateArrayBytes(std::size_t bytes);
void FreeArrayBytes(void* p, std::size_t bytes) noexcept;

// Advises the whole 2 MiB pages inside [p, p + bytes), memory not allocated here (a
// std::vector's), as transparent huge pages before its first touch. Advice only.
void AdviseHugePages(void* p, std::size_t bytes) noexcept;

template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
  using value_type = T;
  DefaultInitAllocator() = default;
  template <typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}  // NOLINT: rebinding
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  T* allocate(std::size_t n) { return static_cast<T*>(AllocateArrayBytes(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { FreeArrayBytes(p, n * sizeof(T)); }
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <typename T>
using Array = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_ARRAY_H_
