// footholdd settings: defaults, config file, flags overriding the file, and bad values.
#include "server/config.h"

#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "testing/process.h"

namespace foothold::server {
namespace {

using ::testing::HasSubstr;

TEST(ConfigTest, Defaults) {
  absl::StatusOr<Config> c = ParseConfig({});
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->listen, "127.0.0.1:50051");
  EXPECT_EQ(c->build_threads, 1);
  EXPECT_FALSE(c->grow);  // a query grows a map only when it or the operator says so
  EXPECT_EQ(c->grow_max_vertices, 5000);
}

TEST(ConfigTest, GrowIsASwitchOrAKey) {
  absl::StatusOr<Config> c = ParseConfig({"--grow", "--grow-max-vertices", "200"});
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_TRUE(c->grow);
  EXPECT_EQ(c->grow_max_vertices, 200);
  testing::TempDir dir("config-grow");
  const std::string path = dir.File("footholdd.conf");
  testing::WriteFile(path, "grow = true\n");
  c = ParseConfig({"--config", path, "--grow=false"});
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_FALSE(c->grow);  // the flag wins over the file
}

TEST(ConfigTest, FileThenFlags) {
  testing::TempDir dir("config");
  const std::string path = dir.File("footholdd.conf");
  testing::WriteFile(path,
                     "# comment\n db = /var/lib/x.db \nlisten=0.0.0.0:1\ncache-mb = 64 # inline\n");
  absl::StatusOr<Config> c = ParseConfig({"--listen", "127.0.0.1:0", "--config", path});
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_EQ(c->db, "/var/lib/x.db");
  EXPECT_EQ(c->listen, "127.0.0.1:0");  // the flag wins wherever it is
  EXPECT_EQ(c->cache_mb, 64u);
  EXPECT_EQ(c->page_reserve_mb, 32u);  // the default
}

TEST(ConfigTest, BadValuesNameTheKey) {
  struct Case {
    std::vector<std::string> args;
    std::string mentions;
  };
  const std::vector<Case> cases = {
      {{"--build-threads", "0"}, "build-threads"},
      {{"--build-threads", "two"}, "build-threads"},
      {{"--cache-mb", "-5"}, "cache-mb"},
      {{"--page-reserve-mb", "-1"}, "page-reserve-mb"},
      {{"--page-reserve-mb", "1e9"}, "page-reserve-mb"},
      {{"--grace-seconds", "nan"}, "grace-seconds"},
      {{"--listen", "nowhere"}, "listen"},
      {{"--log-level", "loud"}, "log-level"},
      {{"--frobnicate", "1"}, "unknown option '--frobnicate'"},
      {{"--frobnicate=1"}, "unknown option '--frobnicate'"},
      {{"--frobnicate"}, "unknown option '--frobnicate'"},  // not "needs a value"
      {{"--db"}, "--db needs a value"},
      {{"stray"}, "stray"},
      {{"--config", "/nonexistent.conf"}, "/nonexistent.conf"},
      {{"--token-file", ""}, "token-file"},
      {{"--tls-cert", "c.pem"}, "tls-key"},
      {{"--grow=maybe"}, "grow must be true or false"},
      {{"--grow-max-vertices", "-1"}, "grow-max-vertices"},
      {{"--grow", "--read-only"}, "--grow needs a writable database"},
  };
  for (const Case& k : cases) {
    absl::StatusOr<Config> c = ParseConfig(k.args);
    ASSERT_FALSE(c.ok()) << k.args[0];
    EXPECT_THAT(std::string(c.status().message()), HasSubstr(k.mentions));
  }
}

TEST(ConfigTest, DaemonRejectsBadFlagsWithExitTwo) {
  testing::RunResult r = testing::Run({FOOTHOLDD_PATH, "--build-threads", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("build-threads"));
  testing::RunResult help = testing::Run({FOOTHOLDD_PATH, "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("--db"));
}

TEST(ConfigTest, DaemonRefusesAnUnusableDatabase) {
  testing::TempDir dir("baddb");
  const std::string db = dir.File("not-a.db");
  testing::WriteFile(db, std::string(4096, 'x'));
  testing::RunResult r = testing::Run({FOOTHOLDD_PATH, "--db", db, "--listen", "127.0.0.1:0"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("cannot start"));
}

TEST(ConfigTest, PortMustBeInRange) {
  testing::RunResult r = testing::Run({FOOTHOLDD_PATH, "--listen", "127.0.0.1:99999"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("0 to 65535"));
}

TEST(ConfigTest, OneDaemonPerDatabase) {
  testing::TempDir dir("onedb");
  const std::string db = dir.File("f.db");
  testing::Daemon first(db, dir.path().string());
  testing::RunResult second = testing::Run({FOOTHOLDD_PATH, "--db", db, "--listen", "127.0.0.1:0"});
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_THAT(second.err,
              HasSubstr("already served by another footholdd (pid " + std::to_string(first.pid())));
}

TEST(ConfigTest, APortInUseIsNotShared) {
  testing::TempDir dir("busyport");
  testing::Daemon first(dir.File("a.db"), dir.path().string());
  testing::RunResult second =
      testing::Run({FOOTHOLDD_PATH, "--db", dir.File("b.db"), "--listen", first.address()});
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_THAT(second.err, HasSubstr("cannot listen"));
}

}  // namespace
}  // namespace foothold::server
