// K-step reachability map (thesis chapter 5): actuated billiards in a room.
//
// The robot flies straight at constant speed and can only turn at a contact, by at most
// theta_max off the mirror reflection. The map discretises the closed loops of a surface,
// takes every free straight segment between two discretised points as a trajectory, and
// assigns each the minimum number of contacts needed to reach a goal disc (k-step number),
// with the shortest remaining path length as tie-break (the cost-to-go of section 5.6).
//
// A built Map is immutable: Plan() is const and safe to call from many threads at once.
#ifndef FOOTHOLD_CORE_KSTEP_MAP_H_
#define FOOTHOLD_CORE_KSTEP_MAP_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"

namespace foothold::kstep {

using geometry::Vec2;

namespace internal {
struct MapData;  // core/kstep/map_data.h
}  // namespace internal

struct Goal {
  Vec2 center = Vec2::Zero();
  double radius = 0.0;
};

struct MapParams {
  double ds = 0.25;  // arc-length spacing of the discretisation
  // When set, the deviation limit used on every loop; otherwise each loop's own theta_max.
  std::optional<double> theta_max_rad;
  Goal goal;
};

struct BuildOptions {
  // Called now and then with the fraction done, in [0, 1], increasing; may be empty. Called
  // from any of the build's threads, never from two at once.
  std::function<void(double fraction)> progress;
  // Polled during the build; once it says stop the build ends with its status (kCancelled or
  // kDeadlineExceeded).
  Termination stop;
  // Refuse to build a map that would need more than this many bytes (ResourceExhausted,
  // saying how much it would need).
  std::size_t max_bytes = std::size_t{4} << 30;
  // Threads for the build, the calling one included; 0 (or less): one per hardware thread;
  // at most 256. Small maps use fewer (waking a thread costs more than it saves). The map is
  // the same for any count.
  int threads = 0;
};

// Number of a trajectory that cannot reach the goal through the map (k = infinity).
inline constexpr int32_t kUnreachable = -1;

struct Trajectory {
  int32_t from = 0;  // index into Map::points()
  int32_t to = 0;
  int32_t k = kUnreachable;  // contacts still needed after leaving `from`; 0: enters the goal
  float cost_to_go = 0.0f;   // path length from `from` to the goal along the best plan
};

struct Plan {
  bool feasible = false;
  std::string reason;        // why not, when infeasible
  std::vector<Vec2> points;  // start, each contact point in order, entry point into the goal
  int contacts = 0;
  double length = 0.0;
};

class Map {
 public:
  static absl::StatusOr<Map> Build(const geometry::Surface& surface, const MapParams& params,
                                   const BuildOptions& options = {});
  // Everything Build would reject before its expensive part (bad parameters, a goal outside
  // free space, no closed loop, more than max_bytes): milliseconds, so a service can answer
  // a bad request at once instead of failing a queued build.
  static absl::Status Check(const geometry::Surface& surface, const MapParams& params,
                            std::size_t max_bytes = BuildOptions{}.max_bytes);

  const MapParams& params() const;
  // The surface the map was built on (a copy owned by the map).
  const geometry::Surface& surface() const;
  const std::vector<geometry::SurfacePoint>& points() const;
  // Every trajectory of T, sorted by (from, to).
  std::span<const Trajectory> trajectories() const;
  // Trajectories that cannot reach the goal through the map (k = kUnreachable).
  int num_unreachable() const;
  // The largest finite k; -1 when no trajectory reaches the goal.
  int k_max() const;
  // Bytes the built map holds (its arrays; the surface copy aside).
  std::size_t memory_bytes() const;
  // The deviation limit in force at a discretised point (the override or its loop's).
  double theta_at(int point) const;
  // The trajectory a plan takes after trajectory `id`: the reachable one with k - 1 and the
  // least cost-to-go (ties: lowest id). -1 if `id` enters the goal (k = 0) or is unreachable.
  int BestSuccessor(int id) const;

  // Plan from a start position in free space flying along `direction` (any length > 0).
  // Infeasible plans are a value (feasible = false, reason); bad input is InvalidArgument.
  absl::StatusOr<Plan> PlanFrom(const Vec2& start, const Vec2& direction) const;

  // Compact, deterministic binary form; Deserialize needs the same surface it was built on.
  // Loading recomputes k and costs from the stored trajectory set on `threads` threads (as
  // BuildOptions::threads).
  std::string Serialize() const;
  static absl::StatusOr<Map> Deserialize(std::string_view bytes, const geometry::Surface& surface,
                                         int threads = 0);

 private:
  explicit Map(std::shared_ptr<const internal::MapData> data);
  // Immutable once built; copies of a Map share it.
  std::shared_ptr<const internal::MapData> data_;
};

// Huge pages kept faulted in for the next builds' large arrays (huge_page_reserve.cc).
//
// On a VM whose host takes back the memory its guest frees (virtio-balloon free page
// reporting, docs/numbers.md), a 2 MiB page the process has not held for a few seconds costs
// about 1.2 ms to fault, against 0.1 ms for one freed a moment ago. A benchmark that frees each
// map gets its pages back at once; a daemon that keeps the maps it builds pays the slow fault
// for every page of every new map, inside the build. The reserve moves that cost off the
// build's path: a build carves its large arrays from pages the reserve holds, freed arrays go
// back to it while it is below its target, and TopUpHugePageReserve() faults in what was taken.
//
// Off by default (target 0): builds then map fresh memory. Maps are the same bytes either way.
// Thread-safe: every function may be called from any thread, during builds too.
//
// Sets how many bytes of faulted-in huge pages to keep (rounded up to whole 2 MiB pages).
// Lowering it unmaps the excess at once; raising it takes effect at the next top-up.
void SetHugePageReserveTarget(std::size_t bytes) noexcept;
std::size_t HugePageReserveTarget() noexcept;
// Maps and faults in pages until the reserve holds its target. Slow by design (the faults are
// the point, about 1.2 ms per 2 MiB on the VM): call it off the latency path, e.g. on a
// background thread after a build. Returns the bytes added; adds less when the system refuses
// memory.
std::size_t TopUpHugePageReserve() noexcept;
// Bytes the reserve holds now, and the largest piece of them that one array can take.
std::size_t HugePageReserveBytes() noexcept;
std::size_t HugePageReserveLargestPiece() noexcept;

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_MAP_H_
