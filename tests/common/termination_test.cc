// The termination condition: each of its conditions stops, says why, and gives its status; a
// default one never stops; copies share the caller's flag.
#include "core/common/termination.h"

#include <atomic>
#include <chrono>
#include <thread>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace foothold {
namespace {

using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;

TEST(Termination, TheDefaultNeverStops) {
  const Termination never;
  EXPECT_FALSE(never.ShouldStop());
  EXPECT_EQ(never.Why(), StopReason::kNone);
  EXPECT_TRUE(never.Status("work").ok());
  EXPECT_FALSE(never.deadline().has_value());
  EXPECT_FALSE(Termination::Never().ShouldStop());
}

TEST(Termination, ADeadlineStopsOnceItPasses) {
  Termination stop;
  stop.WithDeadline(Clock::now() + std::chrono::milliseconds(30));
  EXPECT_FALSE(stop.ShouldStop());
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  EXPECT_TRUE(stop.ShouldStop());
  EXPECT_EQ(stop.Why(), StopReason::kDeadline);
  const absl::Status status = stop.Status("recovery query");
  EXPECT_EQ(status.code(), absl::StatusCode::kDeadlineExceeded);
  EXPECT_EQ(status.message(), "recovery query deadline exceeded");
}

TEST(Termination, TheEarlierOfTwoDeadlinesHolds) {
  const auto soon = Clock::now() - std::chrono::milliseconds(1);
  Termination stop;
  stop.WithDeadline(soon).WithDeadline(soon + std::chrono::hours(1));
  EXPECT_EQ(stop.deadline(), soon);
  EXPECT_EQ(stop.Why(), StopReason::kDeadline);
  Termination later;
  later.WithTimeout(std::chrono::hours(1)).WithDeadline(soon);
  EXPECT_EQ(later.deadline(), soon);
}

TEST(Termination, TheCallersFlagStopsItsCopiesFromAnotherThread) {
  const CancelFlag flag;
  Termination stop;
  stop.WithFlag(flag);
  const Termination copy = stop;
  EXPECT_FALSE(copy.ShouldStop());
  std::thread([flag] { flag.Cancel(); }).join();
  EXPECT_TRUE(flag.cancelled());
  EXPECT_TRUE(stop.ShouldStop());
  EXPECT_EQ(copy.Why(), StopReason::kCancelled);
  const absl::Status status = copy.Status("k-step map build");
  EXPECT_EQ(status.code(), absl::StatusCode::kCancelled);
  EXPECT_EQ(status.message(), "k-step map build cancelled");
}

TEST(Termination, APollingThreadSeesACancelWithinAPoll) {
  const CancelFlag flag;
  const Termination stop = Termination().WithFlag(flag);
  std::atomic<long> polls{0};
  std::thread worker([&] {
    while (!stop.ShouldStop()) polls.fetch_add(1, std::memory_order_relaxed);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto t0 = Clock::now();
  flag.Cancel();
  worker.join();
  EXPECT_LT(Clock::now() - t0, std::chrono::milliseconds(50));
  EXPECT_GT(polls.load(), 0);
}

TEST(Termination, ThePredicateStopsAndIsNamed) {
  int calls = 0;
  Termination stop;
  stop.WithPredicate([&] { return ++calls >= 3; }, "the progress callback asked to stop");
  EXPECT_FALSE(stop.ShouldStop());
  EXPECT_FALSE(stop.ShouldStop());
  EXPECT_TRUE(stop.ShouldStop());
  const absl::Status status = stop.Status("replay");
  EXPECT_EQ(status.code(), absl::StatusCode::kCancelled);
  EXPECT_THAT(status.message(), HasSubstr("replay stopped: the progress callback asked to stop"));
  EXPECT_EQ(stop.Why(), StopReason::kPredicate);
}

// A client whose deadline passed is also cancelled by gRPC: it is told its deadline passed.
TEST(Termination, TheDeadlineComesFirstThenTheFlagThenThePredicate) {
  const CancelFlag flag;
  flag.Cancel();
  Termination stop;
  stop.WithPredicate([] { return true; }, "always").WithFlag(flag);
  EXPECT_EQ(stop.Why(), StopReason::kCancelled);
  stop.WithDeadline(Clock::now() - std::chrono::seconds(1));
  EXPECT_EQ(stop.Why(), StopReason::kDeadline);
  Termination only_predicate;
  only_predicate.WithPredicate([] { return true; }, "always");
  EXPECT_EQ(only_predicate.Why(), StopReason::kPredicate);
}

TEST(Termination, ReasonsHaveNames) {
  EXPECT_EQ(StopReasonName(StopReason::kNone), "none");
  EXPECT_EQ(StopReasonName(StopReason::kDeadline), "deadline");
  EXPECT_EQ(StopReasonName(StopReason::kCancelled), "cancelled");
  EXPECT_EQ(StopReasonName(StopReason::kPredicate), "predicate");
}

}  // namespace
}  // namespace foothold
