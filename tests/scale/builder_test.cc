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
using testing::CliDaemon;
using testing::ExpectOneErrorLine;
using ::testing::HasSubstr;
using testing::ReadFile;
using testing::RunResult;

std::string Deploy(const std::string& file) {
  return std::string(FOOTHOLD_DEPLOY_DIR) + "/" + file;
}

RunResult Build(std::vector<std::string> args) {
  args.insert(args.begin(), FOOTHOLD_BUILD_PATH);
  return testing::Run(args);
}

std::vector<std::string> Recovery(const std::string& out, const std::string& step) {
  return {"recovery",
          "--urdf",
          Deploy("robots/skeleton5.urdf"),
          "--contacts",
          Deploy("robots/skeleton5.contacts.json"),
          "--surface",
          Deploy("surfaces/flat.json"),
          "--step",
          step,
          "--out",
          out};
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
  ASSERT_EQ(daemon
                .Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5", "--surface",
                      "flat", "--step", "0.4", "--name", "served"})
                .exit_code,
            0);
  ASSERT_EQ(daemon.Cli({"maps", "export", "served", "--file", daemon.File("served.fhm")}).exit_code,
            0);
  const storage::MapArtifact mine = Decode(built), theirs = Decode(daemon.File("served.fhm"));
  EXPECT_EQ(mine.blob, theirs.blob);
  EXPECT_EQ(storage::ContentId(mine), storage::ContentId(theirs));
  EXPECT_EQ(mine.name, "getup");

  CliDaemon fresh("builder-import");
  ASSERT_EQ(fresh.Cli({"maps", "import", built}).exit_code, 0);
  const std::vector<std::string> plan = {"plan",   "--start", "prone", "--torque-limit",
                                         "hip=40", "--json",  "--map"};
  std::vector<std::string> a = plan, c = plan;
  a.push_back("getup");
  c.push_back("served");
  const RunResult here = fresh.Cli(a), there = daemon.Cli(c);
  ASSERT_EQ(here.exit_code, 0) << here.err;
  EXPECT_EQ(here.out, there.out);

  // K-step too.
  const std::string room = daemon.File("room.fhm");
  ASSERT_EQ(Build({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "0.25",
                   "--theta-max", "15", "--goal", "8.5,1,0.5", "--out", room})
                .exit_code,
            0);
  ASSERT_EQ(daemon.Cli({"surfaces", "add", Deploy("surfaces/thesis-room.json")}).exit_code, 0);
  ASSERT_EQ(daemon
                .Cli({"maps", "build", "--kind", "kstep", "--surface", "thesis-room", "--ds",
                      "0.25", "--theta-max", "15", "--goal", "8.5,1,0.5", "--name", "hall"})
                .exit_code,
            0);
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
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
  expect_usage({}, "recovery, kstep or merge");
  expect_usage({"bake", "--out", out}, "unknown kind 'bake'");
  expect_usage(
      {"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "0.25", "--out", out},
      "--goal");
  expect_usage({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "nan", "--goal",
                "1,1,1", "--out", out},
               "--ds");
  expect_usage({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "0.25", "--goal",
                "1,1", "--out", out},
               "--goal");
  expect_usage({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "0.25", "--goal",
                "1,1,1", "--out", dir.path().string()},
               "is a directory");
  expect_usage({"kstep", "--surface", dir.File("none.json"), "--ds", "0.25", "--goal", "1,1,1",
                "--out", out},
               "none.json");
  expect_usage({"kstep", "--surface", Deploy("robots/skeleton5.urdf"), "--ds", "0.25", "--goal",
                "1,1,1", "--out", out},
               "--surface");
  expect_usage({"kstep", "--surface", Deploy("surfaces/thesis-room.json"), "--ds", "0.25", "--goal",
                "1,1,1", "--out", out, "--shard", "0/3"},
               "unknown option '--shard' for kstep");
  std::vector<std::string> r = Recovery(out, "0.4");
  r.insert(r.end(), {"--build-limit", "elbow=-3"});
  expect_usage(r, "elbow");
  r = Recovery(out, "0.01");
  expect_usage(r, "lattice_step");
  r = Recovery(out, "0.4");
  r.insert(r.end(), {"--coarsest-step", "0.5"});  // an adaptive lattice doubles: at least 0.8
  expect_usage(r, "spec.recovery.coarsest_step");
  r = Recovery(dir.File("sub/m.fhm"), "0.4");
  expect_usage(r, "does not exist");
}

// Shards as separate processes, merged in another order: the map of a one-process build.
TEST(Builder, ShardedBuildIsByteIdenticalToOneProcess) {
  testing::TempDir dir("builder-shards");
  ASSERT_EQ(Build(Recovery(dir.File("one.fhm"), "0.5")).exit_code, 0);
  const storage::MapArtifact one = Decode(dir.File("one.fhm"));
  ASSERT_GT(one.blob.size(), 100000u);
  for (int n : {1, 2, 3, 7}) {
    std::vector<std::string> merge = {"merge"};
    for (int i = n - 1; i >= 0; --i) {
      const std::string shard =
          dir.File("s" + std::to_string(i) + "of" + std::to_string(n) + ".fhs");
      std::vector<std::string> args = Recovery(shard, "0.5");
      args.insert(args.end(),
                  {"--shard", std::to_string(i) + "/" + std::to_string(n), "--name", "one"});
      RunResult r = Build(args);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      merge.push_back(shard);
    }
    const std::string merged = dir.File("merged" + std::to_string(n) + ".fhm");
    merge.insert(merge.end(), {"--out", merged});
    RunResult m = Build(merge);
    ASSERT_EQ(m.exit_code, 0) << m.err;
    const storage::MapArtifact a = Decode(merged);
    EXPECT_TRUE(a.blob == one.blob)
        << n << " shards: the merged map differs from the one-process map";
    EXPECT_EQ(storage::ContentId(a), storage::ContentId(one)) << n;
  }
}

TEST(Builder, ShardsThatDoNotBelongTogetherAreRefused) {
  testing::TempDir dir("builder-shard-bad");
  auto shard = [&](const std::string& name, const std::string& which,
                   std::vector<std::string> extra = {}) {
    std::vector<std::string> args = Recovery(dir.File(name), "0.5");
    args.insert(args.end(), {"--shard", which, "--name", "m"});
    args.insert(args.end(), extra.begin(), extra.end());
    RunResult r = Build(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  shard("a0.fhs", "0/2");
  shard("a1.fhs", "1/2");
  shard("b1.fhs", "1/2", {"--seed", "7"});
  shard("c1.fhs", "1/3");
  const std::string out = dir.File("m.fhm");
  auto refused = [&](std::vector<std::string> args, const std::string& mentions) {
    args.insert(args.end(), {"--out", out});
    ExpectOneErrorLine(Build(args), 2, mentions);
    EXPECT_FALSE(fs::exists(out));
  };
  refused({"merge", dir.File("a0.fhs"), dir.File("b1.fhs")}, "another build");
  refused({"merge", dir.File("a0.fhs"), dir.File("c1.fhs")}, "of 2 shards");
  refused({"merge", dir.File("a0.fhs")}, "shard 1/2 is missing");
  refused({"merge", dir.File("a0.fhs"), dir.File("a0.fhs"), dir.File("a1.fhs")}, "given twice");
  const std::string bytes = ReadFile(dir.File("a1.fhs"));
  testing::WriteFile(dir.File("cut.fhs"), bytes.substr(0, bytes.size() - 100));
  refused({"merge", dir.File("a0.fhs"), dir.File("cut.fhs")}, "truncated");
  refused({"merge"}, "merge needs the shard files");
  for (const char* bad : {"5/3", "3/3", "0/0", "-1/2", "1of2", "2/1025"}) {
    std::vector<std::string> args = Recovery(out, "0.5");
    args.insert(args.end(), {"--shard", bad});
    ExpectOneErrorLine(Build(args), 2, "--shard takes I/N");
  }
  // A merged map is a map; a shard is not, and no daemon takes one.
  const std::string good = dir.File("good.fhm");
  ASSERT_EQ(Build({"merge", dir.File("a0.fhs"), dir.File("a1.fhs"), "--out", good}).exit_code, 0);
  refused({"merge", good}, "not a foothold build shard");
  CliDaemon daemon("builder-shard-import");
  ExpectOneErrorLine(daemon.Cli({"maps", "import", dir.File("a0.fhs")}), 1,
                     "not a foothold map artifact");
  EXPECT_EQ(daemon.Cli({"maps", "import", good}).exit_code, 0);
}

}  // namespace
}  // namespace foothold
