// foothold: the command-line client of footholdd.
#include <grpc/support/log.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "command_line.h"
#include "commands.h"
#include "text.h"
#include "text/quote.h"

namespace {

constexpr const char* kHelp =
    R"(usage: foothold [--server TARGET] [--json] [--timeout S] [--token T] [--tls-ca PEM] COMMAND ...

  health
  surfaces add FILE.json [--name NAME]
  surfaces list
  robots add FILE.urdf --contacts FILE.json
  robots list
  maps build --kind kstep --surface NAME --ds DS [--theta-max DEG] --goal X,Y,R --name NAME [--detach]
  maps build --kind recovery --robot NAME --surface NAME --name NAME [--step M]
             [--coarsest-step M] [--seed N] [--build-limit JOINT=NM ...]
             [--stability-margin M] [--detach]
  maps build --kind kstep-gravity --surface NAME --ds DS --speed-bins N --speed-min V
             --speed-max V --dv-max V [--theta-max DEG] [--gravity GX,GY] --goal X,Y,R --name NAME
  maps list
  maps show NAME
  maps delete NAME
  maps cancel NAME
  maps export NAME --json
  maps export NAME --file PATH         the map as an artifact file (checksummed, content-addressed)
  maps import PATH [--name NAME]       load an artifact (refused if corrupt, truncated or conflicting)
  maps render NAME [--svg FILE] [--html FILE]
  plan --map NAME --start X,Y --direction DX,DY [--svg FILE] [--html FILE]   (kstep map)
  plan --map NAME --start X,Y --velocity VX,VY [--svg FILE] [--html FILE]    (kstep-gravity map)
  plan --map NAME --start prone|supine|curled|FILE [--goal standing|FILE]
       [--torque-limit JOINT=NM ...] [--resolution M] [--upright-tolerance DEG]
       [--stability-margin M] [--settle-tolerance M] [--simulate] [--grow|--no-grow]
       [--svg FILE] [--html FILE]                                  (recovery map)
  simulate --map NAME --plan FILE.json [--svg FILE] [--html FILE]  (replay a plan in MuJoCo)
  plan-batch --map NAME [FILE|-]       JSON lines in and out (kstep, kstep-gravity or recovery)

--svg writes a picture (a recovery plan: a strip of key frames), --html a self-contained page
that animates the plan (every waypoint) or explores the map.

--coarsest-step M samples a recovery map adaptively: on ground that is not one straight line the
contact placements stay --step apart where the ground bends and widen, by doublings up to M
(at least twice --step), where it is straight (0 or unset: every --step).

A recovery map keeps a stability margin (--stability-margin, default 0.02 m): every pose stays
in equilibrium with its centre of mass moved that far either way, and standing ends with it
inside the feet by that much. A plan keeps the map's margin unless it asks for less. A start or
goal FILE within --settle-tolerance (default 0.02 m) of the ground is settled onto it.
--simulate (or `simulate` on a plan's --json output) replays the plan in MuJoCo in footholdd:
PD tracking with the plan's torques as feed-forward, clipped to its limits, then a 2 s hold;
it says whether the robot ends and stays standing, how far it strayed and which contacts it
made or broke that the plan did not. --html then shows the replay beside the plan.

--grow lets a recovery plan grow its map where the start rests but does not plan (--no-grow
forbids it; neither: footholdd's --grow default): the start's contact state and the states next
to it are solved again around it and, if it then plans, the grown map is stored as the map's
next version (the plan says so; `maps show` lists the versions).

`maps build` shows a progress bar on a terminal; Ctrl-C stops watching, not the build (that
goes on in footholdd; stop it with `maps cancel NAME`).

The server is --server, else $FOOTHOLD_SERVER, else 127.0.0.1:50051: any gRPC target
(dns:///foothold:50051, ipv4:127.0.0.1:1,127.0.0.1:2), calls spread round_robin over its
addresses (--load-balancing pick_first to change). A server started with
--token-file wants --token (or $FOOTHOLD_TOKEN) for surfaces/robots add and maps build/delete/cancel;
one started with --tls-cert wants --tls-ca (or $FOOTHOLD_TLS_CA), the CA that signed it. Output is for people unless
--json. Exit code 0 on success, 1 when the server refused or could not be reached, 2 for a bad
command line.
)";

using Command = int (*)(foothold::cli::Context&, const foothold::cli::Args&);

const std::map<std::string, Command>& Commands() {
  using namespace foothold::cli;
  static const std::map<std::string, Command> commands = {{"health", Health},
                                                          {"plan", Plan},
                                                          {"plan-batch", PlanBatch},
                                                          {"simulate", Simulate},
                                                          {"surfaces add", SurfacesAdd},
                                                          {"surfaces list", SurfacesList},
                                                          {"maps build", MapsBuild},
                                                          {"maps list", MapsList},
                                                          {"maps show", MapsShow},
                                                          {"maps delete", MapsDelete},
                                                          {"maps cancel", MapsCancel},
                                                          {"maps export", MapsExport},
                                                          {"maps render", MapsRender},
                                                          {"maps import", MapsImport},
                                                          {"robots add", RobotsAdd},
                                                          {"robots list", RobotsList}};
  return commands;
}

// gRPC logs its own view of a failure (four handshake lines for a TLS client against a
// plaintext server) before the CLI's one line; it speaks only when GRPC_VERBOSITY asks it to.
void QuietGrpc(gpr_log_func_args*) {}

// The host of HOST:PORT is this machine.
bool IsLoopback(const std::string& address) {
  std::string host = address.substr(0, address.rfind(':'));
  for (const char* scheme : {"dns:///", "ipv4:", "ipv6:"}) {
    if (host.rfind(scheme, 0) == 0) host = host.substr(std::string(scheme).size());
  }
  return host == "localhost" || host.rfind("127.", 0) == 0 || host == "[::1]" ||
         address.rfind("unix:", 0) == 0;
}

// The flag, else the environment variable (when set and, if `nonempty`, not empty), else
// `fallback`.
std::string FlagOrEnv(const foothold::cli::Args& args, const char* flag, const char* env,
                      std::string fallback, bool nonempty) {
  if (args.Has(flag)) return *args.Get(flag);
  const char* value = std::getenv(env);
  if (value != nullptr && (!nonempty || *value != '\0')) return value;
  return fallback;
}

// Where and how to connect: --server, --token, --tls-ca, --load-balancing, --timeout (each
// flag before its environment variable). A bad one is a usage error naming it.
absl::Status ConnectionFromFlags(const foothold::cli::Args& args, std::string& server,
                                 foothold::ClientOptions& options) {
  server = FlagOrEnv(args, "server", "FOOTHOLD_SERVER", "127.0.0.1:50051", true);
  options.token = FlagOrEnv(args, "token", "FOOTHOLD_TOKEN", "", false);
  if (const std::string tls_ca = FlagOrEnv(args, "tls-ca", "FOOTHOLD_TLS_CA", "", false);
      !tls_ca.empty()) {
    absl::StatusOr<std::string> pem = foothold::cli::ReadInputFile("--tls-ca ", tls_ca, 1 << 20);
    if (!pem.ok()) return pem.status();
    options.tls_root_pem = *std::move(pem);
  }
  if (args.Has("load-balancing")) {
    options.load_balancing = *args.Get("load-balancing");
    if (options.load_balancing != "round_robin" && options.load_balancing != "pick_first") {
      return absl::InvalidArgumentError("--load-balancing must be round_robin or pick_first");
    }
  }
  if (args.Has("timeout")) {
    absl::StatusOr<double> t = foothold::ParseNumber("--timeout", *args.Get("timeout"));
    if (!t.ok() || *t <= 0 || *t > 86400) {
      return absl::InvalidArgumentError("--timeout must be seconds in (0, 86400]");
    }
    options.timeout = std::chrono::milliseconds(static_cast<long>(*t * 1000));
  }
  return foothold::CheckServerAddress(server);
}

// One line on stderr, exit code 2.
int RefuseCommandLine(const std::string& message) {
  std::cerr << "foothold: " << foothold::BoundMessage(message) << "\n";
  return foothold::cli::kUsage;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace foothold::cli;
  if (std::getenv("GRPC_VERBOSITY") == nullptr) gpr_set_log_function(QuietGrpc);
  const std::vector<std::string> words(argv + 1, argv + argc);
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (!IsUtf8(words[i])) {
      return RefuseCommandLine("argument " + std::to_string(i + 1) + " is not valid UTF-8 text");
    }
  }
  absl::StatusOr<CommandLine> line = ParseCommandLine(words);
  if (!line.ok()) return RefuseCommandLine(std::string(line.status().message()));
  if (line->help || line->command.empty()) {
    (line->help ? std::cout : std::cerr) << kHelp;
    return line->help ? kOk : kUsage;
  }
  const Args& args = line->args;
  std::string server;
  foothold::ClientOptions options;
  if (absl::Status st = ConnectionFromFlags(args, server, options); !st.ok()) {
    return RefuseCommandLine(std::string(st.message()));
  }
  if (!options.token.empty() && options.tls_root_pem.empty() && !IsLoopback(server)) {
    std::cerr << "foothold: warning: the token goes in plaintext to " << server
              << " (give --tls-ca for a footholdd serving TLS)\n";
  }
  absl::StatusOr<std::unique_ptr<foothold::Client>> client =
      foothold::Client::Connect(server, options);
  if (!client.ok()) return ReportError(client.status());
  Context ctx{client->get(), args.Has("json"), server};
  return Commands().at(line->command)(ctx, args);
}
