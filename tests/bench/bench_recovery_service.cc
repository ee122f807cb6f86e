// Replanning after a motor failure over RPC: a real footholdd on loopback serving a flat
// recovery map (skeleton5, lattice step 0.3), asked for plans from prone under a new
// torque-limit mask (the elbow at a quarter of its limit). Reports the latency of one client's
// Plan RPC (median, p99) and plans/s with 8 concurrent clients, each on its own connection.
//
//   bench_recovery_service [--benchmark_min_time=...]     (map built once, ~2 s, before timing)
#include <benchmark/benchmark.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "foothold/client.h"
#include "testing/process.h"
#include "testing/recovery_requests.h"

namespace foothold {
namespace {

using Clock = std::chrono::steady_clock;

constexpr char kMap[] = "getup";

// The daemon and its map, shared by every benchmark of the run.
struct Service {
  Service() : dir("bench-recovery"), daemon(dir.File("bench.db"), dir.path().string()) {
    auto c = Client::Connect(daemon.address());
    if (!c.ok()) Die("connect", c.status());
    absl::StatusOr<v1::BuildMapEvent> built = (*c)->BuildMap(testing::RecoveryBuild(kMap, 0.3));
    if (!built.ok()) Die("build", built.status());
    std::fprintf(stderr, "map: flat, step 0.3, %d vertices, %d edges, built in %.2f s\n",
                 built->map().recovery_stats().num_vertices(),
                 built->map().recovery_stats().num_edges(), built->map().build_seconds());
  }
  [[noreturn]] static void Die(const char* what, const absl::Status& s) {
    std::fprintf(stderr, "bench_recovery_service: %s failed: %s\n", what, s.ToString().c_str());
    std::exit(1);
  }
  testing::TempDir dir;
  testing::Daemon daemon;
};

Service& TheService() {
  static Service service;  // destroyed at exit: the daemon is killed, its directory removed
  return service;
}

std::unique_ptr<Client> Connect() {
  ClientOptions o;
  o.own_connection = true;
  o.timeout = std::chrono::seconds(60);
  auto c = Client::Connect(TheService().daemon.address(), o);
  if (!c.ok()) Service::Die("connect", c.status());
  return *std::move(c);
}

v1::PlanRequest Replan(double elbow) { return testing::ProneReplan(kMap, elbow); }

// One call; its latency in ms, or a benchmark error.
bool TimedPlan(Client& c, const v1::PlanRequest& request, std::vector<double>* ms,
               std::atomic<int>* infeasible) {
  const auto t0 = Clock::now();
  absl::StatusOr<v1::PlanResponse> plan = c.Plan(request);
  ms->push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  if (!plan.ok()) return false;
  if (!plan->recovery().feasible()) infeasible->fetch_add(1);
  return true;
}

void Percentiles(benchmark::State& state, std::vector<double> ms) {
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  state.counters["p50_ms"] = ms[ms.size() / 2];
  state.counters["p99_ms"] = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
  state.counters["max_ms"] = ms.back();
}

// One client, one weak motor: each call is a fresh mask on the stored map. `elbow` gives the
// mask of call i: the quarter limit (a summarised cap, decided without an LP), or a sweep over
// 3..99 Nm (masks off the caps may need exact LP checks).
template <typename Elbow>
void BM_ReplanAfterMotorFailure(benchmark::State& state, Elbow elbow) {
  std::unique_ptr<Client> c = Connect();
  std::atomic<int> infeasible{0};
  std::vector<double> ms;
  (void)c->Plan(Replan(25.0));  // connect outside the clock
  int i = 0;
  for (auto _ : state) {
    if (!TimedPlan(*c, Replan(elbow(i++)), &ms, &infeasible)) {
      state.SkipWithError("Plan RPC failed");
      return;
    }
  }
  if (infeasible.load() > 0) state.SkipWithError("plans were infeasible");
  Percentiles(state, ms);
  state.SetItemsProcessed(static_cast<std::int64_t>(ms.size()));
}
BENCHMARK_CAPTURE(BM_ReplanAfterMotorFailure, elbow_quarter, [](int) { return 25.0; })
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ReplanAfterMotorFailure, elbow_sweep, [](int i) { return 11.0 + i % 89; })
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Eight clients replanning at once (masks spread over 11..99 Nm on the elbow: the weakest that
// plans with the map's 0.02 m stability margin is 10.9 Nm). One iteration is
// a round of `per_client` calls on every client; items/s is plans/s.
void BM_Replan8Clients(benchmark::State& state) {
  constexpr int kClients = 8;
  const int per_client = static_cast<int>(state.range(0));
  std::vector<std::unique_ptr<Client>> clients;
  for (int k = 0; k < kClients; ++k) {
    clients.push_back(Connect());
    (void)clients.back()->Plan(Replan(25.0));
  }
  std::vector<double> all;
  std::atomic<int> failed{0}, infeasible{0};
  for (auto _ : state) {
    std::vector<std::vector<double>> ms(kClients);
    std::vector<std::thread> threads;
    for (int k = 0; k < kClients; ++k) {
      threads.emplace_back([&, k] {
        for (int i = 0; i < per_client; ++i) {
          const double elbow = 11.0 + (k * per_client + i) % 89;
          if (!TimedPlan(*clients[k], Replan(elbow), &ms[k], &infeasible)) failed.fetch_add(1);
        }
      });
    }
    for (std::thread& t : threads) t.join();
    for (const auto& v : ms) all.insert(all.end(), v.begin(), v.end());
  }
  if (failed.load() > 0) state.SkipWithError("Plan RPCs failed");
  if (infeasible.load() > 0) state.SkipWithError("plans were infeasible");
  Percentiles(state, all);
  state.SetItemsProcessed(static_cast<std::int64_t>(all.size()));
}
BENCHMARK(BM_Replan8Clients)->Arg(25)->Unit(benchmark::kMillisecond)->UseRealTime();

// What replanning does to everything else: Health RPCs (no work at all) while 8 clients
// replan. Inline plans hold gRPC's callback threads, so a health check waits behind them.
void BM_HealthWhile8ClientsReplan(benchmark::State& state) {
  constexpr int kClients = 8;
  std::vector<std::unique_ptr<Client>> clients;
  for (int k = 0; k < kClients; ++k) clients.push_back(Connect());
  std::unique_ptr<Client> probe = Connect();
  (void)probe->Health();
  std::atomic<bool> stop{false};
  std::atomic<int> failed{0};
  std::vector<std::thread> threads;
  for (int k = 0; k < kClients; ++k) {
    threads.emplace_back([&, k] {
      for (int i = 0; !stop.load(); ++i) {
        absl::StatusOr<v1::PlanResponse> p = clients[k]->Plan(Replan(11.0 + (k * 13 + i) % 89));
        // A refusal under saturation (RESOURCE_EXHAUSTED) is an answer: back off a little.
        if (!p.ok()) {
          if (p.status().code() != absl::StatusCode::kResourceExhausted) failed.fetch_add(1);
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      }
    });
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::vector<double> ms;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const absl::Status h = probe->Health();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!h.ok()) failed.fetch_add(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  stop = true;
  for (std::thread& t : threads) t.join();
  if (failed.load() > 0) state.SkipWithError("RPCs failed");
  Percentiles(state, ms);
}
BENCHMARK(BM_HealthWhile8ClientsReplan)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace foothold
