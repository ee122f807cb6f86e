// A fingerprint of a robot model, stored in a recovery map and its bytes so that a map is never
// planned with, or loaded for, a robot other than the one it was built for: a map's vertices
// are equilibria of that robot's masses and limits, and its edges motions of its chain.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_MODEL_FINGERPRINT_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_MODEL_FINGERPRINT_H_

#include <cstdint>

#include "core/robot/model.h"

namespace foothold::pim {

// FNV-1a (64 bits) over the model's name and every number that defines it, in order: each
// link's name, mass, centre of mass and inertia; each joint's name, origin, offset, direction,
// limits and torque limit; each contact's name, link and position; the default friction. The
// same model gives the same fingerprint on every platform (little-endian IEEE bits). Never 0.
std::uint64_t ModelFingerprint(const robot::RobotModel& model);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_MODEL_FINGERPRINT_H_
