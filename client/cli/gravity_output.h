// What the CLI prints for kstep-gravity maps and plans (JSON for --json, lines for people).
#ifndef FOOTHOLD_CLIENT_CLI_GRAVITY_OUTPUT_H_
#define FOOTHOLD_CLIENT_CLI_GRAVITY_OUTPUT_H_

#include <nlohmann/json.hpp>
#include <string>

#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"

namespace foothold::cli {

nlohmann::json GravityParamsJson(const v1::KStepGravityParams& p);
// "kstep-gravity ds=0.25 bins=8 speed=4..12 dv_max=3 gravity=(0,-9.81) theta_max=15deg goal=..."
std::string GravitySpecSummary(const v1::KStepGravityParams& p);
nlohmann::json GravityExportJson(const std::string& name, const v1::KStepGravityExport& e);
// {"feasible", "contacts", "time", "gravity", "flights": [{"from", "velocity", "duration",
// "to", "arrival_velocity"}], "contacts_at": [{"point", "velocity_after"}]} (+ "reason").
nlohmann::json GravityPlanJson(const v1::KStepGravityPlan& p);
std::string GravityPlanText(const v1::KStepGravityPlan& p);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_GRAVITY_OUTPUT_H_
