// Layered k-step assignment (thesis Alg. 3) with the cost-to-go of 5.6 (contacts, then flight
// time). Layer L + 1 is decided from the labels of layer L alone: an open trajectory gets
// k = L + 1 when its best reachable labelled departure has k = L (a reachable one with k < L
// would have labelled it earlier), and cost = its flight time + that departure's cost. So the
// result does not depend on the order trajectories are visited in: it is the exhaustive rule.
#include <algorithm>
#include <cmath>

#include "absl/status/status.h"
#include "core/kstep/goal_disc.h"
#include "core/kstep_gravity/flight.h"
#include "core/kstep_gravity/map_data.h"

namespace foothold::kstep_gravity::internal {
namespace {

// Time from a trajectory's start to where it first meets the goal, if it does. Straight
// flights measure it as the first kind does (the entry distance along the chord).
std::optional<double> GoalTime(const MapData& data, const Trajectory& t) {
  const Vec2& a = data.points[t.from].position;
  const Vec2& b = data.points[t.to].position;
  if (data.zero_gravity()) {
    const std::optional<double> entry = kstep::SegmentEntryDistance(a, b, data.params.goal);
    if (!entry) return std::nullopt;
    return *entry / data.speeds[t.speed_bin];
  }
  return GoalEntryTime(a, t.launch_velocity, data.params.gravity, t.flight_time, data.params.goal);
}

}  // namespace

std::pair<int, int> MapData::BinsWithin(double speed) const {
  int first = 0;
  while (first < num_bins() && speeds[first] < speed - params.dv_max) ++first;
  int last = first;
  while (last < num_bins() && speeds[last] <= speed + params.dv_max) ++last;
  // The same test as Reachable, at the ends of the range.
  while (first < last && !(std::abs(speeds[first] - speed) <= params.dv_max)) ++first;
  while (last > first && !(std::abs(speeds[last - 1] - speed) <= params.dv_max)) --last;
  return {first, last};
}

Label MapData::BestDeparture(const DepartureIndex& index, int point, double angle,
                             double speed) const {
  const kstep::AngleWindow window = Window(point, angle);
  const auto [first, last] = BinsWithin(speed);
  Label best;
  for (int b = first; b < last; ++b) {
    best = std::min(best, index.Best(point * num_bins() + b, window));
  }
  return best;
}

bool MapData::Reachable(int32_t id, int32_t next) const {
  const Trajectory& t = trajectories[id];
  const Trajectory& u = trajectories[next];
  if (u.from != t.to) return false;
  if (!(std::abs(speeds[u.speed_bin] - arrival_speed[id]) <= params.dv_max)) return false;
  return kstep::InWindow(Window(t.to, arrival_angle[id]), launch_angle[next]);
}

int32_t MapData::BestSuccessor(int32_t id) const {
  const Trajectory& t = trajectories[id];
  if (t.k <= 0) return -1;
  return BestDeparture(t.to, arrival_angle[id], arrival_speed[id]).id;
}

absl::Status AssignKSteps(MapData& data, const StopCheck& check) {
  const int32_t n = static_cast<int32_t>(data.trajectories.size());
  std::vector<int32_t> group_of(static_cast<size_t>(n));
  for (int32_t id = 0; id < n; ++id) {
    const Trajectory& t = data.trajectories[id];
    group_of[id] = t.from * data.num_bins() + t.speed_bin;
  }
  const int groups = static_cast<int>(data.points.size()) * data.num_bins();
  data.departures = DepartureIndex(groups, group_of, data.launch_angle);
  // The layer being propagated alone: a group with none of it is skipped at its root, and
  // its best in a window is directly the answer (k = L).
  DepartureIndex current(groups, group_of, data.launch_angle);
  std::vector<int32_t> open;
  std::vector<Label> layer;
  for (int32_t id = 0; id < n; ++id) {
    if (const std::optional<double> time = GoalTime(data, data.trajectories[id])) {
      layer.push_back(Label{0, id, *time});
    } else {
      open.push_back(id);
    }
  }
  int k = 0;
  while (!layer.empty()) {
    for (const Label& label : layer) {
      data.departures.Assign(label);
      current.Assign(label);
      data.trajectories[label.id].k = label.k;
      data.trajectories[label.id].cost_to_go = label.cost;
    }
    data.k_max = k;
    if (absl::Status status = check(0.8 + 0.2 * (1.0 - static_cast<double>(open.size()) / n));
        !status.ok()) {
      return status;
    }
    std::vector<Label> next;
    std::vector<int32_t> still_open;
    for (int32_t id : open) {
      const Trajectory& t = data.trajectories[id];
      const Label best =
          data.BestDeparture(current, t.to, data.arrival_angle[id], data.arrival_speed[id]);
      if (best.assigned()) {
        next.push_back(Label{k + 1, id, t.flight_time + best.cost});
      } else {
        still_open.push_back(id);
      }
    }
    for (const Label& label : layer) current.Reset(label.id);
    layer.swap(next);
    open.swap(still_open);
    ++k;
  }
  data.num_unreachable = static_cast<int>(open.size());
  return absl::OkStatus();
}

}  // namespace foothold::kstep_gravity::internal
