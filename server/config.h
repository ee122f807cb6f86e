// footholdd settings: defaults, then an optional config file (--config FILE, lines of
// `key = value`, '#' comments; keys are the long flag names), then flags, last one wins.
#ifndef FOOTHOLD_SERVER_CONFIG_H_
#define FOOTHOLD_SERVER_CONFIG_H_

#include <cstddef>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "server/default_deploy_dir.h"

namespace foothold::server {

struct Config {
  std::string db = "foothold.db";
  std::string listen = "127.0.0.1:50051";
  std::string port_file;
  // Default robots and surfaces registered on start if absent (robots/, surfaces/ under it).
  std::string deploy_dir = DefaultDeployDir();
  // Given explicitly: then a missing default input stops the start (else it is a warning).
  bool deploy_dir_given = false;  // written with the bound address once listening
  int build_threads = 1;
  int max_queued_builds = 4;
  int plan_threads = 0;       // recovery planning threads; 0: one per core
  int max_queued_plans = 64;  // recovery plans waiting for a thread; then RESOURCE_EXHAUSTED
  std::size_t cache_mb = 512;
  // Huge pages kept faulted in for K-step builds (kstep::SetHugePageReserveTarget; 0: none).
  std::size_t page_reserve_mb = 32;
  // The recovery estimate is a bound (samples x postures, build_estimate.h), 15-30x the map
  // on ground that is not one straight line: curved at step 0.3 bounds 4.6-5 GiB for 140 MB.
  std::size_t map_max_mb = 8192;
  double map_max_minutes = 60.0;  // refuse recovery builds estimated to take longer
  double grace_seconds = 10.0;
  std::string log_level = "info";
  std::string token_file;  // when set, state-changing RPCs need this token
  // TLS: both or neither (PEM files).
  std::string tls_cert;
  std::string tls_key;
  // Scale-out (docs/scale-out.md): serve the database without ever writing it; close each
  // client connection after this long (0: never) so clients spread onto new replicas; serve
  // Prometheus metrics over HTTP on this HOST:PORT ("" : off).
  bool read_only = false;
  double max_connection_age_seconds = 0.0;
  // Recovery queries may grow their maps unless they say otherwise (RecoveryQuery.grow); a
  // map stops growing once its growths added this many vertices.
  bool grow = false;
  int grow_max_vertices = 5000;
  std::string metrics_listen;
  bool help = false;
};

absl::StatusOr<Config> ParseConfig(const std::vector<std::string>& args);
std::string Usage();

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_CONFIG_H_
