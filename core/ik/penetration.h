// The body against the surface: links (and the sole) may touch the surface only at the active
// contact points (thesis 4.3.1, q in C \ C_obs^o: free space, touching allowed at contacts).
//
// Rules, per body segment (RobotModel::body_segments()):
//  * no part of it may be inside an obstacle (deeper than `tolerance`);
//  * a segment whose two ends are both active contacts may lie along the surface between them
//    (an edge contact reduced to its end points, thesis 3.2: lying flat, the sole on the floor);
//  * otherwise it may touch the surface only within `tolerance` of an active contact point;
//  * every active contact must lie on the surface (within `tolerance`).
#ifndef FOOTHOLD_CORE_IK_PENETRATION_H_
#define FOOTHOLD_CORE_IK_PENETRATION_H_

#include <string>
#include <vector>

#include "core/geometry/surface.h"
#include "core/kinematics/kinematics.h"

namespace foothold::ik {

struct BodyCheck {
  bool ok = true;
  std::string reason;  // which link or contact, and what is wrong
  int segment = -1;    // offending body segment, or -1
};

BodyCheck CheckBodyAgainstSurface(const kinematics::Kinematics& k, const geometry::Surface& surface,
                                  const std::vector<int>& active_contacts, double tolerance = 1e-6);

}  // namespace foothold::ik

#endif  // FOOTHOLD_CORE_IK_PENETRATION_H_
