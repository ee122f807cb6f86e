// Import a planar robot from URDF (the ecosystem's format) plus a small JSON sidecar that names
// the contact points, which URDF has no element for.
//
// URDF rules: the links and joints must form one serial chain from the root link (the floating
// base). Revolute and continuous joints must turn about the plane normal, the y axis (either
// sign); their origins may only pitch (rotate about y). Fixed joints are merged into their
// parent link. Every movable link needs a positive mass; y offsets are ignored (they do not
// change planar motion). Each revolute or continuous joint needs a positive effort limit
// (its torque limit); a continuous joint has no position limits.
//
// Sidecar (positions are [x, z] in the named link's URDF frame):
//   {"robot": "skeleton5",                 // optional; if present must equal the URDF name
//    "friction": 0.6,                      // optional default friction coefficient
//    "contacts": [{"name": "heel", "link": "shin", "position": [0, 0]}, ...]}
//
// Errors are InvalidArgument with one message naming the item at fault. Both texts must be
// UTF-8 without NUL bytes; anything else is refused before an XML parser sees it.
#ifndef FOOTHOLD_CORE_ROBOT_URDF_IMPORT_H_
#define FOOTHOLD_CORE_ROBOT_URDF_IMPORT_H_

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/robot/model.h"

namespace foothold::robot {

absl::StatusOr<RobotModel> ParseRobot(std::string_view urdf_xml, std::string_view contacts_json);

// Thin helper: read both files (NotFound if one cannot be read) and parse them.
absl::StatusOr<RobotModel> LoadRobotFiles(const std::string& urdf_path,
                                          const std::string& contacts_path);

}  // namespace foothold::robot

#endif  // FOOTHOLD_CORE_ROBOT_URDF_IMPORT_H_
