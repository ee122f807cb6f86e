// footholdd: the Foothold planning daemon. See config.cc for flags.
#include <signal.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "server/config.h"
#include "server/daemon.h"

namespace {

// Written to a temp name and renamed, so a reader never sees half an address.
bool WritePortFile(const std::string& path, const std::string& address) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << address << "\n";
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

}  // namespace

int main(int argc, char** argv) {
  using foothold::server::Config;
  std::vector<std::string> args(argv + 1, argv + argc);
  absl::StatusOr<Config> config = foothold::server::ParseConfig(args);
  if (!config.ok()) {
    std::cerr << "footholdd: " << config.status().message() << "\n";
    return 2;
  }
  if (config->help) {
    std::cout << foothold::server::Usage();
    return 0;
  }

  // Logs go to stderr; stdout carries only the machine-readable `listening` line.
  auto logger = spdlog::stderr_color_mt("footholdd");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ %v");
  spdlog::set_level(spdlog::level::from_str(config->log_level));
  spdlog::flush_on(spdlog::level::info);
  ::signal(SIGPIPE, SIG_IGN);

  // Install the signal handlers before any gRPC thread exists.
  boost::asio::io_context io;
  boost::asio::signal_set signals(io, SIGTERM, SIGINT);
  int received = 0;
  signals.async_wait([&](const boost::system::error_code& ec, int signo) {
    if (!ec) received = signo;
  });

  absl::StatusOr<std::unique_ptr<foothold::server::Daemon>> daemon =
      foothold::server::Daemon::Start(*config);
  if (!daemon.ok()) {
    spdlog::error("cannot start: {}", daemon.status().ToString());
    return 1;
  }
  std::cout << "listening " << (*daemon)->address() << std::endl;
  if (!config->port_file.empty() && !WritePortFile(config->port_file, (*daemon)->address())) {
    spdlog::error("cannot write port file {}", config->port_file);
    return 1;
  }

  io.run();  // until SIGTERM or SIGINT
  spdlog::info("received {}; draining (grace {:.1f} s)", received == SIGINT ? "SIGINT" : "SIGTERM",
               config->grace_seconds);
  const auto grace = std::chrono::milliseconds(static_cast<long>(config->grace_seconds * 1000));
  // Shutdown always ends within the grace period plus a second: every build and plan polls
  // its cancel flag or deadline, and should one ever not, this exits anyway (the store is
  // crash-safe: a build cut short is marked failed by the next start).
  std::thread([deadline = std::chrono::steady_clock::now() + grace + std::chrono::milliseconds(900),
               port_file = config->port_file] {
    std::this_thread::sleep_until(deadline);
    spdlog::error("shutdown did not finish within the grace period; exiting now");
    spdlog::default_logger()->flush();
    if (!port_file.empty()) std::remove(port_file.c_str());
    std::_Exit(1);
  }).detach();
  (*daemon)->Shutdown(grace);
  daemon->reset();
  if (!config->port_file.empty()) std::remove(config->port_file.c_str());
  spdlog::info("footholdd stopped cleanly");
  return 0;
}
