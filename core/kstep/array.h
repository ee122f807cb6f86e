// Large arrays of a build that their stage fills on its threads.
//
// std::vector's resize() value-initialises: one thread writes every byte before the parallel
// stage writes the bytes again. An Array default-initialises instead (for the trivial types
// used here: leaves the memory as it is). Every element must be written before it is read.
//
// Faulting fresh memory in is the other cost: on the 2-core VM a 4 KiB page fault taken at
// first touch costs microseconds, and a build at ds 0.05 touches about 20 MB, so those faults
// were more than half of its time (bench_kstep, page-faults in the profile). Arrays of at least
// kLargeArrayBytes therefore get whole 2 MiB pages of their own, advised as transparent huge
// pages (one fault per 2 MiB; where the kernel gives none, 4 KiB pages as before), and smaller
// ones have their pages faulted in with one system call when they are allocated.
#ifndef FOOTHOLD_CORE_KSTEP_ARRAY_H_
#define FOOTHOLD_CORE_KSTEP_ARRAY_H_

#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace foothold::kstep {

// From this size an array is rounded up to whole 2 MiB pages; below it, operator new. The
// rounding is memory held but not used, up to 3/4 of the smallest (at ds 0.05 the 4-byte
// arrays are 0.95 MiB), under a tenth of those at ds 0.02.
inline constexpr std::size_t kLargeArrayBytes = std::size_t{512} << 10;

// Memory for an Array: operator new (its pages faulted in with one system call, array.cc), or
// huge-page-advised anonymous memory from kLargeArrayBytes on; freed with the same byte count.
// Throws std::bad_alloc.
void* AllocateArrayBytes(std::size_t bytes);
void FreeArrayBytes(void* p, std::size_t bytes) noexcept;

// What an allocation of `bytes` holds: `bytes`, or whole 2 MiB pages from kLargeArrayBytes on.
std::size_t HeldArrayBytes(std::size_t bytes) noexcept;

// Bytes the process holds in arrays with pages of their own (not the heap's: malloc's
// statistics do not see them), for accounting and tests. Thread-safe.
std::size_t MappedArrayBytes() noexcept;

// One region for the temporary arrays of a build, freed together. From kMinHugeBytes on it
// is whole huge pages, so the arrays share their rounding (at ds 0.05, 6 MB in 3 huge pages
// instead of five arrays of 1-2 MB in 2 MiB each); below, one operator new, whose memory the
// heap can give to the next build or to the successor index after it (huge pages there lost:
// zeroing 2 MiB costs about 30 faults of 4 KiB here). Arrays taken from it must not outlive
// it. Not thread-safe: the build allocates on its calling thread.
class ScratchArena {
 public:
  static constexpr std::size_t kMinHugeBytes = std::size_t{2} << 20;
  explicit ScratchArena(std::size_t bytes);
  ~ScratchArena();
  ScratchArena(const ScratchArena&) = delete;
  ScratchArena& operator=(const ScratchArena&) = delete;

  // `bytes` of the region (64-byte aligned), or nullptr when they do not fit.
  void* Take(std::size_t bytes) noexcept;
  bool Holds(const void* p) const noexcept {
    return p >= begin_ && p < static_cast<const char*>(begin_) + capacity_;
  }

 private:
  void* begin_ = nullptr;
  std::size_t capacity_ = 0;  // what Take may hand out
  std::size_t mapped_ = 0;    // the region's size when it is huge pages, else 0
  std::size_t used_ = 0;
};

// An Array allocator; one built with an arena takes its memory there while it fits (freeing
// it is then a no-op), otherwise AllocateArrayBytes.
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
  using value_type = T;
  using is_always_equal = std::false_type;
  using propagate_on_container_copy_assignment = std::true_type;
  using propagate_on_container_move_assignment = std::true_type;
  using propagate_on_container_swap = std::true_type;
  DefaultInitAllocator() = default;
  explicit DefaultInitAllocator(ScratchArena* arena_in) noexcept : arena(arena_in) {}
  template <typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>& other) noexcept  // NOLINT: rebinding
      : arena(other.arena) {}
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  T* allocate(std::size_t n) {
    if (arena != nullptr) {
      if (void* p = arena->Take(n * sizeof(T))) return static_cast<T*>(p);
    }
    return static_cast<T*>(AllocateArrayBytes(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (arena != nullptr && arena->Holds(p)) return;
    FreeArrayBytes(p, n * sizeof(T));
  }
  friend bool operator==(const DefaultInitAllocator& a, const DefaultInitAllocator& b) noexcept {
    return a.arena == b.arena;
  }
  friend bool operator!=(const DefaultInitAllocator& a, const DefaultInitAllocator& b) noexcept {
    return a.arena != b.arena;
  }
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  ScratchArena* arena = nullptr;
};

template <typename T>
using Array = std::vector<T, DefaultInitAllocator<T>>;

// Memory `array` holds, with the rounding of its pages (an array taken from a scratch arena
// is counted as if it had its own).
template <typename T>
std::size_t HeldBytes(const Array<T>& array) noexcept {
  return array.capacity() == 0 ? 0 : HeldArrayBytes(array.capacity() * sizeof(T));
}

// An empty Array whose memory will come from `arena` (nullptr: its own allocations).
template <typename T>
Array<T> ScratchArray(ScratchArena* arena) {
  return Array<T>(DefaultInitAllocator<T>(arena));
}

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_ARRAY_H_
