#include "core/pim/internal/named_poses.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/ik/ik.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/placement.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/sampling.h"
#include "core/pim/internal/standing.h"

namespace foothold::pim {
namespace {

constexpr double kPi = std::numbers::pi;
// On uneven ground a pose that does not fit at the middle is tried this far apart, this many
// times each way.
constexpr double kPlaceSpacing = 0.1;  // m of arc length
constexpr int kPlaces = 10;

// A pose before it meets the ground: joints and base pitch set. (IK then moves every joint,
// as little as its damping allows: folded legs stay nearly folded.)
struct Shape {
  Eigen::VectorXd q;
};

// The angle, in link i's own frame, of its axis: from its origin to where it ends (the next
// joint, or for the last link its distal point).
double AxisAngle(const robot::RobotModel& model, int link) {
  const Eigen::Vector2d end =
      link + 1 < model.num_links() ? model.joints()[link].origin : model.distal_point(link);
  return std::atan2(end.y(), end.x());
}

// A value of joint j congruent to `target` modulo a turn within its limits, else the limit
// nearest to it.
double WithinLimits(const robot::Joint& j, double target) {
  for (int turns = -2; turns <= 2; ++turns) {
    const double v = target + turns * 2 * kPi;
    if (v >= j.lower && v <= j.upper) return v;
  }
  const double t = std::remainder(target, 2 * kPi);
  return std::abs(t - j.lower) <= std::abs(t - j.upper) ? j.lower : j.upper;
}

// The value of joint j that turns link j + 1's axis to `relative` from link j's axis.
double JointFor(const robot::RobotModel& model, int j, double relative) {
  const robot::Joint& joint = model.joints()[j];
  return WithinLimits(
      joint,
      (AxisAngle(model, j) + relative - AxisAngle(model, j + 1) - joint.offset) / joint.direction);
}

// World angle of link i's axis at q.
double WorldAxis(const robot::RobotModel& model, const Eigen::VectorXd& q, int link) {
  return kinematics::Kinematics(model, q).link_frame(link).angle + AxisAngle(model, link);
}

// The link a curled robot kneels on: the first leg link (below the upright link) at least half
// as long as the longest of them.
int KneelingLink(const robot::RobotModel& model, int upright) {
  auto length = [&](int link) {
    const Eigen::Vector2d end = model.joints()[link].origin;
    return end.norm();
  };
  double longest = 0.0;
  for (int i = 0; i < upright; ++i) longest = std::max(longest, length(i));
  for (int i = 0; i < upright; ++i) {
    if (length(i) >= 0.5 * longest) return i;
  }
  return 0;
}

// The shapes of a pose, the preferred first.
absl::StatusOr<std::vector<Shape>> ShapesOf(const robot::RobotModel& model,
                                            const StandingGoal& standing, const std::string& name) {
  Shape shape;
  shape.q = ReferencePose(model, standing.feet);
  const int u = standing.upright_link;
  const int d0 = robot::kBaseDofs;
  if (name == "prone" || name == "supine") {
    // The arm stretched beyond the head (continuing the upright link), the legs straight; where
    // that does not fit the ground, the arm along the body as it hangs when standing.
    Shape along = shape;
    for (int j = u; j < model.num_joints(); ++j) shape.q[d0 + j] = JointFor(model, j, 0.0);
    std::vector<Shape> shapes = {shape, along};
    for (Shape& s : shapes) {
      // The front is +x when standing: turning the upright link's axis to +x puts the front
      // down (prone); to -x, up (supine).
      s.q[2] += (name == "prone" ? 0.0 : kPi) - WorldAxis(model, s.q, u);
    }
    return shapes;
  }
  if (name == "curled") {
    // Kneeling on the shins: the first leg link at least half as long as the longest (a foot
    // before it keeps its standing angle, toes tucked under); the joints from its far end to
    // the upright link start folded at their limits.
    const int shin = KneelingLink(model, u);
    for (int j = shin; j < u; ++j) {
      const robot::Joint& joint = model.joints()[j];
      if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper)) {
        return absl::FailedPreconditionError(
            absl::StrCat("pose 'curled' folds the leg joints to their limits, and joint ",
                         joint.name, " has none"));
      }
      shape.q[d0 + j] = std::abs(joint.lower) > std::abs(joint.upper) ? joint.lower : joint.upper;
    }
    // The arm points forward from the upright link (a quarter turn towards the front), then
    // straight.
    for (int j = u; j < model.num_joints(); ++j)
      shape.q[d0 + j] = JointFor(model, j, j == u ? -kPi / 2 : 0.0);
    // The shin lies on its front.
    shape.q[2] += -WorldAxis(model, shape.q, shin);
    return std::vector<Shape>{shape};
  }
  if (name == "side") {
    return absl::InvalidArgumentError(
        "start pose 'side': a planar robot moves in its sagittal plane and cannot lie on its side; "
        "the nearest planar pose is 'curled' (folded on the knees); give another pose or a "
        "configuration");
  }
  return absl::InvalidArgumentError(
      absl::StrCat("start pose '", name, "' is not one of: ", absl::StrJoin(PoseNames(), ", ")));
}

// The shape moved over arc length s of the profile and down until its lowest contact touches.
Eigen::VectorXd Drop(const robot::RobotModel& model, const geometry::Surface& ground, double s,
                     Eigen::VectorXd q) {
  kinematics::Kinematics k(model, q);
  double lo = INFINITY, hi = -INFINITY;
  for (int c = 0; c < model.num_contacts(); ++c) {
    lo = std::min(lo, k.ContactPosition(c).x());
    hi = std::max(hi, k.ContactPosition(c).x());
  }
  const Eigen::Vector2d middle = ground.PointAt(s).position;
  q[0] += middle.x() - 0.5 * (lo + hi);
  q[1] += middle.y() - k.ContactPosition(0).y();
  for (int pass = 0; pass < 6; ++pass) {
    k.Update(q);
    double lowest = INFINITY;
    for (int c = 0; c < model.num_contacts(); ++c)
      lowest = std::min(lowest, ground.SignedDistance(k.ContactPosition(c)));
    q[1] -= lowest;
  }
  return q;
}

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// The contacts on the ground side of the dropped pose: per link, those on the lower convex
// hull of its contacts; in chain order, along each link from its origin.
std::vector<int> GroundSide(const robot::RobotModel& model, const Eigen::VectorXd& q) {
  const kinematics::Kinematics k(model, q);
  std::vector<int> out;
  for (int link = 0; link < model.num_links(); ++link) {
    std::vector<int> on;
    for (int c = 0; c < model.num_contacts(); ++c) {
      if (model.contacts()[c].link == link) on.push_back(c);
    }
    std::sort(on.begin(), on.end(), [&](int a, int b) {
      const Eigen::Vector2d pa = k.ContactPosition(a), pb = k.ContactPosition(b);
      return pa.x() != pb.x() ? pa.x() < pb.x() : pa.y() < pb.y();
    });
    std::vector<int> hull;  // Andrew's monotone chain, lower half
    for (int c : on) {
      // Of points one above the other only the lowest (sorted first) can be on the lower hull.
      if (!hull.empty() &&
          std::abs(k.ContactPosition(c).x() - k.ContactPosition(hull.back()).x()) < 1e-9)
        continue;
      while (hull.size() >= 2 &&
             Cross(k.ContactPosition(hull[hull.size() - 2]), k.ContactPosition(hull.back()),
                   k.ContactPosition(c)) <= 1e-12) {
        hull.pop_back();
      }
      hull.push_back(c);
    }
    std::sort(hull.begin(), hull.end(), [&](int a, int b) {
      return model.contacts()[a].local.norm() < model.contacts()[b].local.norm();
    });
    out.insert(out.end(), hull.begin(), hull.end());
  }
  return out;
}

// Layouts to try: all ground-side contacts, then without one, then without two of them (the
// highest first; the first contact, where the pose is anchored, always stays).
std::vector<std::vector<int>> Layouts(const robot::RobotModel& model, const Eigen::VectorXd& q,
                                      const geometry::Surface& ground,
                                      const std::vector<int>& side) {
  const kinematics::Kinematics k(model, q);
  std::vector<std::size_t> order;
  for (std::size_t i = 1; i < side.size(); ++i) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return ground.SignedDistance(k.ContactPosition(side[a])) >
           ground.SignedDistance(k.ContactPosition(side[b]));
  });
  auto without = [&](std::vector<std::size_t> drop) {
    std::vector<int> held;
    for (std::size_t i = 0; i < side.size(); ++i) {
      if (std::find(drop.begin(), drop.end(), i) == drop.end()) held.push_back(side[i]);
    }
    return held;
  };
  std::vector<std::vector<int>> layouts = {side};
  for (std::size_t a : order) layouts.push_back(without({a}));
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t j = i + 1; j < order.size(); ++j)
      layouts.push_back(without({order[i], order[j]}));
  }
  return layouts;
}

}  // namespace

std::vector<std::string> PoseNames() { return {"prone", "supine", "curled"}; }

absl::StatusOr<Eigen::VectorXd> NamedPose(const robot::RobotModel& model,
                                          const geometry::Surface& ground,
                                          const std::string& name) {
  absl::StatusOr<StandingGoal> standing = StandingFor(model);
  if (!standing.ok() && (name == "prone" || name == "supine" || name == "curled")) {
    return absl::FailedPreconditionError(absl::StrCat("pose '", name,
                                                      "' is defined from the robot's standing "
                                                      "pose: ",
                                                      standing.status().message()));
  }
  absl::StatusOr<std::vector<Shape>> shapes =
      ShapesOf(model, standing.ok() ? *standing : StandingGoal{}, name);
  if (!shapes.ok()) return shapes.status();
  const PoseChecker poses(model, ground, model.torque_limits());
  const ContactGeometry geometry(model);
  std::string why = "no layout of its contacts on the ground converged";
  // The middle of the profile first; on uneven ground, places nearby where the body fits.
  const double middle = 0.5 * ground.total_length();
  for (std::size_t variant = 0; variant < shapes->size(); ++variant) {
    for (int step = 0; step <= 2 * kPlaces; ++step) {
      const double s = middle + (step % 2 == 1 ? 1 : -1) * ((step + 1) / 2) * kPlaceSpacing;
      if (s < 0.0 || s > ground.total_length()) continue;
      const Eigen::VectorXd dropped = Drop(model, ground, s, (*shapes)[variant].q);
      for (const std::vector<int>& layout :
           Layouts(model, dropped, ground, GroundSide(model, dropped))) {
        ContactState state = 0;
        for (int c : layout) state = With(state, c);
        const std::optional<Placement> placement =
            NearestPlacement(state, kinematics::Kinematics(model, dropped), ground, geometry);
        if (!placement) continue;
        const ik::IkResult r = ik::SolveIkOnSurface(model, ground, placement->Targets(), dropped);
        if (!r.converged) continue;
        std::string bad;
        if (poses.Feasible(r.q, poses.Touching(r.q), {}, nullptr, &bad)) return r.q;
        if (step == 0 && variant == 0) why = bad;
      }
      if (IsStraightProfile(ground)) break;  // every place is the same there
    }
  }
  return absl::FailedPreconditionError(
      absl::StrCat("pose '", name, "' cannot rest on ground ", ground.name(), ": ", why));
}

}  // namespace foothold::pim
