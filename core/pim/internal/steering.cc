#include "core/pim/internal/steering.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/ik/ik.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/placement.h"

namespace foothold::pim {
namespace {

constexpr double kSamePlace = 1e-6;  // m of arc length

// q moved rigidly so that its first active contact sits where `onto`'s does: an IK seed with
// q's posture at `onto`'s place.
Eigen::VectorXd MovedOnto(const robot::RobotModel& model, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& onto, ContactState state) {
  const int anchor = ActiveContacts(state).front();
  const Eigen::Vector2d shift = kinematics::Kinematics(model, onto).ContactPosition(anchor) -
                                kinematics::Kinematics(model, q).ContactPosition(anchor);
  Eigen::VectorXd moved = q;
  moved[0] += shift.x();
  moved[1] += shift.y();
  return moved;
}

}  // namespace

std::optional<Connection> Steering::Steer(const Eigen::VectorXd& q, ContactState state,
                                          bool forward, const Termination& stop) {
  int tried = 0;
  for (int v : NearestFirst(q, state)) {
    if (tried >= candidates_ || stop.ShouldStop()) break;
    if (!mask_->VertexOk(v)) continue;
    ++tried;
    if (std::optional<Connection> c = SteerTo(q, state, v, forward)) return c;
  }
  return std::nullopt;
}

std::vector<int> Steering::NearestFirst(const Eigen::VectorXd& q, ContactState state) const {
  const Roadmap& map = mask_->map();
  std::vector<std::pair<double, int>> nearest;
  for (int v : map.VerticesIn(state))
    nearest.emplace_back(mask_->poses().Travel(q, map.vertices()[v].q), v);
  std::sort(nearest.begin(), nearest.end());
  std::vector<int> order;
  order.reserve(nearest.size());
  for (const auto& [distance, v] : nearest) order.push_back(v);
  return order;
}

std::optional<Connection> Steering::SteerTo(const Eigen::VectorXd& q, ContactState state, int v,
                                            bool forward) const {
  // The free contacts slide in chain order, then in the reverse order: on curved ground a
  // pose propped on its hand may slide the hand first and then the legs, not the other way
  // round (the legs' IK, the hand held where it was, does not converge: docs/recovery.md).
  for (bool posture_first : {false, true}) {
    for (bool reversed : {false, true}) {
      if (std::optional<Connection> c = SteerTo(q, state, v, forward, posture_first, reversed))
        return c;
    }
  }
  return std::nullopt;
}

std::optional<Connection> Steering::SteerTo(const Eigen::VectorXd& q, ContactState state, int v,
                                            bool forward, bool posture_first, bool reversed) const {
  const PoseChecker& poses = mask_->poses();
  const Vertex& target = mask_->map().vertices()[v];
  const Placement goal = PlacementAt(state, ArcLengths(poses, target.q, state), *geometry_);
  Placement here = PlacementAt(state, ArcLengths(poses, q, state), *geometry_);
  for (std::size_t i = 0; i < here.contacts.size(); ++i) {
    if (here.side[i] != goal.side[i] || here.parent[i] != goal.parent[i]) return std::nullopt;
  }
  Connection out;
  out.vertex = v;
  Eigen::VectorXd current = q;
  auto append = [&](const Placement& a, const Placement& b, const Eigen::VectorXd& qa,
                    const Eigen::VectorXd& qb, Slide slide) -> bool {
    Motion motion;
    const bool ok = forward ? motions_->Reachable(a, b, qa, qb, slide, &motion)
                            : motions_->Reachable(b, a, qb, qa, slide.Reversed(), &motion);
    if (!ok) return false;
    if (!forward) std::reverse(motion.path.begin(), motion.path.end());
    const Slide used = forward ? slide : slide.Reversed();
    for (Eigen::VectorXd& p : motion.path) out.steps.push_back({std::move(p), state, used, -1});
    out.cost += motion.travel;
    return true;
  };
  // Posture first: take the vertex's posture where the pose's contacts are, then slide in it
  // (on curved ground the pose's own posture, stretched lying flat, may not survive a slide).
  if (posture_first) {
    const ik::IkResult ik =
        ik::SolveIkOnSurface(poses.model(), poses.surface(), here.Targets(),
                             MovedOnto(poses.model(), target.q, current, state));
    if (!ik.converged || !poses.Feasible(ik.q, state)) return std::nullopt;
    if (!append(here, here, current, ik.q, {})) return std::nullopt;
    out.steps.push_back({ik.q, state, {}, -1});
    current = ik.q;
  }
  // Slide the free contacts onto the vertex's placement one at a time.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < here.contacts.size(); ++i) {
    if (here.parent[i] < 0 && std::abs(here.s[i] - goal.s[i]) > kSamePlace) order.push_back(i);
  }
  // A reversed order that is the same order is not tried twice.
  if (reversed && order.size() < 2) return std::nullopt;
  if (reversed) std::reverse(order.begin(), order.end());
  for (const std::size_t i : order) {
    Placement next = here;
    next.s[i] = goal.s[i];
    for (std::size_t j = i + 1; j < next.contacts.size(); ++j) {
      if (next.parent[j] < 0) continue;
      const std::optional<double> s =
          ChordPoint(poses.surface(), next.s[next.parent[j]], next.chord[j], next.side[j]);
      if (!s) return std::nullopt;
      next.s[j] = *s;
    }
    const ik::IkResult ik =
        ik::SolveIkOnSurface(poses.model(), poses.surface(), next.Targets(), current);
    if (!ik.converged || !poses.Feasible(ik.q, state)) return std::nullopt;
    const Slide slide{MovingGroup(here, static_cast<int>(i)), next.s[i] > here.s[i] ? 1 : -1};
    if (!append(here, next, current, ik.q, slide)) return std::nullopt;
    out.steps.push_back({ik.q, state, slide, -1});
    current = ik.q;
    here = next;
  }
  // Then the posture change at fixed contacts.
  if (!append(here, goal, current, target.q, {})) return std::nullopt;
  return out;
}

}  // namespace foothold::pim
