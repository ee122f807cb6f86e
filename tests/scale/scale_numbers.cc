// The numbers of docs/scale-out.md (not a test): how long a new replica takes to serve its
// first plan from an artifact, and plans/s through 1 and 3 local replicas behind one ipv4:
// target with 8 clients. usage: scale_numbers ARTIFACT.fhm [SECONDS]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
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

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

v1::PlanRequest Query() {
  v1::PlanRequest request;
  request.set_map("getup");
  request.mutable_recovery()->set_start_named("prone");
  (*request.mutable_recovery()->mutable_torque_limits())["elbow"] = 25.0;
  return request;
}

void FirstPlan(const std::string& artifact_bytes) {
  testing::TempDir dir("numbers-first");
  const auto t0 = Clock::now();
  testing::Daemon daemon(dir.File("r.db"), dir.path().string());
  const auto t1 = Clock::now();
  auto client = Client::Connect(daemon.address());
  absl::StatusOr<v1::ImportArtifactResponse> imported = (*client)->ImportArtifact(artifact_bytes);
  const auto t2 = Clock::now();
  absl::StatusOr<v1::PlanResponse> first = (*client)->Plan(Query());
  const auto t3 = Clock::now();
  absl::StatusOr<v1::PlanResponse> second = (*client)->Plan(Query());
  const auto t4 = Clock::now();
  if (!imported.ok() || !first.ok() || !second.ok()) {
    std::fprintf(stderr, "failed: %s\n",
                 (!imported.ok() ? imported.status() : first.status()).ToString().c_str());
    std::exit(1);
  }
  std::printf(
      "new replica: start %.0f ms, import %.0f ms (%zu bytes), first plan %.1f ms, second %.1f ms; "
      "to the first plan %.0f ms\n",
      Ms(t0, t1), Ms(t1, t2), artifact_bytes.size(), Ms(t2, t3), Ms(t3, t4), Ms(t0, t3));
}

void Throughput(const std::string& artifact_bytes, int replicas, int seconds) {
  testing::TempDir dir("numbers-tput");
  std::vector<std::unique_ptr<testing::Daemon>> daemons;
  std::string target = "ipv4:";
  for (int i = 0; i < replicas; ++i) {
    daemons.push_back(std::make_unique<testing::Daemon>(dir.File("r" + std::to_string(i) + ".db"),
                                                        dir.path().string()));
    target += (i ? "," : "") + daemons.back()->address();
    auto c = Client::Connect(daemons.back()->address());
    if (!(*c)->ImportArtifact(artifact_bytes).ok() || !(*c)->Plan(Query()).ok()) std::exit(1);
  }
  std::atomic<bool> stop{false};
  std::vector<std::vector<double>> latencies(8);
  std::atomic<int> failed{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      ClientOptions options;
      options.own_connection = true;
      auto client = Client::Connect(target, options);
      while (!stop) {
        const auto a = Clock::now();
        if (!(*client)->Plan(Query()).ok()) ++failed;
        latencies[t].push_back(Ms(a, Clock::now()));
      }
    });
  }
  std::this_thread::sleep_for(std::chrono::seconds(seconds));
  stop = true;
  for (std::thread& t : threads) t.join();
  std::vector<double> all;
  for (const auto& l : latencies) all.insert(all.end(), l.begin(), l.end());
  std::sort(all.begin(), all.end());
  std::printf("%d replica(s), 8 clients, %d s: %.0f plans/s, p50 %.1f ms, p99 %.1f ms, %d failed\n",
              replicas, seconds, all.size() / static_cast<double>(seconds), all[all.size() / 2],
              all[all.size() * 99 / 100], failed.load());
}

}  // namespace
}  // namespace foothold

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: scale_numbers ARTIFACT.fhm [SECONDS]\n");
    return 2;
  }
  const std::string bytes = foothold::testing::ReadFile(argv[1]);
  const int seconds = argc > 2 ? std::atoi(argv[2]) : 10;
  for (int round = 0; round < 3; ++round) foothold::FirstPlan(bytes);
  for (int round = 0; round < 2; ++round) {
    foothold::Throughput(bytes, 1, seconds);
    foothold::Throughput(bytes, 3, seconds);
  }
  return 0;
}
