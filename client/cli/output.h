// What the CLI prints: JSON documents for --json and lines for people.
#ifndef FOOTHOLD_CLIENT_CLI_OUTPUT_H_
#define FOOTHOLD_CLIENT_CLI_OUTPUT_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "foothold/v1/registry.pb.h"

namespace foothold::cli {

// A coordinate as scripts should see it: 12 significant digits, 0 below a nanometre.
double Clean(double x);
// One number in a printf format (`Fmt("%.2f", x)`), for tables and text.
std::string Fmt(const char* format, double v);

nlohmann::json SurfaceJson(const v1::Surface& s);
nlohmann::json MapRecordJson(const v1::MapRecord& r);
// The export format of the issue: kind, ds, theta_max_deg, goal, points, trajectories.
nlohmann::json ExportJson(const v1::ExportMapResponse& e);
// {"feasible":..,"contacts":..,"length":..,"points":[[x,y],..]} (+ "reason" when infeasible).
nlohmann::json KStepPlanJson(const v1::KStepPlan& p);

std::string SurfaceTable(const std::vector<v1::Surface>& surfaces);
std::string MapTable(const std::vector<v1::MapRecord>& maps);
std::string MapDetails(const v1::MapRecord& r);
std::string KStepPlanText(const v1::KStepPlan& p);
// "kstep ds=0.25 theta_max=15deg goal=(8.5, 1)/0.5"
std::string SpecSummary(const v1::MapSpec& spec);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_OUTPUT_H_
