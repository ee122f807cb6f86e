#include "core/pim/internal/standing.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/sampling.h"

namespace foothold::pim {

namespace {

constexpr double kMinHeightShare = 0.8;  // of the height point's height when standing upright

// The feet: the two lowest contacts of the base link in its own frame (the URDF stands the
// robot up with its base frame level), or fewer.
std::vector<int> BaseFeet(const robot::RobotModel& model) {
  std::vector<int> base;
  for (int c = 0; c < model.num_contacts(); ++c) {
    if (model.contacts()[c].link == 0) base.push_back(c);
  }
  std::stable_sort(base.begin(), base.end(), [&](int a, int b) {
    return model.contacts()[a].local.y() < model.contacts()[b].local.y() - 1e-12;
  });
  if (base.size() > 2) base.resize(2);
  return base;
}

}  // namespace

Eigen::VectorXd ReferencePose(const robot::RobotModel& model, ContactState feet) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_dofs());
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  for (int d = robot::kBaseDofs; d < model.num_dofs(); ++d) q[d] = std::clamp(0.0, lo[d], hi[d]);
  const std::vector<int> f = ActiveContacts(feet);
  if (f.size() == 2) {
    const Eigen::Vector2d a = model.contacts()[f[0]].local, b = model.contacts()[f[1]].local;
    q[2] = -std::atan2(b.y() - a.y(), b.x() - a.x());
    if (b.x() < a.x()) q[2] += std::numbers::pi;  // the feet level, the base above them
  }
  const kinematics::Kinematics k(model, q);
  double lowest = std::numeric_limits<double>::infinity();
  for (int c : f) lowest = std::min(lowest, k.ContactPosition(c).y());
  if (std::isfinite(lowest)) q[1] -= lowest;
  return q;
}

absl::StatusOr<StandingGoal> StandingFor(const robot::RobotModel& model) {
  const std::optional<int> heel = model.FindContact("heel"), toe = model.FindContact("toe");
  const std::optional<int> hip = model.FindContact("hip");
  const std::optional<int> torso = model.FindLink("torso");
  StandingGoal g;
  const bool named = heel && toe && hip && torso;
  if (named) {
    g.feet = With(With(0, *heel), *toe);
    g.upright_link = *torso;
  } else {
    const std::vector<int> feet = BaseFeet(model);
    if (feet.size() < 2) {
      return absl::FailedPreconditionError(absl::StrCat(
          "robot ", model.name(), " has no standing goal: its base link (", model.links()[0].name,
          ") needs two contacts to stand on; give a goal configuration instead"));
    }
    g.feet = With(With(0, feet[0]), feet[1]);
    for (int i = 1; i < model.num_links(); ++i) {
      if (model.links()[i].mass > model.links()[g.upright_link].mass) g.upright_link = i;
    }
  }
  const Eigen::VectorXd reference = ReferencePose(model, g.feet);
  const kinematics::Kinematics k(model, reference);
  g.upright_angle = k.link_frame(g.upright_link).angle;
  if (named) {
    g.height_point = *hip;
  } else {
    const Eigen::Vector2d origin = k.link_frame(g.upright_link).origin;
    double nearest = std::numeric_limits<double>::infinity();
    for (int c = 0; c < model.num_contacts(); ++c) {
      const double d = (k.ContactPosition(c) - origin).norm();
      if (d < nearest) {
        nearest = d;
        g.height_point = c;
      }
    }
  }
  g.min_height = kMinHeightShare * k.ContactPosition(g.height_point).y();
  return g;
}

bool UprightAndHigh(const robot::RobotModel& model, const geometry::Surface& surface,
                    const StandingGoal& standing, const Eigen::VectorXd& q) {
  const kinematics::Kinematics k(model, q);
  const double tilt = std::abs(std::remainder(
      k.link_frame(standing.upright_link).angle - standing.upright_angle, 2.0 * std::numbers::pi));
  return tilt <= standing.upright_tolerance &&
         surface.SignedDistance(k.ContactPosition(standing.height_point)) >= standing.min_height;
}

bool CentredOverFeet(const robot::RobotModel& model, const StandingGoal& standing,
                     const Eigen::VectorXd& q) {
  const kinematics::Kinematics k(model, q);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int c : ActiveContacts(standing.feet)) {
    lo = std::min(lo, k.ContactPosition(c).x());
    hi = std::max(hi, k.ContactPosition(c).x());
  }
  const double com = k.CenterOfMass().x();
  return com >= lo + standing.support_margin && com <= hi - standing.support_margin;
}

namespace {

// Values a joint takes in the grid: n evenly spread over its range, ends excluded.
std::vector<double> Grid(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 1; i <= n; ++i) v.push_back(lo + (hi - lo) * i / (n + 1));
  if (lo <= 0.0 && hi >= 0.0) v.push_back(0.0);
  return v;
}

// fn(point) for every point of the grid `values` (one list per joint), in order; a grid of more
// than kMaxGridPoints points (a robot of many joints) is visited at kMaxGridPoints of them,
// drawn with a fixed seed, so that the work stays bounded and the answer deterministic.
constexpr std::size_t kMaxGridPoints = 4096;
template <typename Fn>
void ForEachGridPoint(const std::vector<std::vector<double>>& values, const Fn& fn) {
  double size = 1.0;
  for (const std::vector<double>& v : values) size *= static_cast<double>(v.size());
  std::vector<double> point(values.size());
  if (size > static_cast<double>(kMaxGridPoints)) {
    std::mt19937 rng(1);
    for (std::size_t n = 0; n < kMaxGridPoints; ++n) {
      for (std::size_t j = 0; j < values.size(); ++j)
        point[j] = values[j][rng() % values[j].size()];
      fn(point);
    }
    return;
  }
  std::vector<std::size_t> pick(values.size(), 0);
  for (;;) {
    for (std::size_t j = 0; j < values.size(); ++j) point[j] = values[j][pick[j]];
    fn(point);
    std::size_t j = 0;
    while (j < values.size() && ++pick[j] == values[j].size()) pick[j++] = 0;
    if (j == values.size()) return;
  }
}

}  // namespace

std::vector<Eigen::VectorXd> StandingPoses(const robot::RobotModel& model,
                                           const geometry::Surface& surface,
                                           const StandingGoal& standing, double step,
                                           int per_place) {
  const std::vector<int> feet = ActiveContacts(standing.feet);
  std::vector<Eigen::VectorXd> out;
  // The feet must be on the floating base so that placing the base places them.
  if (feet.size() != 2 || standing.upright_link < 1 || standing.upright_link >= model.num_links())
    return out;
  for (int c : feet) {
    if (model.contacts()[c].link != 0) return out;
  }
  const Eigen::Vector2d a = model.contacts()[feet[0]].local, b = model.contacts()[feet[1]].local;
  const double foot = (b - a).norm();
  const PoseChecker poses(model, surface, model.torque_limits(), standing.support_margin);
  const int solved = standing.upright_link - 1;  // the joint right under the upright link
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();

  std::vector<double> anchors;
  if (IsStraightProfile(surface)) {
    anchors.push_back(AnchorHome(surface));
  } else {
    for (double s = step; s < surface.total_length() - step; s += step) anchors.push_back(s);
  }
  for (double s0 : anchors) {
    for (int side : {+1, -1}) {
      const std::optional<double> s1 = ChordPoint(surface, s0, foot, side);
      if (!s1) continue;
      const Eigen::Vector2d p0 = surface.PointAt(s0).position, p1 = surface.PointAt(*s1).position;
      const double pitch =
          std::atan2((p1 - p0).y(), (p1 - p0).x()) - std::atan2((b - a).y(), (b - a).x());
      const Eigen::Rotation2Dd turn(pitch);
      // Every joint but `solved` on a grid: finer below the upright link, coarse above it.
      std::vector<std::vector<double>> values(model.num_joints());
      for (int j = 0; j < model.num_joints(); ++j) {
        const int d = robot::kBaseDofs + j;
        values[j] = j == solved ? std::vector<double>{0.0} : Grid(lo[d], hi[d], j < solved ? 6 : 2);
      }
      std::vector<std::pair<double, Eigen::VectorXd>> found;
      ForEachGridPoint(values, [&](const std::vector<double>& joints) {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_dofs());
        q[2] = pitch;
        q.head<2>() = p0 - turn * a;
        for (int j = 0; j < model.num_joints(); ++j) q[robot::kBaseDofs + j] = joints[j];
        // Turn the upright link vertical with the joint under it (planar: angles add).
        const kinematics::Kinematics k(model, q);
        const double tilt =
            std::remainder(k.link_frame(standing.upright_link).angle - standing.upright_angle,
                           2.0 * std::numbers::pi);
        const int d = robot::kBaseDofs + solved;
        q[d] -= tilt / model.joints()[solved].direction;
        double ratio = 0.0;
        if (q[d] >= lo[d] && q[d] <= hi[d] && poses.Touching(q) == standing.feet &&
            UprightAndHigh(model, surface, standing, q) && CentredOverFeet(model, standing, q) &&
            poses.Feasible(q, standing.feet, {}, &ratio)) {
          found.emplace_back(ratio, q);
        }
      });
      std::stable_sort(found.begin(), found.end(),
                       [](const auto& x, const auto& y) { return x.first < y.first; });
      int kept = 0;
      std::vector<Eigen::VectorXd> here;
      for (const auto& [ratio, q] : found) {
        if (kept >= per_place) break;
        bool distinct = true;
        for (const Eigen::VectorXd& o : here) distinct = distinct && poses.Travel(q, o) > 0.05;
        if (!distinct) continue;
        here.push_back(q);
        ++kept;
      }
      out.insert(out.end(), here.begin(), here.end());
    }
  }
  return out;
}

}  // namespace foothold::pim
