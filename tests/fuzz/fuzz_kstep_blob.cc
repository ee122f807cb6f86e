// libFuzzer: K-step map blobs (kstep::Map::Deserialize) on the thesis room: rejected with a
// status, never a crash; a map that loads plans from a point in the room.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/geometry/surface_json.h"
#include "core/kstep/map.h"
#include "fuzz_blob.h"

namespace {

const foothold::geometry::Surface& Room() {
  static const foothold::geometry::Surface* room = [] {
    std::ifstream in(FOOTHOLD_DEPLOY_DIR "/surfaces/thesis-room.json");
    std::stringstream text;
    text << in.rdbuf();
    return new foothold::geometry::Surface(*foothold::geometry::ParseSurfaceJson(text.str()));
  }();
  return *room;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string blob = foothold::fuzz::BlobFrom(data, size);
  absl::StatusOr<foothold::kstep::Map> map = foothold::kstep::Map::Deserialize(blob, Room());
  if (!map.ok()) {
    if (map.status().message().empty()) std::abort();
    return 0;
  }
  absl::StatusOr<foothold::kstep::Plan> plan = map->PlanFrom({1.0, 1.0}, {1.0, 0.3});
  if (!plan.ok() && plan.status().message().empty()) std::abort();
  return 0;
}
