// A byte count for a message ("1.5 GiB"), shared by the memory checks of both K-step maps
// (internal to core/kstep and core/kstep_gravity).
#ifndef FOOTHOLD_CORE_KSTEP_HUMAN_BYTES_H_
#define FOOTHOLD_CORE_KSTEP_HUMAN_BYTES_H_

#include <string>

#include "absl/strings/str_format.h"

namespace foothold::kstep::internal {

inline std::string HumanBytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int unit = 0;
  while (bytes >= 1024.0 && unit < 6) {
    bytes /= 1024.0;
    ++unit;
  }
  return absl::StrFormat("%.3g %s", bytes, units[unit]);
}

}  // namespace foothold::kstep::internal

#endif  // FOOTHOLD_CORE_KSTEP_HUMAN_BYTES_H_
