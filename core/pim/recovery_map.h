// The recovery map of one robot on one ground profile (thesis chapters 3 and 4): a graph whose
// vertices are statically feasible configurations of the robot in some contact state and
// whose edges are checked quasi-static motions between them, built once with the build torque
// limits and searched for each query under limits no higher than those. Plan() steers a fallen
// start onto the map, searches it and densifies the motion into a plan (recovery_query.h).
//
// A built RecoveryMap is immutable: its const methods are safe to call from many threads at
// once, and copies share one map. It holds its own copies of the robot and the ground it was
// built for, so a query cannot be planned with another robot; Deserialize refuses bytes made
// for another robot, or for the same robot since changed (the map stores a fingerprint of it).
//
// Everything else in core/pim is internal (core/pim/internal/, core/pim/README.md).
#ifndef FOOTHOLD_CORE_PIM_RECOVERY_MAP_H_
#define FOOTHOLD_CORE_PIM_RECOVERY_MAP_H_

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "core/pim/contact_state.h"
#include "core/pim/recovery_query.h"
#include "core/robot/model.h"
#include "core/statics/margin.h"

namespace foothold::pim {

namespace internal {
struct RecoveryMapData;  // core/pim/internal/recovery_map_data.h
}  // namespace internal

// What a map is built with. The planner's finer settings (IK seeds, sampling caps, the
// Reachable resolution) keep their defaults here (core/pim/internal/builder.h).
struct RecoveryMapParams {
  double lattice_step = 0.3;  // m: spacing of the contact placements along the ground
  // m: 0, a regular lattice; at least 2 * lattice_step, an adaptive one on ground that is not
  // one straight line: lattice_step where the ground bends, widening by doublings up to this
  // where it is straight (thesis 6.1; internal/arc_lattice.h has the rule).
  double coarsest_step = 0.0;
  Eigen::VectorXd build_limits;  // per joint in the model's order, Nm; empty: the robot's
  // Every vertex and edge holds this stability margin (m, in [0, statics::kMaxMargin]) under
  // the build limits; a query may ask for this margin or less.
  double stability_margin = statics::kDefaultMargin;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: every hardware thread
};

struct RecoveryBuildOptions {
  // Called now and then with the fraction done, in [0, 1], and the stage's name; may be empty.
  std::function<void(double fraction, const std::string& stage)> progress;
  // Polled throughout; once it says stop the build ends with its status (CANCELLED or
  // DEADLINE_EXCEEDED), within a second whatever the input.
  Termination stop;
  // Once the vertices and edges solved so far take more than this (bytes, counted as
  // memory_bytes() counts a map), the build stops with RESOURCE_EXHAUSTED naming the limit;
  // 0: no limit. It holds the build's memory to the limit whatever the size estimate said
  // (the estimate is a bound, far above most maps: internal/build_estimate.h).
  std::size_t max_bytes = 0;
};

// What a map was built with, as its bytes record it.
struct RecoveryMapInfo {
  std::string robot;
  std::string surface;
  Eigen::VectorXd build_limits;  // per joint, Nm
  double lattice_step = 0.0;     // m
  // m: 0, a regular lattice; otherwise the coarsest spacing of its adaptive lattice (format 4).
  double coarsest_step = 0.0;
  double resolution = 0.0;             // m: the most a designated point moves between checked poses
  bool translation_invariant = false;  // a straight profile: poses stored modulo translation
  std::uint64_t seed = 0;
  // m: every vertex and edge holds it under the build limits, and their torque needs are the
  // needs to hold it (core/statics/margin.h). A query may ask for this margin or less.
  double stability_margin = 0.0;
  // Of the robot the map was built for (its name, links, joints, contacts and limits); 0 for
  // maps stored before blob format 3, which did not record it.
  std::uint64_t model_fingerprint = 0;
};

// One contact state of a map: its vertices and the edges leaving them.
struct StateSummary {
  ContactState state = 0;
  int vertices = 0;
  int edges = 0;
};

// Where a map's contacts rest along its ground: how its samples follow the terrain (thesis
// 3.2.2, 6.1), what `maps render` draws. The positions are the map's lattice (arc length from
// the profile's start; an adaptive one where the map has one); each vertex's active contacts
// are counted at the position nearest them. A straight profile's map stores its poses modulo
// translation, around the middle of the profile (the anchor's home), and is counted there.
struct GroundCoverage {
  std::vector<double> positions;  // m, increasing
  std::vector<int> contacts;      // per position: vertex contacts nearest it
};

// How far one growth may reach (thesis 6.1, incremental maps; PlanGrowing).
struct RecoveryGrowParams {
  int max_samples = 24;  // lattice samples of each grown contact state solved around the start
  int links = 6;         // map vertices each new vertex is joined to, nearest first
  // 1: the start's own contact state; 2: also the states next to it (one contact smaller, and
  // one larger where the map holds that state).
  int rings = 2;
};

// What growing a map for a start did.
struct RecoveryGrowth {
  // Growth was needed and tried: the start rests but did not plan (GrowthCouldHelp).
  bool tried = false;
  bool grew = false;       // the map grew and the start then planned
  ContactState state = 0;  // the contact state it grew (or tried to grow) in
  int vertices_added = 0;  // on the grown map; also when it was not kept
  int edges_added = 0;
  std::string reason;  // tried and not grown: why, for people
};

// Whether growing the map could answer a query that got `plan`: its start rests but could not
// be steered onto the map, or what it was steered onto leads to no standing pose (a goal, or a
// start that does not rest, is not a growth case).
bool GrowthCouldHelp(const RecoveryPlan& plan);

// Sharded builds split the contact states over at most this many parts.
inline constexpr int kMaxShards = 1024;

class RecoveryMap {
 public:
  // Builds the map (minutes for a fine lattice). Errors: what Check refuses (but not size),
  // options.stop's status once it says stop.
  static absl::StatusOr<RecoveryMap> Build(const robot::RobotModel& model,
                                           const geometry::Surface& surface,
                                           const RecoveryMapParams& params,
                                           const RecoveryBuildOptions& options = {});
  // Everything Build would reject before its expensive part, within about two seconds: the
  // surface one open profile and every parameter in range (InvalidArgument naming it); the
  // estimated memory over `max_bytes` or build time over `max_build_seconds` (0: no limit;
  // ResourceExhausted with the estimate).
  static absl::Status Check(const robot::RobotModel& model, const geometry::Surface& surface,
                            const RecoveryMapParams& params, std::size_t max_bytes = 0,
                            double max_build_seconds = 0.0);

  // A sharded build: shard `shard` (0-based) of `num_shards` (at most kMaxShards) solves the
  // contact states dealt to it and returns them as opaque bytes; MergeShards takes every
  // shard's bytes (any order, each state once) and returns the map Build would, byte for byte.
  // The same model, surface and params go to every call.
  static absl::StatusOr<std::string> BuildShard(const robot::RobotModel& model,
                                                const geometry::Surface& surface,
                                                const RecoveryMapParams& params, int shard,
                                                int num_shards,
                                                const RecoveryBuildOptions& options = {});
  static absl::StatusOr<RecoveryMap> MergeShards(const robot::RobotModel& model,
                                                 const geometry::Surface& surface,
                                                 const RecoveryMapParams& params,
                                                 const std::vector<std::string>& parts,
                                                 const RecoveryBuildOptions& options = {});

  // Answers a query on this map for its robot on its ground. A bad query is InvalidArgument
  // naming the field (IsQueryFieldError); "no path" is a value (plan.feasible false, with the
  // reason and the joints that block it); DeadlineExceeded or Cancelled once query.stop says stop.
  absl::StatusOr<RecoveryAnswer> Plan(const RecoveryQuery& query) const;

  // Plan(query), and when it failed at a start that rests under the build limits
  // (GrowthCouldHelp), this map grown around the start (the start's contact state and, with
  // rings 2, the states next to it solved again near it, seeded from it, and joined with the
  // build's checks: core/pim/internal/grower.h) and the query planned again on it. The grown
  // map is returned only when that plan is feasible (so a map grows only where growing
  // answered a query, by at most max_samples lattice poses and a few others per grown state,
  // and their copies); this map is unchanged either way. Same map and query, same grown bytes.
  // Tried and not grown, the answer is Plan(query)'s and growth.reason says why.
  struct GrownAnswer {
    RecoveryAnswer answer;                   // on the grown map when it grew
    RecoveryGrowth growth;                   // growth.grew: `map` holds the grown map
    std::shared_ptr<const RecoveryMap> map;  // set when it grew
  };
  absl::StatusOr<GrownAnswer> PlanGrowing(const RecoveryQuery& query,
                                          const RecoveryGrowParams& params = {}) const;
  // PlanGrowing for a caller that has planned already. Precondition: `planned` is what
  // Plan(query) answered on this map (a caller holding it saves planning the query again).
  absl::StatusOr<GrownAnswer> GrowAfter(const RecoveryQuery& query, RecoveryAnswer planned,
                                        const RecoveryGrowParams& params = {}) const;

  const RecoveryMapInfo& info() const;
  const robot::RobotModel& model() const;  // the map's copy of the robot it was built for
  const geometry::Surface& surface() const;
  int num_vertices() const;
  int num_edges() const;
  // The contact states that hold at least one vertex, in increasing order.
  std::vector<StateSummary> states() const;
  // Computed on each call: forward kinematics of every vertex (milliseconds per 10 000).
  GroundCoverage coverage() const;
  // Bytes the map holds in memory: its graph (measured within 2 % of the heap it takes) and an
  // allowance for its copies of the robot and the ground.
  std::size_t memory_bytes() const;

  // Deterministic little-endian bytes (same map, same bytes; format in core/pim/README.md).
  std::string Serialize() const;
  // DataLoss for bytes that are corrupt or lie; FailedPrecondition for a format version this
  // build does not read, or bytes made for another robot than `model` (or for a robot of that
  // name before it changed), naming both. The surface is the caller's to match (the map's
  // bytes record only its name).
  static absl::StatusOr<RecoveryMap> Deserialize(std::string_view bytes,
                                                 const robot::RobotModel& model,
                                                 const geometry::Surface& surface);

 private:
  friend struct internal::RecoveryMapData;
  explicit RecoveryMap(std::shared_ptr<const internal::RecoveryMapData> data);
  // Immutable once built; copies of a RecoveryMap share it.
  std::shared_ptr<const internal::RecoveryMapData> data_;
};

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_RECOVERY_MAP_H_
