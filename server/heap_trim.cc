#include "server/heap_trim.h"

#include <malloc.h>

#include <chrono>

namespace foothold::server {
namespace {

// A plan that held the last reference to an evicted map lets go within milliseconds; trimming
// a little later frees it too, and several events in a row cost one trim.
constexpr std::chrono::milliseconds kDelay{200};

}  // namespace

HeapTrimmer::HeapTrimmer() : thread_([this] { Loop(); }) {}

HeapTrimmer::~HeapTrimmer() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void HeapTrimmer::Note() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    noted_ = true;
  }
  wake_.notify_all();
}

int HeapTrimmer::trims() const {
  std::lock_guard<std::mutex> lock(mu_);
  return trims_;
}

void HeapTrimmer::Loop() {
  std::unique_lock<std::mutex> lock(mu_);
  while (!stopping_) {
    wake_.wait(lock, [&] { return stopping_ || noted_; });
    if (stopping_) return;
    wake_.wait_for(lock, kDelay, [&] { return stopping_; });
    noted_ = false;
    lock.unlock();
    malloc_trim(0);
    lock.lock();
    ++trims_;
  }
}

}  // namespace foothold::server
