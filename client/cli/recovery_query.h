// A RecoveryQuery from the command line (plan) or from a JSON line (plan-batch). Errors name
// the flag or field.
#ifndef FOOTHOLD_CLIENT_CLI_RECOVERY_QUERY_H_
#define FOOTHOLD_CLIENT_CLI_RECOVERY_QUERY_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "foothold/v1/planner.pb.h"

namespace foothold::cli {

// The recovery flags of `plan`, as given (numbers still text).
struct RecoveryFlags {
  std::string start;                             // --start NAME|FILE
  std::string goal = "standing";                 // --goal standing|FILE
  std::vector<std::string> torque_limits;        // --torque-limit JOINT=NM, repeatable
  std::optional<std::string> resolution;         // --resolution M
  std::optional<std::string> upright_tolerance;  // --upright-tolerance DEG
  std::optional<std::string> stability_margin;   // --stability-margin M
  std::optional<std::string> settle_tolerance;   // --settle-tolerance M
};

// A FILE holds a configuration: [x, z, pitch, q...] or {"q": [...]}.
absl::Status RecoveryQueryFromFlags(const RecoveryFlags& flags, v1::RecoveryQuery* out);

// The configuration in `text` ([x, z, pitch, q...] or {"q": [...]}), from `where` (a quoted
// path) given to `flag`.
absl::Status ConfigurationFromText(const std::string& flag, const std::string& where,
                                   std::string_view text, v1::Configuration* out);

// {"id":..,"start":"prone"|[q...],"goal":"standing"|[q...],"torque_limits":{"elbow":5},
//  "resolution":0.02,"upright_tolerance_deg":35,"stability_margin":0.02,
//  "settle_tolerance":0.02,"grow":true}; `id` is handled by the caller.
absl::Status RecoveryQueryFromJson(const nlohmann::json& doc, v1::RecoveryQuery* out);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_RECOVERY_QUERY_H_
