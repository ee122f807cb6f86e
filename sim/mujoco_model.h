// A MuJoCo model and its simulation state, loaded from MJCF text in memory (a private virtual
// file system, never a path on disk). Move-only; frees both on destruction.
#ifndef FOOTHOLD_SIM_MUJOCO_MODEL_H_
#define FOOTHOLD_SIM_MUJOCO_MODEL_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace foothold::sim {

class MujocoModel {
 public:
  // Parses and compiles `mjcf` and makes its data (at qpos0, at rest). Errors: InvalidArgument
  // with MuJoCo's compiler message for bad MJCF, Internal for an engine error.
  static absl::StatusOr<MujocoModel> FromMjcf(const std::string& mjcf);

  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }  // e.g. to change mjOption
  mjData* data() const { return data_.get(); }

  // Id of a named element, or -1.
  int Id(mjtObj type, const std::string& name) const {
    return mj_name2id(model_.get(), type, name.c_str());
  }

 private:
  struct FreeModel {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct FreeData {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  std::unique_ptr<mjModel, FreeModel> model_;
  std::unique_ptr<mjData, FreeData> data_;
};

}  // namespace foothold::sim

#endif  // FOOTHOLD_SIM_MUJOCO_MODEL_H_
