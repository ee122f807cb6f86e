// Load benchmark of footholdd's plan RPC on loopback: throughput and p50/p99 latency with 1, 8
// and 64 concurrent clients (each its own connection, blocking unary calls back to back), plus
// the time a restarted daemon takes to serve its first plan (map loaded from SQLite).
//
//   bench_service [--seconds S] [--clients 1,8,64] [--ds 0.25]
//
// Not a Google Benchmark binary: latency percentiles across threads need one merged sample.
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "foothold/client.h"
#include "testing/process.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Result {
  int clients = 0;
  double seconds = 0;
  std::size_t calls = 0, errors = 0;
  double p50_us = 0, p99_us = 0, max_us = 0;
};

std::vector<std::pair<foothold::Point2, foothold::Point2>> Queries() {
  std::vector<std::pair<foothold::Point2, foothold::Point2>> q;
  for (double x = 0.5; x < 10; x += 1.0) {
    for (double y : {0.5, 4.5}) {
      for (double a = 0.1; a < 6.2; a += 0.7) q.push_back({{x, y}, {std::cos(a), std::sin(a)}});
    }
  }
  return q;
}

Result Run(const std::string& address, const std::string& map, int clients, double seconds) {
  std::vector<std::vector<double>> latencies(static_cast<std::size_t>(clients));
  std::atomic<std::size_t> errors{0};
  std::atomic<bool> go{false}, stop{false};
  std::vector<std::thread> threads;
  const auto queries = Queries();
  for (int i = 0; i < clients; ++i) {
    threads.emplace_back([&, i] {
      foothold::ClientOptions o;
      o.own_connection = true;
      auto c = *foothold::Client::Connect(address, o);
      (void)c->PlanKStep(map, queries[0].first, queries[0].second);  // connect outside the clock
      std::vector<double>& mine = latencies[static_cast<std::size_t>(i)];
      mine.reserve(1 << 16);
      while (!go.load()) std::this_thread::yield();
      for (std::size_t n = static_cast<std::size_t>(i) * 7; !stop.load(); ++n) {
        const auto& [start, dir] = queries[n % queries.size()];
        const auto t0 = Clock::now();
        absl::StatusOr<foothold::v1::KStepPlan> p = c->PlanKStep(map, start, dir);
        mine.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        if (!p.ok()) errors.fetch_add(1);
      }
    });
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let every client connect
  const auto t0 = Clock::now();
  go = true;
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  stop = true;
  for (std::thread& t : threads) t.join();
  Result r;
  r.clients = clients;
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::vector<double> all;
  for (auto& v : latencies) all.insert(all.end(), v.begin(), v.end());
  std::sort(all.begin(), all.end());
  r.calls = all.size();
  r.errors = errors.load();
  if (!all.empty()) {
    r.p50_us = all[all.size() / 2];
    r.p99_us = all[std::min(all.size() - 1, all.size() * 99 / 100)];
    r.max_us = all.back();
  }
  return r;
}

std::vector<int> ParseClients(const std::string& s) {
  std::vector<int> out;
  std::size_t start = 0;
  while (start < s.size()) {
    const auto comma = s.find(',', start);
    out.push_back(std::atoi(s.substr(start, comma - start).c_str()));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 3.0, ds = 0.25;
  std::string clients_arg = "1,8,64";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--seconds")
      seconds = std::atof(argv[i + 1]);
    else if (flag == "--clients")
      clients_arg = argv[i + 1];
    else if (flag == "--ds")
      ds = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: bench_service [--seconds S] [--clients 1,8,64] [--ds DS]\n");
      return 2;
    }
  }
  foothold::testing::TempDir dir("bench");
  const std::string db = dir.File("bench.db");
  foothold::v1::BuildMapRequest build;
  build.set_name("bench");
  build.set_surface("thesis-room");
  auto* p = build.mutable_spec()->mutable_kstep();
  p->set_ds(ds);
  p->set_theta_max_deg(15);
  p->mutable_goal()->mutable_center()->set_x(8.5);
  p->mutable_goal()->mutable_center()->set_y(1.0);
  p->mutable_goal()->set_radius(0.5);
  {
    foothold::testing::Daemon d(db, dir.path().string());
    auto c = *foothold::Client::Connect(d.address());
    if (!c->AddSurface(foothold::testing::ThesisRoomJson()).ok()) return 1;
    absl::StatusOr<foothold::v1::BuildMapEvent> built = c->BuildMap(build);
    if (!built.ok()) {
      std::fprintf(stderr, "build failed: %s\n", std::string(built.status().message()).c_str());
      return 1;
    }
    std::printf("map: ds %.3f, %d points, %d trajectories, built in %.3f s, %lld bytes stored\n",
                ds, built->map().kstep_stats().num_points(),
                built->map().kstep_stats().num_trajectories(), built->map().build_seconds(),
                static_cast<long long>(built->map().blob_bytes()));
    d.Stop(SIGTERM);
  }
  // Restart: the first plan loads the map from SQLite into the cache.
  foothold::testing::Daemon d(db, dir.path().string());
  auto c = *foothold::Client::Connect(d.address());
  const auto q = Queries();
  auto t0 = Clock::now();
  if (!c->PlanKStep("bench", q[0].first, q[0].second).ok()) return 1;
  const double cold_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  t0 = Clock::now();
  (void)c->PlanKStep("bench", q[1].first, q[1].second);
  const double warm_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  std::printf("first plan after restart (loads the map): %.2f ms; next plan: %.3f ms\n", cold_ms,
              warm_ms);
  const std::string log = d.log();
  const auto at = log.find("loaded from the store in ");
  if (at != std::string::npos) {
    std::printf("server log: %s\n", log.substr(at, log.find('\n', at) - at).c_str());
  }

  std::printf("%8s %10s %12s %10s %10s %10s %7s\n", "clients", "calls", "plans/s", "p50 us",
              "p99 us", "max us", "errors");
  int failures = 0;
  for (int n : ParseClients(clients_arg)) {
    if (n < 1) continue;
    Result r = Run(d.address(), "bench", n, seconds);
    std::printf("%8d %10zu %12.0f %10.1f %10.1f %10.1f %7zu\n", r.clients, r.calls,
                static_cast<double>(r.calls) / r.seconds, r.p50_us, r.p99_us, r.max_us, r.errors);
    std::fflush(stdout);
    failures += r.errors > 0;
  }
  return failures == 0 ? 0 : 1;
}
