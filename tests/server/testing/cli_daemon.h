// A footholdd on a fresh database in its own temp directory, and the real `foothold` CLI
// aimed at it: the fixture of the CLI end-to-end tests. Expectations are GoogleTest ones.
#ifndef FOOTHOLD_TESTS_SERVER_TESTING_CLI_DAEMON_H_
#define FOOTHOLD_TESTS_SERVER_TESTING_CLI_DAEMON_H_

#include <chrono>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "testing/process.h"

namespace foothold::testing {

class CliDaemon {
 public:
  // Starts footholdd --db <dir>/foothold.db in a new temp dir named after `tag`, with
  // `daemon_args` added (e.g. {"--token-file", ...}). A `seed_db` (a database a stopped
  // daemon left) is copied there first, so the daemon starts with its robots and maps.
  explicit CliDaemon(const std::string& tag, std::vector<std::string> daemon_args = {},
                     const std::string& seed_db = "");

  // Runs `foothold --server ADDRESS args...` with `input` on stdin (killed after `timeout`).
  RunResult Cli(std::vector<std::string> args, const std::string& input = "",
                std::chrono::milliseconds timeout = std::chrono::minutes(10)) const;
  // SIGTERM, then a new daemon on the same database and arguments; returns the old one's
  // exit code (0 when it drained cleanly). `while_stopped` runs between the two (to change
  // the database behind the daemon's back).
  int Restart(const std::function<void()>& while_stopped = {});

  std::string File(const std::string& name) const { return dir_.File(name); }
  const TempDir& dir() const { return dir_; }
  Daemon& daemon() { return *daemon_; }
  const std::string& address() const { return daemon_->address(); }

 private:
  TempDir dir_;
  std::vector<std::string> args_;
  std::unique_ptr<Daemon> daemon_;
};

// stdout of a run that must have succeeded, parsed (null, with a failed expectation, if not).
nlohmann::json CliJson(const RunResult& r);
// A refusal: exit code `code` (any non-zero when omitted), exactly one line on stderr that
// contains `mentions`, nothing on stdout.
void ExpectOneErrorLine(const RunResult& r, int code, const std::string& mentions);
void ExpectOneErrorLine(const RunResult& r, const std::string& mentions);

}  // namespace foothold::testing

#endif  // FOOTHOLD_TESTS_SERVER_TESTING_CLI_DAEMON_H_
