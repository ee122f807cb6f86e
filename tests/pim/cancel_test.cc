// Issue 15, defect 2: a 50-joint chain's build ignored `maps cancel` for 77 s (1000 joints: for
// good) and held shutdown. Every long loop of the build polls the flag: on the largest robot
// the model admits, a cancel takes effect within a second whenever it comes.
#include <atomic>
#include <chrono>
#include <future>
#include <iostream>
#include <string>
#include <thread>

#include "core/pim/internal/build_estimate.h"
#include "core/pim/internal/builder.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "test_data.h"

namespace foothold::pim {
namespace {

// A planar chain of `joints` 10 cm links with contacts at the base, the tip and along it.
robot::RobotModel Chain(int joints, int contacts) {
  std::vector<robot::Link> links;
  std::vector<robot::Joint> js;
  std::vector<robot::ContactPoint> cs;
  for (int i = 0; i <= joints; ++i) {
    links.push_back({"l" + std::to_string(i), 1.0, robot::Vec2(0, 0.05), 0.001});
  }
  for (int i = 0; i < joints; ++i) {
    js.push_back({"j" + std::to_string(i), robot::Vec2(0, 0.1), 0, 1, -1.5, 1.5, 100});
  }
  for (int c = 0; c < contacts; ++c) {
    const int link = c * joints / std::max(1, contacts - 1);
    cs.push_back({"c" + std::to_string(c), std::min(link, joints), robot::Vec2(0, 0.05)});
  }
  absl::StatusOr<robot::RobotModel> m = robot::MakeRobotModel("chain", links, js, cs, 0.6);
  EXPECT_TRUE(m.ok()) << m.status();
  return *std::move(m);
}

// Seconds from setting the flag `after` into the build to BuildRoadmap returning.
double CancelLatency(const robot::RobotModel& model, std::chrono::milliseconds after) {
  const geometry::Surface flat = LoadGround("flat");
  RecoveryBuildParams params;
  params.sampling.step = 0.1;
  params.threads = 2;
  const CancelFlag cancel;
  RecoveryBuildOptions options;
  options.stop.WithFlag(cancel);
  auto build =
      std::async(std::launch::async, [&] { return BuildRoadmap(model, flat, params, options); });
  if (build.wait_for(after) == std::future_status::ready) {
    ADD_FAILURE() << "the build ended before the cancel at " << after.count() << " ms";
    return 0.0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  cancel.Cancel();
  absl::StatusOr<Roadmap> map = build.get();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(map.status().code(), absl::StatusCode::kCancelled) << map.status();
  return seconds;
}

TEST(BuildCancel, TheLargestChainStopsWithinASecond) {
  const robot::RobotModel chain = Chain(robot::kMaxJoints, 3);
  for (int ms : {50, 400, 1500}) {
    const double s = CancelLatency(chain, std::chrono::milliseconds(ms));
    std::cout << robot::kMaxJoints << "-joint chain, cancelled at " << ms << " ms: stopped in "
              << s * 1e3 << " ms\n";
    EXPECT_LT(s, 1.0);
  }
}

TEST(BuildCancel, TheMostContactsStopWithinASecond) {
  const robot::RobotModel many = Chain(12, robot::kMaxContacts);
  for (int ms : {50, 1500}) {
    const double s = CancelLatency(many, std::chrono::milliseconds(ms));
    std::cout << "12 joints, 16 contacts, cancelled at " << ms << " ms: stopped in " << s * 1e3
              << " ms\n";
    EXPECT_LT(s, 1.0);
  }
}

// Every stage of a real build (skeleton5, step 0.3: about 4 s) stops within a second of the
// flag, set the moment the stage reports its first progress.
TEST(BuildCancel, EveryStageOfARealBuildStopsWithinASecond) {
  const robot::RobotModel model = LoadSkeleton5();
  const geometry::Surface flat = LoadGround("flat");
  for (const std::string stage : {"contact states", "transitions", "connectivity"}) {
    RecoveryBuildParams params;
    params.sampling.step = 0.3;
    params.threads = 2;
    const CancelFlag cancel;
    std::chrono::steady_clock::time_point t0;
    RecoveryBuildOptions options;
    options.stop.WithFlag(cancel);
    options.progress = [&](double, const std::string& at) {
      if (at == stage && !cancel.cancelled()) {
        t0 = std::chrono::steady_clock::now();
        cancel.Cancel();
      }
    };
    absl::StatusOr<Roadmap> map = BuildRoadmap(model, flat, params, options);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "cancelled in stage '" << stage << "': stopped in " << s * 1e3 << " ms\n";
    EXPECT_EQ(map.status().code(), absl::StatusCode::kCancelled) << stage;
    EXPECT_LT(s, 1.0) << stage;
  }
}

// The size pre-check runs inside the BuildMap RPC: on the biggest robot the model admits it
// answers within a second, and a count that cannot finish stops at its deadline.
TEST(BuildEstimate, AnswersFastOnTheBiggestRobot) {
  const robot::RobotModel many = Chain(robot::kMaxJoints, robot::kMaxContacts);
  const geometry::Surface flat = LoadGround("flat");
  RecoveryBuildParams params;
  params.sampling.step = 0.05;
  for (const auto& [bytes, seconds] :
       {std::pair{std::size_t{2} << 30, 3600.0}, std::pair{std::size_t{0}, 3600.0}}) {
    const auto t0 = std::chrono::steady_clock::now();
    const absl::Status s = CheckBuildSize(many, flat, params, bytes, seconds);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "32 joints, 16 contacts, step 0.05: refused in " << took * 1e3
              << " ms: " << s.message() << "\n";
    EXPECT_EQ(s.code(), absl::StatusCode::kResourceExhausted);
    EXPECT_LT(took, 1.0);
  }
  EstimateStop stop;
  stop.stop.WithTimeout(std::chrono::milliseconds(100));
  const auto t0 = std::chrono::steady_clock::now();
  const BuildEstimate e = EstimateBuild(many, flat, params, stop);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(e.timed_out);
  EXPECT_FALSE(e.complete);
  EXPECT_LT(took, 0.5);
}

// Issue 15, defect 2: the pre-check did not refuse the many-joint chains. It estimates the
// IK work, which grows with the joints: a 32-joint chain (93 s measured at step 0.3 with 3
// contacts) is refused at step 0.05 and with seven contacts under a one-hour limit, a
// 4-joint skeleton5 map is not.
TEST(BuildEstimate, CoversTheJointCount) {
  const geometry::Surface flat = LoadGround("flat");
  RecoveryBuildParams params;
  params.sampling.step = 0.3;
  const BuildEstimate small = EstimateBuild(Chain(8, 3), flat, params);
  const BuildEstimate large = EstimateBuild(Chain(32, 3), flat, params);
  std::cout << "chain, 3 contacts, step 0.3: 8 joints " << small.seconds << " s, 32 joints "
            << large.seconds << " s (measured 0.29 s and 93 s)\n";
  EXPECT_GT(small.seconds, 0.29);
  EXPECT_LT(small.seconds, 10 * 0.29);
  EXPECT_GT(large.seconds, 93.0);
  EXPECT_LT(large.seconds, 10 * 93.0);
  EXPECT_TRUE(CheckBuildSize(LoadSkeleton5(), flat, params, std::size_t{2} << 30, 3600).ok());
  params.sampling.step = 0.05;
  const absl::Status refused =
      CheckBuildSize(Chain(32, 7), flat, params, std::size_t{1} << 40, 3600);
  EXPECT_EQ(refused.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(std::string(refused.message()), ::testing::HasSubstr("32-joint robot 'chain'"));
  EXPECT_THAT(std::string(refused.message()), ::testing::HasSubstr("over the 60 minute limit"));
}

}  // namespace
}  // namespace foothold::pim
