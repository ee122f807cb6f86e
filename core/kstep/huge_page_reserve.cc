#include "core/kstep/huge_page_reserve.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <vector>

#include "core/kstep/huge_pages.h"
#include "core/kstep/map.h"

namespace foothold::kstep {
namespace {

// A run of whole huge pages the reserve holds, faulted in.
struct Piece {
  std::uintptr_t begin = 0;
  std::size_t size = 0;
  std::uintptr_t end() const { return begin + size; }
};

struct Reserve {
  Reserve() { pieces.reserve(64); }  // inserting seldom allocates: it runs in noexcept calls
  std::mutex mu;
  std::size_t target = 0;
  std::size_t held = 0;
  std::vector<Piece> pieces;  // by address; adjacent pieces are merged
  std::mutex topping;         // one top-up at a time (taken before mu, never while holding it)
};

Reserve& TheReserve() {
  static Reserve* reserve = new Reserve;  // never destroyed: arrays may be freed at exit
  return *reserve;
}

// Inserts a piece in address order, merging it with its neighbours. Caller holds mu.
void Insert(Reserve& r, Piece piece) {
  auto at = std::lower_bound(r.pieces.begin(), r.pieces.end(), piece.begin,
                             [](const Piece& p, std::uintptr_t b) { return p.begin < b; });
  if (at != r.pieces.end() && piece.end() == at->begin) {
    at->begin = piece.begin;
    at->size += piece.size;
  } else {
    at = r.pieces.insert(at, piece);
  }
  if (at != r.pieces.begin()) {
    auto before = at - 1;
    if (before->end() == at->begin) {
      before->size += at->size;
      r.pieces.erase(at);
    }
  }
  r.held += piece.size;
}

// Unmaps pieces, the smallest first (a large piece serves more arrays), until at most
// `keep` bytes are held. Caller holds mu.
void ShrinkTo(Reserve& r, std::size_t keep) {
  while (r.held > keep) {
    auto smallest =
        std::min_element(r.pieces.begin(), r.pieces.end(),
                         [](const Piece& a, const Piece& b) { return a.size < b.size; });
    const std::size_t excess = r.held - keep;
    if (smallest->size <= excess) {
      munmap(reinterpret_cast<void*>(smallest->begin), smallest->size);
      r.held -= smallest->size;
      r.pieces.erase(smallest);
    } else {  // the piece's tail; excess is whole pages as both counts are
      munmap(reinterpret_cast<void*>(smallest->end() - excess), excess);
      smallest->size -= excess;
      r.held -= excess;
    }
  }
}

// Writes every page of [p, p + size) so the kernel backs it now.
void FaultIn(void* p, std::size_t size) noexcept {
#ifdef MADV_POPULATE_WRITE
  if (madvise(p, size, MADV_POPULATE_WRITE) == 0) return;
#endif
  constexpr std::size_t kPage = 4096;
  auto* bytes = static_cast<volatile char*>(p);
  for (std::size_t at = 0; at < size; at += kPage) bytes[at] = 0;
}

}  // namespace

void SetHugePageReserveTarget(std::size_t bytes) noexcept {
  Reserve& r = TheReserve();
  std::lock_guard<std::mutex> lock(r.mu);
  r.target = WholeHugePages(bytes);
  ShrinkTo(r, r.target);
}

std::size_t HugePageReserveTarget() noexcept {
  Reserve& r = TheReserve();
  std::lock_guard<std::mutex> lock(r.mu);
  return r.target;
}

std::size_t TopUpHugePageReserve() noexcept {
  Reserve& r = TheReserve();
  std::lock_guard<std::mutex> topping(r.topping);
  std::size_t missing = 0;
  {
    std::lock_guard<std::mutex> lock(r.mu);
    missing = r.target > r.held ? r.target - r.held : 0;
  }
  if (missing == 0) return 0;
  // The faults happen here, without the lock: builds keep taking what is there meanwhile.
  void* p = internal::MapFreshHugePages(missing);
  if (p == nullptr) return 0;
  FaultIn(p, missing);
  std::lock_guard<std::mutex> lock(r.mu);
  Insert(r, Piece{reinterpret_cast<std::uintptr_t>(p), missing});
  ShrinkTo(r, r.target);  // the target may have been lowered meanwhile
  return missing;
}

std::size_t HugePageReserveBytes() noexcept {
  Reserve& r = TheReserve();
  std::lock_guard<std::mutex> lock(r.mu);
  return r.held;
}

std::size_t HugePageReserveLargestPiece() noexcept {
  Reserve& r = TheReserve();
  std::lock_guard<std::mutex> lock(r.mu);
  std::size_t largest = 0;
  for (const Piece& p : r.pieces) largest = std::max(largest, p.size);
  return largest;
}

namespace internal {

void* TakeFromHugePageReserve(std::size_t size) noexcept {
  Reserve& r = TheReserve();
  std::lock_guard<std::mutex> lock(r.mu);
  // The smallest piece that fits, so large pieces stay whole for large arrays.
  auto best = r.pieces.end();
  for (auto it = r.pieces.begin(); it != r.pieces.end(); ++it) {
    if (it->size >= size && (best == r.pieces.end() || it->size < best->size)) best = it;
  }
  if (best == r.pieces.end()) return nullptr;
  void* p = reinterpret_cast<void*>(best->begin);
  best->begin += size;
  best->size -= size;
  if (best->size == 0) r.pieces.erase(best);
  r.held -= size;
  return p;
}

bool ReturnToHugePageReserve(void* p, std::size_t size) noexcept {
  Reserve& r = TheReserve();
  std::lock_guard<std::mutex> lock(r.mu);
  if (r.held + size > r.target) return false;
  Insert(r, Piece{reinterpret_cast<std::uintptr_t>(p), size});
  return true;
}

}  // namespace internal
}  // namespace foothold::kstep
