// Recovery plans and builds at footholdd's limits, through the client library against a real
// daemon: a deadline is honoured on the server (also while a plan waits for a planning
// thread), a full planning queue is RESOURCE_EXHAUSTED at once, and a recovery map that would
// be too big is refused before any record of it exists.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>
#include <vector>

#include "foothold/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "testing/process.h"
#include "testing/recovery_requests.h"

namespace foothold {
namespace {

using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::unique_ptr<Client> Connect(const testing::Daemon& d, bool own = false) {
  ClientOptions o;
  o.own_connection = own;
  o.timeout = std::chrono::seconds(120);  // CI load; the tests set their own deadlines
  absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(d.address(), o);
  EXPECT_TRUE(c.ok()) << c.status();
  return *std::move(c);
}

v1::PlanRequest Prone(double elbow = 25.0) { return testing::ProneReplan("getup", elbow); }

// `clients` threads, each on its own connection, send one plan each at the same moment;
// returns the statuses.
std::vector<absl::Status> Burst(const testing::Daemon& d, int clients,
                                std::optional<std::chrono::milliseconds> timeout = std::nullopt) {
  std::vector<std::unique_ptr<Client>> own;
  for (int k = 0; k < clients; ++k) {
    own.push_back(Connect(d, /*own=*/true));
    EXPECT_TRUE(own.back()->Health().ok());  // connected before the burst
  }
  std::vector<absl::Status> out(clients);
  std::atomic<bool> go{false};
  std::vector<std::thread> threads;
  for (int k = 0; k < clients; ++k) {
    threads.emplace_back([&, k] {
      while (!go.load()) std::this_thread::yield();
      // Elbows from 11 Nm (the weakest that plans on this map with the 0.02 m margin is 10.9).
      absl::StatusOr<v1::PlanResponse> plan = own[k]->Plan(Prone(11.0 + k), timeout);
      out[k] = plan.ok() && !plan->recovery().feasible() ? absl::InternalError("infeasible")
                                                         : plan.status();
    });
  }
  go = true;
  for (std::thread& t : threads) t.join();
  return out;
}

class RecoveryLimitsTest : public ::testing::Test {
 protected:
  RecoveryLimitsTest() : dir_("recovery-limits"), db_(dir_.File("foothold.db")) {}
  // A daemon with a step-0.3 flat map "getup" built.
  std::unique_ptr<testing::Daemon> WithMap(std::vector<std::string> args) {
    auto d = std::make_unique<testing::Daemon>(db_, dir_.path().string(), std::move(args));
    absl::StatusOr<v1::BuildMapEvent> built =
        Connect(*d)->BuildMap(testing::RecoveryBuild("getup", 0.3));
    EXPECT_TRUE(built.ok()) << built.status();
    return d;
  }
  testing::TempDir dir_;
  std::string db_;
};

// The server gives up on a plan whose deadline passed, whether it was planning or waiting,
// and the daemon goes on serving.
TEST_F(RecoveryLimitsTest, DeadlineIsHonouredOnTheServerAndTheDaemonStaysHealthy) {
  auto d = WithMap({"--plan-threads", "1", "--max-queued-plans", "1000"});
  auto c = Connect(*d);
  ASSERT_TRUE(c->Plan(Prone()).ok());  // warm: the map is in the cache
  // A deadline much shorter than a plan: DEADLINE_EXCEEDED, promptly. The plan is densified to
  // 2 mm, tens of ms of work: against a 2-3 ms plan a loaded machine could deliver the answer
  // before the client's 1 ms timer fired (seen once under ctest -j2).
  v1::PlanRequest slow = Prone();
  slow.mutable_recovery()->set_resolution(0.002);
  std::vector<double> ms;
  for (int i = 0; i < 20; ++i) {
    const auto t0 = Clock::now();
    absl::StatusOr<v1::PlanResponse> late = c->Plan(slow, std::chrono::milliseconds(1));
    ms.push_back(MsSince(t0));
    EXPECT_EQ(late.status().code(), absl::StatusCode::kDeadlineExceeded) << late.status();
  }
  std::sort(ms.begin(), ms.end());
  std::cout << "1 ms deadline: DEADLINE_EXCEEDED after " << ms[ms.size() / 2] << " ms median, "
            << ms.back() << " ms max\n";
  EXPECT_LT(ms[ms.size() / 2], 100.0);
  // One planning thread, 24 plans at once with 20 ms to live: those still queued when their
  // deadline passes are answered by the server without planning.
  std::vector<absl::Status> burst = Burst(*d, 24, std::chrono::milliseconds(20));
  int exceeded = 0;
  for (const absl::Status& s : burst) {
    EXPECT_TRUE(s.ok() || s.code() == absl::StatusCode::kDeadlineExceeded) << s;
    exceeded += s.code() == absl::StatusCode::kDeadlineExceeded;
  }
  EXPECT_GT(exceeded, 0);
  // The server's own answers (the client alone would not log anything there).
  for (int i = 0; i < 100 && d->log().find("for a planning thread") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_THAT(d->log(), HasSubstr("the deadline passed while the plan waited"));
  // Still healthy, and the next plan is a normal one.
  EXPECT_TRUE(c->Health().ok());
  const auto t0 = Clock::now();
  absl::StatusOr<v1::PlanResponse> next = c->Plan(Prone());
  ASSERT_TRUE(next.ok()) << next.status();
  EXPECT_TRUE(next->recovery().feasible());
  std::cout << "next plan after the burst: " << MsSince(t0) << " ms\n";
}

// One planning thread and one queue slot: a burst of plans gets RESOURCE_EXHAUSTED for those
// that find the queue full, with a message naming the limit; the others are whole plans.
TEST_F(RecoveryLimitsTest, AFullPlanningQueueIsResourceExhausted) {
  auto d = WithMap({"--plan-threads", "1", "--max-queued-plans", "1"});
  ASSERT_TRUE(Connect(*d)->Plan(Prone()).ok());
  int refused = 0, answered = 0;
  std::string message;
  for (int round = 0; round < 10 && refused == 0; ++round) {
    for (const absl::Status& s : Burst(*d, 16)) {
      if (s.code() == absl::StatusCode::kResourceExhausted) {
        ++refused;
        message = std::string(s.message());
      } else {
        EXPECT_TRUE(s.ok()) << s;
        ++answered;
      }
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(answered, 0);
  EXPECT_THAT(message, HasSubstr("--max-queued-plans"));
  EXPECT_THAT(message, HasSubstr("1 planning thread"));
  std::cout << refused << " refused, " << answered << " answered\n";
  // A batch waits its turn instead: every item is answered.
  std::vector<v1::PlanBatchItem> items(5);
  for (int i = 0; i < 5; ++i) {
    items[i].set_id(std::to_string(i));
    *items[i].mutable_request() = Prone(10.0 + i);
  }
  std::vector<v1::PlanBatchResult> results;
  ASSERT_TRUE(Connect(*d)
                  ->PlanBatch(items, [&](const v1::PlanBatchResult& r) { results.push_back(r); })
                  .ok());
  ASSERT_EQ(results.size(), 5u);
  for (const v1::PlanBatchResult& r : results) EXPECT_TRUE(r.has_plan()) << r.ShortDebugString();
}

// --map-max-mb below what the lattice step could need: refused at once with the estimate, and
// no map record of that name exists; a step that fits still builds.
TEST_F(RecoveryLimitsTest, ATooFineRecoveryMapIsRefusedBeforeAnyRecord) {
  testing::Daemon d(db_, dir_.path().string(), {"--map-max-mb", "64"});
  auto c = Connect(d);
  const auto t0 = Clock::now();
  absl::StatusOr<v1::BuildMapEvent> fine = c->BuildMap(testing::RecoveryBuild("fine", 0.05));
  const double ms = MsSince(t0);
  ASSERT_EQ(fine.status().code(), absl::StatusCode::kResourceExhausted) << fine.status();
  const std::string message(fine.status().message());
  EXPECT_THAT(message, HasSubstr("spec.recovery.lattice_step"));
  EXPECT_THAT(message, HasSubstr("could need up to"));
  EXPECT_THAT(message, HasSubstr("over the 64.0 MiB limit; use a larger lattice step, or start "
                                 "footholdd with a larger --map-max-mb"));
  std::cout << "refused in " << ms << " ms: " << message << "\n";
  EXPECT_LT(ms, 5000.0);
  EXPECT_EQ(c->GetMap("fine").status().code(), absl::StatusCode::kNotFound);
  absl::StatusOr<std::vector<v1::MapRecord>> maps = c->ListMaps();
  ASSERT_TRUE(maps.ok());
  EXPECT_TRUE(maps->empty());
  absl::StatusOr<v1::BuildMapEvent> ok = c->BuildMap(testing::RecoveryBuild("getup", 0.3));
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_EQ(ok->map().state(), v1::MAP_STATE_READY);
}

}  // namespace
}  // namespace foothold
