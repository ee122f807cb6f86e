// The numbers of a URDF document that the import reads, checked as text before urdfdom parses
// them: urdfdom turns an attribute it cannot read ("nan", "1e999", "abc") into 0 and only says
// so on its console, so a link of mass "nan" was reported as "got 0".
#ifndef FOOTHOLD_CORE_ROBOT_URDF_NUMBERS_H_
#define FOOTHOLD_CORE_ROBOT_URDF_NUMBERS_H_

#include "absl/status/status.h"

class TiXmlElement;

namespace foothold::robot {

// Every attribute of <inertial> (origin, mass, inertia) of each link and of <origin>, <axis>
// and <limit> of each joint that is present must hold finite decimal numbers, as many as the
// attribute takes. InvalidArgument naming the element, the attribute and the text otherwise.
absl::Status CheckUrdfNumbers(const TiXmlElement& robot);

}  // namespace foothold::robot

#endif  // FOOTHOLD_CORE_ROBOT_URDF_NUMBERS_H_
