// footholdd --metrics-listen, scraped over HTTP: plans by kind and outcome with latency
// histograms, the map cache, the build queue and build times, counted exactly for known work.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "foothold/client.h"
#include "scrape.h"
#include "testing/process.h"

namespace foothold {
namespace {

using ::testing::HasSubstr;
using testing::Sample;

v1::PlanRequest Recovery(double limit) {
  v1::PlanRequest request;
  request.set_map("getup");
  request.mutable_recovery()->set_start_named("prone");
  for (const char* joint : {"knee", "hip", "shoulder", "elbow"}) {
    (*request.mutable_recovery()->mutable_torque_limits())[joint] = limit;
  }
  return request;
}

TEST(Metrics, ScrapedCountsMatchTheWorkDone) {
  testing::TempDir dir("metrics");
  const std::string metrics = "127.0.0.1:" + std::to_string(testing::FreePort());
  testing::Daemon daemon(dir.File("m.db"), dir.path().string(), {"--metrics-listen", metrics});
  auto client = Client::Connect(daemon.address());
  ASSERT_TRUE(client.ok());
  ASSERT_TRUE((*client)->AddSurface(testing::ThesisRoomJson()).ok());
  v1::BuildMapRequest room;
  room.set_name("room");
  room.set_surface("thesis-room");
  room.mutable_spec()->mutable_kstep()->set_ds(0.25);
  room.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_x(8.5);
  room.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_y(1.0);
  room.mutable_spec()->mutable_kstep()->mutable_goal()->set_radius(0.5);
  ASSERT_TRUE((*client)->BuildMap(room, {}, std::chrono::minutes(10)).ok());
  v1::BuildMapRequest getup;
  getup.set_name("getup");
  getup.set_surface("flat");
  getup.mutable_spec()->mutable_recovery()->set_robot("skeleton5");
  getup.mutable_spec()->mutable_recovery()->set_lattice_step(0.4);
  ASSERT_TRUE((*client)->BuildMap(getup, {}, std::chrono::minutes(10)).ok());

  for (int i = 0; i < 3; ++i) ASSERT_TRUE((*client)->PlanKStep("room", {1, 1}, {1, 0.3}).ok());
  for (int i = 0; i < 4; ++i) ASSERT_TRUE((*client)->Plan(Recovery(100)).ok());
  absl::StatusOr<v1::PlanResponse> weak = (*client)->Plan(Recovery(10));
  ASSERT_TRUE(weak.ok());
  ASSERT_FALSE(weak->recovery().feasible());
  v1::PlanRequest missing = Recovery(100);
  missing.set_map("nope");
  EXPECT_FALSE((*client)->Plan(missing).ok());

  const std::string page = testing::Scrape(metrics);
  ASSERT_FALSE(page.empty()) << daemon.log();
  EXPECT_EQ(Sample(page, "foothold_plans_total{kind=\"kstep\",outcome=\"planned\"}"), 3) << page;
  EXPECT_EQ(Sample(page, "foothold_plans_total{kind=\"recovery\",outcome=\"planned\"}"), 4);
  EXPECT_EQ(Sample(page, "foothold_plans_total{kind=\"recovery\",outcome=\"no_path\"}"), 1);
  EXPECT_EQ(Sample(page, "foothold_plans_total{kind=\"recovery\",outcome=\"not_found\"}"), 1);
  EXPECT_EQ(Sample(page, "foothold_plan_seconds_count{kind=\"recovery\"}"), 6);
  EXPECT_EQ(Sample(page, "foothold_plan_seconds_count{kind=\"kstep\"}"), 3);
  EXPECT_EQ(Sample(page, "foothold_plan_seconds_bucket{kind=\"kstep\",le=\"+Inf\"}"), 3);
  EXPECT_GT(Sample(page, "foothold_plan_seconds_sum{kind=\"recovery\"}"), 0);
  EXPECT_EQ(Sample(page, "foothold_builds_total{kind=\"recovery\",outcome=\"ready\"}"), 1);
  EXPECT_EQ(Sample(page, "foothold_builds_total{kind=\"kstep\",outcome=\"ready\"}"), 1);
  EXPECT_EQ(Sample(page, "foothold_build_seconds_count{kind=\"recovery\"}"), 1);
  EXPECT_GT(Sample(page, "foothold_build_seconds_sum{kind=\"recovery\"}"), 0.1);
  EXPECT_EQ(Sample(page, "foothold_build_queue_length"), 0);
  // No plan here needed its map to grow (flat ground's starts all plan as built).
  EXPECT_EQ(Sample(page, "foothold_map_growths_stored_total"), 0);
  EXPECT_EQ(Sample(page, "foothold_map_growths_not_kept_total"), 0);
  EXPECT_EQ(Sample(page, "foothold_map_growths_not_stored_total"), 0);
  // Built maps go straight into the cache: every map lookup of a plan hit it.
  EXPECT_EQ(Sample(page, "foothold_map_cache_hits_total"), 8);
  EXPECT_EQ(Sample(page, "foothold_map_cache_misses_total"), 0);
  EXPECT_EQ(Sample(page, "foothold_map_cache_maps"), 2);
  EXPECT_GT(Sample(page, "foothold_map_cache_bytes"), 1e6);
  EXPECT_THAT(page, HasSubstr("# TYPE foothold_plan_seconds histogram"));

  // After a restart the first plan loads the map from the store (a miss), the next hits.
  ASSERT_EQ(daemon.Stop(15), 0);
  testing::Daemon again(dir.File("m.db"), dir.path().string(), {"--metrics-listen", metrics});
  auto c2 = Client::Connect(again.address());
  ASSERT_TRUE(c2.ok());
  ASSERT_TRUE((*c2)->Plan(Recovery(100)).ok());
  ASSERT_TRUE((*c2)->Plan(Recovery(100)).ok());
  const std::string after = testing::Scrape(metrics);
  EXPECT_EQ(Sample(after, "foothold_map_cache_misses_total"), 1) << after;
  EXPECT_EQ(Sample(after, "foothold_map_cache_hits_total"), 1);
  EXPECT_EQ(Sample(after, "foothold_map_cache_maps"), 1);
}

// The huge-page reserve (--page-reserve-mb) through the daemon: the gauge shows it full once
// the daemon is up and full again after a fine K-step build (whose arrays take from it), and 0
// when it is off. That a build takes from the reserve, and gives back, is checked in the core
// (tests/kstep/huge_page_reserve_test.cc), where the moment between the two can be seen.
TEST(Metrics, TheHugePageReserveIsFullBeforeAndAfterABuild) {
  testing::TempDir dir("reserve");
  const std::string metrics = "127.0.0.1:" + std::to_string(testing::FreePort());
  testing::Daemon daemon(dir.File("r.db"), dir.path().string(),
                         {"--metrics-listen", metrics, "--page-reserve-mb", "7"});
  auto client = Client::Connect(daemon.address());
  ASSERT_TRUE(client.ok());
  constexpr double kReserve = 8 << 20;  // 7 MiB in whole 2 MiB pages
  auto reserve = [&] { return Sample(testing::Scrape(metrics), "foothold_page_reserve_bytes"); };
  auto settles = [&] {  // the upkeep runs 200 ms after the event that noted it
    for (int i = 0; i < 50 && reserve() != kReserve; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return reserve();
  };
  EXPECT_EQ(settles(), kReserve) << daemon.log();
  ASSERT_TRUE((*client)->AddSurface(testing::ThesisRoomJson()).ok());
  v1::BuildMapRequest room;
  room.set_name("room");
  room.set_surface("thesis-room");
  room.mutable_spec()->mutable_kstep()->set_ds(0.05);  // arrays of 1-4 MiB
  room.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_x(8.5);
  room.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_y(1.0);
  room.mutable_spec()->mutable_kstep()->mutable_goal()->set_radius(0.5);
  ASSERT_TRUE((*client)->BuildMap(room, {}, std::chrono::minutes(10)).ok());
  EXPECT_EQ(settles(), kReserve) << daemon.log();
  EXPECT_TRUE((*client)->PlanKStep("room", {1, 1}, {1, 0.3}).ok());
  EXPECT_THAT(daemon.log(), HasSubstr("page reserve 7 MiB"));

  ASSERT_EQ(daemon.Stop(15), 0);
  testing::Daemon off(dir.File("o.db"), dir.path().string(),
                      {"--metrics-listen", metrics, "--page-reserve-mb", "0"});
  EXPECT_EQ(Sample(testing::Scrape(metrics), "foothold_page_reserve_bytes"), 0);
}

TEST(Metrics, AnAddressInUseStopsTheStart) {
  testing::TempDir dir("metrics-busy");
  const std::string metrics = "127.0.0.1:" + std::to_string(testing::FreePort());
  testing::Daemon daemon(dir.File("a.db"), dir.path().string(), {"--metrics-listen", metrics});
  testing::RunResult second = testing::Run({FOOTHOLDD_PATH, "--db", dir.File("b.db"), "--listen",
                                            "127.0.0.1:0", "--metrics-listen", metrics});
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_THAT(second.err, HasSubstr("--metrics-listen " + metrics));
  testing::RunResult bad = testing::Run({FOOTHOLDD_PATH, "--metrics-listen", "nowhere"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("metrics-listen must be HOST:PORT"));
}

}  // namespace
}  // namespace foothold
