// Development tool: can skeleton5 get from sitting onto its feet while a foot stays on the
// ground? A flood fill over a grid of poses (shin lean, knee, hip, shoulder, elbow) with the
// foot pivot on flat ground (the heel for a backward lean, the toe for a forward one),
// checking only necessary conditions: nothing below the ground and the centre of mass over
// the span of the points that touch it. "Touching" is generous (within kTouch), so a pose the
// grid calls infeasible really is; a path the grid finds still needs a real check.
//   pim_supine_flood [grid degrees]
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <numbers>
#include <queue>
#include <vector>

#include "core/kinematics/kinematics.h"
#include "core/robot/skeleton5.h"
#include "tests/pim/test_data.h"

using namespace foothold;
namespace s5 = robot::skeleton5;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTouch = 0.025;  // m

struct Axis {
  double lo, hi, step;
  int n() const { return static_cast<int>(std::floor((hi - lo) / step + 1e-9)) + 1; }
  double at(int i) const { return lo + i * step; }
};

}  // namespace

int main(int argc, char** argv) {
  const double g = argc > 1 ? std::atof(argv[1]) : 10.0;
  const robot::RobotModel model = pim::LoadSkeleton5();
  const std::array<Axis, 5> axes = {Axis{-90 * kDeg, 90 * kDeg, g / 2 * kDeg},
                                    Axis{s5::kKneeLower, s5::kKneeUpper, g * kDeg},
                                    Axis{s5::kHipLower, s5::kHipUpper, g * kDeg},
                                    Axis{s5::kShoulderLower, s5::kShoulderUpper, g * kDeg},
                                    Axis{s5::kElbowLower, s5::kElbowUpper, g * kDeg}};
  std::array<int, 5> n{};
  long total = 1;
  for (int d = 0; d < 5; ++d) total *= (n[d] = axes[d].n());
  // 0 infeasible, 1 feasible, 2 feasible and standing on feet/knees alone, |4: sitting start.
  std::vector<std::uint8_t> cell(total, 0);
  std::array<int, 5> idx{};
  long feasible = 0, starts = 0, goals = 0;
  for (long c = 0; c < total; ++c) {
    long r = c;
    for (int d = 4; d >= 0; --d) {
      idx[d] = static_cast<int>(r % n[d]);
      r /= n[d];
    }
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    q[2] = axes[0].at(idx[0]);
    for (int j = 0; j < 4; ++j) q[3 + j] = axes[1 + j].at(idx[1 + j]);
    kinematics::Kinematics k(model, q);
    // Pivot: put the lowest point of the foot on the ground.
    const double lift = std::min(k.ContactPosition(s5::kHeel).y(), k.ContactPosition(s5::kToe).y());
    q[1] = -lift;
    k = kinematics::Kinematics(model, q);
    double lo = 1e9, hi = -1e9, zmin = 1e9;
    std::array<bool, 7> touch{};
    for (int p = 0; p < model.num_contacts(); ++p) {
      const Eigen::Vector2d x = k.ContactPosition(p);
      zmin = std::min(zmin, x.y());
      if (x.y() > kTouch) continue;
      touch[p] = true;
      lo = std::min(lo, x.x());
      hi = std::max(hi, x.x());
    }
    if (zmin < -1e-9) continue;
    const double com = k.CenterOfMass().x();
    if (!(com >= lo && com <= hi && hi - lo > 0.01)) continue;
    std::uint8_t v = 1;
    ++feasible;
    // The standing side: on flat feet, or kneeling on toe and knee, with nothing else needed.
    auto over = [&](int a, int b) {
      const double xa = k.ContactPosition(a).x(), xb = k.ContactPosition(b).x();
      return touch[a] && touch[b] && com >= std::min(xa, xb) && com <= std::max(xa, xb);
    };
    if (over(s5::kHeel, s5::kToe) || over(s5::kToe, s5::kKneeContact)) {
      v |= 2;
      ++goals;
    }
    if (k.ContactPosition(s5::kHipContact).y() <= kTouch && k.ContactPosition(s5::kHeel).y() <= kTouch &&
        q[2] > 0.0) {
      v |= 4;
      ++starts;
    }
    cell[c] = v;
  }
  std::cout << total << " grid poses at " << g << " deg: " << feasible << " pass, " << starts
            << " sitting, " << goals << " on the feet or knees alone\n";
  std::vector<long> stride(5);
  stride[4] = 1;
  for (int d = 3; d >= 0; --d) stride[d] = stride[d + 1] * n[d + 1];
  std::vector<std::uint8_t> seen(total, 0);
  std::vector<long> parent(total, -1);
  long first_goal = -1;
  std::queue<long> open;
  for (long c = 0; c < total; ++c) {
    if (cell[c] & 4) {
      seen[c] = 1;
      open.push(c);
    }
  }
  long reached = 0, goal_reached = 0;
  double best_lean = -1e9;
  while (!open.empty()) {
    const long c = open.front();
    open.pop();
    ++reached;
    if (cell[c] & 2) {
      ++goal_reached;
      if (first_goal < 0) first_goal = c;
    }
    for (int d = 0; d < 5; ++d) {
      const int i = static_cast<int>((c / stride[d]) % n[d]);
      for (int step : {-1, 1}) {
        if (i + step < 0 || i + step >= n[d]) continue;
        const long m = c + step * stride[d];
        if (!cell[m] || seen[m]) continue;
        seen[m] = 1;
        parent[m] = c;
        open.push(m);
      }
    }
    best_lean = std::max(best_lean, -axes[0].at(static_cast<int>((c / stride[0]) % n[0])));
  }
  std::cout << "from sitting: " << reached << " poses reached, " << goal_reached
            << " of them on the feet or knees alone; most forward shin lean " << best_lean / kDeg << " deg\n";
  if (first_goal >= 0) {
    // The path, one line per change of the touching set.
    std::vector<long> path;
    for (long c = first_goal; c >= 0; c = parent[c]) path.push_back(c);
    std::string last;
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
      std::array<int, 5> ix{};
      for (int d = 0; d < 5; ++d) ix[d] = static_cast<int>((*it / stride[d]) % n[d]);
      q[2] = axes[0].at(ix[0]);
      for (int j = 0; j < 4; ++j) q[3 + j] = axes[1 + j].at(ix[1 + j]);
      kinematics::Kinematics k(model, q);
      q[1] = -std::min(k.ContactPosition(s5::kHeel).y(), k.ContactPosition(s5::kToe).y());
      k = kinematics::Kinematics(model, q);
      std::string touching;
      const char* names[] = {"heel", "toe", "knee", "hip", "shoulder", "elbow", "hand"};
      for (int p = 0; p < 7; ++p) {
        if (k.ContactPosition(p).y() <= kTouch) touching += std::string(touching.empty() ? "" : "+") + names[p];
      }
      if (touching != last) {
        std::cout << "  " << touching << ": lean " << q[2] / kDeg << " knee " << q[3] / kDeg << " hip " << q[4] / kDeg
                  << " shoulder " << q[5] / kDeg << " elbow " << q[6] / kDeg << ", com x " << k.CenterOfMass().x()
                  << ", hip z " << k.ContactPosition(s5::kHipContact).y() << "\n";
        last = touching;
      }
    }
    std::cout << path.size() << " grid steps\n";
  }
  return 0;
}
