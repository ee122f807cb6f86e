// libFuzzer: recovery map blobs (pim::Roadmap::Deserialize and the checks against skeleton5
// the server runs on load): rejected with DATA_LOSS or another status, never a crash; a map
// that loads can be walked edge by edge and state by state.
#include <cstdint>
#include <cstdlib>

#include "core/pim/internal/roadmap.h"
#include "core/pim/internal/roadmap_check.h"
#include "core/robot/skeleton5.h"
#include "fuzz_blob.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const foothold::robot::RobotModel* model =
      new foothold::robot::RobotModel(*foothold::robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR));
  const std::string blob = foothold::fuzz::BlobFrom(data, size);
  absl::StatusOr<foothold::pim::Roadmap> map = foothold::pim::Roadmap::Deserialize(blob);
  if (!map.ok()) {
    if (map.status().message().empty()) std::abort();
    return 0;
  }
  if (!foothold::pim::CheckRoadmapFits(*map, *model).ok()) return 0;
  std::size_t edges = 0;
  for (int v = 0; v < static_cast<int>(map->vertices().size()); ++v) {
    const auto [begin, end] = map->OutEdges(v);
    for (int e = begin; e < end; ++e) edges += map->edges()[e].to >= 0;
  }
  for (foothold::pim::ContactState s = 0; s < (1u << model->num_contacts()); ++s) {
    for (int v : map->VerticesIn(s)) edges += map->vertices()[v].state == s ? 0 : 1u << 30;
  }
  if (edges != map->edges().size() || map->memory_bytes() == 0) std::abort();
  return 0;
}
