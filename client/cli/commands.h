// The foothold CLI commands. Each returns the process exit code: 0 only on success; errors
// are one line on stderr ("foothold: <message> (<CODE>)").
#ifndef FOOTHOLD_CLIENT_CLI_COMMANDS_H_
#define FOOTHOLD_CLIENT_CLI_COMMANDS_H_

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "absl/status/status.h"
#include "args.h"
#include "foothold/client.h"

namespace foothold::cli {

struct Context {
  Client* client = nullptr;
  bool json = false;
  std::string server;
};

// Exit codes.
inline constexpr int kOk = 0;
inline constexpr int kFailed = 1;  // the server said no, or could not be reached
inline constexpr int kUsage = 2;   // the command line is wrong

int ReportError(const absl::Status& status);
// Usage errors: one stderr line, exit code 2.
int UsageError(const absl::Status& status);
// Checks the flags (the common ones are always allowed) and the positional count.
absl::Status Expect(const Args& args, std::size_t positionals, const std::string& usage,
                    std::set<std::string> flags = {});
// "" when every flag of `flags` is given, else "--FLAG is required; usage: foothold USAGE".
std::string Required(const Args& args, const std::string& usage,
                     std::initializer_list<const char*> flags);
// One line: --json output is for scripts.
void PrintJson(const nlohmann::json& j);
// Starts a build and follows it (progress bar), or only starts it with --detach; prints.
int RunBuild(Context& ctx, const Args& args, const v1::BuildMapRequest& request);

int Health(Context& ctx, const Args& args);
int SurfacesAdd(Context& ctx, const Args& args);
int SurfacesList(Context& ctx, const Args& args);
int MapsBuild(Context& ctx, const Args& args);
int MapsList(Context& ctx, const Args& args);
int MapsShow(Context& ctx, const Args& args);
int MapsDelete(Context& ctx, const Args& args);
int MapsCancel(Context& ctx, const Args& args);
int MapsExport(Context& ctx, const Args& args);
// artifact_commands.cc
int MapsExportFile(Context& ctx, const Args& args);
int MapsImport(Context& ctx, const Args& args);
int Plan(Context& ctx, const Args& args);
int PlanBatch(Context& ctx, const Args& args);  // batch.cc
// recovery_commands.cc
int RobotsAdd(Context& ctx, const Args& args);
int RobotsList(Context& ctx, const Args& args);
int MapsBuildRecovery(Context& ctx, const Args& args);
int MapsBuildGravity(Context& ctx, const Args& args);  // gravity_commands.cc
int PlanGravity(Context& ctx, const Args& args);       // gravity_commands.cc
int PlanRecovery(Context& ctx, const Args& args);
// pictures.cc
int MapsRender(Context& ctx, const Args& args);
// simulation.cc
int Simulate(Context& ctx, const Args& args);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_COMMANDS_H_
