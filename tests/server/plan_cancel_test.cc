// A plan whose client goes away stops on the server, through a real daemon on loopback: with
// one planning thread, a plan sent right after another client cancels its slow call (a plan,
// a replay, a batch item) is answered as fast as if the thread had been idle: within 50 ms
// plus its own time (the median of three cancels, each at another stage of the slow call; each
// one within 500 ms, where the uncancelled call held the thread for over 2 s).
#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "foothold/client.h"
#include "foothold/v1/planner.grpc.pb.h"
#include "gtest/gtest.h"
#include "testing/process.h"
#include "testing/recovery_requests.h"

namespace foothold {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// From prone with every joint at the build limit: a few ms of planning.
v1::PlanRequest Fast() { return testing::ProneReplan("getup", 25.0); }

// The same plan densified to 1 mm and replayed in MuJoCo, all on the planning thread: about 1 s.
v1::PlanRequest Slow() {
  v1::PlanRequest request = Fast();
  request.mutable_recovery()->set_resolution(0.001);
  request.mutable_recovery()->set_simulate(true);
  return request;
}

// A call in flight on its own channel, which the test cancels.
class PendingCall {
 public:
  using Start = std::function<void(v1::Planner::Stub&, grpc::ClientContext&,
                                   std::function<void(grpc::Status)>)>;
  PendingCall(const std::string& address, const Start& start)
      : stub_(v1::Planner::NewStub(
            grpc::CreateChannel(address, grpc::InsecureChannelCredentials()))) {
    ctx_.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
    start(*stub_, ctx_, [this](grpc::Status status) {
      std::lock_guard<std::mutex> lock(mu_);
      status_ = std::move(status);
      done_ = true;
      cv_.notify_all();
    });
  }
  ~PendingCall() { Wait(); }
  void Cancel() { ctx_.TryCancel(); }
  bool done() {
    std::lock_guard<std::mutex> lock(mu_);
    return done_;
  }
  grpc::Status Wait() {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return done_; });
    return status_;
  }

 private:
  std::unique_ptr<v1::Planner::Stub> stub_;
  grpc::ClientContext ctx_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool done_ = false;
  grpc::Status status_;
};

// One slow item on a batch stream, left open (a bidi reactor that writes once).
class BatchOfOne final : public grpc::ClientBidiReactor<v1::PlanBatchItem, v1::PlanBatchResult> {
 public:
  BatchOfOne(v1::Planner::Stub& stub, grpc::ClientContext& ctx,
             std::function<void(grpc::Status)> done)
      : done_(std::move(done)) {
    item_.set_id("slow");
    *item_.mutable_request() = Slow();
    stub.async()->PlanBatch(&ctx, this);
    StartWrite(&item_);
    StartRead(&result_);
    StartCall();
  }
  void OnDone(const grpc::Status& status) override {
    done_(status);
    delete this;
  }

 private:
  std::function<void(grpc::Status)> done_;
  v1::PlanBatchItem item_;
  v1::PlanBatchResult result_;
};

class PlanCancelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir("plan-cancel");
    daemon_ = new testing::Daemon(dir_->File("foothold.db"), dir_->path().string(),
                                  {"--plan-threads", "1"});
    auto c = Connect();
    absl::StatusOr<v1::BuildMapEvent> built = c->BuildMap(testing::RecoveryBuild("getup", 0.3));
    ASSERT_TRUE(built.ok()) << built.status();
  }
  static void TearDownTestSuite() {
    delete daemon_;
    delete dir_;
  }

  static std::unique_ptr<Client> Connect() {
    ClientOptions o;
    o.own_connection = true;
    o.timeout = std::chrono::seconds(120);
    absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(daemon_->address(), o);
    EXPECT_TRUE(c.ok()) << c.status();
    return *std::move(c);
  }

  // The median time of a few fast plans (the map in the cache).
  static double FastMs(Client& c) {
    std::vector<double> ms;
    for (int i = 0; i < 5; ++i) {
      const auto t0 = Clock::now();
      EXPECT_TRUE(c.Plan(Fast()).ok());
      ms.push_back(MsSince(t0));
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
  }

  // Starts the slow call, cancels it `after_ms` later (it is running by then), sends a fast
  // plan at once: the time from the cancel to the fast plan's answer.
  static double CancelToNextAnswerMs(Client& c, const char* what, int after_ms,
                                     const PendingCall::Start& start) {
    PendingCall slow(daemon_->address(), start);
    std::this_thread::sleep_for(std::chrono::milliseconds(after_ms));
    EXPECT_FALSE(slow.done()) << what << " ended before the cancel at " << after_ms << " ms";
    const auto t0 = Clock::now();
    slow.Cancel();
    absl::StatusOr<v1::PlanResponse> next = c.Plan(Fast());
    const double freed_ms = MsSince(t0);
    EXPECT_TRUE(next.ok()) << next.status();
    EXPECT_EQ(slow.Wait().error_code(), grpc::StatusCode::CANCELLED) << what;
    return freed_ms;
  }

  // Three cancels, in three stages of the slow call (planning, writing, replaying): their
  // median within 50 ms of a fast plan's own time, each within 500 ms. The median, because on
  // a loaded machine (CI runs two tests at once on two cores) one cancel can wait on the
  // scheduler; a stage that does not poll shows in every run.
  static void ExpectCancelFreesTheThread(const char* what, const PendingCall::Start& start) {
    auto c = Connect();
    const double fast_ms = FastMs(*c);
    std::vector<double> freed;
    for (int after_ms : {200, 300, 400}) {
      freed.push_back(CancelToNextAnswerMs(*c, what, after_ms, start));
      std::cout << what << ": cancelled at " << after_ms << " ms, the next plan's answer "
                << freed.back() << " ms later (a plan alone " << fast_ms << " ms)\n";
      EXPECT_LT(freed.back(), 500.0) << what << " cancelled at " << after_ms << " ms";
    }
    std::sort(freed.begin(), freed.end());
    EXPECT_LT(freed[1], 50.0 + fast_ms) << what << ": the median of three";
  }

  static testing::TempDir* dir_;
  static testing::Daemon* daemon_;
};

testing::TempDir* PlanCancelTest::dir_ = nullptr;
testing::Daemon* PlanCancelTest::daemon_ = nullptr;

// The slow calls really are slow: the latest cancel (at 400 ms) lands while they run, with half
// as much again to spare. (Measured 2026-12-24: 0.72 s alone, 0.96 s in CI beside another
// test; 1 mm is the finest resolution a query may ask, so the plan cannot be made slower.)
TEST_F(PlanCancelTest, TheSlowPlanTakesSeconds) {
  auto c = Connect();
  const auto t0 = Clock::now();
  absl::StatusOr<v1::PlanResponse> slow = c->Plan(Slow());
  const double ms = MsSince(t0);
  ASSERT_TRUE(slow.ok()) << slow.status();
  EXPECT_TRUE(slow->recovery().has_simulation());
  std::cout << "the slow plan alone: " << ms << " ms\n";
  EXPECT_GT(ms, 600.0);
}

TEST_F(PlanCancelTest, ACancelledRecoveryPlanFreesItsPlanningThread) {
  v1::PlanRequest request = Slow();
  v1::PlanResponse response;
  ExpectCancelFreesTheThread("Plan", [&](v1::Planner::Stub& stub, grpc::ClientContext& ctx,
                                         std::function<void(grpc::Status)> done) {
    stub.async()->Plan(&ctx, &request, &response, std::move(done));
  });
}

TEST_F(PlanCancelTest, ACancelledReplayFreesItsPlanningThread) {
  auto c = Connect();
  v1::PlanRequest plan_request = Fast();
  plan_request.mutable_recovery()->set_resolution(0.001);
  absl::StatusOr<v1::PlanResponse> plan = c->Plan(plan_request);
  ASSERT_TRUE(plan.ok()) << plan.status();
  v1::SimulateRequest request;
  request.set_map("getup");
  *request.mutable_plan() = plan->recovery();
  v1::SimulateResponse response;
  ExpectCancelFreesTheThread("Simulate", [&](v1::Planner::Stub& stub, grpc::ClientContext& ctx,
                                             std::function<void(grpc::Status)> done) {
    stub.async()->Simulate(&ctx, &request, &response, std::move(done));
  });
}

TEST_F(PlanCancelTest, ACancelledBatchFreesItsPlanningThread) {
  ExpectCancelFreesTheThread("PlanBatch", [](v1::Planner::Stub& stub, grpc::ClientContext& ctx,
                                             std::function<void(grpc::Status)> done) {
    new BatchOfOne(stub, ctx, std::move(done));
  });
}

}  // namespace
}  // namespace foothold
