// A daemon told to stop (SIGTERM) answers the plans it has started, through a real daemon on
// loopback: even an answer still on its way to a slow client arrives whole, because the drain
// waits until gRPC is done with each call (server/unary_reactor.h), not only until the handler
// has finished it. The slow client is a proxy that passes the daemon's bytes on at 400 KB/s.
#include <arpa/inet.h>
#include <grpcpp/grpcpp.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/numbers.h"
#include "foothold/client.h"
#include "gtest/gtest.h"
#include "testing/process.h"
#include "testing/recovery_requests.h"

namespace foothold {
namespace {

using Clock = std::chrono::steady_clock;

// Forwards one loopback port to another: what the client sends goes on at once, what the
// server sends goes on at `bytes_per_second`.
class SlowProxy {
 public:
  SlowProxy(int target_port, int bytes_per_second)
      : target_port_(target_port), rate_(bytes_per_second) {
    listener_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a = Loopback(0);
    EXPECT_EQ(bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    EXPECT_EQ(listen(listener_, 8), 0);
    socklen_t len = sizeof a;
    getsockname(listener_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    accepter_ = std::thread([this] { Accept(); });
  }
  ~SlowProxy() {
    stop_ = true;
    shutdown(listener_, SHUT_RDWR);
    close(listener_);
    accepter_.join();
    for (int fd : fds_) shutdown(fd, SHUT_RDWR);
    for (std::thread& t : pumps_) t.join();
    for (int fd : fds_) close(fd);
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  static sockaddr_in Loopback(int port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return a;
  }
  void Accept() {
    while (!stop_) {
      const int client = accept(listener_, nullptr, nullptr);
      if (client < 0) return;
      const int server = socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in a = Loopback(target_port_);
      if (connect(server, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
        close(client);
        close(server);
        continue;
      }
      fds_.push_back(client);
      fds_.push_back(server);
      pumps_.emplace_back([=, this] { Pump(client, server, 0); });
      pumps_.emplace_back([=, this] { Pump(server, client, rate_); });
    }
  }
  // Copies `from` to `to` until either closes; at most `rate` bytes a second when rate > 0.
  void Pump(int from, int to, int rate) {
    char buf[4096];
    const auto t0 = Clock::now();
    long total = 0;
    while (true) {
      const ssize_t n = read(from, buf, sizeof buf);
      if (n <= 0) break;
      // MSG_NOSIGNAL: a peer that closed is an error here, not a SIGPIPE that kills the test
      // (seen once on a fresh clone, the daemon's side closing while a pump still wrote).
      if (send(to, buf, static_cast<size_t>(n), MSG_NOSIGNAL) != n) break;
      total += n;
      if (rate > 0)
        std::this_thread::sleep_until(t0 + std::chrono::microseconds(total * 1000000L / rate));
    }
    shutdown(to, SHUT_WR);
  }

  int target_port_;
  int rate_;
  int listener_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread accepter_;
  std::vector<int> fds_;
  std::vector<std::thread> pumps_;
};

int PortOf(const std::string& address) {
  int port = 0;
  EXPECT_TRUE(absl::SimpleAtoi(address.substr(address.rfind(':') + 1), &port)) << address;
  return port;
}

TEST(Drain, APlanAnsweredDuringTheDrainArrivesWholeAtASlowClient) {
  testing::TempDir dir("drain");
  testing::Daemon daemon(dir.File("foothold.db"), dir.path().string(),
                         {"--plan-threads", "1", "--grace-seconds", "20"});
  {
    ClientOptions o;
    o.own_connection = true;
    absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(daemon.address(), o);
    ASSERT_TRUE(c.ok()) << c.status();
    ASSERT_TRUE((*c)->BuildMap(testing::RecoveryBuild("getup", 0.3)).ok());
  }
  // Densified to 1 mm: thousands of waypoints, an answer of megabytes, seconds on the wire.
  v1::PlanRequest request = testing::ProneReplan("getup", 25.0);
  request.mutable_recovery()->set_resolution(0.001);
  SlowProxy proxy(PortOf(daemon.address()), 400 * 1000);
  ClientOptions o;
  o.own_connection = true;
  o.timeout = std::chrono::seconds(60);
  absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(proxy.address(), o);
  ASSERT_TRUE(c.ok()) << c.status();
  absl::StatusOr<v1::PlanResponse> plan;
  const auto t0 = Clock::now();
  std::thread call([&] { plan = (*c)->Plan(request); });
  // By then the call has reached the daemon even on a loaded machine (100 ms was not always
  // enough under ctest -j2: the call then met a draining server, UNAVAILABLE), and its answer
  // of more than 400 kB is still on its way: more than a second at the proxy's 400 kB/s.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(kill(daemon.pid(), SIGTERM), 0);
  call.join();
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_TRUE(plan.ok()) << plan.status() << " after " << seconds << " s\n" << daemon.log();
  EXPECT_TRUE(plan->recovery().feasible());
  std::cout << "answer of " << plan->ByteSizeLong() << " bytes in " << seconds << " s\n";
  EXPECT_GT(plan->ByteSizeLong(), 400u * 1000u) << "an answer that takes a second on the wire";
  EXPECT_EQ(daemon.Stop(SIGTERM), 0) << daemon.log();
}

// Clients that keep planning while the daemon drains see answers, or UNAVAILABLE once it is
// gone, never CANCELLED. gRPC ends a call its stopping server received but had not yet handed
// to a handler with CANCELLED (grpc/grpc#41785: here a few calls in most rounds, raw stubs);
// the client library tries such a call again, as plans change nothing.
TEST(Drain, PlansDuringTheDrainAreAnsweredOrUnavailableNeverCancelled) {
  testing::TempDir dir("drain-load");
  for (int round = 0; round < 5; ++round) {
    testing::Daemon daemon(dir.File("foothold.db"), dir.path().string(),
                           {"--plan-threads", "2", "--grace-seconds", "5"});
    ClientOptions o;
    o.own_connection = true;
    o.initial_backoff = std::chrono::milliseconds(20);
    if (round == 0) {
      absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(daemon.address(), o);
      ASSERT_TRUE(c.ok()) << c.status();
      ASSERT_TRUE((*c)->BuildMap(testing::RecoveryBuild("getup", 0.3)).ok());
    }
    std::atomic<bool> done{false};
    std::atomic<int> answered{0}, unavailable{0};
    std::mutex mu;
    std::vector<std::string> others;
    std::vector<std::thread> clients;
    for (int i = 0; i < 16; ++i) {
      clients.emplace_back([&] {
        absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(daemon.address(), o);
        if (!c.ok()) return;
        const v1::PlanRequest request = testing::ProneReplan("getup", 25.0);
        while (!done) {
          const absl::StatusOr<v1::PlanResponse> plan = (*c)->Plan(request);
          if (plan.ok()) {
            ++answered;
          } else if (absl::IsUnavailable(plan.status())) {
            ++unavailable;
          } else {
            std::lock_guard<std::mutex> lock(mu);
            others.push_back(plan.status().ToString());
          }
        }
      });
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    EXPECT_EQ(daemon.Stop(SIGTERM), 0) << daemon.log();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    done = true;
    for (std::thread& t : clients) t.join();
    std::cout << "round " << round << ": " << answered << " answered, " << unavailable
              << " unavailable after the exit\n";
    EXPECT_GT(answered, 0);
    EXPECT_TRUE(others.empty()) << others.size()
                                << " other failures, the first: " << others.front();
  }
}

}  // namespace
}  // namespace foothold
