#include "server/memory_upkeep.h"

#include <malloc.h>

#include <chrono>

#include "core/kstep/map.h"

namespace foothold::server {
namespace {

// A plan that held the last reference to an evicted map lets go within milliseconds; trimming
// a little later frees it too, and several events in a row cost one trim.
constexpr std::chrono::milliseconds kDelay{200};

}  // namespace

MemoryUpkeep::MemoryUpkeep(std::size_t reserve_bytes) : reserve_bytes_(reserve_bytes) {
  if (reserve_bytes_ > 0) {
    kstep::SetHugePageReserveTarget(reserve_bytes_);
    noted_ = true;  // the first top-up, before any build needs it
  }
  thread_ = std::thread([this] { Loop(); });
}

MemoryUpkeep::~MemoryUpkeep() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (reserve_bytes_ > 0) kstep::SetHugePageReserveTarget(0);
}

void MemoryUpkeep::Note() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    noted_ = true;
  }
  wake_.notify_all();
}

void MemoryUpkeep::Loop() {
  std::unique_lock<std::mutex> lock(mu_);
  while (!stopping_) {
    wake_.wait(lock, [&] { return stopping_ || noted_; });
    if (stopping_) return;
    wake_.wait_for(lock, kDelay, [&] { return stopping_; });
    noted_ = false;
    lock.unlock();
    malloc_trim(0);
    // After the trim: the reserve maps fresh memory, it does not reuse what the heap gave back.
    if (reserve_bytes_ > 0) kstep::TopUpHugePageReserve();
    lock.lock();
  }
}

}  // namespace foothold::server
