// libFuzzer: recovery map blobs as the server loads them (pim::RecoveryMap::Deserialize against
// skeleton5 on flat ground: the framing, the parts, the robot's name and fingerprint): rejected
// with DATA_LOSS or another status, never a crash; a map that loads can be walked edge by edge
// and state by state.
#include <cstdint>
#include <cstdlib>

#include "core/pim/internal/recovery_map_data.h"
#include "core/pim/recovery_map.h"
#include "core/robot/skeleton5.h"
#include "fuzz_blob.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const foothold::robot::RobotModel* model =
      new foothold::robot::RobotModel(*foothold::robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR));
  static const foothold::geometry::Surface flat = foothold::fuzz::DeploySurface("flat");
  const std::string blob = foothold::fuzz::BlobFrom(data, size);
  absl::StatusOr<foothold::pim::RecoveryMap> loaded =
      foothold::pim::RecoveryMap::Deserialize(blob, *model, flat);
  if (!loaded.ok()) {
    if (loaded.status().message().empty()) std::abort();
    return 0;
  }
  const foothold::pim::Roadmap& map = foothold::pim::internal::RecoveryMapData::RoadmapOf(*loaded);
  std::size_t edges = 0;
  for (int v = 0; v < static_cast<int>(map.vertices().size()); ++v) {
    const auto [begin, end] = map.OutEdges(v);
    for (int e = begin; e < end; ++e) edges += map.edges()[e].to >= 0;
  }
  for (foothold::pim::ContactState s = 0; s < (1u << model->num_contacts()); ++s) {
    for (int v : map.VerticesIn(s)) edges += map.vertices()[v].state == s ? 0 : 1u << 30;
  }
  int vertices = 0;
  for (const foothold::pim::StateSummary& s : loaded->states()) vertices += s.vertices;
  if (edges != map.edges().size() || vertices != loaded->num_vertices() ||
      loaded->memory_bytes() == 0) {
    std::abort();
  }
  return 0;
}
