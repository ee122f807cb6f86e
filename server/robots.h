// Robots in the registry: a URDF and its contact sidecar, parsed by core/robot, stored with a
// content hash; and the inputs footholdd registers by default from its deploy directory.
#ifndef FOOTHOLD_SERVER_ROBOTS_H_
#define FOOTHOLD_SERVER_ROBOTS_H_

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/robot/model.h"
#include "foothold/v1/registry.pb.h"
#include "storage/store.h"

namespace foothold::server {

struct RegisteredRobot {
  storage::PutRobotResult put;
  robot::RobotModel model;
};

// Parses (InvalidArgument with the parser's message, prefixed by the field), canonicalises the
// sidecar and stores the robot under its URDF name.
absl::StatusOr<RegisteredRobot> RegisterRobot(storage::Store& store, std::string_view urdf,
                                              std::string_view contacts_json);

v1::Robot RobotFromRow(const storage::RobotRow& row, const robot::RobotModel& model);

// Registers what is missing of the defaults under `deploy_dir`: robots/NAME.urdf with
// robots/NAME.contacts.json for skeleton5, skeleton5-deep-knee and ankle6, and
// surfaces/{flat,incline10,curved}.json. A default whose name is taken by
// other content is left alone (with a warning); an unreadable file is an error.
absl::Status RegisterDefaults(storage::Store& store, const std::string& deploy_dir);

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_ROBOTS_H_
