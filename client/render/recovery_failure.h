// The word for why a recovery plan is infeasible (v1::RecoveryFailure), as the CLI's JSON and
// the pictures show it: "start", "goal", "no path"; "" for a feasible plan.
#ifndef FOOTHOLD_CLIENT_RENDER_RECOVERY_FAILURE_H_
#define FOOTHOLD_CLIENT_RENDER_RECOVERY_FAILURE_H_

#include <string>

#include "foothold/v1/planner.pb.h"

namespace foothold::render {

inline std::string RecoveryFailureName(v1::RecoveryFailure failure) {
  static constexpr const char* kNames[] = {"", "start", "goal", "no path"};  // by enum value
  const int i = static_cast<int>(failure);
  return i >= 0 && i < 4 ? kNames[i] : "";
}

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_RECOVERY_FAILURE_H_
