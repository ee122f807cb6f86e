// foothold-build, the daemon-less builder, as a real process: its artifact holds the same map
// bytes as footholdd's build of the same inputs and plans the same once imported; SIGTERM
// stops it leaving no file; bad command lines are one line, exit code 2, nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "storage/artifact.h"
#include "testing/cli_daemon.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::CliDaemon;
using testing::ExpectOneErrorLine;
using testing::ReadFile;
using testing::RunResult;

std::string Deploy(const std::string& file) { return std::string(FOOTHOLD_DEPLOY_DIR) + "/" + file; }

RunResult Build(std::vector<std::string> args) {
  args.insert(args.begin(), FOOTHOLD_BUILD_PATH);
  return testing::Run(args);
}

std::vector<std::string> Recovery(const std::string& out, const std::string& step) {
  return {"recovery", "--urdf", Deploy("robots/skeleton5.urdf"), "--contacts",
          Deploy("robots/skeleton5.contacts.json"), "--surface", Deploy("surfaces/flat.json"),
          "--step", step, "--out", out};
}

storage::MapArtifact Decode(const std::string& path) {
  absl::StatusOr<storage::MapArtifact> a = storage::DecodeArtifact(ReadFile(path));
  EXPECT_TRUE(a.ok()) << a.status();
  return a.ok() ? *a : storage::MapArtifact{};
}

TEST(Builder, SameMapAsTheDaemonAndItPlansTheSame) {
  CliDaemon daemon("builder-same");
  const std::string built = daemon.File("getup.fhm");
  RunResult b = Build(Recovery(built, "0.4"));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_THAT(b.out, HasSubstr("wrote " + built));
  ASSERT_EQ(daemon.Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5", "--surface",
                        "flat", "--step", "0.4", "--name", "served"}).exit_code, 0);
  ASSERT_EQ(daemon.Cli({"maps", "export", "served", "--file", daemon.File("served.fhm")}).exit_code, 0);
  const storage::MapArtifact mine = Decode(built), theirs = Decode(daemon.File("served.fhm"));
  EXPECT_EQ(mine.blob, theirs.blob);
  EXPECT_EQ(storage::ContentId(mine), storage::ContentId(theirs));
  EXPECT_EQ(mine.name, "getup");

  CliDaemon fresh("builder-import");
  ASSERT_EQ(fresh.Cli({"maps", "import", built}).exit_code, 0);
  const std::vector<std::string> plan = {"plan", "--start", "prone", "--torque-limit", "hip=40", "--json", "--map"};
  std::vector<std::string> a = plan, c = plan;
  a.push_back("getup");
  c.push_back("served");
  const RunResult here = fresh.Cli(a), there = daemon.Cli(c);
  ASSERT_EQ(here.exit_code, 0) << here.err;
  EXPECT_EQ(here.out, there.out);

  // K-step too.
  const std::string room = daemon.File("room.fhm");
  ASSERT_EQ(Build({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "0.25",
                   "--theta-max", "15", "--goal", "8.5,1,0.5", "--out", room}).exit_code, 0);
  ASSERT_EQ(daemon.Cli({"surfaces", "add", Deploy("surfaces/thesis-room.json")}).exit_code, 0);
  ASSERT_EQ(daemon.Cli({"maps", "build", "--kind", "kstep", "--surface", "thesis-room", "--ds", "0.25",
                        "--theta-max", "15", "--goal", "8.5,1,0.5", "--name", "hall"}).exit_code, 0);
  ASSERT_EQ(daemon.Cli({"maps", "export", "hall", "--file", daemon.File("hall.fhm")}).exit_code, 0);
  EXPECT_EQ(Decode(room).blob, Decode(daemon.File("hall.fhm")).blob);
}

TEST(Builder, SigtermStopsTheBuildAndLeavesNoFile) {
  testing::TempDir dir("builder-stop");
  const std::string out = dir.File("big.fhm");
  std::vector<std::string> args = Recovery(out, "0.1");
  args.insert(args.begin(), FOOTHOLD_BUILD_PATH);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_LT(seconds, 10.0);
  EXPECT_TRUE(fs::is_empty(dir.path())) << "the stopped build left a file";
}

TEST(Builder, BadCommandLinesAreOneLineAndWriteNothing) {
  testing::TempDir dir("builder-bad");
  const std::string out = dir.File("m.fhm");
  auto expect_usage = [&](std::vector<std::string> args, const std::string& mentions) {
    ExpectOneErrorLine(Build(std::move(args)), 2, mentions);
    EXPECT_TRUE(fs::is_empty(dir.path()));
  };
  expect_usage({}, "recovery or kstep");
  expect_usage({"bake", "--out", out}, "unknown kind 'bake'");
  expect_usage({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "0.25", "--out", out}, "--goal");
  expect_usage({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "nan", "--goal", "1,1,1", "--out", out}, "--ds");
  expect_usage({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "0.25", "--goal", "1,1", "--out", out}, "--goal");
  expect_usage({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "0.25", "--goal", "1,1,1", "--out", dir.path().string()}, "is a directory");
  expect_usage({"kstep", "--surface", dir.File("none.json"), "--ds", "0.25", "--goal", "1,1,1", "--out", out}, "none.json");
  expect_usage({"kstep", "--surface", Deploy("robots/skeleton5.urdf"), "--ds", "0.25", "--goal", "1,1,1", "--out", out}, "--surface");
  expect_usage({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "0.25", "--goal", "1,1,1", "--out", out, "--shard", "5/3"}, "unknown option '--shard'");
  std::vector<std::string> r = Recovery(out, "0.4");
  r.insert(r.end(), {"--build-limit", "elbow=-3"});
  expect_usage(r, "elbow");
  r = Recovery(out, "0.01");
  expect_usage(r, "lattice_step");
  r = Recovery(dir.File("sub/m.fhm"), "0.4");
  expect_usage(r, "does not exist");
}

}  // namespace
}  // namespace foothold
