// What a RecoveryMap shares between its copies, and the way in for tests and tools that build
// a roadmap with the internal builder's full parameters (builder.h) and want the facade on it.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_RECOVERY_MAP_DATA_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_RECOVERY_MAP_DATA_H_

#include "core/geometry/surface.h"
#include "core/pim/internal/roadmap.h"
#include "core/pim/recovery_map.h"
#include "core/robot/model.h"

namespace foothold::pim::internal {

struct RecoveryMapData {
  Roadmap roadmap;  // its info's model_fingerprint is that of `model`
  robot::RobotModel model;
  geometry::Surface surface;

  // The facade on a roadmap built for `model` on `surface` (stamps the model's fingerprint).
  static RecoveryMap Wrap(Roadmap roadmap, const robot::RobotModel& model,
                          const geometry::Surface& surface);
  // The roadmap inside a map, for the internal planner (query.h) and tests.
  static const Roadmap& RoadmapOf(const RecoveryMap& map) { return map.data_->roadmap; }
};

}  // namespace foothold::pim::internal

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_RECOVERY_MAP_DATA_H_
