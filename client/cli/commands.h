// The foothold CLI commands. Each returns the process exit code: 0 only on success; errors
// are one line on stderr ("foothold: <message> (<CODE>)").
#ifndef FOOTHOLD_CLIENT_CLI_COMMANDS_H_
#define FOOTHOLD_CLIENT_CLI_COMMANDS_H_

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

int Health(Context& ctx, const Args& args);
int SurfacesAdd(Context& ctx, const Args& args);
int SurfacesList(Context& ctx, const Args& args);
int MapsBuild(Context& ctx, const Args& args);
int MapsList(Context& ctx, const Args& args);
int MapsShow(Context& ctx, const Args& args);
int MapsDelete(Context& ctx, const Args& args);
int MapsCancel(Context& ctx, const Args& args);
int MapsExport(Context& ctx, const Args& args);
int Plan(Context& ctx, const Args& args);
int PlanBatch(Context& ctx, const Args& args);  // batch.cc

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_COMMANDS_H_
