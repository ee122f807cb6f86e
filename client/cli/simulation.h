// Replays in MuJoCo from the CLI: `plan --simulate` and `foothold simulate --map NAME --plan
// FILE.json` (a plan as `plan --json` wrote it). The replay runs in footholdd (the Simulate
// RPC); the CLI reads and prints.
#ifndef FOOTHOLD_CLIENT_CLI_SIMULATION_H_
#define FOOTHOLD_CLIENT_CLI_SIMULATION_H_

#include <nlohmann/json.hpp>
#include <string>

#include "absl/status/statusor.h"
#include "args.h"
#include "commands.h"
#include "foothold/v1/planner.pb.h"

namespace foothold::cli {

// The plan JSON of RecoveryPlanJson back on the wire. InvalidArgument naming the field.
absl::StatusOr<v1::RecoveryPlan> RecoveryPlanFromJson(const nlohmann::json& plan);

nlohmann::json SimulationJson(const v1::Simulation& s);
std::string SimulationText(const v1::Simulation& s);

// foothold simulate --map NAME --plan FILE.json [--html FILE]
int Simulate(Context& ctx, const Args& args);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_SIMULATION_H_
