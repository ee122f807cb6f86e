// The real `foothold` binary against a real footholdd: exit codes, stderr lines and JSON.
#include <unistd.h>

#include <nlohmann/json.hpp>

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

class CliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    env_ = new testing::CliDaemon("cli");
    surface_ = env_->File("room.json");
    testing::WriteFile(surface_, testing::ThesisRoomJson());
    RunResult add = Cli({"surfaces", "add", surface_});
    ASSERT_EQ(add.exit_code, 0) << add.err;
    RunResult build =
        Cli({"maps", "build", "--kind", "kstep", "--surface", "thesis-room", "--ds", "0.25",
             "--theta-max", "15", "--goal", "8.5,1.0,0.5", "--name", "room", "--json"});
    ASSERT_EQ(build.exit_code, 0) << build.err;
    first_build_ = new json(json::parse(build.out));
  }
  static void TearDownTestSuite() {
    delete first_build_;
    delete env_;
  }
  static RunResult Cli(std::vector<std::string> args, const std::string& input = "") {
    return env_->Cli(std::move(args), input);
  }

  static testing::CliDaemon* env_;
  static std::string surface_;
  static json* first_build_;
};

testing::CliDaemon* CliTest::env_ = nullptr;
std::string CliTest::surface_;
json* CliTest::first_build_ = nullptr;

TEST_F(CliTest, Health) {
  RunResult r = Cli({"health"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("SERVING"));
  EXPECT_EQ(CliJson(Cli({"health", "--json"}))["status"], "SERVING");
  // The environment variable is the fallback for --server.
  RunResult env =
      testing::Run({FOOTHOLD_CLI_PATH, "health"}, "", {{"FOOTHOLD_SERVER", env_->address()}});
  EXPECT_EQ(env.exit_code, 0) << env.err;
}

TEST_F(CliTest, UnreachableServerIsOneLineExitOne) {
  RunResult r = testing::Run({FOOTHOLD_CLI_PATH, "--server", "127.0.0.1:1", "health"});
  EXPECT_EQ(r.exit_code, 1);
  ExpectOneErrorLine(r, "127.0.0.1:1");
}

TEST_F(CliTest, BuildRecordHasBuildSecondsAndReuses) {
  const json& b = *first_build_;
  EXPECT_EQ(b["name"], "room");
  EXPECT_EQ(b["state"], "ready");
  EXPECT_EQ(b["kind"], "kstep");
  EXPECT_GT(b["build_seconds"].get<double>(), 0.0);
  EXPECT_EQ(b["params"]["ds"], 0.25);
  EXPECT_EQ(b["existing"], false);
  json again =
      CliJson(Cli({"maps", "build", "--kind", "kstep", "--surface", "thesis-room", "--ds", "0.25",
                   "--theta-max", "15", "--goal", "8.5,1.0,0.5", "--name", "room", "--json"}));
  EXPECT_EQ(again["existing"], true);
  EXPECT_EQ(again["id"], b["id"]);
  RunResult human = Cli({"maps", "build", "--surface", "thesis-room", "--ds", "0.25", "--theta-max",
                         "15", "--goal", "8.5,1.0,0.5", "--name", "room"});
  EXPECT_EQ(human.exit_code, 0);
  EXPECT_THAT(human.out, HasSubstr("already exists"));
}

TEST_F(CliTest, SurfacesAndMapsListAndShow) {
  // The room added by the suite, and the default grounds footholdd registers itself.
  json surfaces = CliJson(Cli({"surfaces", "list", "--json"}));
  std::vector<std::string> names;
  for (const json& s : surfaces["surfaces"]) {
    names.push_back(s["name"]);
    EXPECT_EQ(s["content_hash"].get<std::string>().size(), 64u);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"curved", "flat", "incline10", "thesis-room"}));
  RunResult again = Cli({"surfaces", "add", surface_, "--json"});
  EXPECT_EQ(CliJson(again)["created"], false);
  json maps = CliJson(Cli({"maps", "list", "--json"}));
  ASSERT_GE(maps["maps"].size(), 1u);
  json show = CliJson(Cli({"maps", "show", "room", "--json"}));
  EXPECT_EQ(show["state"], "ready");
  EXPECT_GT(show["stats"]["num_trajectories"].get<int>(), 0);
  RunResult human = Cli({"maps", "show", "room"});
  EXPECT_THAT(human.out, HasSubstr("ready"));
  ExpectOneErrorLine(Cli({"maps", "show", "nope"}), "nope");
  EXPECT_EQ(Cli({"maps", "show", "nope"}).exit_code, 1);
}

// A typo is a typo wherever it stands; numbers are decimal.
TEST_F(CliTest, UnknownLastFlagsAndHexNumbersAreRefused) {
  ExpectOneErrorLine(Cli({"maps", "show", "room", "--bogus"}), 2, "unknown option --bogus");
  ExpectOneErrorLine(Cli({"maps", "show", "room", "--bogus", "1"}), 2, "unknown option --bogus");
  ExpectOneErrorLine(Cli({"plan", "--map", "room", "--start"}), 2, "--start needs a value");
  ExpectOneErrorLine(Cli({"plan", "--map", "room", "--start", "0x1,1", "--direction", "1,0"}), 2,
                     "0x1");
  ExpectOneErrorLine(Cli({"maps", "show", "room", "--json", "--timeout", "5", "--timeout", "6"}), 2,
                     "--timeout is given more than once");
  // A batch on a map that is not there: one line, not one per input line.
  ExpectOneErrorLine(Cli({"plan-batch", "--map", "nosuch", "-"}, "{\"id\":1}\n{\"id\":2}\n"), 1,
                     "nosuch");
}

TEST_F(CliTest, ExportFormat) {
  RunResult r = Cli({"maps", "export", "room", "--json"});
  json e = CliJson(r);
  EXPECT_EQ(e["kind"], "kstep");
  EXPECT_EQ(e["ds"], 0.25);
  EXPECT_EQ(e["theta_max_deg"], 15.0);
  EXPECT_EQ(e["goal"]["center"], json({8.5, 1.0}));
  EXPECT_EQ(e["goal"]["radius"], 0.5);
  const json& points = e["points"];
  const json& trajectories = e["trajectories"];
  ASSERT_GT(points.size(), 10u);
  EXPECT_EQ(static_cast<int>(trajectories.size()),
            (*first_build_)["stats"]["num_trajectories"].get<int>());
  for (const char* k : {"x", "y", "nx", "ny"}) EXPECT_TRUE(points[0].contains(k)) << k;
  int unreachable = 0;
  for (const json& t : trajectories) {
    ASSERT_LT(t["from"].get<std::size_t>(), points.size());
    ASSERT_LT(t["to"].get<std::size_t>(), points.size());
    ASSERT_TRUE(t["k"].is_null() || t["k"].is_number_integer());
    unreachable += t["k"].is_null();
  }
  EXPECT_EQ(unreachable, (*first_build_)["stats"]["num_unreachable"].get<int>());
}

TEST_F(CliTest, PlanJsonAndHuman) {
  json p =
      CliJson(Cli({"plan", "--map", "room", "--start", "1,1", "--direction", "1,0.3", "--json"}));
  ASSERT_TRUE(p.contains("feasible"));
  if (p["feasible"].get<bool>()) {
    EXPECT_GE(p["contacts"].get<int>(), 0);
    EXPECT_GT(p["length"].get<double>(), 0.0);
    EXPECT_EQ(p["points"][0], json({1.0, 1.0}));
  } else {
    EXPECT_TRUE(p["reason"].is_string());
  }
  RunResult human = Cli({"plan", "--map", "room", "--start", "1,1", "--direction", "1,0.3"});
  EXPECT_EQ(human.exit_code, 0) << human.err;
  EXPECT_THAT(human.out, ::testing::AnyOf(HasSubstr("feasible"), HasSubstr("infeasible")));
}

TEST_F(CliTest, BadCommandLines) {
  struct Case {
    std::vector<std::string> args;
    int code;
    std::string mentions;
  };
  const std::vector<Case> cases = {
      {{"plan", "--map", "room", "--start", "nan,1", "--direction", "1,0"}, 2, "--start"},
      {{"plan", "--map", "room", "--start", "1", "--direction", "1,0"}, 2, "--start"},
      {{"plan", "--map", "room", "--start", "1,1,1", "--direction", "1,0"}, 2, "--start"},
      {{"plan", "--map", "room", "--start", "1,1", "--direction", "1e999,0"}, 2, "--direction"},
      {{"plan", "--map", "room", "--start", ",", "--direction", "1,0"}, 2, "--start"},
      {{"plan", "--map", "room", "--start", "1,1"}, 2, "--direction"},
      {{"plan", "--map", "room", "--start", "1,1", "--direction", "0,0"}, 1, "direction"},
      {{"plan", "--map", "room", "--start", "5,2.5", "--direction", "1,0"}, 1, ""},
      {{"plan", "--map", "nope", "--start", "1,1", "--direction", "1,0"}, 1, "nope"},
      {{"plan", "--map", "", "--start", "1,1", "--direction", "1,0"}, 1, "map"},
      {{"maps", "build", "--surface", "thesis-room", "--ds", "abc", "--goal", "1,1,1", "--name",
        "x"},
       2,
       "--ds"},
      {{"maps", "build", "--surface", "thesis-room", "--ds", "-1", "--goal", "8.5,1,0.5", "--name",
        "x"},
       1,
       "ds"},
      {{"maps", "build", "--kind", "pim", "--surface", "s", "--goal", "1,1,1", "--name", "x"},
       2,
       "--kind"},
      {{"maps", "build", "--surface", "nope", "--goal", "8.5,1,0.5", "--name", "x"}, 1, "nope"},
      {{"maps", "build", "--surface", "thesis-room", "--goal", "8.5,1,0.5"}, 2, "--name"},
      {{"maps", "frobnicate"}, 2, "unknown command"},
      {{"frobnicate"}, 2, "unknown command"},
      {{"plan", "--map", "room", "--start", "1,1", "--direction", "1,0", "--bogus", "1"},
       2,
       "--bogus"},
      {{"surfaces", "add", "/nonexistent.json"}, 1, "/nonexistent.json"},
      {{"maps", "delete", "nope"}, 1, "nope"},
  };
  for (const Case& k : cases) {
    RunResult r = Cli(k.args);
    std::string joined;
    for (const std::string& a : k.args) joined += a + " ";
    EXPECT_EQ(r.exit_code, k.code) << joined << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(k.mentions)) << joined;
  }
}

TEST_F(CliTest, BadSurfaceFiles) {
  const std::string empty = env_->File("empty.json");
  testing::WriteFile(empty, "");
  ExpectOneErrorLine(Cli({"surfaces", "add", empty}), "empty");
  const std::string broken = env_->File("broken.json");
  testing::WriteFile(broken, "{\"name\": \"x\", \"loops\": [");
  ExpectOneErrorLine(Cli({"surfaces", "add", broken}), "json");
  const std::string huge = env_->File("huge.json");
  testing::WriteFile(huge, std::string(5 << 20, ' '));
  ExpectOneErrorLine(Cli({"surfaces", "add", huge}), "4 MiB");
  const std::string latin1 = env_->File("latin1.json");
  testing::WriteFile(latin1, "{\"name\": \"caf\xe9\"}");
  ExpectOneErrorLine(Cli({"surfaces", "add", latin1}), "not UTF-8");
  ExpectOneErrorLine(Cli({"surfaces", "add", env_->dir().path().string()}), "is a directory");
  ExpectOneErrorLine(Cli({"plan-batch", "--map", "room", env_->dir().path().string()}),
                     "is a directory");
  RunResult bad_name = Cli({"maps", "show", "\xff\xfe"});
  EXPECT_EQ(bad_name.exit_code, 2);
  EXPECT_THAT(bad_name.err, HasSubstr("not valid UTF-8"));
}

TEST_F(CliTest, PlanBatchInOrderWithBadLines) {
  const std::string input =
      "{\"id\":\"q1\",\"start\":[1,1],\"direction\":[1,0.3]}\n"
      "not json\n"
      "\n"
      "{\"id\":\"q3\",\"start\":[NaN,1],\"direction\":[1,0]}\n"
      "{\"id\":\"q4\",\"start\":[5,2.5],\"direction\":[1,0]}\n"
      "{\"id\":7,\"start\":[2,4],\"direction\":[0.5,-1]}\n"
      "{\"start\":[2,4],\"direction\":[0.5,-1]}\n"
      "{\"id\":\"q8\",\"start\":[2,4],\"direction\":[0,0]}\n"
      "{\"id\":\"q9\",\"start\":[9,4],\"direction\":[-1,-0.2]}\n";
  RunResult r = Cli({"plan-batch", "--map", "room", "-"}, input);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  std::vector<json> lines;
  std::istringstream out(r.out);
  for (std::string line; std::getline(out, line);) lines.push_back(json::parse(line));
  ASSERT_EQ(lines.size(), 8u) << r.out;
  EXPECT_EQ(lines[0]["id"], "q1");
  EXPECT_TRUE(lines[0].contains("feasible"));
  EXPECT_TRUE(lines[1]["id"].is_null());
  EXPECT_THAT(lines[1]["error"].get<std::string>(), HasSubstr("not valid JSON"));
  EXPECT_EQ(lines[2]["id"], nullptr);  // NaN is not JSON: the whole line is bad
  EXPECT_EQ(lines[3]["id"], "q4");
  EXPECT_TRUE(lines[3].contains("error"));  // start inside the obstacle
  EXPECT_EQ(lines[4]["id"], 7);
  EXPECT_TRUE(lines[4].contains("feasible"));
  EXPECT_THAT(lines[5]["error"].get<std::string>(), HasSubstr("id"));
  EXPECT_EQ(lines[6]["id"], "q8");
  EXPECT_THAT(lines[6]["error"].get<std::string>(), HasSubstr("direction"));
  EXPECT_EQ(lines[7]["id"], "q9");
  EXPECT_TRUE(lines[7].contains("feasible"));
  // All good lines from a file: exit 0.
  const std::string file = env_->File("batch.jsonl");
  std::string good;
  for (int i = 0; i < 500; ++i) {
    good += "{\"id\":\"g" + std::to_string(i) + "\",\"start\":[" + std::to_string(1 + i % 8) +
            ",4.5],\"direction\":[1," + std::to_string(0.1 * (i % 9) + 0.05) + "]}\n";
  }
  testing::WriteFile(file, good);
  RunResult ok = Cli({"plan-batch", "--map", "room", file});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(std::count(ok.out.begin(), ok.out.end(), '\n'), 500);
  EXPECT_EQ(json::parse(ok.out.substr(0, ok.out.find('\n')))["id"], "g0");
}

// A key given twice in a batch line is that line's error, not last-wins.
TEST_F(CliTest, DuplicateKeysInABatchLineAreRefused) {
  RunResult r = Cli({"plan-batch", "--map", "room", "-"},
                    "{\"id\":\"a\",\"start\":[1,1],\"start\":[9,4],\"direction\":[1,0.3]}\n"
                    "{\"id\":\"b\",\"start\":[1,1],\"direction\":[1,0.3]}\n");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  std::istringstream out(r.out);
  std::vector<json> lines;
  for (std::string line; std::getline(out, line);) lines.push_back(json::parse(line));
  ASSERT_EQ(lines.size(), 2u) << r.out;
  EXPECT_THAT(lines[0]["error"].get<std::string>(),
              HasSubstr("line 1 is ambiguous JSON: the key 'start' appears twice"));
  EXPECT_TRUE(lines[1].contains("feasible"));
}

TEST_F(CliTest, DeleteThenGone) {
  RunResult b = Cli({"maps", "build", "--surface", "thesis-room", "--ds", "0.5", "--goal",
                     "8.5,1,0.5", "--name", "tmp", "--json"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(Cli({"maps", "delete", "tmp"}).exit_code, 0);
  EXPECT_EQ(Cli({"maps", "show", "tmp"}).exit_code, 1);
}

TEST(CliTokenTest, TokenFromFlagOrEnvironment) {
  testing::TempDir dir("cli-token");
  testing::WriteFile(dir.File("token"), "letmein");
  testing::Daemon d(dir.File("foothold.db"), dir.path().string(),
                    {"--token-file", dir.File("token")});
  const std::string surface = dir.File("room.json");
  testing::WriteFile(surface, testing::ThesisRoomJson());
  testing::RunResult refused =
      testing::Run({FOOTHOLD_CLI_PATH, "--server", d.address(), "surfaces", "add", surface});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_THAT(refused.err, HasSubstr("UNAUTHENTICATED"));
  testing::RunResult by_flag = testing::Run({FOOTHOLD_CLI_PATH, "--server", d.address(), "--token",
                                             "letmein", "surfaces", "add", surface});
  EXPECT_EQ(by_flag.exit_code, 0) << by_flag.err;
  testing::RunResult by_env =
      testing::Run({FOOTHOLD_CLI_PATH, "--server", d.address(), "maps", "build", "--surface",
                    "thesis-room", "--ds", "0.5", "--goal", "8.5,1,0.5", "--name", "m"},
                   "", {{"FOOTHOLD_TOKEN", "letmein"}});
  EXPECT_EQ(by_env.exit_code, 0) << by_env.err;
  EXPECT_EQ(testing::Run({FOOTHOLD_CLI_PATH, "--server", d.address(), "plan", "--map", "m",
                          "--start", "1,1", "--direction", "1,0.3"})
                .exit_code,
            0);
}

TEST(CliTlsTest, TrustsTheGivenCa) {
  if (::access("/usr/bin/openssl", X_OK) != 0) GTEST_SKIP() << "no openssl to make a certificate";
  testing::TempDir dir("cli-tls");
  const std::string cert = dir.File("cert.pem"), key = dir.File("key.pem");
  ASSERT_EQ(testing::Run({"/usr/bin/openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes",
                          "-keyout", key, "-out", cert, "-days", "2", "-subj", "/CN=localhost",
                          "-addext", "subjectAltName=IP:127.0.0.1"})
                .exit_code,
            0);
  testing::Daemon d(dir.File("foothold.db"), dir.path().string(),
                    {"--tls-cert", cert, "--tls-key", key});
  testing::RunResult ok =
      testing::Run({FOOTHOLD_CLI_PATH, "--server", d.address(), "--tls-ca", cert, "health"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  testing::RunResult env = testing::Run({FOOTHOLD_CLI_PATH, "--server", d.address(), "health"}, "",
                                        {{"FOOTHOLD_TLS_CA", cert}});
  EXPECT_EQ(env.exit_code, 0) << env.err;
  EXPECT_EQ(testing::Run({FOOTHOLD_CLI_PATH, "--server", d.address(), "health"}).exit_code, 1);
  EXPECT_EQ(testing::Run({FOOTHOLD_CLI_PATH, "--server", d.address(), "--tls-ca",
                          dir.File("missing.pem"), "health"})
                .exit_code,
            2);
}

}  // namespace
}  // namespace foothold
