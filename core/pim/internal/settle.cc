#include "core/pim/internal/settle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "absl/strings/str_format.h"
#include "core/ik/ik.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/placement.h"

namespace foothold::pim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSampleSpacing = 0.005;  // m along a link when looking for its lowest point

struct Height {
  double distance = kInf;  // signed distance to the ground (negative: below it)
  std::string where;
};

// The lowest point of the body: contacts, and the links sampled along their segments.
Height LowestPoint(const PoseChecker& poses, const kinematics::Kinematics& k) {
  const robot::RobotModel& model = poses.model();
  Height low;
  auto consider = [&](const Eigen::Vector2d& p, const std::string& where) {
    const double d = poses.surface().SignedDistance(p);
    if (d < low.distance) low = {d, where};
  };
  for (int c = 0; c < model.num_contacts(); ++c)
    consider(k.ContactPosition(c), model.contacts()[c].name);
  for (const robot::BodySegment& s : model.body_segments()) {
    const Eigen::Vector2d a = k.Point(s.link, s.a), b = k.Point(s.link, s.b);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kSampleSpacing)));
    for (int i = 0; i <= n; ++i)
      consider(a + (b - a) * (static_cast<double>(i) / n), model.links()[s.link].name);
  }
  return low;
}

// The contact sets to try: all candidates, then without one, then without two of those that
// were above the ground (highest first), never empty.
std::vector<std::vector<int>> ContactSets(const std::vector<int>& candidates,
                                          const std::vector<double>& distance) {
  std::vector<int> above;
  for (int c : candidates) {
    if (distance[c] > 0.0) above.push_back(c);
  }
  std::stable_sort(above.begin(), above.end(),
                   [&](int a, int b) { return distance[a] > distance[b]; });
  auto without = [&](std::initializer_list<int> drop) {
    std::vector<int> set;
    for (int c : candidates) {
      if (std::find(drop.begin(), drop.end(), c) == drop.end()) set.push_back(c);
    }
    return set;
  };
  std::vector<std::vector<int>> sets = {candidates};
  for (std::size_t i = 0; i < above.size(); ++i) sets.push_back(without({above[i]}));
  for (std::size_t i = 0; i < above.size(); ++i) {
    for (std::size_t j = i + 1; j < above.size(); ++j)
      sets.push_back(without({above[i], above[j]}));
  }
  std::erase_if(sets, [](const std::vector<int>& s) { return s.empty(); });
  return sets;
}

// How far each named point moves from `from` to `to`.
std::vector<double> Moves(const PoseChecker& poses, const Eigen::VectorXd& from,
                          const Eigen::VectorXd& to) {
  const std::vector<Eigen::Vector2d> a = poses.points().Positions(from),
                                     b = poses.points().Positions(to);
  std::vector<double> moves(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) moves[i] = (b[i] - a[i]).norm();
  return moves;
}

absl::Status ValidateSettle(const PoseChecker& poses, const Eigen::VectorXd& q, double tolerance,
                            const std::string& what) {
  if (!(tolerance >= 0.0 && tolerance <= kMaxSettleTolerance)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: the settle tolerance must be in [0, %g] m, got %g", what,
                        kMaxSettleTolerance, tolerance));
  }
  if (q.size() != poses.model().num_dofs() || !q.allFinite()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: expected %d finite values (x, z, pitch, joints)", what, poses.model().num_dofs()));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<Settled> SettleOnGround(const PoseChecker& poses, const Eigen::VectorXd& q,
                                       double tolerance, const std::string& what) {
  if (absl::Status valid = ValidateSettle(poses, q, tolerance, what); !valid.ok()) return valid;
  const robot::RobotModel& model = poses.model();
  Settled out;
  out.q = q;
  out.moves.assign(poses.points().size(), 0.0);
  const ContactState touching = poses.Touching(q);
  std::string why;
  if (touching != 0 && poses.Feasible(q, touching, {}, nullptr, &why)) {
    out.rests = true;
    out.state = touching;
    return out;
  }
  const kinematics::Kinematics k(model, q);
  const Height low = LowestPoint(poses, k);
  if (low.distance < -PoseChecker::kContactTolerance - tolerance) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: the pose is below the ground (%s %.4g m under it), deeper than the settle tolerance "
        "of %g m; lay it on the ground",
        what, low.where, -low.distance, tolerance));
  }
  std::vector<double> distance(model.num_contacts());
  std::vector<int> candidates;
  int lowest = 0;
  for (int c = 0; c < model.num_contacts(); ++c) {
    distance[c] = poses.surface().SignedDistance(k.ContactPosition(c));
    if (distance[c] < distance[lowest]) lowest = c;
    if (distance[c] <= tolerance + PoseChecker::kContactTolerance) candidates.push_back(c);
  }
  if (candidates.empty()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: no contact point is within the settle tolerance of %g m of the ground (the lowest, "
        "%s, is %.4g m above it, %.4g m beyond the tolerance); a recovery pose rests on the ground",
        what, tolerance, model.contacts()[lowest].name, distance[lowest],
        distance[lowest] - tolerance));
  }
  double too_far = kInf;
  std::string too_far_point;
  const ContactGeometry geometry(model);
  for (const std::vector<int>& set : ContactSets(candidates, distance)) {
    ContactState wanted = 0;
    for (int c : set) wanted = With(wanted, c);
    const std::optional<Placement> placement =
        NearestPlacement(wanted, k, poses.surface(), geometry);
    if (!placement) continue;
    const ik::IkResult r = ik::SolveIkOnSurface(model, poses.surface(), placement->Targets(), q);
    if (!r.converged) continue;
    const ContactState state = poses.Touching(r.q);
    std::string reason;
    if (state == 0 || !poses.Feasible(r.q, state, {}, nullptr, &reason)) {
      if (why.empty() || set.size() == candidates.size()) why = reason;
      continue;
    }
    const std::vector<double> moves = Moves(poses, q, r.q);
    const auto most = std::max_element(moves.begin(), moves.end());
    if (*most > tolerance + 1e-9) {
      if (*most < too_far) {
        too_far = *most;
        too_far_point = poses.points().names()[most - moves.begin()];
      }
      continue;
    }
    if (!out.rests || *most < out.max_move) {
      out = Settled{true, "", r.q, state, *most, moves};
    }
  }
  if (out.rests) return out;
  if (too_far < kInf) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: settling it on the ground would move %s by %.4g m, more than the settle tolerance of "
        "%g m",
        what, too_far_point, too_far, tolerance));
  }
  out.reason = why.empty() ? "no placement of its contacts on the ground converged" : why;
  return out;
}

}  // namespace foothold::pim
