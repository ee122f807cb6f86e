// K-step reachability map under gravity (thesis 5.6): speed becomes a dimension of the state.
//
// Flights are ballistic parabolas x(t) = x0 + u t + g t^2 / 2. At a contact the robot reflects
// its velocity about the normal (elastic: the reflected speed equals the arrival speed), may
// turn the reflected direction by at most theta_max and may change its speed by at most
// dv_max, to one of `speed_bins` launch speeds between speed_min and speed_max. The map takes
// every (discretised point i, speed bin b, discretised point j, branch) whose parabola from i
// at speed v_b lands on j without touching the surface first (at most two launch directions
// per pair and speed: the low and the high arc) and assigns each the fewest contacts still
// needed to reach the goal disc, then the least flight time (lexicographic cost-to-go), by the
// layered assignment of the first kind. With g = 0 and one speed bin it is the first kind
// (core/kstep) exactly: the same trajectories, k, costs (times at speed 1) and successors.
//
// A built Map is immutable: every const method is safe to call from many threads at once.
#ifndef FOOTHOLD_CORE_KSTEP_GRAVITY_MAP_H_
#define FOOTHOLD_CORE_KSTEP_GRAVITY_MAP_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/kstep/map.h"

namespace foothold::kstep_gravity {

using geometry::Vec2;

namespace internal {
struct MapData;  // core/kstep_gravity/map_data.h
}  // namespace internal

// The goal disc of the first kind (the same validation: strictly inside free space).
using Goal = kstep::Goal;

struct MapParams {
  double ds = 0.25;  // arc-length spacing of the discretisation (as core/kstep)
  // When set, the deviation limit used on every loop; otherwise each loop's own theta_max.
  std::optional<double> theta_max_rad;
  Goal goal;
  // Launch speeds: speed_bins values evenly from speed_min to speed_max (both included);
  // one bin needs speed_min == speed_max. 0 < speed_min <= speed_max.
  int speed_bins = 1;
  double speed_min = 1.0;
  double speed_max = 1.0;
  // Largest change of speed at one contact (>= 0): | |u| - |reflected| | <= dv_max.
  double dv_max = 0.0;
  Vec2 gravity = Vec2(0.0, -9.81);
};

struct BuildOptions {
  // Called now and then with the fraction done, in [0, 1], increasing; may be empty.
  std::function<void(double fraction)> progress;
  // Polled during the build; once it says stop the build ends with its status (kCancelled or
  // kDeadlineExceeded).
  Termination stop;
  // Refuse to build a map that would need more than this many bytes (ResourceExhausted).
  std::size_t max_bytes = std::size_t{4} << 30;
};

inline constexpr int32_t kUnreachable = -1;

// Which of the two launch directions that hit a target at a given speed: the shorter flight
// (low arc) or the longer one (high arc). With g = 0 there is only kLow (the straight line).
enum class Branch : uint8_t { kLow = 0, kHigh = 1 };

struct Trajectory {
  int32_t from = 0;  // index into Map::points()
  int32_t to = 0;
  uint8_t speed_bin = 0;  // launch speed Map::speed(speed_bin)
  Branch branch = Branch::kLow;
  int32_t k = kUnreachable;  // contacts still needed after leaving `from`; 0: meets the goal
  Vec2 launch_velocity = Vec2::Zero();
  Vec2 arrival_velocity = Vec2::Zero();  // at `to`, before the contact
  double flight_time = 0.0;              // from `from` to `to`
  double cost_to_go = 0.0;               // flight time from `from` to the goal along the best plan
};

// One ballistic flight of a plan: x(t) = from + launch_velocity t + gravity t^2 / 2 for t in
// [0, duration], ending at `to` (a contact, or the entry into the goal for the last one).
struct Flight {
  Vec2 from = Vec2::Zero();
  Vec2 launch_velocity = Vec2::Zero();
  double duration = 0.0;
  Vec2 to = Vec2::Zero();
  Vec2 arrival_velocity = Vec2::Zero();
};

struct Plan {
  bool feasible = false;
  std::string reason;           // why not, when infeasible
  std::vector<Flight> flights;  // the start's flight first; contacts are between flights
  int contacts = 0;             // flights.size() - 1
  double time = 0.0;            // total flight time
};

class Map {
 public:
  static absl::StatusOr<Map> Build(const geometry::Surface& surface, const MapParams& params,
                                   const BuildOptions& options = {});
  // Everything Build rejects before its expensive part (bad parameters naming the field, a
  // goal outside free space, no closed loop, more than max_bytes): milliseconds.
  static absl::Status Check(const geometry::Surface& surface, const MapParams& params,
                            std::size_t max_bytes = BuildOptions{}.max_bytes);
  // Upper bound of the bytes a build with N points and these parameters may need.
  static double EstimatedBuildBytes(int64_t num_points, const MapParams& params);

  const MapParams& params() const;
  const geometry::Surface& surface() const;
  const std::vector<geometry::SurfacePoint>& points() const;
  // Every trajectory, sorted by (from, speed_bin, to, branch).
  const std::vector<Trajectory>& trajectories() const;
  // Launch speed of a bin.
  double speed(int bin) const;
  int num_unreachable() const;
  int k_max() const;  // -1 when nothing reaches the goal
  std::size_t memory_bytes() const;
  double theta_at(int point) const;
  // Whether trajectory `next` may follow trajectory `id` at their common point (the contact
  // rule above; the same test the build and the query use).
  bool Reachable(int id, int next) const;
  // The trajectory a plan takes after `id`: the reachable one with k - 1 and the least
  // cost-to-go (ties: lowest id). -1 if `id` has k = 0 or is unreachable.
  int BestSuccessor(int id) const;

  // Plan from a start position in free space with a start velocity (any non-zero vector).
  // Infeasible plans are a value (feasible = false, reason); bad input is InvalidArgument.
  absl::StatusOr<Plan> PlanFrom(const Vec2& start, const Vec2& velocity) const;

  // Compact, deterministic binary form; Deserialize needs the same surface it was built on
  // and rejects anything malformed with InvalidArgument / DataLoss (never crashes).
  std::string Serialize() const;
  static absl::StatusOr<Map> Deserialize(std::string_view bytes, const geometry::Surface& surface);

 private:
  explicit Map(std::shared_ptr<const internal::MapData> data);
  std::shared_ptr<const internal::MapData> data_;
};

}  // namespace foothold::kstep_gravity

#endif  // FOOTHOLD_CORE_KSTEP_GRAVITY_MAP_H_
