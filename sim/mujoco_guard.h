// MuJoCo's error and warning handlers are process-wide function pointers (mju_user_error,
// mju_user_warning; MuJoCo 2.2.2 has no per-thread ones). foothold::sim sets them once, on
// first use, and owns them from then on (nothing else in the process may set them):
//  * an error (MuJoCo's default calls exit()) throws a C++ exception out of the engine, which
//    RunGuarded catches on the same thread and returns as absl::InternalError with MuJoCo's
//    message. The model and data it was working on are then discarded by the caller;
//  * a warning (MuJoCo's default prints it and appends to MUJOCO_LOG.TXT in the working
//    directory) is handed to the RunGuarded call active on the calling thread, or written to
//    stderr when there is none.
// So concurrent simulations on different threads each see only their own messages. One window
// remains: while mj_loadXML compiles, MuJoCo swaps in handlers of its own for the whole process
// and restores ours after (loads are serialised, so the restore is never lost); a warning from
// another thread in that window goes to the compiler, so callers rely on the per-data warning
// counters (mjData::warning), never on the text, and an error there still ends in RunGuarded.
#ifndef FOOTHOLD_SIM_MUJOCO_GUARD_H_
#define FOOTHOLD_SIM_MUJOCO_GUARD_H_

#include <string>
#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"

namespace foothold::sim {

// Runs `body`, which calls MuJoCo, with the handlers routed to this thread: MuJoCo's warnings
// are appended to `warnings` (may be null: dropped), an error ends `body` and is returned.
// Calls may nest; each warning goes to the innermost.
absl::Status RunGuarded(absl::FunctionRef<void()> body, std::vector<std::string>* warnings);

}  // namespace foothold::sim

#endif  // FOOTHOLD_SIM_MUJOCO_GUARD_H_
