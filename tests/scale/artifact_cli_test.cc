// Map artifacts and read-only daemons end to end: the real CLI against real footholdd
// processes on real SQLite files. Export -> import into another daemon -> plan gives the same
// plan JSON byte for byte; corrupt, truncated and conflicting artifacts are refused with one
// line and leave the daemon as it was; a --read-only daemon serves a copied database and
// refuses every state-changing call.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "storage/artifact.h"
#include "testing/cli_daemon.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::CliDaemon;
using testing::CliJson;
using testing::ExpectOneErrorLine;
using ::testing::HasSubstr;
using testing::ReadFile;
using testing::RunResult;
using testing::WriteFile;

const std::vector<std::string> kRecoveryPlan = {"plan",  "--map",          "getup",    "--start",
                                                "prone", "--torque-limit", "elbow=25", "--json"};
const std::vector<std::string> kKStepPlan = {"plan", "--map",       "room",  "--start",
                                             "1,1",  "--direction", "1,0.3", "--json"};

std::string Deploy(const std::string& file) {
  return std::string(FOOTHOLD_DEPLOY_DIR) + "/" + file;
}

class ArtifactCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_ = new CliDaemon("artifact-source");
    ASSERT_EQ(source_->Cli({"surfaces", "add", Deploy("surfaces/thesis-room.json")}).exit_code, 0);
    RunResult room = source_->Cli({"maps", "build", "--kind", "kstep", "--surface", "thesis-room",
                                   "--ds", "0.25", "--theta-max", "15", "--goal", "8.5,1,0.5",
                                   "--name", "room", "--json"});
    ASSERT_EQ(room.exit_code, 0) << room.err;
    RunResult getup =
        source_->Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5", "--surface",
                      "flat", "--name", "getup", "--step", "0.4", "--json"});
    ASSERT_EQ(getup.exit_code, 0) << getup.err;
    for (const char* map : {"room", "getup"}) {
      RunResult e =
          source_->Cli({"maps", "export", map, "--file", source_->File(std::string(map) + ".fhm")});
      ASSERT_EQ(e.exit_code, 0) << e.err;
    }
  }
  static void TearDownTestSuite() { delete source_; }
  static std::string Artifact(const std::string& map) { return source_->File(map + ".fhm"); }
  // The target's map names, for "nothing was imported".
  static json MapNames(const CliDaemon& d) {
    json names = json::array();
    for (const json& m : CliJson(d.Cli({"maps", "list", "--json"}))["maps"])
      names.push_back(m["name"]);
    return names;
  }
  static CliDaemon* source_;
};
CliDaemon* ArtifactCliTest::source_ = nullptr;

TEST_F(ArtifactCliTest, ExportImportPlanIsByteIdentical) {
  CliDaemon target("artifact-target");
  for (const auto& [map, plan] : {std::pair{std::string("room"), kKStepPlan},
                                  std::pair{std::string("getup"), kRecoveryPlan}}) {
    RunResult imported = target.Cli({"maps", "import", Artifact(map), "--json"});
    ASSERT_EQ(imported.exit_code, 0) << imported.err;
    const json record = CliJson(imported);
    EXPECT_EQ(record["name"], map);
    EXPECT_EQ(record["state"], "ready");
    EXPECT_FALSE(record["existing"].get<bool>());
    const RunResult here = source_->Cli(plan);
    const RunResult there = target.Cli(plan);
    ASSERT_EQ(here.exit_code, 0) << here.err;
    ASSERT_EQ(there.exit_code, 0) << there.err;
    EXPECT_EQ(here.out, there.out) << map;
    EXPECT_GT(here.out.size(), 100u);
    // Importing it again changes nothing and says so.
    const json again = CliJson(target.Cli({"maps", "import", Artifact(map), "--json"}));
    EXPECT_TRUE(again["existing"].get<bool>());
    EXPECT_EQ(again["content_id"], record["content_id"]);
  }
  // The target's own export of an imported map is the same file (content-addressed, stable).
  ASSERT_EQ(target.Cli({"maps", "export", "getup", "--file", target.File("again.fhm")}).exit_code,
            0);
  EXPECT_EQ(ReadFile(target.File("again.fhm")), ReadFile(Artifact("getup")));
  // Under another name: the same map is already here, whatever it is called.
  const json renamed =
      CliJson(target.Cli({"maps", "import", Artifact("room"), "--name", "other", "--json"}));
  EXPECT_TRUE(renamed["existing"].get<bool>());
  EXPECT_EQ(renamed["name"], "room");
}

TEST_F(ArtifactCliTest, ImportUnderAnotherNameOnAFreshDaemon) {
  CliDaemon target("artifact-rename");
  const json record =
      CliJson(target.Cli({"maps", "import", Artifact("room"), "--name", "hall", "--json"}));
  EXPECT_EQ(record["name"], "hall");
  std::vector<std::string> plan = kKStepPlan;
  plan[2] = "hall";
  EXPECT_EQ(target.Cli(plan).out, source_->Cli(kKStepPlan).out);
  // The summary export stays as it was.
  EXPECT_EQ(target.Cli({"maps", "export", "hall", "--json"}).exit_code, 0);
}

TEST_F(ArtifactCliTest, CorruptTruncatedAndForeignFilesAreRefused) {
  CliDaemon target("artifact-bad");
  const std::string bytes = ReadFile(Artifact("getup"));
  WriteFile(target.File("cut.fhm"), bytes.substr(0, bytes.size() / 2));
  ExpectOneErrorLine(target.Cli({"maps", "import", target.File("cut.fhm")}), 1, "truncated");
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x20;
  WriteFile(target.File("flipped.fhm"), flipped);
  ExpectOneErrorLine(target.Cli({"maps", "import", target.File("flipped.fhm")}), 1, "corrupt");
  WriteFile(target.File("short.fhm"), bytes.substr(0, bytes.size() - 1));
  ExpectOneErrorLine(target.Cli({"maps", "import", target.File("short.fhm")}), 1, "DATA_LOSS");
  ExpectOneErrorLine(target.Cli({"maps", "import", Deploy("surfaces/flat.json")}), 1,
                     "not a foothold map artifact");
  ExpectOneErrorLine(target.Cli({"maps", "import", target.File("missing.fhm")}), "missing.fhm");
  // A well-formed artifact (its checksum holds) whose map needs a robot it does not carry.
  absl::StatusOr<storage::MapArtifact> a = storage::DecodeArtifact(bytes);
  ASSERT_TRUE(a.ok()) << a.status();
  a->robot_name.clear();
  a->robot_urdf.clear();
  a->robot_contacts_json.clear();
  WriteFile(target.File("robotless.fhm"), storage::EncodeArtifact(*a));
  ExpectOneErrorLine(target.Cli({"maps", "import", target.File("robotless.fhm")}), 1,
                     "robot 'skeleton5'");
  EXPECT_EQ(MapNames(target), json::array());
}

TEST_F(ArtifactCliTest, ConflictingSurfaceOrRobotIsRefused) {
  // A daemon whose 'skeleton5' is another robot (a weaker knee) and whose 'thesis-room' is
  // another room.
  testing::TempDir deploy("artifact-deploy");
  fs::copy(Deploy("robots"), deploy.path() / "robots", fs::copy_options::recursive);
  fs::copy(Deploy("surfaces"), deploy.path() / "surfaces", fs::copy_options::recursive);
  const std::string urdf_path = (deploy.path() / "robots" / "skeleton5.urdf").string();
  std::string urdf = ReadFile(urdf_path);
  const std::size_t effort = urdf.find("effort=\"");
  ASSERT_NE(effort, std::string::npos);
  urdf.insert(effort + 8, "1");  // effort="100" -> "1100"
  WriteFile(urdf_path, urdf);
  CliDaemon target("artifact-conflict", {"--deploy-dir", deploy.path().string()});
  ExpectOneErrorLine(target.Cli({"maps", "import", Artifact("getup")}), 1, "robot 'skeleton5'");
  json room = json::parse(ReadFile(Deploy("surfaces/thesis-room.json")));
  room["friction"] = 0.5;
  WriteFile(target.File("room.json"), room.dump());
  ASSERT_EQ(target.Cli({"surfaces", "add", target.File("room.json")}).exit_code, 0);
  ExpectOneErrorLine(target.Cli({"maps", "import", Artifact("room")}), 1, "surface 'thesis-room'");
  EXPECT_EQ(MapNames(target), json::array());
}

TEST_F(ArtifactCliTest, ExportRefusesABadFileOrAMissingMap) {
  ExpectOneErrorLine(source_->Cli({"maps", "export", "nope", "--file", source_->File("nope.fhm")}),
                     1, "nope");
  EXPECT_FALSE(fs::exists(source_->File("nope.fhm")));
  ExpectOneErrorLine(
      source_->Cli({"maps", "export", "room", "--file", source_->dir().path().string()}), "--file");
}

TEST_F(ArtifactCliTest, ReadOnlyDaemonServesACopyAndRefusesChanges) {
  // A database made by importing, closed cleanly (its log folded in), then copied.
  testing::TempDir dir("artifact-ro");
  const std::string db = dir.File("maps.db");
  {
    CliDaemon writer("artifact-writer");
    ASSERT_EQ(writer.Cli({"maps", "import", Artifact("getup")}).exit_code, 0);
    ASSERT_EQ(writer.daemon().Stop(15), 0);
    fs::copy_file(writer.File("foothold.db"), db);
  }
  const std::string before = ReadFile(db);
  {
    testing::Daemon ro(db, dir.path().string(), {"--read-only"});
    auto cli = [&](std::vector<std::string> args) {
      args.insert(args.begin(), {FOOTHOLD_CLI_PATH, "--server", ro.address()});
      return testing::Run(args);
    };
    EXPECT_EQ(cli(kRecoveryPlan).out, source_->Cli(kRecoveryPlan).out);
    ExpectOneErrorLine(cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5",
                            "--surface", "flat", "--name", "x", "--step", "0.5"}),
                       1, "read-only");
    ExpectOneErrorLine(cli({"surfaces", "add", Deploy("surfaces/thesis-room.json")}), 1,
                       "FAILED_PRECONDITION");
    ExpectOneErrorLine(cli({"maps", "delete", "getup"}), 1, "read-only");
    ExpectOneErrorLine(cli({"maps", "import", Artifact("room")}), 1, "read-only");
    EXPECT_EQ(cli({"maps", "export", "getup", "--file", dir.File("out.fhm")}).exit_code, 0);
    EXPECT_EQ(ReadFile(dir.File("out.fhm")), ReadFile(Artifact("getup")));
    EXPECT_EQ(ro.Stop(15), 0);
  }
  EXPECT_EQ(ReadFile(db), before);
  EXPECT_FALSE(fs::exists(db + "-wal"));
  EXPECT_FALSE(fs::exists(db + "-shm"));
  // A database with a write-ahead log may still have a writer: refused, with the reason.
  WriteFile(db + "-wal", "x");
  RunResult refused =
      testing::Run({FOOTHOLDD_PATH, "--db", db, "--read-only", "--listen", "127.0.0.1:0"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_THAT(refused.err, HasSubstr("write-ahead log"));
  fs::remove(db + "-wal");
  RunResult missing = testing::Run({FOOTHOLDD_PATH, "--db", dir.File("none.db"), "--read-only"});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.err, HasSubstr("not an existing file"));
}

}  // namespace
}  // namespace foothold
