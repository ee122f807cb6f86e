#include "testing/cli_daemon.h"

#include <signal.h>

#include <algorithm>
#include <filesystem>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace foothold::testing {

CliDaemon::CliDaemon(const std::string& tag, std::vector<std::string> daemon_args,
                     const std::string& seed_db)
    : dir_(tag), args_(std::move(daemon_args)) {
  if (!seed_db.empty()) {
    std::filesystem::copy_file(seed_db, dir_.File("foothold.db"));
  }
  daemon_ = std::make_unique<Daemon>(dir_.File("foothold.db"), dir_.path().string(), args_);
}

RunResult CliDaemon::Cli(std::vector<std::string> args, const std::string& input,
                         std::chrono::milliseconds timeout) const {
  args.insert(args.begin(), {FOOTHOLD_CLI_PATH, "--server", daemon_->address()});
  return Run(args, input, {}, timeout);
}

int CliDaemon::Restart(const std::function<void()>& while_stopped) {
  const int code = daemon_->Stop(SIGTERM);
  daemon_.reset();  // its lock on the database must be gone first
  if (while_stopped) while_stopped();
  daemon_ = std::make_unique<Daemon>(dir_.File("foothold.db"), dir_.path().string(), args_);
  return code;
}

nlohmann::json CliJson(const RunResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out;
  return j.is_discarded() ? nlohmann::json() : j;
}

void ExpectOneErrorLine(const RunResult& r, const std::string& mentions) {
  EXPECT_NE(r.exit_code, 0) << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_THAT(r.err, ::testing::HasSubstr(mentions));
  EXPECT_EQ(r.out, "");
}

void ExpectOneErrorLine(const RunResult& r, int code, const std::string& mentions) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  ExpectOneErrorLine(r, mentions);
}

}  // namespace foothold::testing
