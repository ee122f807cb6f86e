// Large arrays of a build that their stage fills on its threads.
//
// std::vector's resize() value-initialises: one thread writes every byte, and takes every
// page fault of a fresh allocation, before the parallel stage writes the bytes again. An
// Array default-initialises instead (for the trivial types used here: leaves the memory
// as it is), so the first touch happens in the stage, on all its threads. Every element
// must be written before it is read.
#ifndef FOOTHOLD_CORE_KSTEP_ARRAY_H_
#define FOOTHOLD_CORE_KSTEP_ARRAY_H_

#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace foothold::kstep {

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
