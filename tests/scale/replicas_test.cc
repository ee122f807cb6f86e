// Three footholdd replicas on loopback serving one imported artifact behind one `ipv4:`
// target: 8 clients plan for 20 s (FOOTHOLD_REPLICA_SECONDS to change) while one replica is
// SIGKILLed and another restarted. Every plan must succeed (UNAVAILABLE is retried, and lands
// on a live replica), every answer must equal the single-daemon answer, and each replica's
// own metrics must show that it served.
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "foothold/client.h"
#include "scrape.h"
#include "testing/process.h"

namespace foothold {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using testing::Scrape;

const char kPlanned[] = "foothold_plans_total{kind=\"recovery\",outcome=\"planned\"}";

struct Replica {
  std::string db;
  int port = 0;
  std::string metrics;
  std::unique_ptr<testing::Daemon> daemon;

  void Start(const std::string& dir) {
    daemon = std::make_unique<testing::Daemon>(
        db, dir,
        std::vector<std::string>{"--listen", "127.0.0.1:" + std::to_string(port),
                                 "--metrics-listen", metrics, "--max-connection-age-seconds", "3",
                                 "--grace-seconds", "2"});
  }
  double Served() const { return testing::Sample(Scrape(metrics), kPlanned); }
};

v1::PlanRequest Query() {
  v1::PlanRequest request;
  request.set_map("getup");
  request.mutable_recovery()->set_start_named("prone");
  (*request.mutable_recovery()->mutable_torque_limits())["elbow"] = 25.0;
  return request;
}

int Seconds() {
  const char* env = std::getenv("FOOTHOLD_REPLICA_SECONDS");
  return env != nullptr ? std::max(6, std::atoi(env)) : 20;
}

TEST(Replicas, KillAndRestartUnderLoadLoseNoPlan) {
  testing::TempDir dir("replicas");
  std::vector<Replica> replicas(3);
  std::string target = "ipv4:";
  for (std::size_t i = 0; i < replicas.size(); ++i) {
    replicas[i].db = dir.File("replica" + std::to_string(i) + ".db");
    replicas[i].port = testing::FreePort();
    replicas[i].metrics = "127.0.0.1:" + std::to_string(testing::FreePort());
    target += (i ? "," : "") + std::string("127.0.0.1:") + std::to_string(replicas[i].port);
    replicas[i].Start(dir.path().string());
  }
  // Replica 0 builds the map; the others import its artifact.
  auto first = Client::Connect(replicas[0].daemon->address());
  ASSERT_TRUE(first.ok());
  v1::BuildMapRequest build;
  build.set_name("getup");
  build.set_surface("flat");
  build.mutable_spec()->mutable_recovery()->set_robot("skeleton5");
  build.mutable_spec()->mutable_recovery()->set_lattice_step(0.4);
  absl::StatusOr<v1::BuildMapEvent> built = (*first)->BuildMap(build, {}, std::chrono::minutes(10));
  ASSERT_TRUE(built.ok()) << built.status();
  absl::StatusOr<Client::Artifact> artifact = (*first)->ExportArtifact("getup");
  ASSERT_TRUE(artifact.ok()) << artifact.status();
  for (std::size_t i = 1; i < replicas.size(); ++i) {
    auto c = Client::Connect(replicas[i].daemon->address());
    ASSERT_TRUE(c.ok());
    ASSERT_TRUE((*c)->ImportArtifact(artifact->bytes).ok());
  }
  absl::StatusOr<v1::PlanResponse> reference = (*first)->Plan(Query());
  ASSERT_TRUE(reference.ok()) << reference.status();
  ASSERT_TRUE(reference->recovery().feasible());

  std::atomic<bool> stop{false};
  std::atomic<int> ok{0}, failed{0}, different{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < 8; ++c) {
    clients.emplace_back([&, c] {
      ClientOptions options;
      options.own_connection = true;
      options.max_attempts = 6;
      auto client = Client::Connect(target, options);
      if (!client.ok()) {
        failed += 1;
        return;
      }
      while (!stop) {
        absl::StatusOr<v1::PlanResponse> plan = (*client)->Plan(Query());
        if (!plan.ok()) {
          if (failed++ < 5) ADD_FAILURE() << "client " << c << ": " << plan.status();
          continue;
        }
        ++ok;
        if (!google::protobuf::util::MessageDifferencer::Equals(*plan, *reference)) ++different;
      }
    });
  }
  const int total = Seconds();
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_until(t0 + seconds(total) / 5);
  const double killed_served = replicas[2].Served();
  replicas[2].daemon->Kill();
  std::this_thread::sleep_until(t0 + seconds(total) * 2 / 5);
  EXPECT_EQ(replicas[1].daemon->Stop(15), 0);
  replicas[1].Start(dir.path().string());
  std::this_thread::sleep_until(t0 + seconds(total));
  const double served0 = replicas[0].Served(), served1 = replicas[1].Served();
  stop = true;
  for (std::thread& t : clients) t.join();

  EXPECT_EQ(failed.load(), 0);
  EXPECT_EQ(different.load(), 0);
  EXPECT_GT(ok.load(), 100);
  // Every replica served: the killed one before it died, the restarted one after its restart.
  EXPECT_GT(killed_served, 0);
  EXPECT_GT(served0, 0);
  EXPECT_GT(served1, 0);
  std::printf(
      "plans: %d in %d s (%.0f/s); replica 0 served %.0f, replica 1 (since its restart) "
      "%.0f, replica 2 (before SIGKILL at %d s) %.0f\n",
      ok.load(), total, ok.load() / static_cast<double>(total), served0, served1, total / 5,
      killed_served);
}

}  // namespace
}  // namespace foothold
