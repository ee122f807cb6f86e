#include "sim/mujoco_guard.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <exception>
#include <mutex>
#include <utility>

#include "absl/strings/str_cat.h"

namespace foothold::sim {
namespace {

// What an engine error becomes: unwound through MuJoCo's C frames (Debian builds it with
// unwind tables) up to RunGuarded.
class MujocoError : public std::exception {
 public:
  explicit MujocoError(std::string message) : message_(std::move(message)) {}
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

struct Route {
  std::vector<std::string>* warnings = nullptr;
  bool active = false;
};

// The innermost RunGuarded of this thread.
thread_local Route route;

void OnError(const char* message) { throw MujocoError(message ? message : "(no message)"); }

void OnWarning(const char* message) {
  const char* text = message ? message : "(no message)";
  if (!route.active) {
    std::fprintf(stderr, "MuJoCo warning outside a simulation: %s\n", text);
  } else if (route.warnings != nullptr) {
    route.warnings->emplace_back(text);
  }
}

void InstallHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = OnError;
    mju_user_warning = OnWarning;
  });
}

}  // namespace

absl::Status RunGuarded(absl::FunctionRef<void()> body, std::vector<std::string>* warnings) {
  InstallHandlers();
  // Restores the enclosing route however `body` ends.
  struct Scope {
    Route outer = route;
    ~Scope() { route = outer; }
  } scope;
  route = Route{warnings, true};
  try {
    body();
  } catch (const MujocoError& e) {
    return absl::InternalError(absl::StrCat("MuJoCo error: ", e.what()));
  } catch (...) {
    // MuJoCo's compiler swaps in handlers of its own while it compiles (under the loader mutex,
    // sim/mujoco_model.cc); an engine error on another thread in that window throws its type.
    return absl::InternalError("MuJoCo error (reported while a model was being compiled)");
  }
  return absl::OkStatus();
}

}  // namespace foothold::sim
