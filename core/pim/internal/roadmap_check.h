// The consistency of a recovery map read back from bytes: Roadmap::Deserialize checks its
// checksum and framing, these check what the bytes say, so that a blob that passes its
// checksum but lies (a state of 2^32, a NaN pose, an edge to nowhere) is refused as DATA_LOSS
// instead of crashing the reader (issue 15: std::bad_alloc in Roadmap's state index).
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_ROADMAP_CHECK_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_ROADMAP_CHECK_H_

#include <cstddef>
#include <vector>

#include "absl/status/status.h"
#include "core/pim/internal/roadmap.h"
#include "core/robot/model.h"

namespace foothold::pim {

inline constexpr int kMaxRoadmapDofs = robot::kBaseDofs + robot::kMaxJoints;

// The fewest bytes a vertex and an edge take in Serialize's form: a count of them is checked
// against the bytes left before anything is allocated for them.
std::size_t MinVertexBytes(int dofs, int joints);
std::size_t MinEdgeBytes(int joints);

// What holds for any map the builder makes: every pose kBaseDofs + joints finite values;
// states non-empty and within kMaxContacts contacts; needs with an entry per joint (and cap),
// none NaN or negative; edges between existing vertices, of a known kind, direction -1, 0 or
// +1, contact -1 or within kMaxContacts, finite shift and travel; a positive finite lattice
// step, resolution and build limit per joint. DATA_LOSS naming the first part that is not so.
absl::Status CheckRoadmapParts(const RecoveryMapInfo& info, const std::vector<Vertex>& vertices,
                               const std::vector<Edge>& edges);

// That the map fits `model`: its dofs and joints, every state and contact within its contacts.
absl::Status CheckRoadmapFits(const Roadmap& map, const robot::RobotModel& model);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_ROADMAP_CHECK_H_
