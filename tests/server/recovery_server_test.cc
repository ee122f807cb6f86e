// Robots and recovery maps through the client library against a real footholdd: the registry's
// robot RPCs, start-up with the deploy directory, and masked replans over RPC (their latency
// is printed: the replan-after-failure number).
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "foothold/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "testing/process.h"
#include "testing/recovery_requests.h"

namespace foothold {
namespace {

using testing::Daemon;
using ::testing::HasSubstr;
using testing::TempDir;

std::string DeployFile(const std::string& name) {
  return testing::ReadFile(std::string(FOOTHOLD_DEPLOY_DIR) + "/" + name);
}

class RecoveryServerTest : public ::testing::Test {
 protected:
  RecoveryServerTest() : dir_("recovery-server"), db_(dir_.File("foothold.db")) {}
  std::unique_ptr<Client> Connect(const Daemon& d, ClientOptions options = {}) {
    absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(d.address(), options);
    EXPECT_TRUE(c.ok()) << c.status();
    return *std::move(c);
  }
  TempDir dir_;
  std::string db_;
};

TEST_F(RecoveryServerTest, RobotRegistry) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  absl::StatusOr<v1::Robot> robot = c->GetRobot("skeleton5");
  ASSERT_TRUE(robot.ok()) << robot.status();
  EXPECT_EQ(robot->joints_size(), 4);
  EXPECT_EQ(robot->contacts_size(), 7);
  EXPECT_EQ(robot->torque_limits(3), 100.0);
  EXPECT_THAT(robot->urdf(), HasSubstr("skeleton5"));
  EXPECT_EQ(c->GetRobot("nope").status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(c->GetRobot("../x").status().code(), absl::StatusCode::kInvalidArgument);
  absl::StatusOr<v1::AddRobotResponse> empty = c->AddRobot("", "{}");
  EXPECT_EQ(empty.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(empty.status().message()), HasSubstr("urdf"));
  absl::StatusOr<v1::AddRobotResponse> bad_json =
      c->AddRobot(DeployFile("robots/skeleton5.urdf"), "{not json");
  EXPECT_EQ(bad_json.status().code(), absl::StatusCode::kInvalidArgument);
  // The sidecar is stored canonically: whitespace does not make another robot.
  absl::StatusOr<v1::AddRobotResponse> spaced = c->AddRobot(
      DeployFile("robots/skeleton5.urdf"), "\n\n" + DeployFile("robots/skeleton5.contacts.json"));
  ASSERT_TRUE(spaced.ok()) << spaced.status();
  EXPECT_FALSE(spaced->created());
  EXPECT_EQ(spaced->robot().content_hash(), robot->content_hash());
  absl::StatusOr<std::vector<v1::Robot>> list = c->ListRobots();
  ASSERT_TRUE(list.ok());
  ASSERT_EQ(list->size(), 3u);
  EXPECT_EQ((*list)[0].name(), "ankle6");  // a robot with an ankle
  EXPECT_EQ((*list)[1].name(), "skeleton5");
  EXPECT_EQ((*list)[2].name(), "skeleton5-deep-knee");  // the supine experiments' robot
  EXPECT_NE((*list)[2].content_hash(), robot->content_hash());
}

TEST_F(RecoveryServerTest, AddRobotNeedsTheToken) {
  testing::WriteFile(dir_.File("token"), "s3cret\n");
  Daemon d(db_, dir_.path().string(), {"--token-file", dir_.File("token")});
  auto c = Connect(d);
  absl::StatusOr<v1::AddRobotResponse> refused = c->AddRobot(
      DeployFile("robots/skeleton5.urdf"), DeployFile("robots/skeleton5.contacts.json"));
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kUnauthenticated) << refused.status();
  ClientOptions right;
  right.token = "s3cret";
  EXPECT_TRUE(Connect(d, right)
                  ->AddRobot(DeployFile("robots/skeleton5.urdf"),
                             DeployFile("robots/skeleton5.contacts.json"))
                  .ok());
}

TEST_F(RecoveryServerTest, AnExplicitDeployDirMustHoldTheDefaults) {
  testing::RunResult r = testing::Run({FOOTHOLDD_PATH, "--db", db_, "--listen", "127.0.0.1:0",
                                       "--deploy-dir", dir_.File("nowhere")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("--deploy-dir"));
  EXPECT_THAT(r.err, HasSubstr("skeleton5.urdf"));
}

// A motor weakens, the operator asks again: the same map, a new mask, one RPC each.
TEST_F(RecoveryServerTest, MaskedReplansOverRpc) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  v1::BuildMapRequest build;
  build.set_name("getup");
  build.set_surface("flat");
  build.mutable_spec()->mutable_recovery()->set_robot("skeleton5");
  absl::StatusOr<v1::BuildMapEvent> built = c->BuildMap(build);
  ASSERT_TRUE(built.ok()) << built.status();
  ASSERT_EQ(built->map().state(), v1::MAP_STATE_READY);
  EXPECT_GT(built->map().recovery_stats().num_vertices(), 0);

  std::vector<double> ms;
  int feasible = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    v1::PlanRequest request;
    request.set_map("getup");
    request.mutable_recovery()->set_start_named("prone");
    // From 11 Nm: with the 0.02 m margin the weakest elbow that plans on this map is 10.9 Nm.
    const double elbow = 11.0 + 89.0 * (i % 50) / 49.0;
    (*request.mutable_recovery()->mutable_torque_limits())["elbow"] = elbow;
    const auto t0 = std::chrono::steady_clock::now();
    absl::StatusOr<v1::PlanResponse> plan = c->Plan(request);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ASSERT_TRUE(plan.ok()) << plan.status();
    ASSERT_TRUE(plan->has_recovery());
    if (plan->recovery().feasible()) {
      ++feasible;
      for (const v1::RecoveryWaypoint& w : plan->recovery().waypoints()) {
        ASSERT_LE(std::abs(w.tau().at("elbow")), elbow * (1 + 1e-9) + 1e-9);
      }
    }
  }
  EXPECT_EQ(feasible, n);
  // Too weak an elbow: an answer that says why, as an enum for programs and a sentence for
  // people; the deprecated word stays filled for older clients.
  v1::PlanRequest weak;
  weak.set_map("getup");
  weak.mutable_recovery()->set_start_named("prone");
  (*weak.mutable_recovery()->mutable_torque_limits())["elbow"] = 0.5;
  absl::StatusOr<v1::PlanResponse> too_weak = c->Plan(weak);
  ASSERT_TRUE(too_weak.ok()) << too_weak.status();
  EXPECT_FALSE(too_weak->recovery().feasible());
  EXPECT_NE(too_weak->recovery().failure_kind(), v1::RECOVERY_FAILURE_NONE);
  EXPECT_FALSE(too_weak->recovery().reason().empty());
  const std::map<v1::RecoveryFailure, std::string> words = {
      {v1::RECOVERY_FAILURE_START, "start"},
      {v1::RECOVERY_FAILURE_GOAL, "goal"},
      {v1::RECOVERY_FAILURE_NO_PATH, "no path"}};
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  EXPECT_EQ(too_weak->recovery().failure(), words.at(too_weak->recovery().failure_kind()));
#pragma GCC diagnostic pop
  std::sort(ms.begin(), ms.end());
  const double median = ms[n / 2], p99 = ms[(n * 99) / 100];
  std::cout << "masked replan over RPC (prone, elbow 11..100 Nm, " << n << " plans): median "
            << median << " ms, p99 " << p99 << " ms\n";
  EXPECT_LT(p99, 2000.0);

  // Eight clients replanning at once (each its own connection).
  const int clients = 8, each = 25;
  std::vector<std::thread> threads;
  std::atomic<int> ok{0};
  std::mutex failures_mu;
  std::vector<std::string> failures;  // what went wrong, so a failure explains itself
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < clients; ++k) {
    threads.emplace_back([&, k] {
      ClientOptions own;
      own.own_connection = true;
      // Correctness, not latency, is asserted here: on a loaded CI machine (ctest -j2 beside
      // other heavy tests) a call may wait well past the default 10 s in the queue.
      own.timeout = std::chrono::seconds(120);
      absl::StatusOr<std::unique_ptr<Client>> client = Client::Connect(d.address(), own);
      if (!client.ok()) {
        std::lock_guard<std::mutex> lock(failures_mu);
        failures.push_back(client.status().ToString());
        return;
      }
      for (int i = 0; i < each; ++i) {
        v1::PlanRequest request;
        request.set_map("getup");
        request.mutable_recovery()->set_start_named("prone");
        (*request.mutable_recovery()->mutable_torque_limits())["elbow"] =
            11.0 + (k * each + i) % 89;
        absl::StatusOr<v1::PlanResponse> plan = (*client)->Plan(request);
        if (plan.ok() && plan->recovery().feasible()) {
          ++ok;
        } else {
          std::lock_guard<std::mutex> lock(failures_mu);
          failures.push_back(plan.ok() ? plan->recovery().reason() : plan.status().ToString());
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(ok.load(), clients * each)
      << "first failure: " << (failures.empty() ? "" : failures[0]);
  std::cout << "8 clients: " << clients * each / seconds << " recovery plans/s\n";

  // A deadline already passed is DEADLINE_EXCEEDED, not a plan.
  v1::PlanRequest late;
  late.set_map("getup");
  late.mutable_recovery()->set_start_named("prone");
  EXPECT_EQ(c->Plan(late, std::chrono::milliseconds(-1)).status().code(),
            absl::StatusCode::kDeadlineExceeded);
  // Replays over RPC: the Plan RPC's `simulate`, and the Simulate RPC on the plan it gave.
  v1::PlanRequest simulated;
  simulated.set_map("getup");
  simulated.mutable_recovery()->set_start_named("prone");
  simulated.mutable_recovery()->set_simulate(true);
  absl::StatusOr<v1::PlanResponse> with_replay = c->Plan(simulated, std::chrono::seconds(120));
  ASSERT_TRUE(with_replay.ok()) << with_replay.status();
  ASSERT_TRUE(with_replay->recovery().has_simulation());
  const v1::Simulation& replay = with_replay->recovery().simulation();
  EXPECT_TRUE(replay.stays_standing()) << replay.summary();
  EXPECT_EQ(replay.waypoint_times_size(), with_replay->recovery().waypoints_size());
  v1::RecoveryPlan plan = with_replay->recovery();
  plan.clear_simulation();
  absl::StatusOr<v1::Simulation> again = c->Simulate("getup", plan, std::chrono::seconds(120));
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(again->summary().substr(0, 40), replay.summary().substr(0, 40));
  EXPECT_NEAR(again->worst().distance(), replay.worst().distance(), 1e-12);
  // A deadline shorter than the replay ends it with DEADLINE_EXCEEDED; the server goes on serving.
  EXPECT_EQ(c->Simulate("getup", plan, std::chrono::milliseconds(50)).status().code(),
            absl::StatusCode::kDeadlineExceeded);
  v1::RecoveryPlan bad = plan;
  bad.mutable_waypoints(2)->set_state("heel+wing");
  absl::StatusOr<v1::Simulation> refused = c->Simulate("getup", bad);
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(refused.status().message()), HasSubstr("plan.waypoints[2].state"));
  bad = plan;
  bad.set_upright_tolerance_deg(120);
  refused = c->Simulate("getup", bad);
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(refused.status().message()), HasSubstr("upright_tolerance_deg"));
  EXPECT_EQ(c->Simulate("nosuch", plan).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(c->Simulate("getup", v1::RecoveryPlan()).status().code(),
            absl::StatusCode::kInvalidArgument);

  // A kstep query on a recovery map names the kind.
  v1::PlanRequest wrong;
  wrong.set_map("getup");
  wrong.mutable_kstep()->mutable_start()->set_x(1);
  absl::StatusOr<v1::PlanResponse> w = c->Plan(wrong);
  EXPECT_EQ(w.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(w.status().message()), HasSubstr("recovery"));
}

// The build streams its progress, and a restarted daemon loads the stored map well under a
// second.
TEST_F(RecoveryServerTest, BuildStreamsProgressAndReloadsQuickly) {
  {
    Daemon d(db_, dir_.path().string());
    auto c = Connect(d);
    std::vector<double> progress;
    absl::StatusOr<v1::BuildMapEvent> built =
        c->BuildMap(testing::RecoveryBuild("getup", 0.3),
                    [&](const v1::BuildMapEvent& e) { progress.push_back(e.map().progress()); });
    ASSERT_TRUE(built.ok()) << built.status();
    EXPECT_TRUE(
        std::any_of(progress.begin(), progress.end(), [](double p) { return p > 0 && p < 1; }))
        << progress.size() << " events";
    EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
    ASSERT_EQ(d.Stop(SIGTERM), 0);
  }
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  v1::PlanRequest request;
  request.set_map("getup");
  request.mutable_recovery()->set_start_named("prone");
  const auto t0 = std::chrono::steady_clock::now();
  absl::StatusOr<v1::PlanResponse> plan = c->Plan(request);
  const double first_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_TRUE(plan->recovery().feasible());
  std::cout << "first plan after a restart (load from the store + plan): " << first_ms << " ms\n";
  EXPECT_LT(first_ms, 1000.0);
  EXPECT_THAT(d.log(), HasSubstr("loaded from the store"));
}

// CancelBuild stops a recovery build (core's cancel flag) and records it cancelled.
TEST_F(RecoveryServerTest, CancelStopsARecoveryBuild) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  absl::StatusOr<v1::BuildMapEvent> started = c->StartBuild(testing::RecoveryBuild("fine", 0.1));
  ASSERT_TRUE(started.ok()) << started.status();
  // Under way (not merely queued), so that the build itself has to stop.
  for (int i = 0; i < 3000; ++i) {
    absl::StatusOr<v1::MapRecord> r = c->GetMap("fine");
    ASSERT_TRUE(r.ok()) << r.status();
    if (r->state() == v1::MAP_STATE_BUILDING && r->progress() > 0) break;
    ASSERT_NE(r->state(), v1::MAP_STATE_READY) << "built before it could be cancelled";
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  absl::StatusOr<v1::MapRecord> cancel = c->CancelBuild("fine");
  ASSERT_TRUE(cancel.ok()) << cancel.status();
  const auto t0 = std::chrono::steady_clock::now();
  v1::MapRecord last;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    absl::StatusOr<v1::MapRecord> r = c->GetMap("fine");
    ASSERT_TRUE(r.ok()) << r.status();
    last = *r;
    if (last.state() == v1::MAP_STATE_CANCELLED) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(last.state(), v1::MAP_STATE_CANCELLED) << last.ShortDebugString();
  std::cout << "recovery build cancelled after "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s\n";
  v1::PlanRequest request;
  request.set_map("fine");
  request.mutable_recovery()->set_start_named("prone");
  EXPECT_EQ(c->Plan(request).status().code(), absl::StatusCode::kFailedPrecondition);
}

}  // namespace
}  // namespace foothold
