// One line of `foothold plan-batch` (a JSON object) as a PlanBatchItem: a kstep-gravity query
// when it has a velocity, a K-step query when it has a direction (or a two-number start), else
// a recovery query (recovery_query.h).
#ifndef FOOTHOLD_CLIENT_CLI_BATCH_LINE_H_
#define FOOTHOLD_CLIENT_CLI_BATCH_LINE_H_

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "absl/status/status.h"
#include "foothold/v1/planner.pb.h"

namespace foothold::cli {

// Lines of more than this are refused (and end the batch: where the next one starts is
// unknown).
inline constexpr std::size_t kMaxLineBytes = 1 << 20;

// Parses line `lineno` for map `map` into `item`; `id` is set as soon as it is known (also for
// errors). INVALID_ARGUMENT naming the line and the field.
absl::Status ParseBatchLine(const std::string& line, const std::string& map, std::size_t lineno,
                            v1::PlanBatchItem* item, nlohmann::json* id);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_BATCH_LINE_H_
