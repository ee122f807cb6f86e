// Growth end to end (issue 13) through the real `foothold` binary and a real footholdd on a real
// database: a recovery map with a hole around a fallen start (a map whose samples did not reach
// there: tools/recovery/map_cut.h), imported as an artifact (refused while the map it was cut
// from, same inputs and another blob, is there); the start does not plan on it; a growing plan
// SIGKILLed while it grows leaves the map whole; the next growing plan answers the start and
// stores the grown map as version 2, which a restarted daemon serves, its plan standing in
// MuJoCo.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/geometry/surface_json.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/recovery_map_data.h"
#include "core/pim/recovery_map.h"
#include "core/robot/urdf_import.h"
#include "server/recovery_kind.h"
#include "storage/artifact.h"
#include "tests/server/testing/cli_daemon.h"
#include "tools/recovery/map_cut.h"
#include "tools/recovery/perturbed_starts.h"

namespace foothold {
namespace {

using nlohmann::json;
using testing::CliJson;
using ::testing::HasSubstr;
using testing::RunResult;

// Level ground with a 0.5 mm kink (3 m): its map keeps absolute placements, as any real
// terrain's does, and builds in under a minute (docs/recovery.md).
constexpr char kKinkedGround[] =
    R"({"name": "level-kink", "loops": [{"profile": [[-1.5, 0.0], [0.0, 0.0005], [1.5, 0.0]]}],
        "friction": 0.6, "theta_max_deg": 15})";

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string StartFile(const Eigen::VectorXd& q) {
  std::ostringstream out;
  out.precision(17);
  out << "[";
  for (int i = 0; i < q.size(); ++i) out << (i ? ", " : "") << q[i];
  out << "]";
  return out.str();
}

// Blocks until the daemon's log holds `line` (or 60 s pass: false).
bool WaitForLog(testing::CliDaemon& env, const std::string& line) {
  for (int i = 0; i < 6000; ++i) {
    if (env.daemon().log().find(line) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(GrowthCli, AStartTheMapDoesNotReachIsAnsweredAfterGrowthAndAKillWhileGrowingLosesNothing) {
  testing::CliDaemon env("growth-cli");
  const std::string ground = env.File("kink.json");
  testing::WriteFile(ground, kKinkedGround);
  ASSERT_EQ(env.Cli({"surfaces", "add", ground}).exit_code, 0);
  const RunResult build =
      env.Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5", "--surface",
               "level-kink", "--name", "kink", "--step", "0.3", "--json"});
  ASSERT_EQ(build.exit_code, 0) << build.err;
  const std::string file = env.File("kink.fhm");
  ASSERT_EQ(env.Cli({"maps", "export", "kink", "--file", file}).exit_code, 0);

  // The map with a 0.7 m hole around the first perturbed prone start it then leaves unanswered
  // and growth answers (checked here in process: the daemon runs the same code on the same
  // bytes), as an artifact named "holed".
  absl::StatusOr<storage::MapArtifact> artifact = storage::DecodeArtifact(ReadBytes(file));
  ASSERT_TRUE(artifact.ok()) << artifact.status();
  absl::StatusOr<robot::RobotModel> model =
      robot::ParseRobot(artifact->robot_urdf, artifact->robot_contacts_json);
  ASSERT_TRUE(model.ok()) << model.status();
  absl::StatusOr<geometry::Surface> surface = geometry::ParseSurfaceJson(artifact->surface_json);
  ASSERT_TRUE(surface.ok()) << surface.status();
  absl::StatusOr<pim::RecoveryMap> built =
      pim::RecoveryMap::Deserialize(artifact->blob, *model, *surface);
  ASSERT_TRUE(built.ok()) << built.status();
  const pim::PoseChecker touching(*model, *surface, built->info().build_limits, 0.0);
  const Eigen::VectorXd prone = *pim::NamedPose(*model, *surface, "prone");
  std::optional<pim::RecoveryMap> holed;
  Eigen::VectorXd start;
  for (const Eigen::VectorXd& q : pim::PerturbedProneStarts(*model, *surface, prone, 10, 2026)) {
    absl::StatusOr<pim::Roadmap> roadmap = pim::WithoutVerticesNear(
        pim::internal::RecoveryMapData::RoadmapOf(*built), touching, q, touching.Touching(q), 0.7);
    ASSERT_TRUE(roadmap.ok()) << roadmap.status();
    pim::RecoveryMap cut =
        pim::internal::RecoveryMapData::Wrap(*std::move(roadmap), *model, *surface);
    pim::RecoveryQuery query;
    query.start = q;
    absl::StatusOr<pim::RecoveryMap::GrownAnswer> a = cut.PlanGrowing(query);
    ASSERT_TRUE(a.ok()) << a.status();
    if (!a->growth.grew) continue;
    holed = std::move(cut);
    start = q;
    break;
  }
  ASSERT_TRUE(holed.has_value()) << "no start of 10 is unanswered by the cut map and grown";
  absl::StatusOr<server::BuiltMap> stored =
      server::recovery_kind::Grown(*holed, std::get<storage::RecoverySpec>(artifact->spec), 0);
  ASSERT_TRUE(stored.ok()) << stored.status();
  artifact->name = "holed";
  artifact->blob = stored->blob;
  artifact->stats_json = stored->stats_json;
  const std::string holed_file = env.File("holed.fhm");
  WriteBytes(holed_file, storage::EncodeArtifact(*artifact));
  // The same inputs with another blob are not the map here (a grown version on one side): the
  // import says so instead of answering "existing" and dropping the artifact's content.
  testing::ExpectOneErrorLine(env.Cli({"maps", "import", holed_file, "--name", "holed"}),
                              "other content");
  ASSERT_EQ(env.Cli({"maps", "delete", "kink"}).exit_code, 0);
  const json imported =
      CliJson(env.Cli({"maps", "import", holed_file, "--name", "holed", "--json"}));
  EXPECT_EQ(imported["name"], "holed");
  EXPECT_FALSE(imported["existing"].get<bool>());
  const std::string start_file = env.File("start.json");
  testing::WriteFile(start_file, StartFile(start));
  // A growth takes a second or so here, more on a loaded machine: well inside two minutes.
  const std::vector<std::string> plan = {"--timeout", "120",     "plan",     "--map",
                                         "holed",     "--start", start_file, "--json"};
  auto with = [&](const std::string& flag) {
    std::vector<std::string> args = plan;
    args.push_back(flag);
    return args;
  };

  json before = CliJson(env.Cli(with("--no-grow")));
  EXPECT_FALSE(before["feasible"].get<bool>()) << before.dump();
  EXPECT_EQ(before["map_version"], 1);
  const json shown = CliJson(env.Cli({"maps", "show", "holed", "--json"}));
  ASSERT_EQ(shown["versions"].size(), 1u);
  const std::string v1_sha = shown["versions"][0]["blob_sha256"];

  // SIGKILL once the growth has begun (the daemon logs it), then a daemon on the same file.
  RunResult killed;
  std::thread growing([&] { killed = env.Cli(with("--grow")); });
  const bool began = WaitForLog(env, "map 'holed' version 1: growing");
  env.daemon().Kill();
  growing.join();
  ASSERT_TRUE(began) << env.daemon().log();
  env.Restart();
  json after_kill = CliJson(env.Cli({"maps", "show", "holed", "--json"}));
  ASSERT_EQ(after_kill["state"], "ready") << after_kill.dump();
  ASSERT_GE(after_kill["versions"].size(), 1u);
  EXPECT_EQ(after_kill["versions"][0]["blob_sha256"], v1_sha);
  // Whichever version the kill left, it is whole: it loads and answers as that version does.
  const int left = after_kill["version"];
  std::cout << "the kill while growing left version " << left << "\n";
  // A plan that was answered was answered on a stored version 2; one cut short left version 1.
  if (killed.exit_code == 0) {
    EXPECT_EQ(left, 2) << killed.out;
  }
  json replanned = CliJson(env.Cli(with("--no-grow")));
  EXPECT_EQ(replanned["map_version"], left);
  EXPECT_EQ(replanned["feasible"].get<bool>(), left == 2) << replanned.dump();

  // Growing answers the start (or the version the kill left already does).
  json grown = CliJson(env.Cli(with("--grow")));
  ASSERT_TRUE(grown["feasible"].get<bool>()) << grown.dump();
  EXPECT_EQ(grown["map_version"], 2);
  if (left == 1) {
    EXPECT_TRUE(grown["growth"]["grew"].get<bool>()) << grown.dump();
    EXPECT_TRUE(grown["growth"]["stored"].get<bool>());
    EXPECT_GT(grown["growth"]["vertices_added"].get<int>(), 0);
  }
  json history = CliJson(env.Cli({"maps", "show", "holed", "--json"}));
  ASSERT_EQ(history["versions"].size(), 2u) << history.dump();
  EXPECT_EQ(history["versions"][1]["origin"], "grown");
  EXPECT_THAT(history["versions"][1]["note"].get<std::string>(), HasSubstr("grown in"));

  // A restarted daemon serves version 2: the start plans without growing, and the plan made
  // on the grown map gets the robot up in MuJoCo.
  env.Restart();
  std::vector<std::string> simulated = with("--no-grow");
  simulated.push_back("--simulate");
  json served = CliJson(env.Cli(simulated));
  ASSERT_TRUE(served["feasible"].get<bool>()) << served.dump();
  EXPECT_EQ(served["map_version"], 2);
  const json& sim = served["simulation"];
  std::cout << "MuJoCo: " << sim["summary"].get<std::string>() << "\n";
  EXPECT_TRUE(sim["ends_standing"].get<bool>()) << sim["summary"];
  EXPECT_TRUE(sim["stays_standing"].get<bool>()) << sim["summary"];
  EXPECT_FALSE(sim["fell"].get<bool>());
}

}  // namespace
}  // namespace foothold
