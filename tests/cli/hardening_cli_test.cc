// Issue 15 end to end: inputs that crashed or wedged footholdd, each through the real `foothold`
// binary against a real daemon on a real database. Every refusal is one stderr line with a
// non-zero exit code, and the daemon answers the next call.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "storage/store.h"
#include "testing/cli_daemon.h"

namespace foothold {
namespace {

using nlohmann::json;
using testing::CliDaemon;
using testing::ExpectOneErrorLine;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::ReadFile;
using testing::RunResult;
using testing::WriteFile;

std::string Deploy(const std::string& file) {
  return std::string(FOOTHOLD_DEPLOY_DIR) + "/" + file;
}

// skeleton5 renamed `name`, with the shin's 2 kg written as `shin_mass`.
void WriteRobot(const CliDaemon& env, const std::string& name, const std::string& shin_mass,
                std::string* urdf_out = nullptr, std::string* contacts_out = nullptr) {
  std::string urdf = ReadFile(Deploy("robots/skeleton5.urdf"));
  urdf.replace(urdf.find("<robot name=\"skeleton5\">"), 23, "<robot name=\"" + name + "\">");
  const std::string shin = "<mass value=\"2.0\"/>";
  urdf.replace(urdf.find(shin), shin.size(), "<mass value=\"" + shin_mass + "\"/>");
  std::string contacts = ReadFile(Deploy("robots/skeleton5.contacts.json"));
  contacts.replace(contacts.find("\"skeleton5\""), 11, "\"" + name + "\"");
  WriteFile(env.File(name + ".urdf"), urdf);
  WriteFile(env.File(name + ".contacts.json"), contacts);
  if (urdf_out) *urdf_out = urdf;
  if (contacts_out) *contacts_out = json::parse(contacts).dump();
}

// One daemon for the tests that need no daemon of their own, destroyed at exit (SIGKILL): a
// leaked pointer left it running after the test binary had ended.
CliDaemon& Shared() {
  static CliDaemon env("harden-shared");
  return env;
}

// chain<joints>_<contacts>: a planar chain of 10 cm links with `contacts` contacts spread from
// the base to the tip.
void WriteChain(const CliDaemon& env, int joints, int contacts) {
  const std::string name = "chain" + std::to_string(joints) + "_" + std::to_string(contacts);
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"" + name + "\">\n";
  for (int i = 0; i <= joints; ++i) {
    urdf += "<link name=\"l" + std::to_string(i) +
            "\"><inertial><origin xyz=\"0 0 0.05\"/>"
            "<mass value=\"1.0\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" "
            "iyz=\"0\" izz=\"0\"/></inertial></link>\n";
  }
  for (int i = 0; i < joints; ++i) {
    urdf += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" +
            std::to_string(i) + "\"/><child link=\"l" + std::to_string(i + 1) +
            "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 -1 0\"/><limit lower=\"-1.5\" "
            "upper=\"1.5\" effort=\"100\" velocity=\"1\"/></joint>\n";
  }
  urdf += "</robot>\n";
  json list = json::array();
  for (int c = 0; c < contacts; ++c) {
    list.push_back(
        {{"name", "c" + std::to_string(c)},
         {"link", "l" + std::to_string(std::min(joints, c * joints / std::max(1, contacts - 1)))},
         {"position", {0, 0.05}}});
  }
  WriteFile(env.File(name + ".urdf"), urdf);
  WriteFile(env.File(name + ".contacts.json"), json{{"contacts", list}}.dump());
}

RunResult AddChain(const CliDaemon& env, int joints, int contacts = 3) {
  WriteChain(env, joints, contacts);
  const std::string name = "chain" + std::to_string(joints) + "_" + std::to_string(contacts);
  return env.Cli(
      {"robots", "add", env.File(name + ".urdf"), "--contacts", env.File(name + ".contacts.json")});
}

std::string MapState(const CliDaemon& env, const std::string& map) {
  RunResult r = env.Cli({"--json", "maps", "show", map});
  if (r.exit_code != 0) return "error: " + r.err;
  return json::parse(r.out).value("state", "");
}

// Polls until `map` leaves `state` (or 30 s pass); the seconds it took.
double SecondsUntilNot(const CliDaemon& env, const std::string& map, const std::string& state) {
  const auto t0 = std::chrono::steady_clock::now();
  while (MapState(env, map) == state &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void ExpectServing(const CliDaemon& env) {
  RunResult health = env.Cli({"health"});
  EXPECT_EQ(health.exit_code, 0) << health.err << "\n"
                                 << const_cast<CliDaemon&>(env).daemon().log();
}

// Defect 1: a link of 1e308 (or 2e307) kg was registered, and the next build of that robot
// killed footholdd (exit 139), again after every restart.
TEST(HardeningCli, AnOverflowingMassIsRefusedAtRegistration) {
  CliDaemon env("harden-mass");
  for (const char* mass : {"1e308", "2e307", "nan"}) {
    WriteRobot(env, "heavy", mass);
    RunResult added = env.Cli(
        {"robots", "add", env.File("heavy.urdf"), "--contacts", env.File("heavy.contacts.json")});
    ExpectOneErrorLine(added, 1, "link 'shin'");
    EXPECT_THAT(added.err, HasSubstr(std::string(mass) == "nan" ? "'nan' is not a finite number"
                                                                : "[1e-06, 10000] kg"));
  }
  RunResult list = env.Cli({"robots", "list"});
  EXPECT_THAT(list.out, Not(HasSubstr("heavy")));
  ExpectServing(env);
}

// A robot stored before the boundary existed (or by hand) no longer parses: its builds are
// refused with DATA_LOSS naming it, every time, and the daemon keeps serving.
TEST(HardeningCli, AStoredRobotThatNoLongerParsesIsRefusedNotBuilt) {
  CliDaemon env("harden-stored-mass");
  std::string urdf, contacts;
  WriteRobot(env, "heavy", "1e308", &urdf, &contacts);
  env.Restart([&] {
    absl::StatusOr<std::unique_ptr<storage::Store>> store =
        storage::Store::Open(env.File("foothold.db"));
    ASSERT_TRUE(store.ok()) << store.status();
    ASSERT_TRUE((*store)->PutRobot("heavy", urdf, contacts).ok());
  });
  for (int attempt = 0; attempt < 2; ++attempt) {
    RunResult build = env.Cli({"maps", "build", "--kind", "recovery", "--robot", "heavy",
                               "--surface", "flat", "--name", "h"});
    ExpectOneErrorLine(build, 1, "stored robot 'heavy' no longer parses");
    EXPECT_THAT(build.err, HasSubstr("DATA_LOSS"));
    ExpectServing(env);
  }
  RunResult list = env.Cli({"robots", "list"});
  EXPECT_EQ(list.exit_code, 0) << list.err;
  EXPECT_THAT(list.out, HasSubstr("skeleton5"));
  EXPECT_THAT(list.out, HasSubstr("heavy"));
}

// Defect 4: a huge build limit silently gave a useless map (64 vertices instead of about 1 133,
// and prone had no path). Refused before any record is made, naming the field and the range.
TEST(HardeningCli, AHugeBuildLimitIsRefusedBeforeBuilding) {
  CliDaemon& env = Shared();
  auto build = [&](std::vector<std::string> limits) {
    std::vector<std::string> args = {"maps",      "build",     "--kind", "recovery", "--robot",
                                     "skeleton5", "--surface", "flat",   "--name",   "useless"};
    for (const std::string& l : limits) args.insert(args.end(), {"--build-limit", l});
    return env.Cli(args);
  };
  ExpectOneErrorLine(build({"elbow=1e20"}), 1,
                     "spec.recovery.build_limits[elbow] must be in [0.001, 10000] Nm, got 1e+20");
  ExpectOneErrorLine(build({"knee=0.005"}), 1, "build limits span more than a factor 10000");
  RunResult show = env.Cli({"maps", "show", "useless"});
  ExpectOneErrorLine(show, 1, "does not exist");
}

// Defect 2: a 1000-joint chain was accepted, its build sat at 0 % for over a minute, ignored
// `maps cancel` and held shutdown; with 50 joints a cancel took 77 s. Now robots over 32
// joints are refused at registration, a build the estimate says is too long is refused up
// front, and a cancel stops the largest chain the model admits within a second.
TEST(HardeningCli, ManyJointChainsAreRefusedOrCancelledAtOnce) {
  CliDaemon env("harden-chain", {"--grace-seconds", "2"});
  for (int joints : {50, 1000}) {
    ExpectOneErrorLine(AddChain(env, joints), 1,
                       "has " + std::to_string(joints) + " joints; at most 32 are supported");
  }
  // With seven contacts its estimate is over an hour at step 0.3 (586 MB: not the memory).
  ASSERT_EQ(AddChain(env, 32, 7).exit_code, 0);
  ExpectOneErrorLine(env.Cli({"maps", "build", "--kind", "recovery", "--robot", "chain32_7",
                              "--surface", "flat", "--name", "slow"}),
                     1, "--map-max-minutes");
  // With three it is accepted (93 s measured): cancel it mid-build, with a build queued behind.
  ASSERT_EQ(AddChain(env, 32).exit_code, 0);
  ASSERT_EQ(env.Cli({"maps", "build", "--kind", "recovery", "--robot", "chain32_3", "--surface",
                     "flat", "--name", "long", "--detach"})
                .exit_code,
            0);
  ASSERT_EQ(env.Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5", "--surface",
                     "flat", "--name", "next", "--step", "0.4", "--detach"})
                .exit_code,
            0);
  SecondsUntilNot(env, "long", "queued");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(MapState(env, "long"), "building");
  ASSERT_EQ(env.Cli({"maps", "cancel", "long"}).exit_code, 0);
  const double cancel = SecondsUntilNot(env, "long", "building");
  std::cout << "a 32-joint build stopped " << cancel * 1e3 << " ms after `maps cancel`\n";
  EXPECT_LT(cancel, 1.0);
  EXPECT_EQ(MapState(env, "long"), "cancelled");
  SecondsUntilNot(env, "next", "queued");
  SecondsUntilNot(env, "next", "building");
  EXPECT_NE(MapState(env, "next"), "queued");
  ExpectServing(env);
}

// ... and SIGTERM during such a build exits within the grace period plus a second.
TEST(HardeningCli, ShutdownDuringALongBuildIsWithinTheGracePeriod) {
  CliDaemon env("harden-chain-term", {"--grace-seconds", "2"});
  ASSERT_EQ(AddChain(env, 32).exit_code, 0);
  ASSERT_EQ(env.Cli({"maps", "build", "--kind", "recovery", "--robot", "chain32_3", "--surface",
                     "flat", "--name", "long", "--detach"})
                .exit_code,
            0);
  SecondsUntilNot(env, "long", "queued");
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const auto t0 = std::chrono::steady_clock::now();
  const int code = env.daemon().Stop(SIGTERM, std::chrono::seconds(10));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "SIGTERM during a 32-joint build: exit " << code << " after " << took * 1e3
            << " ms\n";
  EXPECT_EQ(code, 0) << env.daemon().log();
  EXPECT_LT(took, 3.0);
}

std::size_t LogBytes(CliDaemon& env) { return env.daemon().log().size(); }

// Defect 3: user strings went whole into errors and logs (five `surfaces add` with a 7 MB name
// grew the log by 37 MB; a 10 kB name came back as "received initial metadata size exceeds
// limit"). Every echo is bounded: 80 characters and the length.
TEST(HardeningCli, LongUserTextIsEchoedBounded) {
  CliDaemon env("harden-echo");
  for (std::size_t size : {std::size_t{10} << 10, std::size_t{3} << 20}) {
    const std::string name(size, 'n');
    WriteFile(env.File("long.json"),
              R"({"name": ")" + name + R"(", "loops": [{"profile": [[0, 0], [1, 0]]}]})");
    const std::size_t before = LogBytes(env);
    for (int i = 0; i < 5; ++i) {
      RunResult r = env.Cli({"surfaces", "add", env.File("long.json")});
      ExpectOneErrorLine(r, 1, "name must be 1-64 characters");
      EXPECT_THAT(r.err, HasSubstr("(" + std::to_string(size) + " bytes)"));
      EXPECT_LT(r.err.size(), 400u);
    }
    EXPECT_LT(LogBytes(env) - before, 5 * 600u) << "the log grew by " << LogBytes(env) - before;
  }
  const std::string key(1 << 20, 'k');
  WriteFile(env.File("key.json"), R"({"name": "k", ")" + key + R"(": 1, "loops": []})");
  RunResult r = env.Cli({"surfaces", "add", env.File("key.json")});
  ExpectOneErrorLine(r, 1, "surface has unknown field 'kkkk");
  EXPECT_LT(r.err.size(), 400u);
  // A batch line naming a start pose of 500 kB: one bounded answer, one bounded log line.
  ASSERT_EQ(env.Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5", "--surface",
                     "flat", "--name", "getup", "--step", "0.4"})
                .exit_code,
            0);
  const std::size_t before = LogBytes(env);
  RunResult batch = env.Cli({"plan-batch", "--map", "getup"},
                            R"({"id": 1, "start": ")" + std::string(500000, 'p') + "\"}\n");
  EXPECT_EQ(batch.exit_code, 1);
  EXPECT_THAT(batch.out, HasSubstr("recovery.start_named must be at most 64 bytes"));
  EXPECT_LT(batch.out.size(), 400u);
  EXPECT_LT(LogBytes(env) - before, 600u);
  // A line (and a surface file) holding one long string JSON cannot read: nlohmann quotes the
  // token it stopped in whole ("last read: ..."); the answer quotes it bounded.
  const std::string bad_token = "\"" + std::string(500000, 'f') + "\\q\"";
  RunResult bad_line = env.Cli({"plan-batch", "--map", "getup"}, "{" + bad_token + ": 1}\n");
  EXPECT_EQ(bad_line.exit_code, 1);
  EXPECT_THAT(bad_line.out, HasSubstr("forbidden character after backslash"));
  EXPECT_LT(bad_line.out.size(), 600u);
  WriteFile(env.File("token.json"), "{" + bad_token + ": 1}");
  RunResult bad_file = env.Cli({"surfaces", "add", env.File("token.json")});
  ExpectOneErrorLine(bad_file, 1, "forbidden character after backslash");
  EXPECT_LT(bad_file.err.size(), 600u);
  RunResult flag = env.Cli({"maps", "show", "getup", "--" + std::string(100000, 'f')});
  ExpectOneErrorLine(flag, 2, "unknown option '--ffff");
  EXPECT_LT(flag.err.size(), 400u);
  ExpectServing(env);
}

// Defect 5: the CLI read a whole input before its size check: `foothold surfaces add
// /dev/zero` never returned (670 MB in 5 s). Every input is read no further than its limit.
TEST(HardeningCli, EndlessInputsAreRefusedAtTheirLimit) {
  CliDaemon& env = Shared();
  const auto limit = std::chrono::seconds(5);
  auto refused = [&](std::vector<std::string> args, const std::string& mention) {
    const auto t0 = std::chrono::steady_clock::now();
    RunResult r = env.Cli(args, "", limit);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_NE(r.exit_code, -2) << "still reading after 5 s: " << args[0] << " " << args[1];
    ExpectOneErrorLine(r, mention);
    EXPECT_LT(s, 2.0);
  };
  refused({"surfaces", "add", "/dev/zero"}, "'/dev/zero' is over 4 MiB");
  refused({"robots", "add", "/dev/zero", "--contacts", Deploy("robots/skeleton5.contacts.json")},
          "URDF '/dev/zero' is over 4 MiB");
  refused({"robots", "add", Deploy("robots/skeleton5.urdf"), "--contacts", "/dev/zero"},
          "--contacts '/dev/zero' is over 4 MiB");
  refused({"plan", "--map", "any", "--start", "/dev/zero"}, "--start: '/dev/zero' is over 1 MiB");
  refused({"--tls-ca", "/dev/zero", "health"}, "--tls-ca '/dev/zero' is over 1 MiB");
  ASSERT_EQ(env.Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5", "--surface",
                     "flat", "--name", "zero", "--step", "0.4"})
                .exit_code,
            0);
  RunResult batch = env.Cli({"plan-batch", "--map", "zero", "/dev/zero"}, "", limit);
  EXPECT_EQ(batch.exit_code, 1);
  EXPECT_THAT(batch.out,
              HasSubstr("line 1 is longer than 1 MiB; the rest of the input is not read"));
  ExpectServing(env);
}

// Issue 15, "Smaller" (item 9), each with the behaviour asked for.
TEST(HardeningCli, SmallerItems) {
  CliDaemon& env = Shared();
  // `--server 127.0.0.1:99999` connected to port 34463 (gRPC reads the port mod 65536).
  RunResult port = testing::Run({FOOTHOLD_CLI_PATH, "--server", "127.0.0.1:99999", "health"});
  ExpectOneErrorLine(port, 2, "the port must be 1 to 65535");
  // `--torque-limit elbow=1e-320` said "must be a finite number".
  ExpectOneErrorLine(
      env.Cli({"plan", "--map", "m", "--start", "prone", "--torque-limit", "elbow=1e-320"}), 2,
      "'1e-320' is too close to zero to be a double");
  // Unknown keys in a contacts sidecar were ignored (surfaces refuse them).
  WriteFile(env.File("typo.contacts.json"),
            R"({"robot": "skeleton5", "frction": 0.6, "contacts": []})");
  ExpectOneErrorLine(env.Cli({"robots", "add", Deploy("robots/skeleton5.urdf"), "--contacts",
                              env.File("typo.contacts.json")}),
                     1, "contacts sidecar has unknown field 'frction'");
  // A token sent over plaintext to a non-loopback address: a warning line first.
  RunResult remote = testing::Run({FOOTHOLD_CLI_PATH, "--server", "10.255.255.1:1", "--token", "t",
                                   "--timeout", "0.2", "health"});
  EXPECT_EQ(remote.exit_code, 1);
  EXPECT_THAT(remote.err, HasSubstr("warning: the token goes in plaintext to 10.255.255.1:1"));
  RunResult local = env.Cli({"--token", "t", "health"});
  EXPECT_EQ(local.err, "");
}

// Validation at the boundary: surface and K-step numbers have physical ranges too.
TEST(HardeningCli, SurfaceAndKStepNumbersHaveRanges) {
  CliDaemon& env = Shared();
  WriteFile(env.File("sticky.json"),
            R"({"name": "sticky", "loops": [{"profile": [[0, 0], [1, 0]]}], "friction": 50})");
  ExpectOneErrorLine(env.Cli({"surfaces", "add", env.File("sticky.json")}), 1,
                     "loops[0].friction must be in [0, 10], got 50");
  ASSERT_EQ(env.Cli({"surfaces", "add", Deploy("surfaces/thesis-room.json")}).exit_code, 0);
  auto kstep = [&](const std::string& ds, const std::string& goal) {
    return env.Cli({"maps", "build", "--kind", "kstep", "--surface", "thesis-room", "--ds", ds,
                    "--goal", goal, "--name", "k"});
  };
  ExpectOneErrorLine(kstep("1e-9", "8.5,1,0.5"), 1, "would need about");
  ExpectOneErrorLine(kstep("1e9", "8.5,1,0.5"), 1,
                     "spec.kstep.ds must be in (0, 100] m, got 1000000000");
  ExpectOneErrorLine(kstep("0.5", "8.5,1,1e300"), 1,
                     "spec.kstep.goal.radius must be in [0.001, 1000000] m");
}

// `--db /dev/null` created files in /dev.
TEST(HardeningCli, TheDatabaseMustBeARegularFile) {
  const bool had_lock = std::filesystem::exists("/dev/null.lock");
  const bool had_wal = std::filesystem::exists("/dev/null-wal");
  RunResult r = testing::Run({FOOTHOLDD_PATH, "--db", "/dev/null", "--listen", "127.0.0.1:0"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("--db '/dev/null' is not a regular file"));
  EXPECT_TRUE(had_lock || !std::filesystem::exists("/dev/null.lock"));
  EXPECT_TRUE(had_wal || !std::filesystem::exists("/dev/null-wal"));
}

// A world-readable token file, and a token on a plaintext non-loopback listener: warned.
TEST(HardeningCli, TokenExposureIsWarnedAbout) {
  testing::TempDir dir("harden-token");
  WriteFile(dir.File("token"), "s3cret\n");
  std::filesystem::permissions(dir.File("token"), std::filesystem::perms::owner_read |
                                                      std::filesystem::perms::owner_write |
                                                      std::filesystem::perms::others_read);
  testing::Daemon d(dir.File("foothold.db"), dir.path().string(),
                    {"--token-file", dir.File("token"), "--listen", "0.0.0.0:0"});
  const std::string log = d.log();
  EXPECT_THAT(log, HasSubstr("can be read by other users (mode 604); chmod 600 it"));
  EXPECT_THAT(log, HasSubstr("the token travels in plaintext"));
}

// A TLS client against a plaintext server printed four gRPC log lines before its own error.
TEST(HardeningCli, ATlsMismatchIsOneLine) {
  if (::access("/usr/bin/openssl", X_OK) != 0) GTEST_SKIP() << "no openssl to make a certificate";
  CliDaemon& env = Shared();
  const std::string cert = env.File("cert.pem"), key = env.File("key.pem");
  ASSERT_EQ(testing::Run({"/usr/bin/openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes",
                          "-keyout", key, "-out", cert, "-days", "2", "-subj", "/CN=localhost"})
                .exit_code,
            0);
  ExpectOneErrorLine(env.Cli({"--tls-ca", cert, "--timeout", "2", "health"}), 1,
                     "cannot reach footholdd");
}

}  // namespace
}  // namespace foothold
