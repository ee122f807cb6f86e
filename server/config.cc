#include "server/config.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <type_traits>

#include "server/fmt_absl.h"
#include "text/numbers.h"

namespace foothold::server {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// A number of `key` in [min, max] into `out` (text/numbers.h reads it).
template <typename T>
absl::Status SetNumber(const std::string& key, const std::string& value, T min, T max, T* out) {
  absl::StatusOr<T> v;
  if constexpr (std::is_floating_point_v<T>) {
    v = ParseNumberIn(key, value, min, max);
  } else {
    v = ParseInteger<T>(key, value, min, max);
  }
  if (!v.ok()) return v.status();
  *out = *v;
  return absl::OkStatus();
}

absl::Status Set(Config& c, const std::string& key, const std::string& value) {
  if (key == "db") {
    if (value.empty()) return absl::InvalidArgumentError("db must not be empty");
    c.db = value;
  } else if (key == "listen") {
    const std::size_t colon = value.rfind(':');
    if (colon == std::string::npos) {
      return absl::InvalidArgumentError(
          fmt::format("listen must be HOST:PORT (port 0 picks a free one), got '{}'", value));
    }
    const std::string port = value.substr(colon + 1);
    if (port.empty() || port.size() > 5 ||
        port.find_first_not_of("0123456789") != std::string::npos || std::stoi(port) > 65535) {
      return absl::InvalidArgumentError(
          fmt::format("listen port must be a number from 0 to 65535, got '{}'", port));
    }
    c.listen = value;
  } else if (key == "token-file") {
    if (value.empty()) return absl::InvalidArgumentError("token-file must not be empty");
    c.token_file = value;
  } else if (key == "tls-cert" || key == "tls-key") {
    if (value.empty()) return absl::InvalidArgumentError(fmt::format("{} must not be empty", key));
    (key == "tls-cert" ? c.tls_cert : c.tls_key) = value;
  } else if (key == "deploy-dir") {
    if (value.empty()) return absl::InvalidArgumentError("deploy-dir must not be empty");
    c.deploy_dir = value;
    c.deploy_dir_given = true;
  } else if (key == "port-file") {
    c.port_file = value;
  } else if (key == "build-threads") {
    return SetNumber(key, value, 1, 64, &c.build_threads);
  } else if (key == "max-queued-builds") {
    return SetNumber(key, value, 0, 1000, &c.max_queued_builds);
  } else if (key == "plan-threads") {
    return SetNumber(key, value, 0, 256, &c.plan_threads);
  } else if (key == "max-queued-plans") {
    return SetNumber(key, value, 0, 100000, &c.max_queued_plans);
  } else if (key == "cache-mb") {
    return SetNumber<std::size_t>(key, value, 1, std::size_t{1} << 20, &c.cache_mb);
  } else if (key == "page-reserve-mb") {
    return SetNumber<std::size_t>(key, value, 0, std::size_t{1} << 16, &c.page_reserve_mb);
  } else if (key == "map-max-mb") {
    return SetNumber<std::size_t>(key, value, 1, std::size_t{1} << 20, &c.map_max_mb);
  } else if (key == "map-max-minutes") {
    return SetNumber(key, value, 0.1, 10080.0, &c.map_max_minutes);
  } else if (key == "grace-seconds") {
    return SetNumber(key, value, 0.0, 3600.0, &c.grace_seconds);
  } else if (key == "read-only" || key == "grow") {
    if (value != "true" && value != "false") {
      return absl::InvalidArgumentError(
          fmt::format("{} must be true or false, got '{}'", key, value));
    }
    (key == "grow" ? c.grow : c.read_only) = value == "true";
  } else if (key == "grow-max-vertices") {
    return SetNumber(key, value, 0, 10000000, &c.grow_max_vertices);
  } else if (key == "max-connection-age-seconds") {
    return SetNumber(key, value, 0.0, 1e6, &c.max_connection_age_seconds);
  } else if (key == "metrics-listen") {
    if (value.rfind(':') == std::string::npos || value.back() == ':') {
      return absl::InvalidArgumentError(
          fmt::format("metrics-listen must be HOST:PORT, got '{}'", value));
    }
    c.metrics_listen = value;
  } else if (key == "log-level") {
    if (value != "trace" && value != "debug" && value != "info" && value != "warn" &&
        value != "error") {
      return absl::InvalidArgumentError(
          fmt::format("log-level must be trace, debug, info, warn or error, got '{}'", value));
    }
    c.log_level = value;
  } else {
    // NOT_FOUND, not INVALID_ARGUMENT: callers tell "no such option" from "bad value".
    return absl::NotFoundError(fmt::format("unknown option '{}' (see --help)", key));
  }
  return absl::OkStatus();
}

// A flag's error: its bad value named with the flag (`--db must not be empty`), or the
// unknown flag itself.
absl::Status FlagError(const std::string& key, const absl::Status& st) {
  if (absl::IsNotFound(st))
    return absl::InvalidArgumentError(fmt::format("unknown option '--{}' (see --help)", key));
  return absl::InvalidArgumentError(fmt::format("--{}", st.message()));
}

absl::Status LoadFile(Config& c, const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(fmt::format("cannot read config file '{}'", path));
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    line = Trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      return absl::InvalidArgumentError(
          fmt::format("{}:{}: expected `key = value`, got '{}'", path, lineno, line));
    }
    absl::Status st = Set(c, Trim(line.substr(0, eq)), Trim(line.substr(eq + 1)));
    if (!st.ok()) {
      return absl::InvalidArgumentError(fmt::format("{}:{}: {}", path, lineno, st.message()));
    }
  }
  return absl::OkStatus();
}

}  // namespace

std::string Usage() {
  return R"(usage: footholdd [--db PATH] [--listen HOST:PORT] [options]

Serves Foothold maps and plans over gRPC (foothold.v1, grpc.health.v1, reflection).

  --db PATH               SQLite database (created if missing)       [foothold.db]
  --listen HOST:PORT      address to bind; port 0 picks a free port  [127.0.0.1:50051]
  --port-file PATH        write the bound HOST:PORT here once listening
  --deploy-dir DIR        default robot (skeleton5) and surfaces (flat, incline10, curved)
                          registered on start if absent      [bin/../share/foothold]
  --config FILE           read `key = value` lines (keys as the long flags) first
  --build-threads N       concurrent map builds                      [1]
  --max-queued-builds N   builds waiting beyond those; then RESOURCE_EXHAUSTED [4]
  --plan-threads N        threads for recovery plans; 0: one per core  [0]
  --max-queued-plans N    recovery plans waiting beyond those; then
                          RESOURCE_EXHAUSTED                         [64]
  --cache-mb N            memory budget for loaded maps (LRU)        [512]
  --page-reserve-mb N     huge pages kept faulted in, off the build's path, for the
                          arrays of K-step builds (a new page can cost over 1 ms
                          on a VM; docs/numbers.md); 0: none             [32]
  --map-max-mb N          refuse a map whose size bound is over this, and
                          stop a build once its map grows past it    [8192]
  --map-max-minutes M     refuse a recovery map estimated to take longer
                          to build (the estimate grows with the robot's
                          joints; measured on a 2-core VM)           [60]
  --grace-seconds S       on SIGTERM/SIGINT, time running RPCs get   [10]
  --log-level LEVEL       trace|debug|info|warn|error                [info]
  --tls-cert PEM --tls-key PEM
                          serve TLS with this certificate chain and private key
  --read-only             serve the database without writing it (opened immutable; the file
                          must not change meanwhile): builds, deletes, imports and registry
                          additions are FAILED_PRECONDITION; defaults are not registered
  --grow                  recovery queries may grow their map where the start cannot be
                          steered onto it (RecoveryQuery.grow overrides; needs a writable
                          database): the grown map is stored as the map's next version
  --grow-max-vertices N   a map grows no more once its growths added N vertices  [5000]
  --max-connection-age-seconds S
                          after S seconds a client connection takes no new calls (its calls
                          in flight finish), so clients reconnect, spreading onto new
                          replicas; 0: never                                 [0]
  --metrics-listen HOST:PORT
                          serve Prometheus metrics (text format) at /metrics there
  --token-file PATH       require the token in PATH (first line) for calls that change
                          state: surfaces/robots add, maps build/delete/cancel

On start footholdd prints one line `listening HOST:PORT` to stdout.
)";
}

namespace {

// Every key, as a --flag and in a config file (Set knows what each means).
constexpr const char* kKeys[] = {"db",
                                 "listen",
                                 "port-file",
                                 "deploy-dir",
                                 "build-threads",
                                 "max-queued-builds",
                                 "plan-threads",
                                 "max-queued-plans",
                                 "cache-mb",
                                 "page-reserve-mb",
                                 "map-max-mb",
                                 "map-max-minutes",
                                 "grace-seconds",
                                 "log-level",
                                 "token-file",
                                 "tls-cert",
                                 "tls-key",
                                 "read-only",
                                 "grow",
                                 "grow-max-vertices",
                                 "max-connection-age-seconds",
                                 "metrics-listen"};

// CLI11's refusal as one line naming the flag: an unknown flag or word, a flag left without
// its value ("--db: 1 required TEXT missing" in CLI11's words).
absl::Status CommandLineError(const CLI::App& app, const CLI::ParseError& e) {
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    // A flag rather than the word after it ("--frobnicate 1": both are left over).
    const std::vector<std::string> extras = app.remaining();
    auto flag = std::find_if(extras.begin(), extras.end(),
                             [](const std::string& a) { return a.rfind("--", 0) == 0; });
    const std::string first = flag != extras.end() ? *flag : extras.empty() ? "" : extras.front();
    if (first.rfind("--", 0) == 0) {
      return FlagError(first.substr(2, first.find('=') - 2), absl::NotFoundError(""));
    }
    return absl::InvalidArgumentError(fmt::format("unexpected argument '{}' (see --help)", first));
  }
  const std::string what = e.what();
  if (e.get_name() == "ArgumentMismatch" && what.find(" missing") != std::string::npos) {
    return absl::InvalidArgumentError(what.substr(0, what.find(": ")) + " needs a value");
  }
  return absl::InvalidArgumentError(what);
}

}  // namespace

absl::StatusOr<Config> ParseConfig(const std::vector<std::string>& args) {
  CLI::App app{"footholdd"};
  app.set_help_flag();  // Usage() is the help
  Config c;
  app.add_flag("-h,--help", c.help);
  std::map<std::string, std::vector<std::string>> given;  // key -> values, in order
  std::vector<std::string> config_files;
  app.add_option("--config", config_files)->allow_extra_args(false)->take_all();
  for (const char* key : kKeys) {
    const std::string_view k(key);
    CLI::Option* flag = k == "read-only" || k == "grow"  // a switch, or --read-only=false
                            ? app.add_flag(std::string("--") + key + "{true}", given[key])
                            : app.add_option(std::string("--") + key, given[key]);
    flag->allow_extra_args(false)->take_all();
  }
  try {
    app.parse(std::vector<std::string>(args.rbegin(), args.rend()));  // CLI11 takes them reversed
  } catch (const CLI::ParseError& e) {
    return CommandLineError(app, e);
  }
  // The config files first, so that flags override them.
  for (const std::string& path : config_files) {
    if (absl::Status st = LoadFile(c, path); !st.ok()) return st;
  }
  for (const auto& [key, values] : given) {
    for (const std::string& value : values) {
      if (absl::Status st = Set(c, key, value); !st.ok()) return FlagError(key, st);
    }
  }
  if (c.grow && c.read_only) {
    return absl::InvalidArgumentError(
        "--grow needs a writable database: a read-only daemon cannot store grown maps");
  }
  if (c.tls_cert.empty() != c.tls_key.empty()) {
    return absl::InvalidArgumentError("tls-cert and tls-key go together: give both or neither");
  }
  return c;
}

}  // namespace foothold::server
