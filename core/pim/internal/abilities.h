// What a robot can do, said when it is registered: which named fallen poses it has
// (named_poses.h) and whether it can stand at all (standing.h: upright, its centre of mass inside
// the feet by the margin, in equilibrium under its own torque limits). Both on flat ground: a
// property of the robot, not of a terrain.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_ABILITIES_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_ABILITIES_H_

#include <string>
#include <vector>

#include "core/robot/model.h"

namespace foothold::pim {

struct Abilities {
  std::vector<std::string> fallen_poses;   // the named poses that rest on flat ground
  std::vector<std::string> missing_poses;  // "name: why not", one per other named pose
  bool can_stand = false;
  std::string cannot_stand;  // why not, when it cannot
};

// Bounded work for any valid model (the standing grid is sampled for many joints).
Abilities AssessOnFlatGround(const robot::RobotModel& model, double margin);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_ABILITIES_H_
