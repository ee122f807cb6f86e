// The steps both K-step queries share (core/kstep/plan_query.cc and, over speed too,
// core/kstep_gravity/plan_query.cc; internal to them): the start's checks, the best-first
// choice among continuations, and the descent of the map to the goal.
#ifndef FOOTHOLD_CORE_KSTEP_QUERY_STEPS_H_
#define FOOTHOLD_CORE_KSTEP_QUERY_STEPS_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "core/geometry/surface.h"

namespace foothold::kstep::internal {

// A first contact this close to a discretised point is taken to be that point.
inline constexpr double kSamePoint = 1e-10;

inline bool IsFinite(const geometry::Vec2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

// InvalidArgument unless `start` is finite and in the free space of `surface`.
inline absl::Status CheckStart(const geometry::Surface& surface, const geometry::Vec2& start) {
  if (!IsFinite(start)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("start must be finite, got (%g, %g)", start.x(), start.y()));
  }
  if (!surface.InFreeSpace(start)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "start (%g, %g) is not in free space: it is inside an obstacle or on the surface",
        start.x(), start.y()));
  }
  return absl::OkStatus();
}

// A plan that does not reach the goal, saying why.
template <typename Plan>
Plan Infeasible(std::string reason) {
  Plan plan;
  plan.reason = std::move(reason);
  return plan;
}

// From trajectory `id` of `map` down to the goal by best successors (k - 1, least cost-to-go),
// calling visit(trajectory) for each one on the way, the k = 0 one last. InternalError if a
// trajectory has no successor with k - 1 (a map that breaks its own invariant).
template <typename MapData, typename Trajectories, typename Visit>
absl::Status Descend(const MapData& map, const Trajectories& trajectories, int32_t id,
                     Visit visit) {
  while (true) {
    const auto& t = trajectories[id];
    if (absl::Status status = visit(t); !status.ok()) return status;
    if (t.k == 0) return absl::OkStatus();
    const int32_t next = map.BestSuccessor(id);
    if (next < 0 || trajectories[next].k != t.k - 1) {
      return absl::InternalError(
          absl::StrFormat("map trajectory %d (k = %d) has no successor with k - 1", id, t.k));
    }
    id = next;
  }
}

// Best first over continuations (ordered by operator<, a strict total order): `candidates`
// are exact, `bounds` are lower bounds that make_exact(c) turns exact in place (false: the
// bound has no continuation). A bound is made exact only while it could beat the best exact
// candidate, so that few are. Each exact candidate in turn, best first, goes to try(c), which
// returns nullopt when its leg is blocked (the next one is tried) or the result; nullopt when
// every candidate is blocked.
template <typename Continuation, typename MakeExact, typename Try>
auto FirstUnblocked(std::vector<Continuation> candidates, std::vector<Continuation> bounds,
                    MakeExact make_exact, Try try_candidate)
    -> decltype(try_candidate(candidates.front())) {
  auto worse = [](const Continuation& a, const Continuation& b) { return b < a; };
  std::make_heap(candidates.begin(), candidates.end(), worse);
  std::make_heap(bounds.begin(), bounds.end(), worse);  // most are never looked at
  while (true) {
    // Every bound left is then no better than the top: the top is the true minimum.
    while (!bounds.empty() && (candidates.empty() || bounds.front() < candidates.front())) {
      std::pop_heap(bounds.begin(), bounds.end(), worse);
      Continuation c = std::move(bounds.back());
      bounds.pop_back();
      if (!make_exact(c)) continue;
      candidates.push_back(std::move(c));
      std::push_heap(candidates.begin(), candidates.end(), worse);
    }
    if (candidates.empty()) return std::nullopt;
    std::pop_heap(candidates.begin(), candidates.end(), worse);
    const Continuation c = std::move(candidates.back());
    candidates.pop_back();
    if (auto result = try_candidate(c)) return result;
  }
}

}  // namespace foothold::kstep::internal

#endif  // FOOTHOLD_CORE_KSTEP_QUERY_STEPS_H_
