// Pictures through the real `foothold` binary and a real footholdd: --svg and --html of K-step
// and recovery plans, `maps render` of both map kinds, checked with a real XML parser against
// the plan the same CLI prints as JSON; and bad output paths refused in one line.
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "testing/cli_daemon.h"
#include "xml_check.h"

namespace foothold {
namespace {

using nlohmann::json;
using testing::CliJson;
using ::testing::Contains;
using testing::ExpectOneErrorLine;
using ::testing::HasSubstr;
using testing::RunResult;
using testing::XmlError;
using testing::XPathValues;

class RenderCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Started on the CLI tests' database when there is one: its recovery map is the one built
    // below, which then answers at once (tests/cli/recovery_cli_test.cc, RecoveryCliSeed).
    const char* seed = std::getenv("FOOTHOLD_TEST_SEED_DB");
    env_ = new testing::CliDaemon("render-cli", {},
                                  seed != nullptr && std::filesystem::exists(seed) ? seed : "");
    const std::string room = env_->File("room.json");
    testing::WriteFile(room, testing::ThesisRoomJson());
    ASSERT_EQ(Cli({"surfaces", "add", room}).exit_code, 0);
    RunResult kstep = Cli({"maps", "build", "--kind", "kstep", "--surface", "thesis-room", "--ds",
                           "0.5", "--goal", "8.5,1.0,0.5", "--name", "room"});
    ASSERT_EQ(kstep.exit_code, 0) << kstep.err;
    RunResult recovery = Cli({"maps", "build", "--kind", "recovery", "--robot", "skeleton5",
                              "--surface", "flat", "--name", "getup", "--step", "0.3"});
    ASSERT_EQ(recovery.exit_code, 0) << recovery.err;
  }
  static void TearDownTestSuite() { delete env_; }
  static RunResult Cli(std::vector<std::string> args) { return env_->Cli(std::move(args)); }
  static std::string File(const std::string& name) { return env_->File(name); }
  // A written picture, checked to be well-formed XML.
  static std::string Picture(const std::string& path) {
    EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
    const std::string text = testing::ReadFile(path);
    EXPECT_EQ(XmlError(text), "") << path;
    return text;
  }

  static testing::CliDaemon* env_;
};

testing::CliDaemon* RenderCliTest::env_ = nullptr;

TEST_F(RenderCliTest, KStepPlanPictureShowsTheBouncesAndTheGoal) {
  const std::string svg = File("kplan.svg"), html = File("kplan.html");
  RunResult r = Cli({"plan", "--map", "room", "--start", "1,1", "--direction", "1,0.3", "--svg",
                     svg, "--html", html});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("feasible"));
  EXPECT_THAT(r.out, HasSubstr("wrote SVG " + svg));
  EXPECT_THAT(r.out, HasSubstr("wrote HTML " + html));
  const json plan =
      CliJson(Cli({"plan", "--map", "room", "--start", "1,1", "--direction", "1,0.3", "--json"}));
  ASSERT_TRUE(plan["feasible"].get<bool>());
  const std::string picture = Picture(svg);
  EXPECT_EQ(XPathValues(picture, "//svg:circle[@class='bounce']").size(),
            plan["contacts"].get<std::size_t>());
  EXPECT_EQ(XPathValues(picture, "//svg:circle[@class='goal']").size(), 1u);
  EXPECT_EQ(XPathValues(picture, "//svg:circle[@class='start']").size(), 1u);
  // The room and the obstacle come from the registry's JSON.
  EXPECT_EQ(XPathValues(picture, "//svg:g[@class='surface']/svg:polygon").size(), 1u);
  EXPECT_EQ(XPathValues(picture, "//svg:g[@class='surface']/svg:circle").size(), 1u);
  const std::string page = Picture(html);
  EXPECT_EQ(XPathValues(page, "//svg:circle[@id='robot']").size(), 1u);
  EXPECT_EQ(XPathValues(page, "//h:input[@id='slider']").size(), 1u);
}

TEST_F(RenderCliTest, KStepMapRenderColoursEveryPointByItsKStepNumber) {
  const std::string svg = File("kmap.svg"), html = File("kmap.html");
  RunResult r = Cli({"maps", "render", "room", "--svg", svg, "--html", html});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json e = CliJson(Cli({"maps", "export", "room", "--json"}));
  const std::string picture = Picture(svg);
  const std::vector<std::string> k = XPathValues(picture, "//svg:circle[@class='point']/@data-k");
  ASSERT_EQ(k.size(), e["points"].size());
  // A point's number is its best departure's k.
  std::vector<int> best(e["points"].size(), -1);
  for (const json& t : e["trajectories"]) {
    if (t["k"].is_null()) continue;
    int& b = best[t["from"].get<int>()];
    if (b < 0 || t["k"].get<int>() < b) b = t["k"].get<int>();
  }
  for (std::size_t i = 0; i < k.size(); ++i) {
    EXPECT_EQ(k[i], best[i] < 0 ? "none" : std::to_string(best[i])) << i;
  }
  EXPECT_THAT(XPathValues(picture, "//svg:text[@class='legend']"), Contains(HasSubstr("k = 0")));
  EXPECT_EQ(XPathValues(Picture(html), "//svg:circle[@class='point']").size(), k.size());
}

TEST_F(RenderCliTest, RecoveryPlanStripAndPlayer) {
  const std::string svg = File("getup.svg"), html = File("getup.html");
  RunResult r =
      Cli({"plan", "--map", "getup", "--start", "prone", "--json", "--svg", svg, "--html", html});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // With --json stdout stays one document: the plan.
  const json plan = CliJson(r);
  ASSERT_TRUE(plan["feasible"].get<bool>());
  const json& waypoints = plan["waypoints"];
  ASSERT_GT(waypoints.size(), 20u);

  const std::string strip = Picture(svg);
  const std::vector<std::string> said = XPathValues(strip, "/svg:svg/@data-waypoints");
  ASSERT_EQ(said.size(), 1u);
  const std::vector<std::string> drawn =
      XPathValues(strip, "//svg:g[@class='frame']/@data-waypoint");
  std::string joined;
  std::set<int> drawn_indices;
  for (const std::string& d : drawn) {
    joined += (joined.empty() ? "" : " ") + d;
    drawn_indices.insert(std::stoi(d));
  }
  EXPECT_EQ(joined, said[0]);
  EXPECT_LT(drawn.size(), waypoints.size());  // key frames, not every waypoint
  EXPECT_THAT(XPathValues(strip, "//svg:desc")[0],
              HasSubstr(std::to_string(drawn.size()) + " of " + std::to_string(waypoints.size())));
  // Every contact change is drawn, and every state of the plan labels some frame.
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if (waypoints[i]["state"] != waypoints[i - 1]["state"]) {
      EXPECT_TRUE(drawn_indices.count(static_cast<int>(i))) << "change at waypoint " << i;
    }
  }
  const std::vector<std::string> frame_states =
      XPathValues(strip, "//svg:g[@class='frame']/@data-state");
  for (const json& s : plan["states"]) EXPECT_THAT(frame_states, Contains(s.get<std::string>()));
  for (std::size_t f = 0; f < drawn.size(); ++f) {
    EXPECT_EQ(frame_states[f], waypoints[std::stoi(drawn[f])]["state"]) << drawn[f];
  }
  EXPECT_THAT(XPathValues(strip, "//svg:text[@class='state']"), Contains("heel+toe"));
  EXPECT_EQ(XPathValues(strip, "//svg:text[@class='ratio']").size(), drawn.size());
  // The last frame stands on heel and toe: two contacts marked.
  EXPECT_EQ(
      XPathValues(strip, "//svg:g[@class='frame'][last()]//svg:circle[@class='contact']").size(),
      2u);

  const std::string page = Picture(html);
  const std::vector<std::string> frames = XPathValues(page, "//svg:g[@class='frame']/@data-state");
  ASSERT_EQ(frames.size(), waypoints.size());
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(frames[i], waypoints[i]["state"]) << i;
  EXPECT_EQ(XPathValues(page, "//h:input[@id='slider']/@max"),
            std::vector<std::string>{std::to_string(waypoints.size() - 1)});
  EXPECT_THAT(XPathValues(page, "//h:script")[0], HasSubstr("const PLAN = "));
}

TEST_F(RenderCliTest, MaskedRecoveryPlanSaysItsMaskInTheTitle) {
  const std::string svg = File("masked.svg");
  RunResult r = Cli(
      {"plan", "--map", "getup", "--start", "prone", "--torque-limit", "elbow=50", "--svg", svg});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("waypoints drawn"));
  EXPECT_THAT(XPathValues(Picture(svg), "//svg:title")[0], HasSubstr("elbow 50 Nm"));
}

TEST_F(RenderCliTest, RecoveryMapRenderIsABarPerContactState) {
  const std::string svg = File("rmap.svg"), html = File("rmap.html");
  RunResult r = Cli({"maps", "render", "getup", "--svg", svg, "--html", html});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("poses stay in the server"));
  const json e = CliJson(Cli({"maps", "export", "getup", "--json"}));
  std::vector<std::string> states;
  for (const json& s : e["states"]) states.push_back(s["state"]);
  EXPECT_EQ(XPathValues(Picture(svg), "//svg:g[@class='state']/@data-state"), states);
  EXPECT_EQ(XPathValues(Picture(html), "//h:td").size(), 3 * states.size());
}

TEST_F(RenderCliTest, BadOutputPathsAreOneLineAndWriteNothing) {
  const std::string dir = env_->dir().path().string();
  const std::vector<std::string> plan = {"plan", "--map",       "room", "--start",
                                         "1,1",  "--direction", "1,0.3"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = plan;
    args.insert(args.end(), extra.begin(), extra.end());
    return Cli(args);
  };
  ExpectOneErrorLine(with({"--svg", dir}), 1, "is a directory");
  ExpectOneErrorLine(with({"--html", dir + "/no-such-dir/p.html"}), 1, "no directory");
  const std::string file = File("plain.txt");
  testing::WriteFile(file, "x");
  ExpectOneErrorLine(with({"--svg", file + "/p.svg"}), 1, "is not a directory");
  ExpectOneErrorLine(with({"--svg", File("same"), "--html", File("same")}), 1, "the same file");
  EXPECT_FALSE(std::filesystem::exists(File("same")));
  // Two spellings of one file that does not exist yet.
  ExpectOneErrorLine(with({"--svg", File("new.svg"), "--html", dir + "/./new.svg"}), 1,
                     "the same file");
  ExpectOneErrorLine(
      with({"--svg", File("new.svg"), "--html",
            dir + "/../" + std::filesystem::path(dir).filename().string() + "/new.svg"}),
      1, "the same file");
  EXPECT_FALSE(std::filesystem::exists(File("new.svg")));
  // A symbolic link is written through, not replaced.
  std::filesystem::create_symlink(File("target.svg"), File("link.svg"));
  ASSERT_EQ(with({"--svg", File("link.svg")}).exit_code, 0);
  EXPECT_TRUE(std::filesystem::is_symlink(File("link.svg")));
  EXPECT_GT(std::filesystem::file_size(File("target.svg")), 100u);
  ExpectOneErrorLine(Cli({"plan", "--map", "getup", "--start", "prone", "--svg", dir}), 1,
                     "is a directory");
  ExpectOneErrorLine(Cli({"maps", "render", "room"}), 2, "--svg FILE or --html FILE");
  ExpectOneErrorLine(Cli({"maps", "render", "nosuch", "--svg", File("x.svg")}), 1, "NOT_FOUND");
  EXPECT_FALSE(std::filesystem::exists(File("x.svg")));
  ExpectOneErrorLine(Cli({"maps", "render", "room", "--svg", dir}), 1, "is a directory");
  ExpectOneErrorLine(Cli({"maps", "render", "room", "--svg", File("y.svg"), "--color"}), 2,
                     "--color");
}

}  // namespace
}  // namespace foothold
