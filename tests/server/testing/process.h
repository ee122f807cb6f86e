// Test helpers: temp dirs, a real footholdd on an ephemeral loopback port, and running a
// program to completion with captured output. Binaries come from compile definitions
// (FOOTHOLDD_PATH, FOOTHOLD_CLI_PATH) set by CMake to $<TARGET_FILE:...>.
#ifndef FOOTHOLD_TESTS_SERVER_TESTING_PROCESS_H_
#define FOOTHOLD_TESTS_SERVER_TESTING_PROCESS_H_

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace foothold::testing {

// A fresh directory, removed with its contents on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::string ReadFile(const std::string& path);
void WriteFile(const std::string& path, const std::string& text);

// footholdd as a child process, logging to files in `dir`.
class Daemon {
 public:
  // Starts footholdd --db DB --listen 127.0.0.1:0 --port-file ... and waits until the port
  // file appears (aborts the test binary with a message after 20 s).
  Daemon(const std::string& db, const std::string& dir, std::vector<std::string> extra_args = {});
  ~Daemon();  // SIGKILL if still running

  const std::string& address() const { return address_; }
  pid_t pid() const { return pid_; }
  // Sends `signo` and waits for the exit; returns the exit code (128 + signal if killed).
  int Stop(int signo, std::chrono::milliseconds timeout = std::chrono::seconds(30));
  void Kill() { Stop(9); }
  bool running() const { return pid_ > 0; }
  std::string log() const;  // stderr so far

 private:
  pid_t pid_ = -1;
  std::string address_;
  std::string log_path_;
};

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `argv` (argv[0] is the program path) with `input` on stdin and `env` added to the
// environment; waits for it to end, or kills it after `timeout` (exit code -2 then).
RunResult Run(const std::vector<std::string>& argv, const std::string& input = "",
              const std::map<std::string, std::string>& env = {},
              std::chrono::milliseconds timeout = std::chrono::minutes(10));

// The default test surface (deploy/surfaces/thesis-room.json).
std::string ThesisRoomJson();

}  // namespace foothold::testing

#endif  // FOOTHOLD_TESTS_SERVER_TESTING_PROCESS_H_
