#include "sim/mujoco_model.h"

#include <cstdio>
#include <cstring>
#include <mutex>

#include "absl/strings/str_cat.h"
#include "sim/mujoco_guard.h"

namespace foothold::sim {
namespace {

constexpr char kFileName[] = "foothold.xml";

// MuJoCo 2.2.2's XML loader keeps the last parsed model in a process-wide variable (for
// mj_saveLastXML), so loads are serialised; compiling a robot takes about a millisecond.
std::mutex& LoaderMutex() {
  static std::mutex mutex;
  return mutex;
}

// A virtual file system holding one file (an mjVFS is 2 MB: on the heap), freed however the
// load ends.
struct OneFileVfs {
  OneFileVfs() { mj_defaultVFS(vfs.get()); }
  ~OneFileVfs() { mj_deleteVFS(vfs.get()); }
  std::unique_ptr<mjVFS> vfs = std::make_unique<mjVFS>();
};

mjModel* LoadFromMemory(const std::string& mjcf, char* error, int error_size) {
  OneFileVfs files;
  if (mj_makeEmptyFileVFS(files.vfs.get(), kFileName, static_cast<int>(mjcf.size())) != 0) {
    std::snprintf(error, error_size, "could not make the in-memory MJCF file");
    return nullptr;
  }
  std::memcpy(files.vfs->filedata[mj_findFileVFS(files.vfs.get(), kFileName)], mjcf.data(),
              mjcf.size());
  const std::lock_guard<std::mutex> lock(LoaderMutex());
  return mj_loadXML(kFileName, files.vfs.get(), error, error_size);
}

}  // namespace

absl::StatusOr<MujocoModel> MujocoModel::FromMjcf(const std::string& mjcf) {
  if (mjcf.empty()) return absl::InvalidArgumentError("MJCF text is empty");
  MujocoModel out;
  char error[1000] = "";
  const absl::Status engine = RunGuarded(
      [&] {
        out.model_.reset(LoadFromMemory(mjcf, error, sizeof error));
        if (out.model_) out.data_.reset(mj_makeData(out.model_.get()));
        if (out.data_) mj_forward(out.model_.get(), out.data_.get());
      },
      nullptr);
  if (!engine.ok()) return engine;
  if (!out.model_) return absl::InvalidArgumentError(absl::StrCat("MJCF does not load: ", error));
  if (!out.data_) return absl::InternalError("MuJoCo could not allocate the simulation data");
  return out;
}

}  // namespace foothold::sim
