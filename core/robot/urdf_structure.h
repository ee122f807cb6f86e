// Structural check of a URDF document before urdfdom parses it: urdfdom only reports failures
// to its console, so the chain rules (one root, no cycle, no branch, links that exist) are
// checked here to give one clear message.
#ifndef FOOTHOLD_CORE_ROBOT_URDF_STRUCTURE_H_
#define FOOTHOLD_CORE_ROBOT_URDF_STRUCTURE_H_

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace foothold::robot {

struct UrdfChain {
  std::string robot_name;
  std::vector<std::string> links;   // root first, in chain order
  std::vector<std::string> joints;  // joints[i] connects links[i] to links[i + 1]
};

// Precondition: `urdf_xml` is UTF-8 without NUL bytes (ParseRobot checks it; TinyXML reads
// past the end of a cut UTF-8 sequence).
absl::StatusOr<UrdfChain> CheckUrdfChain(std::string_view urdf_xml);

}  // namespace foothold::robot

#endif  // FOOTHOLD_CORE_ROBOT_URDF_STRUCTURE_H_
