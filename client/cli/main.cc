// foothold: the command-line client of footholdd.
#include <grpc/support/log.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "args.h"
#include "commands.h"
#include "core/common/quote.h"
#include "text.h"

namespace {

constexpr const char* kHelp =
    R"(usage: foothold [--server TARGET] [--json] [--timeout S] [--token T] [--tls-ca PEM] COMMAND ...

  health
  surfaces add FILE.json [--name NAME]
  surfaces list
  robots add FILE.urdf --contacts FILE.json
  robots list
  maps build --kind kstep --surface NAME --ds DS [--theta-max DEG] --goal X,Y,R --name NAME [--detach]
  maps build --kind recovery --robot NAME --surface NAME --name NAME [--step M] [--seed N]
             [--build-limit JOINT=NM ...] [--stability-margin M] [--detach]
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
       [--stability-margin M] [--settle-tolerance M] [--simulate]
       [--svg FILE] [--html FILE]                                  (recovery map)
  simulate --map NAME --plan FILE.json [--svg FILE] [--html FILE]  (replay a plan in MuJoCo)
  plan-batch --map NAME [FILE|-]       JSON lines in and out (kstep, kstep-gravity or recovery)

--svg writes a picture (a recovery plan: a strip of key frames), --html a self-contained page
that animates the plan (every waypoint) or explores the map.

A recovery map keeps a stability margin (--stability-margin, default 0.02 m): every pose stays
in equilibrium with its centre of mass moved that far either way, and standing ends with it
inside the feet by that much. A plan keeps the map's margin unless it asks for less. A start or
goal FILE within --settle-tolerance (default 0.02 m) of the ground is settled onto it.
--simulate (or `simulate` on a plan's --json output) replays the plan in MuJoCo in footholdd:
PD tracking with the plan's torques as feed-forward, clipped to its limits, then a 2 s hold;
it says whether the robot ends and stays standing, how far it strayed and which contacts it
made or broke that the plan did not. --html then shows the replay beside the plan.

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

}  // namespace

int main(int argc, char** argv) {
  using namespace foothold::cli;
  if (std::getenv("GRPC_VERBOSITY") == nullptr) gpr_set_log_function(QuietGrpc);
  std::vector<std::string> argv_vec(argv + 1, argv + argc);
  for (std::size_t i = 0; i < argv_vec.size(); ++i) {
    if (!foothold::cli::IsUtf8(argv_vec[i])) {
      std::cerr << "foothold: argument " << i + 1 << " is not valid UTF-8 text\n";
      return 2;
    }
  }
  absl::StatusOr<Args> parsed = Args::Parse(argv_vec, {"json", "help", "detach", "simulate"});
  if (!parsed.ok()) {
    std::cerr << "foothold: " << foothold::BoundMessage(parsed.status().message()) << "\n";
    return kUsage;
  }
  const Args& args = *parsed;
  const std::vector<std::string>& pos = args.positionals();
  if (args.Has("help") || pos.empty()) {
    (pos.empty() && !args.Has("help") ? std::cerr : std::cout) << kHelp;
    return pos.empty() && !args.Has("help") ? kUsage : kOk;
  }

  static const std::map<std::string, Command> kOne = {
      {"health", Health}, {"plan", Plan}, {"plan-batch", PlanBatch}, {"simulate", Simulate}};
  static const std::map<std::string, Command> kTwo = {
      {"surfaces add", SurfacesAdd}, {"surfaces list", SurfacesList}, {"maps build", MapsBuild},
      {"maps list", MapsList},       {"maps show", MapsShow},         {"maps delete", MapsDelete},
      {"maps cancel", MapsCancel},   {"maps export", MapsExport},     {"maps render", MapsRender},
      {"maps import", MapsImport},   {"robots add", RobotsAdd},       {"robots list", RobotsList}};
  Command command = nullptr;
  std::size_t words = 0;
  if (auto it = kOne.find(pos[0]); it != kOne.end()) {
    command = it->second;
    words = 1;
  } else if (pos.size() >= 2) {
    if (auto it2 = kTwo.find(pos[0] + " " + pos[1]); it2 != kTwo.end()) {
      command = it2->second;
      words = 2;
    }
  }
  if (command == nullptr) {
    std::cerr << "foothold: unknown command "
              << foothold::QuoteText(pos[0] + (pos.size() > 1 ? " " + pos[1] : ""))
              << " (see foothold --help)\n";
    return kUsage;
  }

  std::string server = "127.0.0.1:50051";
  if (const char* env = std::getenv("FOOTHOLD_SERVER"); env != nullptr && *env != '\0')
    server = env;
  if (args.Has("server")) server = *args.Get("server");
  foothold::ClientOptions options;
  if (const char* env = std::getenv("FOOTHOLD_TOKEN"); env != nullptr) options.token = env;
  if (args.Has("token")) options.token = *args.Get("token");
  std::string tls_ca;
  if (const char* env = std::getenv("FOOTHOLD_TLS_CA"); env != nullptr) tls_ca = env;
  if (args.Has("tls-ca")) tls_ca = *args.Get("tls-ca");
  if (!tls_ca.empty()) {
    absl::StatusOr<std::string> pem = ReadInputFile("--tls-ca ", tls_ca, 1 << 20);
    if (!pem.ok()) {
      std::cerr << "foothold: " << pem.status().message() << "\n";
      return kUsage;
    }
    options.tls_root_pem = *std::move(pem);
  }
  if (args.Has("load-balancing")) {
    options.load_balancing = *args.Get("load-balancing");
    if (options.load_balancing != "round_robin" && options.load_balancing != "pick_first") {
      std::cerr << "foothold: --load-balancing must be round_robin or pick_first\n";
      return kUsage;
    }
  }
  if (args.Has("timeout")) {
    absl::StatusOr<double> t = ParseNumber("--timeout", *args.Get("timeout"));
    if (!t.ok() || *t <= 0 || *t > 86400) {
      std::cerr << "foothold: --timeout must be seconds in (0, 86400]\n";
      return kUsage;
    }
    options.timeout = std::chrono::milliseconds(static_cast<long>(*t * 1000));
  }
  if (absl::Status address = foothold::CheckServerAddress(server); !address.ok()) {
    std::cerr << "foothold: " << address.message() << "\n";
    return kUsage;
  }
  if (!options.token.empty() && options.tls_root_pem.empty() && !IsLoopback(server)) {
    std::cerr << "foothold: warning: the token goes in plaintext to " << server
              << " (give --tls-ca for a footholdd serving TLS)\n";
  }
  absl::StatusOr<std::unique_ptr<foothold::Client>> client =
      foothold::Client::Connect(server, options);
  if (!client.ok()) return ReportError(client.status());

  // The command sees its own words stripped off.
  Context ctx{client->get(), args.Has("json"), server};
  return command(ctx, args.Shifted(words));
}
