#include "core/robot/skeleton5.h"

#include "core/robot/urdf_import.h"

namespace foothold::robot::skeleton5 {

absl::StatusOr<RobotModel> Load(const std::string& deploy_dir) {
  return LoadRobotFiles(deploy_dir + "/robots/skeleton5.urdf",
                        deploy_dir + "/robots/skeleton5.contacts.json");
}

}  // namespace foothold::robot::skeleton5
