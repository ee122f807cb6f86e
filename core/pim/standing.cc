#include "core/pim/standing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "core/kinematics/kinematics.h"
#include "core/pim/pose_check.h"
#include "core/pim/sampling.h"

namespace foothold::pim {

bool UprightAndHigh(const robot::RobotModel& model, const geometry::Surface& surface,
                    const StandingGoal& standing, const Eigen::VectorXd& q) {
  const kinematics::Kinematics k(model, q);
  const double tilt = std::abs(std::remainder(k.link_frame(standing.upright_link).angle, 2.0 * std::numbers::pi));
  return tilt <= standing.upright_tolerance &&
         surface.SignedDistance(k.ContactPosition(standing.height_point)) >= standing.min_height;
}

namespace {

// Values a joint takes in the grid: n evenly spread over its range, ends excluded.
std::vector<double> Grid(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 1; i <= n; ++i) v.push_back(lo + (hi - lo) * i / (n + 1));
  if (lo <= 0.0 && hi >= 0.0) v.push_back(0.0);
  return v;
}

}  // namespace

std::vector<Eigen::VectorXd> StandingPoses(const robot::RobotModel& model,
                                           const geometry::Surface& surface,
                                           const StandingGoal& standing, double step,
                                           int per_place) {
  const std::vector<int> feet = ActiveContacts(standing.feet);
  std::vector<Eigen::VectorXd> out;
  // The feet must be on the floating base so that placing the base places them.
  if (feet.size() != 2 || standing.upright_link < 1 || standing.upright_link >= model.num_links()) return out;
  for (int c : feet) {
    if (model.contacts()[c].link != 0) return out;
  }
  const Eigen::Vector2d a = model.contacts()[feet[0]].local, b = model.contacts()[feet[1]].local;
  const double foot = (b - a).norm();
  const PoseChecker poses(model, surface, model.torque_limits());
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
      const double pitch = std::atan2((p1 - p0).y(), (p1 - p0).x()) - std::atan2((b - a).y(), (b - a).x());
      const Eigen::Rotation2Dd turn(pitch);
      // Every joint but `solved` on a grid: finer below the upright link, coarse above it.
      std::vector<std::vector<double>> values(model.num_joints());
      for (int j = 0; j < model.num_joints(); ++j) {
        const int d = robot::kBaseDofs + j;
        values[j] = j == solved ? std::vector<double>{0.0} : Grid(lo[d], hi[d], j < solved ? 6 : 2);
      }
      std::vector<std::pair<double, Eigen::VectorXd>> found;
      std::vector<int> pick(model.num_joints(), 0);
      for (;;) {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_dofs());
        q[2] = pitch;
        q.head<2>() = p0 - turn * a;
        for (int j = 0; j < model.num_joints(); ++j) q[robot::kBaseDofs + j] = values[j][pick[j]];
        // Turn the upright link vertical with the joint under it (planar: angles add).
        const kinematics::Kinematics k(model, q);
        const double tilt = std::remainder(k.link_frame(standing.upright_link).angle, 2.0 * std::numbers::pi);
        const int d = robot::kBaseDofs + solved;
        q[d] -= tilt / model.joints()[solved].direction;
        double ratio = 0.0;
        if (q[d] >= lo[d] && q[d] <= hi[d] && poses.Touching(q) == standing.feet &&
            UprightAndHigh(model, surface, standing, q) && poses.Feasible(q, standing.feet, {}, &ratio)) {
          found.emplace_back(ratio, q);
        }
        int j = 0;
        while (j < model.num_joints() && ++pick[j] == static_cast<int>(values[j].size())) pick[j++] = 0;
        if (j == model.num_joints()) break;
      }
      std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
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
