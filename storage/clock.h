// The store's clock: wall-clock milliseconds since the Unix epoch, as its records keep times.
#ifndef FOOTHOLD_STORAGE_CLOCK_H_
#define FOOTHOLD_STORAGE_CLOCK_H_

#include <chrono>
#include <cstdint>

namespace foothold::storage {

inline int64_t NowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace foothold::storage

#endif  // FOOTHOLD_STORAGE_CLOCK_H_
