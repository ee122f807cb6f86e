// libFuzzer: K-step map blobs (kstep::Map::Deserialize) on the thesis room: rejected with a
// status, never a crash; a map that loads plans from a point in the room.
#include <cstdint>
#include <cstdlib>

#include "core/kstep/map.h"
#include "fuzz_blob.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const foothold::geometry::Surface room = foothold::fuzz::DeploySurface("thesis-room");
  const std::string blob = foothold::fuzz::BlobFrom(data, size);
  absl::StatusOr<foothold::kstep::Map> map = foothold::kstep::Map::Deserialize(blob, room);
  if (!map.ok()) {
    if (map.status().message().empty()) std::abort();
    return 0;
  }
  absl::StatusOr<foothold::kstep::Plan> plan = map->PlanFrom({1.0, 1.0}, {1.0, 0.3});
  if (!plan.ok() && plan.status().message().empty()) std::abort();
  return 0;
}
