#include "core/kstep/array.h"

#include <sys/mman.h>

#include <atomic>
#include <cstdint>
#include <new>

namespace foothold::kstep {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t MappedBytes(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

std::atomic<std::size_t> mapped_bytes{0};

// `size` (whole 2 MiB pages) advised as huge pages. One page more is mapped and only its
// 2 MiB-aligned part kept: a huge page must be aligned to its size.
void* MapHugePages(std::size_t size) {
  void* mapped =
      mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED) throw std::bad_alloc();
  const auto begin = reinterpret_cast<std::uintptr_t>(mapped);
  const std::uintptr_t aligned = (begin + kHugePage - 1) / kHugePage * kHugePage;
  if (aligned > begin) munmap(mapped, aligned - begin);
  munmap(reinterpret_cast<void*>(aligned + size), begin + kHugePage - aligned);  // > 0
  void* p = reinterpret_cast<void*>(aligned);
  mapped_bytes.fetch_add(size, std::memory_order_relaxed);
#ifdef MADV_HUGEPAGE
  madvise(p, size, MADV_HUGEPAGE);  // advice only: without it, 4 KiB pages
#endif
  return p;
}

// Below this, prefaulting is not worth its system call.
constexpr std::size_t kMinPopulateBytes = std::size_t{16} << 10;

// Faults in the pages of [p, p + bytes) in one system call (Linux 5.14 on; elsewhere a no-op):
// on the VM a fault taken page by page at first touch costs several times more, and pages
// the heap still holds are only looked up. Every page is written by the build anyway.
void Populate(void* p, std::size_t bytes) noexcept {
#ifdef MADV_POPULATE_WRITE
  if (bytes < kMinPopulateBytes) return;
  constexpr std::uintptr_t kPage = 4096;
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t begin = at / kPage * kPage;
  const std::uintptr_t end = (at + bytes + kPage - 1) / kPage * kPage;
  madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#else
  (void)p;
  (void)bytes;
#endif
}

void UnmapHugePages(void* p, std::size_t size) noexcept {
  munmap(p, size);
  mapped_bytes.fetch_sub(size, std::memory_order_relaxed);
}

}  // namespace

std::size_t HeldArrayBytes(std::size_t bytes) noexcept {
  return bytes < kLargeArrayBytes ? bytes : MappedBytes(bytes);
}

std::size_t MappedArrayBytes() noexcept { return mapped_bytes.load(std::memory_order_relaxed); }

void* AllocateArrayBytes(std::size_t bytes) {
  if (bytes < kLargeArrayBytes) {
    void* p = ::operator new(bytes);
    Populate(p, bytes);
    return p;
  }
  return MapHugePages(MappedBytes(bytes));
}

void FreeArrayBytes(void* p, std::size_t bytes) noexcept {
  if (p == nullptr) return;
  if (bytes < kLargeArrayBytes) {
    ::operator delete(p);
    return;
  }
  UnmapHugePages(p, MappedBytes(bytes));
}

ScratchArena::ScratchArena(std::size_t bytes) : capacity_(bytes) {
  if (bytes >= kMinHugeBytes) {
    mapped_ = MappedBytes(bytes);
    capacity_ = mapped_;
    begin_ = MapHugePages(mapped_);
  } else if (bytes > 0) {
    begin_ = ::operator new (bytes, std::align_val_t{64});
    Populate(begin_, bytes);
  }
}

ScratchArena::~ScratchArena() {
  if (mapped_ > 0) {
    UnmapHugePages(begin_, mapped_);
  } else if (begin_ != nullptr) {
    ::operator delete (begin_, std::align_val_t{64});
  }
}

void* ScratchArena::Take(std::size_t bytes) noexcept {
  const std::size_t aligned = (bytes + 63) / 64 * 64;
  if (bytes == 0 || aligned > capacity_ - used_) return nullptr;
  void* p = static_cast<char*>(begin_) + used_;
  used_ += aligned;
  return p;
}

void PrepareFreshMemory(void* p, std::size_t bytes) noexcept {
#ifdef MADV_HUGEPAGE
  const auto begin = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t first = (begin + kHugePage - 1) / kHugePage * kHugePage;
  const std::uintptr_t last = (begin + bytes) / kHugePage * kHugePage;
  if (first < last) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
  Populate(p, bytes);
}

}  // namespace foothold::kstep
