// Gives freed heap back to the system after maps go away. glibc keeps freed memory in its
// arenas, and maps of megabytes are built on a build thread, loaded on gRPC threads and freed
// on whichever drops the last reference: with --cache-mb 16 over 12 maps footholdd's RSS
// stood at 88 MB while 18.6 MB of heap was in use (issue 15). MapManager notes every event
// that frees a map (an eviction, a delete, a build's end, a load); a thread then trims.
#ifndef FOOTHOLD_SERVER_HEAP_TRIM_H_
#define FOOTHOLD_SERVER_HEAP_TRIM_H_

#include <condition_variable>
#include <mutex>
#include <thread>

namespace foothold::server {

class HeapTrimmer {
 public:
  HeapTrimmer();
  ~HeapTrimmer();
  HeapTrimmer(const HeapTrimmer&) = delete;
  HeapTrimmer& operator=(const HeapTrimmer&) = delete;

  // Memory was (or is about to be) freed: trim soon, once.
  void Note();
  int trims() const;

 private:
  void Loop();

  mutable std::mutex mu_;
  std::condition_variable wake_;
  bool noted_ = false;
  bool stopping_ = false;
  int trims_ = 0;
  std::thread thread_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_HEAP_TRIM_H_
