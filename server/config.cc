#include "server/config.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "server/fmt_absl.h"

namespace foothold::server {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

template <typename T>
absl::Status ParseNumber(const std::string& key, const std::string& value, T min, T max, T* out) {
  T v{};
  const char* end = value.data() + value.size();
  auto [ptr, ec] = std::from_chars(value.data(), end, v);
  if (ec != std::errc() || ptr != end || value.empty() || !(v >= min && v <= max)) {
    return absl::InvalidArgumentError(
        fmt::format("{} must be a number in [{}, {}], got '{}'", key, min, max, value));
  }
  *out = v;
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
    return ParseNumber(key, value, 1, 64, &c.build_threads);
  } else if (key == "max-queued-builds") {
    return ParseNumber(key, value, 0, 1000, &c.max_queued_builds);
  } else if (key == "plan-threads") {
    return ParseNumber(key, value, 0, 256, &c.plan_threads);
  } else if (key == "max-queued-plans") {
    return ParseNumber(key, value, 0, 100000, &c.max_queued_plans);
  } else if (key == "cache-mb") {
    return ParseNumber<std::size_t>(key, value, 1, std::size_t{1} << 20, &c.cache_mb);
  } else if (key == "map-max-mb") {
    return ParseNumber<std::size_t>(key, value, 1, std::size_t{1} << 20, &c.map_max_mb);
  } else if (key == "map-max-minutes") {
    double m = 0;
    absl::Status st = ParseNumber(key, value, 0.1, 10080.0, &m);
    if (st.ok()) c.map_max_minutes = m;
    return st;
  } else if (key == "grace-seconds") {
    double g = 0;
    absl::Status st = ParseNumber(key, value, 0.0, 3600.0, &g);
    if (st.ok()) c.grace_seconds = g;
    return st;
  } else if (key == "read-only") {
    if (value != "true" && value != "false") {
      return absl::InvalidArgumentError(
          fmt::format("read-only must be true or false, got '{}'", value));
    }
    c.read_only = value == "true";
  } else if (key == "max-connection-age-seconds") {
    return ParseNumber(key, value, 0.0, 1e6, &c.max_connection_age_seconds);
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
  --map-max-mb N          refuse to build a map bigger than this     [2048]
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

absl::StatusOr<Config> ParseConfig(const std::vector<std::string>& args) {
  Config c;
  // The config file first, wherever --config appears, so that flags override it.
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string value;
    if (args[i] == "--config") {
      if (i + 1 >= args.size()) return absl::InvalidArgumentError("--config needs a FILE");
      value = args[i + 1];
    } else if (args[i].rfind("--config=", 0) == 0) {
      value = args[i].substr(9);
    } else {
      continue;
    }
    absl::Status st = LoadFile(c, value);
    if (!st.ok()) return st;
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      c.help = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) {
      return absl::InvalidArgumentError(fmt::format("unexpected argument '{}' (see --help)", a));
    }
    std::string key = a.substr(2);
    std::string value;
    const auto eq = key.find('=');
    if (eq != std::string::npos) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    } else if (key == "read-only") {
      value = "true";  // a switch: `--read-only`, or `--read-only=false`
    } else {
      if (i + 1 >= args.size()) {
        // The last word: an unknown flag is reported as unknown, not as missing its value.
        Config scratch;
        if (absl::Status known = Set(scratch, key, ""); absl::IsNotFound(known))
          return FlagError(key, known);
        return absl::InvalidArgumentError(fmt::format("{} needs a value", a));
      }
      value = args[++i];
    }
    if (key == "config") continue;
    absl::Status st = Set(c, key, value);
    if (!st.ok()) return FlagError(key, st);
  }
  if (c.tls_cert.empty() != c.tls_key.empty()) {
    return absl::InvalidArgumentError("tls-cert and tls-key go together: give both or neither");
  }
  return c;
}

}  // namespace foothold::server
