// The daemon's memory between builds: the heap's free memory goes back to the system, and the
// K-step builds' huge-page reserve is faulted in full again, both on one thread off the RPCs'
// path.
//
// Trimming: glibc keeps freed memory in its arenas, and maps of megabytes are built on a build
// thread, loaded on gRPC threads and freed on whichever drops the last reference: with
// --cache-mb 16 over 12 maps footholdd's RSS stood at 88 MB while 18.6 MB of heap was in use
// (issue 15). The reserve (kstep::SetHugePageReserveTarget, core/kstep/map.h): a daemon keeps
// the maps it builds, so each build would fault in pages nobody held, over 1 ms per 2 MiB on a
// VM whose host takes freed memory back (docs/numbers.md). MapManager notes every event that
// frees or takes memory (an eviction, a delete, a build's end, a load); the thread then does
// both.
#ifndef FOOTHOLD_SERVER_MEMORY_UPKEEP_H_
#define FOOTHOLD_SERVER_MEMORY_UPKEEP_H_

#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>

namespace foothold::server {

class MemoryUpkeep {
 public:
  // Keeps `reserve_bytes` of huge pages faulted in for K-step builds (0: none), filled at once.
  // The reserve is the process's: one MemoryUpkeep with a reserve at a time.
  explicit MemoryUpkeep(std::size_t reserve_bytes = 0);
  ~MemoryUpkeep();  // releases the reserve it kept
  MemoryUpkeep(const MemoryUpkeep&) = delete;
  MemoryUpkeep& operator=(const MemoryUpkeep&) = delete;

  // Memory was (or is about to be) freed or taken: trim and top up soon, once.
  void Note();

 private:
  void Loop();

  const std::size_t reserve_bytes_;
  mutable std::mutex mu_;
  std::condition_variable wake_;
  bool noted_ = false;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_MEMORY_UPKEEP_H_
