// The recovery build's per-state intermediate results (builder.cc), and their serialised form
// for sharded builds (shard_codec.cc): what a shard hands to the merge. Internal to core/pim.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_BUILD_WORK_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_BUILD_WORK_H_

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/pim/contact_state.h"
#include "core/pim/internal/placement.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/reachable.h"
#include "core/pim/internal/roadmap.h"
#include "core/pim/internal/sampling.h"
#include "core/pim/internal/torque_need.h"

namespace foothold::pim::build {

// An edge before vertices have global ids: endpoints are indices within one state's list.
struct LocalEdge {
  int from = 0;
  int to = 0;
  EdgeKind kind = EdgeKind::kSlide;
  int contact = -1;
  Slide slide;
  double shift = 0.0;
  Motion motion;
};

struct StateWork {
  ContactState state = 0;
  std::vector<Sample> samples;  // steps 1-2 only; not carried by shards
  // The state's vertices: lattice configurations first (several may share a sample), then
  // transition vertices (sample_of = -1).
  std::vector<Eigen::VectorXd> q;
  std::vector<Placement> placements;
  std::vector<TorqueNeed> needs;
  std::vector<int> sample_of;
  std::vector<LocalEdge> edges;
  int first_vertex = 0;  // global id of q[0]
};

// A lattice pose of a larger state that stays feasible with one contact unloaded (step 3a).
struct Transition {
  int state_index = 0;  // of the smaller state
  int from_state = 0;   // of the larger one
  int from_vertex = 0;  // local index in the larger state
  int contact = 0;
  double shift = 0.0;
  Eigen::VectorXd q;
  TorqueNeed need;
};

// A shard's part: the states it owns (indices into the build's state list), their work after
// steps 1, 2 and 3a, and the transitions found from their lattice poses, in lattice order.
struct ShardPart {
  int shard = 0;
  int num_shards = 1;
  int num_states = 0;
  std::vector<int> states;
  std::vector<StateWork> work;                 // parallel to states
  std::vector<std::vector<Transition>> found;  // parallel to states
};

std::string EncodeShardPart(const ShardPart& part);
// DataLoss naming what is wrong when the bytes are not a whole part.
absl::StatusOr<ShardPart> DecodeShardPart(std::string_view bytes);

}  // namespace foothold::pim::build

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_BUILD_WORK_H_
