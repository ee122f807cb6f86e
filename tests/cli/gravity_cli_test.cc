// kstep-gravity maps through the real `foothold` binary and a real footholdd: build, show,
// plan (text, JSON, pictures), export, batch, a restart reloading the stored map, bad input.
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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

std::vector<std::string> BuildArgs(const std::string& name, const std::string& bins) {
  return {"maps",         "build",       "--kind",      "kstep-gravity",
          "--surface",    "thesis-room", "--ds",        "0.5",
          "--speed-bins", bins,          "--speed-min", "5",
          "--speed-max",  "11",          "--dv-max",    "3",
          "--theta-max",  "15",          "--goal",      "8.5,1.0,0.4",
          "--name",       name,          "--json"};
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class GravityCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    env_ = new testing::CliDaemon("gravity");
    const std::string surface = env_->File("room.json");
    testing::WriteFile(surface, testing::ThesisRoomJson());
    ASSERT_EQ(Cli({"surfaces", "add", surface}).exit_code, 0);
    RunResult build = Cli(BuildArgs("fall", "4"));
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
  static testing::CliDaemon* env_;
  static json* build_;
};

testing::CliDaemon* GravityCliTest::env_ = nullptr;
json* GravityCliTest::build_ = nullptr;

// Each flight of a plan's JSON ends where its parabola says, starts where the last ended.
void ExpectConsistentPlan(const json& plan) {
  ASSERT_TRUE(plan["feasible"].get<bool>()) << plan.dump();
  const double gx = plan["gravity"][0], gy = plan["gravity"][1];
  const json& flights = plan["flights"];
  ASSERT_EQ(flights.size(), plan["contacts"].get<size_t>() + 1);
  ASSERT_EQ(plan["contacts_at"].size(), plan["contacts"].get<size_t>());
  double time = 0.0;
  for (size_t i = 0; i < flights.size(); ++i) {
    const json& f = flights[i];
    const double t = f["duration"];
    time += t;
    EXPECT_NEAR(f["to"][0].get<double>(),
                f["from"][0].get<double>() + f["velocity"][0].get<double>() * t + 0.5 * gx * t * t,
                1e-6);
    EXPECT_NEAR(f["to"][1].get<double>(),
                f["from"][1].get<double>() + f["velocity"][1].get<double>() * t + 0.5 * gy * t * t,
                1e-6);
    if (i > 0) {
      EXPECT_NEAR(f["from"][0].get<double>(), flights[i - 1]["to"][0].get<double>(), 1e-6);
      EXPECT_EQ(plan["contacts_at"][i - 1]["velocity_after"], f["velocity"]);
    }
  }
  EXPECT_NEAR(plan["time"].get<double>(), time, 1e-6);
}

TEST_F(GravityCliTest, BuildShowsTheKindAndIsStored) {
  const json& b = *build_;
  EXPECT_EQ(b["kind"], "kstep-gravity");
  EXPECT_EQ(b["state"], "ready");
  EXPECT_EQ(b["params"]["speed_bins"], 4);
  EXPECT_EQ(b["params"]["gravity"], json({0.0, -9.81}));
  EXPECT_GT(b["stats"]["num_trajectories"].get<int>(), 1000);
  EXPECT_EQ(CliJson(Cli(BuildArgs("fall", "4")))["existing"], true);
  RunResult show = Cli({"maps", "show", "fall"});
  EXPECT_THAT(show.out, HasSubstr("kstep-gravity ds=0.5 bins=4"));
  // Another number of bins is another map.
  json other = CliJson(Cli(BuildArgs("fall2", "2")));
  EXPECT_EQ(other["existing"], false);
  EXPECT_NE(other["stats"]["num_trajectories"], b["stats"]["num_trajectories"]);
}

TEST_F(GravityCliTest, PlanTextJsonAndPictures) {
  const std::vector<std::string> query = {"plan", "--map",      "fall", "--start",
                                          "2,3",  "--velocity", "6,1"};
  RunResult text = Cli(query);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("feasible"));
  EXPECT_THAT(text.out, HasSubstr("m/s"));
  std::vector<std::string> with_json = query;
  with_json.push_back("--json");
  const json plan = CliJson(Cli(with_json));
  ExpectConsistentPlan(plan);
  const std::string svg = env_->File("fall.svg"), html = env_->File("fall.html");
  std::vector<std::string> with_pictures = query;
  for (const std::string& a : {std::string("--svg"), svg, std::string("--html"), html}) {
    with_pictures.push_back(a);
  }
  RunResult drawn = Cli(with_pictures);
  ASSERT_EQ(drawn.exit_code, 0) << drawn.err;
  const std::string picture = ReadFile(svg);
  EXPECT_EQ(Count(picture, "class=\"flight\""), static_cast<int>(plan["flights"].size()));
  EXPECT_EQ(Count(picture, "class=\"bounce\""), plan["contacts"].get<int>());
  // The map: points coloured by their best k over every speed.
  const std::string map_svg = env_->File("fall-map.svg");
  ASSERT_EQ(Cli({"maps", "render", "fall", "--svg", map_svg}).exit_code, 0);
  EXPECT_EQ(Count(ReadFile(map_svg), "class=\"point\""), 79);
  const std::string page = ReadFile(html);
  EXPECT_THAT(page, HasSubstr("const PATH"));
  EXPECT_THAT(page, HasSubstr("id=\"robot\""));
}

TEST_F(GravityCliTest, ExportBatchAndRestart) {
  const json e = CliJson(Cli({"maps", "export", "fall", "--json"}));
  EXPECT_EQ(e["kind"], "kstep-gravity");
  EXPECT_EQ(e["speeds"], json({5.0, 7.0, 9.0, 11.0}));
  EXPECT_EQ(static_cast<int>(e["trajectories"].size()),
            (*build_)["stats"]["num_trajectories"].get<int>());
  const json& t = e["trajectories"][0];
  for (const char* key : {"from", "to", "speed_bin", "branch", "k", "velocity", "flight_time"}) {
    EXPECT_TRUE(t.contains(key)) << key;
  }
  const std::string lines =
      "{\"id\":\"a\",\"start\":[2,3],\"velocity\":[6,1]}\n"
      "{\"id\":\"b\",\"start\":[2,3],\"velocity\":[\"x\",1]}\n"
      "{\"id\":\"c\",\"start\":[1,1],\"velocity\":[3,7]}\n";
  RunResult batch = Cli({"plan-batch", "--map", "fall", "-"}, lines);
  std::istringstream out(batch.out);
  std::string line;
  std::vector<json> answers;
  while (std::getline(out, line)) answers.push_back(json::parse(line));
  ASSERT_EQ(answers.size(), 3u) << batch.out << batch.err;
  EXPECT_EQ(answers[0]["id"], "a");
  EXPECT_TRUE(answers[0].contains("flights"));
  EXPECT_TRUE(answers[1].contains("error"));
  EXPECT_EQ(answers[2]["id"], "c");
  const json before =
      CliJson(Cli({"plan", "--map", "fall", "--start", "2,3", "--velocity", "6,1", "--json"}));
  ASSERT_EQ(env_->Restart(), 0);
  const json after =
      CliJson(Cli({"plan", "--map", "fall", "--start", "2,3", "--velocity", "6,1", "--json"}));
  EXPECT_EQ(before, after);  // the stored map, reloaded, plans the same
}

TEST_F(GravityCliTest, BadInputIsOneLineNamingTheField) {
  auto build = [&](std::vector<std::pair<std::string, std::string>> changes) {
    std::vector<std::string> args = BuildArgs("bad", "4");
    for (const auto& [flag, value] : changes) {
      for (size_t i = 0; i + 1 < args.size(); ++i) {
        if (args[i] == flag) args[i + 1] = value;
      }
    }
    return Cli(args);
  };
  ExpectOneErrorLine(build({{"--ds", "nan"}}), 2, "--ds");
  ExpectOneErrorLine(build({{"--speed-bins", "2.5"}}), 2, "--speed-bins");
  ExpectOneErrorLine(build({{"--speed-bins", "-3"}}), 1, "speed_bins");
  ExpectOneErrorLine(build({{"--speed-min", "12"}}), 1, "speed_max");
  ExpectOneErrorLine(build({{"--speed-min", "0"}}), 1, "speed_min");
  ExpectOneErrorLine(build({{"--dv-max", "-1"}}), 1, "dv_max");
  ExpectOneErrorLine(build({{"--ds", "0.0005"}, {"--speed-bins", "64"}}), 1, "would need about");
  RunResult no_bins = Cli({"maps", "build", "--kind", "kstep-gravity", "--surface", "thesis-room",
                           "--goal", "8.5,1,0.4", "--name", "x"});
  ExpectOneErrorLine(no_bins, 2, "--speed-bins is required");
  ExpectOneErrorLine(Cli({"plan", "--map", "fall", "--start", "2,3", "--velocity", "0,0"}), 1,
                     "velocity");
  ExpectOneErrorLine(Cli({"plan", "--map", "fall", "--start", "5,2.5", "--velocity", "1,0"}), 1,
                     "free space");
  ExpectOneErrorLine(Cli({"plan", "--map", "fall", "--start", "2,3", "--direction", "1,0"}), 1,
                     "kstep_gravity");
}

}  // namespace
}  // namespace foothold
