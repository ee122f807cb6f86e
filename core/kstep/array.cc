#include "core/kstep/array.h"

#include <sys/mman.h>

#include <atomic>
#include <cstdint>
#include <new>

#include "core/kstep/huge_page_reserve.h"
#include "core/kstep/huge_pages.h"

namespace foothold::kstep {
namespace {

std::atomic<std::size_t> mapped_bytes{0};

// `size` (whole 2 MiB pages) from the reserve when one is kept and has them (faulted in
// already), else fresh.
void* MapHugePages(std::size_t size) {
  void* p = internal::TakeFromHugePageReserve(size);
  if (p == nullptr) p = internal::MapFreshHugePages(size);
  if (p == nullptr) throw std::bad_alloc();
  mapped_bytes.fetch_add(size, std::memory_order_relaxed);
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
  if (!internal::ReturnToHugePageReserve(p, size)) munmap(p, size);
  mapped_bytes.fetch_sub(size, std::memory_order_relaxed);
}

}  // namespace

std::size_t HeldArrayBytes(std::size_t bytes) noexcept {
  return bytes < kLargeArrayBytes ? bytes : WholeHugePages(bytes);
}

std::size_t MappedArrayBytes() noexcept { return mapped_bytes.load(std::memory_order_relaxed); }

void* AllocateArrayBytes(std::size_t bytes) {
  if (bytes < kLargeArrayBytes) {
    void* p = ::operator new(bytes);
    Populate(p, bytes);
    return p;
  }
  return MapHugePages(WholeHugePages(bytes));
}

void FreeArrayBytes(void* p, std::size_t bytes) noexcept {
  if (p == nullptr) return;
  if (bytes < kLargeArrayBytes) {
    ::operator delete(p);
    return;
  }
  UnmapHugePages(p, WholeHugePages(bytes));
}

ScratchArena::ScratchArena(std::size_t bytes) : capacity_(bytes) {
  if (bytes >= kMinHugeBytes) {
    mapped_ = WholeHugePages(bytes);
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

}  // namespace foothold::kstep
