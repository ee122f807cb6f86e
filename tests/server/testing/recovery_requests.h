// The recovery requests the server tests and benchmarks send: a map of skeleton5 on the flat
// ground, and a plan from prone with the elbow weakened.
#ifndef FOOTHOLD_TESTS_SERVER_TESTING_RECOVERY_REQUESTS_H_
#define FOOTHOLD_TESTS_SERVER_TESTING_RECOVERY_REQUESTS_H_

#include <string>

#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"

namespace foothold::testing {

inline v1::BuildMapRequest RecoveryBuild(const std::string& name, double lattice_step) {
  v1::BuildMapRequest build;
  build.set_name(name);
  build.set_surface("flat");
  build.mutable_spec()->mutable_recovery()->set_robot("skeleton5");
  build.mutable_spec()->mutable_recovery()->set_lattice_step(lattice_step);
  return build;
}

// From prone, every joint at the map's build limit but the elbow, at `elbow` Nm.
inline v1::PlanRequest ProneReplan(const std::string& map, double elbow) {
  v1::PlanRequest request;
  request.set_map(map);
  request.mutable_recovery()->set_start_named("prone");
  (*request.mutable_recovery()->mutable_torque_limits())["elbow"] = elbow;
  return request;
}

}  // namespace foothold::testing

#endif  // FOOTHOLD_TESTS_SERVER_TESTING_RECOVERY_REQUESTS_H_
