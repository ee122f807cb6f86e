// What the CLI prints for robots and recovery plans: JSON for --json and lines for people.
#ifndef FOOTHOLD_CLIENT_CLI_RECOVERY_OUTPUT_H_
#define FOOTHOLD_CLIENT_CLI_RECOVERY_OUTPUT_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "foothold/v1/registry.pb.h"

namespace foothold::cli {

nlohmann::json RobotJson(const v1::Robot& r);
std::string RobotTable(const std::vector<v1::Robot>& robots);
nlohmann::json RecoveryParamsJson(const v1::RecoveryParams& p);
nlohmann::json RecoveryStatsJson(const v1::RecoveryStats& s);
// {"kind":"recovery","name":..,"robot":..,"surface":..,"lattice_step":..,"seed":..,
//  "build_limits":{..},"resolution":..,"translation_invariant":..,"stability_margin":..,
//  "coarsest_step":.. (0: a regular lattice),"num_vertices":..,"num_edges":..,
//  "states":[{"state":"heel+toe","vertices":..,"edges":..},..],
//  "coverage":{"positions":[m,..],"contacts":[n,..]}} (where the map's contacts rest along the
//  ground: RecoveryExport.lattice_positions and contacts_at)
nlohmann::json RecoveryExportJson(const std::string& name, const v1::RecoveryExport& e);
// {"feasible":..,"contact_changes":..,"states":[..],"length":..,"peak_ratio":{..},
//  "waypoints":[{"q":[..],"state":..,"contacts":[..],"points":{name:[x,z]},"tau":{..},
//  "forces":{name:[fx,fz]}}]} (+ "failure", "reason" when infeasible).
nlohmann::json RecoveryPlanJson(const v1::RecoveryPlan& p);
// Contact-state sequence, peak ratio per joint, length, waypoint count.
std::string RecoveryPlanText(const v1::RecoveryPlan& p);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_RECOVERY_OUTPUT_H_
