// Active contacts as the surface sees them: the normal and friction of the surface at each
// contact point's current position (the closest surface point; at a polygon corner the normal
// is the bisector, per core/geometry). The surface's friction overrides the robot's default.
#ifndef FOOTHOLD_CORE_STATICS_SURFACE_CONTACTS_H_
#define FOOTHOLD_CORE_STATICS_SURFACE_CONTACTS_H_

#include <vector>

#include "core/geometry/surface.h"
#include "core/statics/equilibrium.h"

namespace foothold::statics {

std::vector<ActiveContact> ContactsOnSurface(const kinematics::Kinematics& k,
                                             const geometry::Surface& surface,
                                             const std::vector<int>& contacts);

}  // namespace foothold::statics

#endif  // FOOTHOLD_CORE_STATICS_SURFACE_CONTACTS_H_
