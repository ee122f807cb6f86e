// A RecoveryQuery from the command line (plan) or from a JSON line (plan-batch). Errors name
// the flag or field.
#ifndef FOOTHOLD_CLIENT_CLI_RECOVERY_QUERY_H_
#define FOOTHOLD_CLIENT_CLI_RECOVERY_QUERY_H_

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "foothold/v1/planner.pb.h"

namespace foothold::cli {

// --start NAME|FILE, --goal standing|FILE, --torque-limit JOINT=NM (repeatable),
// --resolution M, --upright-tolerance DEG. A FILE holds a configuration: [x, z, pitch, q...]
// or {"q": [...]}.
absl::Status RecoveryQueryFromFlags(const std::string& start, const std::string& goal,
                                    const std::vector<std::string>& torque_limits,
                                    const std::string* resolution,
                                    const std::string* upright_tolerance, v1::RecoveryQuery* out);

// The configuration in `text` ([x, z, pitch, q...] or {"q": [...]}), from `where` (a quoted
// path) given to `flag`.
absl::Status ConfigurationFromText(const std::string& flag, const std::string& where,
                                   std::string_view text, v1::Configuration* out);

// {"id":..,"start":"prone"|[q...],"goal":"standing"|[q...],"torque_limits":{"elbow":5},
//  "resolution":0.02,"upright_tolerance_deg":35}; `id` is handled by the caller.
absl::Status RecoveryQueryFromJson(const nlohmann::json& doc, v1::RecoveryQuery* out);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_RECOVERY_QUERY_H_
