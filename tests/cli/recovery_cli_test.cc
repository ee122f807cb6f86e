// Recovery maps end to end through the real `foothold` binary and a real footholdd on a real
// database: the default robot and grounds, a recovery map built on flat ground, plans from
// prone at full torque and under a torque mask, bad masks, a batch with good and bad lines,
// and a restart that serves the same plan without a rebuild.
//
// The step-0.3 map every case plans on is built once per test run (a build is most of a case's
// time): RecoveryCliSeed builds it through the CLI and leaves the stopped daemon's database at
// $FOOTHOLD_TEST_SEED_DB (a ctest fixture, tests/cli/CMakeLists.txt); each RecoveryCliTest case
// starts its daemon on a copy, where the same `maps build` answers with the ready map. Without
// the variable (the binary run by hand) every case builds the map itself.
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "testing/cli_daemon.h"

namespace foothold {
namespace {

using nlohmann::json;
using testing::CliJson;
using testing::ExpectOneErrorLine;
using ::testing::HasSubstr;
using testing::RunResult;

const std::vector<std::string> kContacts = {"heel",     "toe",   "knee", "hip",
                                            "shoulder", "elbow", "hand"};
const std::vector<std::string> kJoints = {"knee", "hip", "shoulder", "elbow"};

const std::vector<std::string> kBuildGetup = {
    "maps", "build",  "--kind", "recovery", "--robot", "skeleton5", "--surface",
    "flat", "--name", "getup",  "--step",   "0.3",     "--json"};

// The shared database (see the top of the file); "" when not run under ctest's fixture.
std::string SeedDb() {
  const char* path = std::getenv("FOOTHOLD_TEST_SEED_DB");
  return path == nullptr ? "" : path;
}

TEST(RecoveryCliSeed, BuildsTheMapEveryCaseShares) {
  if (SeedDb().empty()) GTEST_SKIP() << "FOOTHOLD_TEST_SEED_DB is not set";
  std::filesystem::remove(SeedDb());
  testing::CliDaemon env("recovery-cli-seed");
  const RunResult build = env.Cli(kBuildGetup);
  ASSERT_EQ(build.exit_code, 0) << build.err;
  EXPECT_EQ(CliJson(build)["state"], "ready");
  ASSERT_EQ(env.daemon().Stop(SIGTERM), 0);
  // Drained: the last connection folded the write-ahead log into the file, which is whole.
  const std::string wal = env.File("foothold.db-wal");
  ASSERT_TRUE(!std::filesystem::exists(wal) || std::filesystem::file_size(wal) == 0);
  std::filesystem::copy_file(env.File("foothold.db"), SeedDb());
}

class RecoveryCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string seed = SeedDb();
    env_ = new testing::CliDaemon("recovery-cli", {},
                                  std::filesystem::exists(seed) ? seed : std::string());
    RunResult build = Cli(kBuildGetup);
    ASSERT_EQ(build.exit_code, 0) << build.err;
    build_ = new json(json::parse(build.out));
  }
  static void TearDownTestSuite() {
    delete build_;
    delete env_;
  }
  static RunResult Cli(std::vector<std::string> args, const std::string& input = "") {
    return env_->Cli(std::move(args), input);
  }
  static std::string Deploy(const std::string& file) {
    return std::string(FOOTHOLD_DEPLOY_DIR) + "/" + file;
  }
  // Every waypoint within the limits, in equilibrium-shaped output: named points, torques by
  // joint, a force per active contact.
  static void CheckPlanJson(const json& plan, double elbow_limit, double other_limit,
                            double margin = 0.02) {
    ASSERT_TRUE(plan["feasible"].get<bool>()) << plan.dump().substr(0, 400);
    // The map's margin (0.02 m by default), kept by every waypoint.
    EXPECT_EQ(plan["stability_margin"], margin);
    EXPECT_GE(plan["min_margin"].get<double>(), margin - 1e-9);
    for (const json& w : plan["waypoints"]) EXPECT_GE(w["margin"].get<double>(), margin - 1e-9);
    EXPECT_GE(plan["contact_changes"].get<int>(), 3);
    ASSERT_GE(plan["waypoints"].size(), 2u);
    EXPECT_EQ(plan["states"].back(), "heel+toe");
    EXPECT_GT(plan["length"].get<double>(), 0.0);
    for (const std::string& j : kJoints) {
      EXPECT_GT(plan["peak_ratio"][j].get<double>(), 0.0) << j;
      EXPECT_LE(plan["peak_ratio"][j].get<double>(), 1.0 + 1e-9) << j;
    }
    for (const json& w : plan["waypoints"]) {
      ASSERT_EQ(w["q"].size(), 7u);
      for (const std::string& name : kContacts) {
        ASSERT_TRUE(w["points"].contains(name)) << name;
        EXPECT_EQ(w["points"][name].size(), 2u);
      }
      // Every joint, chain end and contact once: the foot (base end, at the heel), the four
      // joints (each the contact of its name), the hand (distal end), the heel and the toe.
      std::vector<std::string> names;
      for (const auto& [name, p] : w["points"].items()) names.push_back(name);
      EXPECT_THAT(names, ::testing::UnorderedElementsAre("foot", "knee", "hip", "shoulder", "elbow",
                                                         "hand", "heel", "toe"));
      EXPECT_EQ(w["points"]["foot"], w["points"]["heel"]);
      ASSERT_EQ(w["tau"].size(), 4u);
      for (const std::string& j : kJoints) {
        const double limit = j == "elbow" ? elbow_limit : other_limit;
        EXPECT_LE(std::abs(w["tau"][j].get<double>()), limit * (1 + 1e-9) + 1e-9) << j;
      }
      ASSERT_FALSE(w["contacts"].empty());
      EXPECT_EQ(w["forces"].size(), w["contacts"].size());
      for (const json& c : w["contacts"]) {
        ASSERT_TRUE(w["forces"].contains(c.get<std::string>()));
        // A contact point in contact is on the flat ground (z = 0) and pushed, not pulled.
        EXPECT_NEAR(w["points"][c.get<std::string>()][1].get<double>(), 0.0, 1e-6);
        EXPECT_GE(w["forces"][c.get<std::string>()][1].get<double>(), -1e-6);
      }
    }
    EXPECT_EQ(plan["waypoints"].back()["contacts"], json({"heel", "toe"}));
  }

  static testing::CliDaemon* env_;
  static json* build_;
};

testing::CliDaemon* RecoveryCliTest::env_ = nullptr;
json* RecoveryCliTest::build_ = nullptr;

TEST_F(RecoveryCliTest, DefaultRobotAndGroundsAreRegistered) {
  json robots = CliJson(Cli({"robots", "list", "--json"}));
  // By name: ankle6 (an ankle, other proportions), skeleton5, its deep-knee variant.
  ASSERT_EQ(robots["robots"].size(), 3u);
  EXPECT_EQ(robots["robots"][0]["name"], "ankle6");
  EXPECT_EQ(robots["robots"][2]["name"], "skeleton5-deep-knee");
  const json& r = robots["robots"][1];
  EXPECT_EQ(r["name"], "skeleton5");
  EXPECT_EQ(r["joints"], json(kJoints));
  EXPECT_EQ(r["contacts"], json(kContacts));
  EXPECT_EQ(r["torque_limits"]["elbow"], 100.0);
  EXPECT_EQ(r["content_hash"].get<std::string>().size(), 64u);
  EXPECT_THAT(Cli({"robots", "list"}).out, HasSubstr("skeleton5"));
  json surfaces = CliJson(Cli({"surfaces", "list", "--json"}));
  std::vector<std::string> names;
  for (const json& s : surfaces["surfaces"]) names.push_back(s["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"curved", "flat", "incline10"}));
  // Adding the same files again is idempotent, with the same hash.
  json again = CliJson(Cli({"robots", "add", Deploy("robots/skeleton5.urdf"), "--contacts",
                            Deploy("robots/skeleton5.contacts.json"), "--json"}));
  EXPECT_EQ(again["created"], false);
  EXPECT_EQ(again["content_hash"], r["content_hash"]);
}

TEST_F(RecoveryCliTest, BadRobotsAreOneLineWithTheParsersMessage) {
  const std::string urdf = env_->File("bad.urdf");
  testing::WriteFile(urdf, "<robot name=\"broken\"><link name=\"a\"/></robot>");
  RunResult bad =
      Cli({"robots", "add", urdf, "--contacts", Deploy("robots/skeleton5.contacts.json")});
  ExpectOneErrorLine(bad, 1, "INVALID_ARGUMENT");
  EXPECT_THAT(bad.err, HasSubstr("robot: "));
  const std::string contacts = env_->File("bad.contacts.json");
  testing::WriteFile(
      contacts, R"({"contacts": [{"name": "heel", "link": "no_such_link", "position": [0, 0]}]})");
  RunResult bad_contacts =
      Cli({"robots", "add", Deploy("robots/skeleton5.urdf"), "--contacts", contacts});
  ExpectOneErrorLine(bad_contacts, 1, "no_such_link");
  ExpectOneErrorLine(Cli({"robots", "add", Deploy("robots/skeleton5.urdf")}), 2, "--contacts");
  EXPECT_EQ(CliJson(Cli({"robots", "list", "--json"}))["robots"].size(), 3u);  // the defaults only
}

// Registering says what the robot can do: its fallen poses, and whether it can stand holding
// the default margin under its own limits; one that cannot is registered with a warning.
TEST_F(RecoveryCliTest, RobotsAddSaysWhichPosesExistAndWhetherItCanStand) {
  json ankle = CliJson(Cli({"robots", "add", Deploy("robots/ankle6.urdf"), "--contacts",
                            Deploy("robots/ankle6.contacts.json"), "--json"}));
  EXPECT_EQ(ankle["fallen_poses"], json({"prone", "supine", "curled"}));
  EXPECT_EQ(ankle["can_stand"], true);
  RunResult text = Cli({"robots", "add", Deploy("robots/ankle6.urdf"), "--contacts",
                        Deploy("robots/ankle6.contacts.json")});
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_THAT(text.out, HasSubstr("fallen poses: prone, supine, curled"));
  EXPECT_THAT(text.out, HasSubstr("it can stand"));
  // skeleton5 with a 1 Nm hip cannot hold its torso up.
  std::string urdf = testing::ReadFile(Deploy("robots/skeleton5.urdf"));
  urdf.replace(urdf.find("<robot name=\"skeleton5\">"), 24, "<robot name=\"weak-hip5\">");
  const std::size_t hip = urdf.find("<joint name=\"hip\"");
  urdf.replace(urdf.find("effort=\"100\"", hip), 13, "effort=\"1\"");
  std::string contacts = testing::ReadFile(Deploy("robots/skeleton5.contacts.json"));
  contacts.replace(contacts.find("\"skeleton5\""), 11, "\"weak-hip5\"");
  testing::WriteFile(env_->File("weak.urdf"), urdf);
  testing::WriteFile(env_->File("weak.contacts.json"), contacts);
  RunResult weak = Cli({"robots", "add", env_->File("weak.urdf"), "--contacts",
                        env_->File("weak.contacts.json"), "--json"});
  ASSERT_EQ(weak.exit_code, 0) << weak.err;
  EXPECT_EQ(json::parse(weak.out)["can_stand"], false);
  EXPECT_THAT(weak.err, HasSubstr("warning: robot 'weak-hip5' cannot stand"));
  json listed = CliJson(Cli({"robots", "list", "--json"}));
  bool found = false;
  for (const json& r : listed["robots"]) found = found || r["name"] == "weak-hip5";
  EXPECT_TRUE(found) << "a robot that cannot stand is still registered";
}

TEST_F(RecoveryCliTest, BuildRecordAndReuse) {
  EXPECT_EQ((*build_)["state"], "ready");
  EXPECT_EQ((*build_)["kind"], "recovery");
  EXPECT_EQ((*build_)["params"]["robot"], "skeleton5");
  EXPECT_EQ((*build_)["params"]["lattice_step"], 0.3);
  EXPECT_EQ((*build_)["params"]["build_limits"]["knee"], 100.0);
  EXPECT_GT((*build_)["stats"]["num_vertices"].get<int>(), 100);
  EXPECT_GT((*build_)["stats"]["num_edges"].get<int>(), 100);
  EXPECT_GT((*build_)["blob_bytes"].get<int64_t>(), 0);
  // Same inputs under another name: the existing map, no second build.
  json again = CliJson(Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5",
                            "--surface", "flat", "--name", "other", "--json"}));
  EXPECT_EQ(again["existing"], true);
  EXPECT_EQ(again["name"], "getup");
  EXPECT_EQ(again["id"], (*build_)["id"]);
  EXPECT_THAT(Cli({"maps", "show", "getup"}).out, HasSubstr("contact states"));
}

// Issue 13, adaptive sampling: on ground with a step the lattice is fine at the step and coarse
// on the levels; the record, the export, its coverage and the picture say so.
TEST_F(RecoveryCliTest, AnAdaptiveLatticeIsFineWhereTheGroundBends) {
  const std::string ground = env_->File("ledge.json");
  testing::WriteFile(ground, R"({"name": "ledge", "friction": 0.6, "theta_max_deg": 15,
      "loops": [{"profile": [[-1.5, 0.0], [-0.05, 0.0], [0.05, 0.1], [1.5, 0.1]]}]})");
  ASSERT_EQ(Cli({"surfaces", "add", ground}).exit_code, 0);
  json built = CliJson(
      Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5", "--surface", "ledge",
           "--name", "ledge-adaptive", "--step", "0.3", "--coarsest-step", "1.2", "--json"}));
  ASSERT_EQ(built["state"], "ready") << built.dump();
  EXPECT_EQ(built["params"]["coarsest_step"], 1.2);
  EXPECT_EQ(built["stats"]["coarsest_step"], 1.2);
  json e = CliJson(Cli({"maps", "export", "ledge-adaptive", "--json"}));
  EXPECT_EQ(e["coarsest_step"], 1.2);
  EXPECT_FALSE(e["translation_invariant"].get<bool>());
  const std::vector<double> positions = e["coverage"]["positions"].get<std::vector<double>>();
  const std::vector<int> contacts = e["coverage"]["contacts"].get<std::vector<int>>();
  ASSERT_EQ(contacts.size(), positions.size());
  ASSERT_GE(positions.size(), 3u);
  // Gaps of 0.3 m around the ledge (arc length 1.45 to 1.63), wider on the levels, none over
  // 1.2 m; fewer positions than the regular 0.3 m lattice's 11.
  double widest = 0.0, at_ledge = 10.0;
  for (std::size_t i = 0; i + 1 < positions.size(); ++i) {
    const double gap = positions[i + 1] - positions[i];
    widest = std::max(widest, gap);
    if (positions[i + 1] > 1.45 && positions[i] < 1.63) at_ledge = std::min(at_ledge, gap);
  }
  EXPECT_NEAR(at_ledge, 0.3, 1e-9);
  EXPECT_GT(widest, 0.3 + 1e-9);
  EXPECT_LE(widest, 1.2 + 1e-9);
  EXPECT_LT(positions.size(), 11u);
  int total = 0;
  for (int n : contacts) total += n;
  EXPECT_GE(total, e["num_vertices"].get<int>());  // every vertex has a contact
  const std::string svg = env_->File("ledge.svg");
  ASSERT_EQ(Cli({"maps", "render", "ledge-adaptive", "--svg", svg}).exit_code, 0);
  EXPECT_THAT(testing::ReadFile(svg),
              HasSubstr("adaptive lattice positions (spacing 0.3 to 1.2 m)"));
  // The regular map of the shared fixture has no coarsest step.
  EXPECT_EQ(CliJson(Cli({"maps", "export", "getup", "--json"}))["coarsest_step"], 0.0);
}

// Issue 13: a map's versions and the grow switches. Prone plans on the map as built, so
// even with --grow nothing grows; the answer says which version it was planned on.
TEST_F(RecoveryCliTest, VersionsAndTheGrowSwitches) {
  json shown = CliJson(Cli({"maps", "show", "getup", "--json"}));
  EXPECT_EQ(shown["version"], 1);
  ASSERT_EQ(shown["versions"].size(), 1u) << shown.dump();
  EXPECT_EQ(shown["versions"][0]["origin"], "built");
  EXPECT_EQ(shown["versions"][0]["blob_bytes"], shown["blob_bytes"]);
  EXPECT_EQ(shown["versions"][0]["blob_sha256"].get<std::string>().size(), 64u);
  EXPECT_THAT(Cli({"maps", "show", "getup"}).out, HasSubstr("version:     1"));
  json grown = CliJson(Cli({"plan", "--map", "getup", "--start", "prone", "--grow", "--json"}));
  EXPECT_TRUE(grown["feasible"].get<bool>());
  EXPECT_EQ(grown["map_version"], 1);
  EXPECT_FALSE(grown.contains("growth")) << "nothing to grow for a start that plans";
  RunResult both = Cli({"plan", "--map", "getup", "--start", "prone", "--grow", "--no-grow"});
  EXPECT_EQ(both.exit_code, 2);
  ExpectOneErrorLine(both, "--grow and --no-grow");
  RunResult batch =
      Cli({"plan-batch", "--map", "getup", "-"}, R"({"id":"a","start":"prone","grow":false})"
                                                 "\n"
                                                 R"({"id":"b","start":"prone","grow":"yes"})"
                                                 "\n");
  std::vector<json> lines;
  std::istringstream out(batch.out);
  for (std::string line; std::getline(out, line);) lines.push_back(json::parse(line));
  ASSERT_EQ(lines.size(), 2u) << batch.out;
  EXPECT_TRUE(lines[0]["feasible"].get<bool>());
  EXPECT_THAT(lines[1]["error"].get<std::string>(), HasSubstr("grow must be true or false"));
}

TEST_F(RecoveryCliTest, BadBuildsAreRefusedNamingTheField) {
  auto build = [](std::vector<std::string> extra) {
    std::vector<std::string> args = {"maps", "build", "--kind", "recovery", "--name", "bad"};
    args.insert(args.end(), extra.begin(), extra.end());
    return Cli(args);
  };
  RunResult robot = build({"--robot", "nobot", "--surface", "flat"});
  ExpectOneErrorLine(robot, 1, "robot 'nobot' is not registered");
  EXPECT_THAT(robot.err, HasSubstr("NOT_FOUND"));
  const std::string room = env_->File("room.json");
  testing::WriteFile(room, testing::ThesisRoomJson());
  ASSERT_EQ(Cli({"surfaces", "add", room}).exit_code, 0);
  ExpectOneErrorLine(build({"--robot", "skeleton5", "--surface", "thesis-room"}), 1,
                     "single ground profile");
  ExpectOneErrorLine(build({"--robot", "skeleton5", "--surface", "flat", "--step", "0"}), 1,
                     "lattice_step");
  ExpectOneErrorLine(
      build({"--robot", "skeleton5", "--surface", "flat", "--build-limit", "wrist=5"}), 1, "wrist");
  ExpectOneErrorLine(
      build({"--robot", "skeleton5", "--surface", "flat", "--build-limit", "knee=-5"}), 1,
      "build_limits[knee]");
  ExpectOneErrorLine(build({"--robot", "skeleton5"}), 2, "--surface");
  ExpectOneErrorLine(
      build({"--robot", "skeleton5", "--surface", "flat", "--stability-margin", "-0.01"}),
      "stability_margin");
  ExpectOneErrorLine(
      build({"--robot", "skeleton5", "--surface", "flat", "--stability-margin", "0.3"}),
      "stability_margin");
  ExpectOneErrorLine(
      build({"--robot", "skeleton5", "--surface", "flat", "--stability-margin", "nan"}),
      "stability");
  // An adaptive lattice widens by doublings: its coarsest step is at least twice the step.
  ExpectOneErrorLine(build({"--robot", "skeleton5", "--surface", "flat", "--step", "0.3",
                            "--coarsest-step", "0.5"}),
                     1, "spec.recovery.coarsest_step must be 0 (a regular lattice) or in [2 x");
  ExpectOneErrorLine(build({"--robot", "skeleton5", "--surface", "flat", "--coarsest-step", "nan"}),
                     2, "--coarsest-step must be a finite number, got 'nan'");
  ExpectOneErrorLine(
      build({"--robot", "skeleton5", "--surface", "flat", "--coarsest-step", "1e300"}), 1,
      "spec.recovery.coarsest_step");
  // Nothing was recorded for the refused builds.
  for (const json& m : CliJson(Cli({"maps", "list", "--json"}))["maps"])
    EXPECT_NE(m["name"], "bad");
}

TEST_F(RecoveryCliTest, ExportIsASummaryPerContactState) {
  json e = CliJson(Cli({"maps", "export", "getup", "--json"}));
  EXPECT_EQ(e["kind"], "recovery");
  EXPECT_EQ(e["robot"], "skeleton5");
  EXPECT_EQ(e["surface"], "flat");
  EXPECT_EQ(e["lattice_step"], 0.3);
  EXPECT_EQ(e["build_limits"]["elbow"], 100.0);
  EXPECT_EQ(e["num_vertices"], (*build_)["stats"]["num_vertices"]);
  EXPECT_EQ(e["num_edges"], (*build_)["stats"]["num_edges"]);
  ASSERT_EQ(e["states"].size(), (*build_)["stats"]["num_states"].get<std::size_t>());
  int vertices = 0, edges = 0;
  bool standing_state = false;
  for (const json& s : e["states"]) {
    vertices += s["vertices"].get<int>();
    edges += s["edges"].get<int>();
    standing_state = standing_state || s["state"] == "heel+toe";
  }
  EXPECT_EQ(vertices, e["num_vertices"].get<int>());
  EXPECT_EQ(edges, e["num_edges"].get<int>());
  EXPECT_TRUE(standing_state);
}

TEST_F(RecoveryCliTest, ProneGetsUpAtFullTorque) {
  json plan =
      CliJson(Cli({"plan", "--map", "getup", "--start", "prone", "--goal", "standing", "--json"}));
  CheckPlanJson(plan, 100.0, 100.0);
  RunResult human = Cli({"plan", "--map", "getup", "--start", "prone"});
  EXPECT_EQ(human.exit_code, 0) << human.err;
  EXPECT_THAT(human.out, HasSubstr("heel+toe\n"));
  EXPECT_THAT(human.out, HasSubstr("waypoints"));
  EXPECT_THAT(human.out, HasSubstr("elbow"));
}

TEST_F(RecoveryCliTest, AWeakElbowIsAMaskOnTheSameMap) {
  RunResult r = Cli({"plan", "--map", "getup", "--start", "prone", "--torque-limit", "elbow=12.5",
                     "--torque-limit", "knee=50", "--torque-limit", "hip=50", "--torque-limit",
                     "shoulder=50", "--json"});
  json plan = CliJson(r);
  CheckPlanJson(plan, 12.5, 50.0);
  EXPECT_EQ(plan["torque_limits"]["elbow"], 12.5);
}

// 11 Nm binds: the full-torque plan uses more at the elbow (14 Nm), the masked one finds another
// way. (With the 0.02 m margin the weakest elbow that plans on this map is 10.9 Nm.)
TEST_F(RecoveryCliTest, ABindingMaskChangesThePlan) {
  auto max_elbow = [](const json& plan) {
    double m = 0;
    for (const json& w : plan["waypoints"])
      m = std::max(m, std::abs(w["tau"]["elbow"].get<double>()));
    return m;
  };
  json full = CliJson(Cli({"plan", "--map", "getup", "--start", "prone", "--json"}));
  ASSERT_GT(max_elbow(full), 11.0);
  json masked = CliJson(
      Cli({"plan", "--map", "getup", "--start", "prone", "--torque-limit", "elbow=11", "--json"}));
  CheckPlanJson(masked, 11.0, 100.0);
  EXPECT_LE(max_elbow(masked), 11.0 * (1 + 1e-9));
}

// Too weak a hip to stand: an answer (exit 0) that says why, not an error.
TEST_F(RecoveryCliTest, TooWeakIsAnAnswerWithAReason) {
  RunResult r = Cli({"plan", "--map", "getup", "--start", "prone", "--torque-limit", "hip=20"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("infeasible (no path)"));
  EXPECT_THAT(r.out, HasSubstr("with hip at the build limit it would plan"));  // what blocks
  // Every joint weak: no single one is to blame, and the reason does not pretend one is.
  json all = CliJson(Cli({"plan", "--map", "getup", "--start", "prone", "--torque-limit", "hip=10",
                          "--torque-limit", "knee=10", "--torque-limit", "shoulder=10",
                          "--torque-limit", "elbow=10", "--json"}));
  EXPECT_FALSE(all["feasible"].get<bool>());
  EXPECT_THAT(all["reason"].get<std::string>(), ::testing::Not(HasSubstr("would plan")));
}

TEST_F(RecoveryCliTest, BadMasksNameTheJoint) {
  ExpectOneErrorLine(
      Cli({"plan", "--map", "getup", "--start", "prone", "--torque-limit", "wrist=3"}), 1, "wrist");
  ExpectOneErrorLine(
      Cli({"plan", "--map", "getup", "--start", "prone", "--torque-limit", "elbow=150"}), 1,
      "build limit");
  ExpectOneErrorLine(
      Cli({"plan", "--map", "getup", "--start", "prone", "--torque-limit", "elbow=-1"}), 1,
      "torque_limits[elbow]");
  ExpectOneErrorLine(Cli({"plan", "--map", "getup", "--start", "prone", "--torque-limit", "elbow"}),
                     2, "JOINT=NM");
  ExpectOneErrorLine(Cli({"plan", "--map", "getup", "--start", "sideways"}), 1, "sideways");
  // An unreadable input file is exit 1 (README), as for plan-batch and surfaces add.
  ExpectOneErrorLine(Cli({"plan", "--map", "getup", "--start", env_->File("missing.json")}), 1,
                     "missing.json");
  ExpectOneErrorLine(
      Cli({"plan", "--map", "getup", "--start", "prone", "--goal", env_->File("missing.json")}), 1,
      "missing.json");
}

TEST_F(RecoveryCliTest, SupineIsAnHonestNo) {
  json plan = CliJson(Cli({"plan", "--map", "getup", "--start", "supine", "--json"}));
  EXPECT_FALSE(plan["feasible"].get<bool>());
  EXPECT_FALSE(plan["failure"].get<std::string>().empty());
  EXPECT_FALSE(plan["reason"].get<std::string>().empty());
}

// The supine experiments run on the shipped skeleton5-deep-knee (the knee folds to 170
// degrees; skeleton5's 150 allows no way up): a step-0.05 map built through the daemon plans
// supine to standing at full torque, folding the knee past 150 degrees, every waypoint within
// the limits; 40 Nm, below this map's frontier (47 Nm), is an honest "no path".
// The deep-knee robot gets up from supine only on a margin-0 map, through a knife edge (its
// centre of mass exactly over a support point on toe+hand; docs/margins.md): the user asks for
// that map, sees the plan's margin of 0, and a query for a margin is refused naming it.
TEST_F(RecoveryCliTest, SupineGetsUpOnTheDeepKneeRobotOnlyWithoutAMargin) {
  RunResult build =
      Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5-deep-knee", "--surface",
           "flat", "--name", "deep-knee", "--step", "0.05", "--stability-margin", "0", "--json"});
  ASSERT_EQ(build.exit_code, 0) << build.err;
  json plan = CliJson(Cli({"plan", "--map", "deep-knee", "--start", "supine", "--json"}));
  CheckPlanJson(plan, 100, 100, 0.0);
  EXPECT_LT(plan["min_margin"].get<double>(), 1e-6);
  double deepest_knee = 0;
  for (const json& w : plan["waypoints"])
    deepest_knee = std::max(deepest_knee, w["q"][3].get<double>());
  EXPECT_GT(deepest_knee, 150.0 * std::numbers::pi / 180.0);
  ExpectOneErrorLine(
      Cli({"plan", "--map", "deep-knee", "--start", "supine", "--stability-margin", "0.01"}), 1,
      "stability_margin");
  std::vector<std::string> below = {"plan", "--map", "deep-knee", "--start", "supine", "--json"};
  for (const std::string& j : kJoints) {
    below.push_back("--torque-limit");
    below.push_back(j + "=40");
  }
  json weak = CliJson(Cli(below));
  EXPECT_FALSE(weak["feasible"].get<bool>());
  EXPECT_EQ(weak["failure"], "no path");
}

// The thesis's experiments (4.4), from prone on the one stored map, through the CLI: full
// torque; the lowest uniform limit that plans (found by bisection over RPC); that limit with the
// elbow at 40 % of it (a mask on the same map; with the 0.02 m margin the weakest elbow at the
// frontier is a third of it, where without a margin a quarter planned); and below it, a quick
// answer with the reason.
TEST_F(RecoveryCliTest, ThesisExperimentsFromOneStoredMap) {
  auto uniform = [](double nm, double elbow) {
    std::vector<std::string> args = {"plan", "--map", "getup", "--start", "prone", "--json"};
    for (const std::string& j : kJoints) {
      args.push_back("--torque-limit");
      args.push_back(j + "=" + std::to_string(j == "elbow" ? elbow : nm));
    }
    return args;
  };
  CheckPlanJson(CliJson(Cli(uniform(100, 100))), 100, 100);
  double lo = 0, hi = 100;
  while (hi - lo > 0.5) {
    const double mid = 0.5 * (lo + hi);
    json plan = CliJson(Cli(uniform(mid, mid)));
    (plan["feasible"].get<bool>() ? hi : lo) = mid;
  }
  EXPECT_GT(hi, 10.0);
  EXPECT_LT(hi, 60.0);
  json frontier = CliJson(Cli(uniform(hi, hi)));
  CheckPlanJson(frontier, hi, hi);
  json damaged = CliJson(Cli(uniform(hi, 0.4 * hi)));
  CheckPlanJson(damaged, 0.4 * hi, hi);
  auto peak_elbow = [](const json& plan) {
    double m = 0;
    for (const json& w : plan["waypoints"])
      m = std::max(m, std::abs(w["tau"]["elbow"].get<double>()));
    return m;
  };
  EXPECT_LT(peak_elbow(damaged), peak_elbow(frontier));
  json below = CliJson(Cli(uniform(0.9 * lo, 0.9 * lo)));
  EXPECT_FALSE(below["feasible"].get<bool>());
  EXPECT_EQ(below["failure"], "no path") << below.dump();
  std::cout << "frontier over RPC: " << hi << " Nm; elbow peak " << peak_elbow(frontier)
            << " Nm, damaged " << peak_elbow(damaged) << " Nm\n";
}

TEST_F(RecoveryCliTest, CurledGetsUpAndSideIsRefusedWithTheReason) {
  CheckPlanJson(CliJson(Cli({"plan", "--map", "getup", "--start", "curled", "--json"})), 100, 100);
  ExpectOneErrorLine(Cli({"plan", "--map", "getup", "--start", "side"}), 1,
                     "cannot lie on its side");
}

// JSON typed by people: the error says where, and names NaN, which JSON cannot spell.
TEST_F(RecoveryCliTest, MalformedJsonSaysWhere) {
  const std::string nan = env_->File("nan.json");
  testing::WriteFile(nan, "{\"q\": [0, 0, NaN, 0, 0, 0, 0]}");
  ExpectOneErrorLine(Cli({"plan", "--map", "getup", "--start", nan}), 2,
                     "NaN and Infinity are not JSON numbers");
  const std::string broken = env_->File("broken.json");
  testing::WriteFile(broken, "{\n  \"q\": [0, 0,\n  ]\n}");
  ExpectOneErrorLine(Cli({"plan", "--map", "getup", "--start", broken}), 2, "line 3, column");
  RunResult batch = Cli({"plan-batch", "--map", "getup", "-"},
                        "{\"id\": 1, \"start\": [0, 0, Infinity, 0, 0, 0, 0]}\n");
  EXPECT_EQ(batch.exit_code, 1);
  EXPECT_THAT(batch.out, HasSubstr("NaN and Infinity are not JSON numbers"));
}

TEST_F(RecoveryCliTest, StartFromAConfigurationFile) {
  json prone = CliJson(Cli({"plan", "--map", "getup", "--start", "prone", "--json"}));
  const std::string file = env_->File("start.json");
  testing::WriteFile(file, prone["waypoints"][0]["q"].dump());
  json plan = CliJson(Cli({"plan", "--map", "getup", "--start", file, "--json"}));
  CheckPlanJson(plan, 100.0, 100.0);
  // A goal configuration: the prone plan's standing pose, reached exactly.
  const std::string goal = env_->File("goal.json");
  testing::WriteFile(goal, json{{"q", prone["waypoints"].back()["q"]}}.dump());
  json to_goal =
      CliJson(Cli({"plan", "--map", "getup", "--start", "prone", "--goal", goal, "--json"}));
  ASSERT_TRUE(to_goal["feasible"].get<bool>());
  const json& end = to_goal["waypoints"].back()["q"];
  for (std::size_t i = 0; i < end.size(); ++i) {
    EXPECT_NEAR(end[i].get<double>(), prone["waypoints"].back()["q"][i].get<double>(), 1e-9) << i;
  }
  testing::WriteFile(file, "[1, 2, 3]");
  ExpectOneErrorLine(Cli({"plan", "--map", "getup", "--start", file}), 1, "7 values");
}

// MuJoCo through the CLI: `plan --simulate` replays the plan in footholdd; `simulate` replays a
// saved plan JSON, so a user can change it (here: cut every limit to 10 Nm) and see it fail.
TEST_F(RecoveryCliTest, PlansReplayInMuJoCo) {
  json plan = CliJson(Cli({"plan", "--map", "getup", "--start", "prone", "--simulate", "--json"}));
  CheckPlanJson(plan, 100.0, 100.0);
  ASSERT_TRUE(plan.contains("simulation"));
  const json& sim = plan["simulation"];
  EXPECT_TRUE(sim["ends_standing"].get<bool>()) << sim["summary"];
  EXPECT_TRUE(sim["stays_standing"].get<bool>()) << sim["summary"];
  EXPECT_FALSE(sim["fell"].get<bool>());
  EXPECT_EQ(sim["waypoint_times"].size(), plan["waypoints"].size());
  EXPECT_GT(sim["simulated_seconds"].get<double>(), sim["waypoint_times"].back().get<double>());
  for (const std::string& j : kJoints)
    EXPECT_LE(sim["peak_torque"][j].get<double>(), 100.0 + 1e-6) << j;
  ASSERT_FALSE(sim["samples"].empty());
  EXPECT_EQ(sim["samples"][0]["q"].size(), 7u);
  EXPECT_EQ(plan["upright_tolerance_deg"], 10.0);

  const std::string saved = env_->File("plan.json");
  json without = plan;
  without.erase("simulation");
  testing::WriteFile(saved, without.dump());
  RunResult human =
      Cli({"simulate", "--map", "getup", "--plan", saved, "--html", env_->File("sim.html")});
  EXPECT_EQ(human.exit_code, 0) << human.err;
  EXPECT_THAT(human.out, HasSubstr("in MuJoCo: stands"));
  EXPECT_THAT(testing::ReadFile(env_->File("sim.html")), HasSubstr("simframe"));
  json again = CliJson(Cli({"simulate", "--map", "getup", "--plan", saved, "--json"}));
  EXPECT_TRUE(again["stays_standing"].get<bool>());
  // MuJoCo is deterministic: the same plan (up to the JSON's 12 digits), the same replay.
  EXPECT_EQ(again["worst_deviation"]["waypoint"], sim["worst_deviation"]["waypoint"]);
  EXPECT_NEAR(again["worst_deviation"]["distance"].get<double>(),
              sim["worst_deviation"]["distance"].get<double>(), 1e-4);

  json weak = without;
  for (const std::string& j : kJoints) weak["torque_limits"][j] = 10.0;
  const std::string cut = env_->File("weak.json");
  testing::WriteFile(cut, weak.dump());
  json fell = CliJson(Cli({"simulate", "--map", "getup", "--plan", cut, "--json"}));
  EXPECT_TRUE(fell["fell"].get<bool>()) << fell["summary"];
  EXPECT_FALSE(fell["stays_standing"].get<bool>());
  for (const std::string& j : kJoints)
    EXPECT_LE(fell["peak_torque"][j].get<double>(), 10.0 + 1e-6) << j;

  // Bad plans name what is wrong; a missing file or map is exit 1, a malformed one 2.
  ExpectOneErrorLine(Cli({"simulate", "--map", "getup", "--plan", env_->File("missing.json")}), 1,
                     "missing.json");
  ExpectOneErrorLine(Cli({"simulate", "--map", "nosuch", "--plan", saved}), 1, "nosuch");
  ExpectOneErrorLine(Cli({"simulate", "--map", "getup"}), 2, "--plan");
  json huge = without;
  huge["waypoints"][3]["q"][2] = 1e308;
  testing::WriteFile(cut, huge.dump());
  ExpectOneErrorLine(Cli({"simulate", "--map", "getup", "--plan", cut}), 1, "waypoints[3].q[2]");
  json infeasible = without;
  infeasible["feasible"] = false;
  testing::WriteFile(cut, infeasible.dump());
  ExpectOneErrorLine(Cli({"simulate", "--map", "getup", "--plan", cut}), "feasible");
  testing::WriteFile(cut, "{}");
  ExpectOneErrorLine(Cli({"simulate", "--map", "getup", "--plan", cut}), 2, "feasible");
}

// Margins and settling through the CLI: a query keeps the map's margin or asks for less; a start
// or goal a few millimetres off the ground is settled and the answer says how far it moved;
// beyond the tolerance, or with a bad tolerance or margin, one line naming the field. Batch
// lines take the same keys.
TEST_F(RecoveryCliTest, MarginsAndSettlingNameTheirFields) {
  json less = CliJson(
      Cli({"plan", "--map", "getup", "--start", "prone", "--stability-margin", "0.01", "--json"}));
  CheckPlanJson(less, 100, 100, 0.01);
  ExpectOneErrorLine(
      Cli({"plan", "--map", "getup", "--start", "prone", "--stability-margin", "0.05"}), 1,
      "stability_margin");
  ExpectOneErrorLine(
      Cli({"plan", "--map", "getup", "--start", "prone", "--stability-margin", "-1"}), 1,
      "stability_margin");
  ExpectOneErrorLine(
      Cli({"plan", "--map", "getup", "--start", "prone", "--settle-tolerance", "0.5"}), 1,
      "settle");

  json prone = CliJson(Cli({"plan", "--map", "getup", "--start", "prone", "--json"}));
  json q = prone["waypoints"][0]["q"];
  q[1] = q[1].get<double>() + 0.005;  // 5 mm above the ground, as an estimator might report it
  const std::string above = env_->File("above.json");
  testing::WriteFile(above, json{{"q", q}}.dump());
  json settled = CliJson(Cli({"plan", "--map", "getup", "--start", above, "--json"}));
  CheckPlanJson(settled, 100, 100);
  ASSERT_TRUE(settled.contains("start_settle"));
  EXPECT_NEAR(settled["start_settle"]["max_move"].get<double>(), 0.005, 0.002);
  RunResult human = Cli({"plan", "--map", "getup", "--start", above});
  EXPECT_THAT(human.out, HasSubstr("start settled onto the ground"));

  q[1] = q[1].get<double>() + 0.045;  // 5 cm above: beyond the default 2 cm
  const std::string far = env_->File("far.json");
  testing::WriteFile(far, json{{"q", q}}.dump());
  ExpectOneErrorLine(Cli({"plan", "--map", "getup", "--start", far}), 1, "settle tolerance");
  json wide = CliJson(
      Cli({"plan", "--map", "getup", "--start", far, "--settle-tolerance", "0.1", "--json"}));
  EXPECT_TRUE(wide["feasible"].get<bool>());
  EXPECT_NEAR(wide["start_settle"]["max_move"].get<double>(), 0.05, 0.01);

  // A goal: the plan's own standing pose, 3 mm above the ground.
  json stand = prone["waypoints"].back()["q"];
  stand[1] = stand[1].get<double>() + 0.003;
  const std::string goal = env_->File("goal-above.json");
  testing::WriteFile(goal, json{{"q", stand}}.dump());
  json to_goal =
      CliJson(Cli({"plan", "--map", "getup", "--start", "prone", "--goal", goal, "--json"}));
  EXPECT_TRUE(to_goal["feasible"].get<bool>()) << to_goal.dump().substr(0, 300);
  ASSERT_TRUE(to_goal.contains("goal_settle"));
  EXPECT_NEAR(to_goal["goal_settle"]["max_move"].get<double>(), 0.003, 0.002);

  const std::string lines = json{{"id", 1}, {"start", q}, {"settle_tolerance", 0.1}}.dump() + "\n" +
                            json{{"id", 2}, {"start", q}}.dump() + "\n" +
                            json{{"id", 3}, {"start", "prone"}, {"stability_margin", 0.5}}.dump() +
                            "\n";
  RunResult batch = Cli({"plan-batch", "--map", "getup", "-"}, lines);
  EXPECT_EQ(batch.exit_code, 1);  // some lines failed
  std::vector<json> answers;
  std::istringstream out(batch.out);
  for (std::string line; std::getline(out, line);) answers.push_back(json::parse(line));
  ASSERT_EQ(answers.size(), 3u) << batch.out;
  EXPECT_TRUE(answers[0]["feasible"].get<bool>()) << answers[0].dump().substr(0, 300);
  EXPECT_THAT(answers[1]["error"].dump(), HasSubstr("settle tolerance"));
  EXPECT_THAT(answers[2]["error"].dump(), HasSubstr("stability_margin"));
}

TEST_F(RecoveryCliTest, BatchWithGoodAndBadLines) {
  json prone = CliJson(Cli({"plan", "--map", "getup", "--start", "prone", "--json"}));
  const std::string input =
      R"({"id":"a","start":"prone"})"
      "\n"
      R"({"id":"b","start":"prone","torque_limits":{"elbow":12.5,"knee":50,"hip":50,"shoulder":50}})"
      "\n"
      R"({"id":"c","start":"prone","torque_limits":{"wrist":3}})"
      "\n"
      "not json\n"
      R"({"id":"e","start":)" +
      prone["waypoints"][0]["q"].dump() + "}\n" +
      R"({"id":"f","start":"supine"})"
      "\n"
      R"({"id":"g","start":[1,1]})"
      "\n"
      R"({"start":"curled"})"
      "\n";
  RunResult r = Cli({"plan-batch", "--map", "getup", "-"}, input);
  EXPECT_EQ(r.exit_code, 1);
  std::vector<json> lines;
  std::istringstream out(r.out);
  for (std::string line; std::getline(out, line);) lines.push_back(json::parse(line));
  ASSERT_EQ(lines.size(), 8u) << r.out;
  EXPECT_EQ(lines[0]["id"], "a");
  CheckPlanJson(lines[0], 100.0, 100.0);
  EXPECT_EQ(lines[1]["id"], "b");
  CheckPlanJson(lines[1], 12.5, 50.0);
  EXPECT_EQ(lines[2]["id"], "c");
  EXPECT_THAT(lines[2]["error"].get<std::string>(), HasSubstr("wrist"));
  EXPECT_TRUE(lines[3].contains("error"));
  EXPECT_EQ(lines[4]["id"], "e");
  EXPECT_TRUE(lines[4]["feasible"].get<bool>());
  EXPECT_EQ(lines[5]["id"], "f");
  EXPECT_FALSE(lines[5]["feasible"].get<bool>());
  EXPECT_EQ(lines[6]["id"], "g");
  EXPECT_THAT(lines[6]["error"].get<std::string>(), HasSubstr("direction"));
  EXPECT_THAT(lines[7]["error"].get<std::string>(), HasSubstr("line 8: no id"));  // traceable
  EXPECT_THAT(r.err, HasSubstr("4 lines"));
}

// On the 10 degree incline an ankle-less robot cannot stand within 10 degrees of upright; leaning
// into the slope (35 degrees) it gets up from prone, on a map of its own.
TEST_F(RecoveryCliTest, InclineNeedsALeaningStandingGoal) {
  RunResult build = Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5", "--surface",
                         "incline10", "--name", "slope", "--json"});
  ASSERT_EQ(build.exit_code, 0) << build.err;
  json upright = CliJson(Cli({"plan", "--map", "slope", "--start", "prone", "--json"}));
  EXPECT_FALSE(upright["feasible"].get<bool>());
  // The answer says what would help: the tolerance, not the torque.
  EXPECT_THAT(upright["reason"].get<std::string>(), HasSubstr("larger upright tolerance"));
  json leaning = CliJson(
      Cli({"plan", "--map", "slope", "--start", "prone", "--upright-tolerance", "35", "--json"}));
  ASSERT_TRUE(leaning["feasible"].get<bool>()) << leaning.dump().substr(0, 300);
  EXPECT_EQ(leaning["waypoints"].back()["contacts"], json({"heel", "toe"}));
  ExpectOneErrorLine(
      Cli({"plan", "--map", "slope", "--start", "prone", "--upright-tolerance", "90"}), 1,
      "upright_tolerance_deg");
}

// Last: it restarts the suite's daemon on the same database.
TEST_F(RecoveryCliTest, ZRestartServesTheSamePlanWithoutARebuild) {
  const std::string before =
      Cli({"plan", "--map", "getup", "--start", "prone", "--torque-limit", "elbow=12.5", "--json"})
          .out;
  ASSERT_FALSE(before.empty());
  ASSERT_EQ(env_->Restart(), 0);
  json show = CliJson(Cli({"maps", "show", "getup", "--json"}));
  EXPECT_EQ(show["state"], "ready");
  EXPECT_EQ(show["id"], (*build_)["id"]);
  const std::string after =
      Cli({"plan", "--map", "getup", "--start", "prone", "--torque-limit", "elbow=12.5", "--json"})
          .out;
  EXPECT_EQ(after, before);
  EXPECT_THAT(env_->daemon().log(), HasSubstr("loaded from the store"));
  EXPECT_THAT(env_->daemon().log(), ::testing::Not(HasSubstr("build ready")));
  // The defaults are not registered twice.
  EXPECT_THAT(env_->daemon().log(),
              ::testing::Not(HasSubstr("default robot 'skeleton5' registered")));
}

}  // namespace
}  // namespace foothold
