// Issue 15 end to end: inputs that crashed or wedged footholdd, each through the real `foothold`
// binary against a real daemon on a real database. Every refusal is one stderr line with a
// non-zero exit code, and the daemon answers the next call.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "storage/store.h"
#include "testing/cli_daemon.h"

namespace foothold {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using nlohmann::json;
using testing::CliDaemon;
using testing::ExpectOneErrorLine;
using testing::ReadFile;
using testing::RunResult;
using testing::WriteFile;

std::string Deploy(const std::string& file) { return std::string(FOOTHOLD_DEPLOY_DIR) + "/" + file; }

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

// One daemon for the tests that need no daemon of their own (destroyed at exit: SIGKILL).
CliDaemon& Shared() {
  static CliDaemon* env = new CliDaemon("harden-shared");
  return *env;
}

void ExpectServing(const CliDaemon& env) {
  RunResult health = env.Cli({"health"});
  EXPECT_EQ(health.exit_code, 0) << health.err << "\n" << const_cast<CliDaemon&>(env).daemon().log();
}

// Defect 1: a link of 1e308 (or 2e307) kg was registered, and the next build of that robot
// killed footholdd (exit 139), again after every restart.
TEST(HardeningCli, AnOverflowingMassIsRefusedAtRegistration) {
  CliDaemon env("harden-mass");
  for (const char* mass : {"1e308", "2e307", "nan"}) {
    WriteRobot(env, "heavy", mass);
    RunResult added = env.Cli({"robots", "add", env.File("heavy.urdf"), "--contacts",
                               env.File("heavy.contacts.json")});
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
    absl::StatusOr<std::unique_ptr<storage::Store>> store = storage::Store::Open(env.File("foothold.db"));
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
    std::vector<std::string> args = {"maps", "build", "--kind", "recovery", "--robot", "skeleton5",
                                     "--surface", "flat", "--name", "useless"};
    for (const std::string& l : limits) args.insert(args.end(), {"--build-limit", l});
    return env.Cli(args);
  };
  ExpectOneErrorLine(build({"elbow=1e20"}), 1,
                     "spec.recovery.build_limits[elbow] must be in [0.001, 10000] Nm, got 1e+20");
  ExpectOneErrorLine(build({"knee=0.005"}), 1, "build limits span more than a factor 10000");
  RunResult show = env.Cli({"maps", "show", "useless"});
  ExpectOneErrorLine(show, 1, "does not exist");
}

}  // namespace
}  // namespace foothold
