// Development tool: can skeleton5 get from sitting onto its feet (or its knees) with one foot
// on the ground and the hand on it? A flood fill over a grid of poses (shin lean, knee, hip,
// shoulder) with exact contacts: the foot pivot on flat ground (the heel for a backward lean,
// the toe for a forward one, both when flat), the elbow solved so that the hand lies exactly on
// the ground (two roots, followed while the elbow angle is continuous). A pose passes when
// nothing is below the ground and the centre of mass lies over the span of its contacts (the
// hip counts when within 1 cm of the ground: the sitting starts; the knee likewise: kneeling).
// These are necessary conditions only, so a pose the grid drops is infeasible; the goal is a
// pose whose centre of mass is over the feet (flat) or over toe and knee, so the hand can go.
//   recovery_supine_flood [--lean-step 2] [--joint-step 4] (degrees; --help for all flags)
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <numbers>
#include <queue>
#include <vector>

#include "core/kinematics/kinematics.h"
#include "core/robot/skeleton5.h"
#include "tools/recovery/tool_inputs.h"

using namespace foothold;
namespace s5 = robot::skeleton5;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kLeanLow = -120.0;  // deg: far enough forward for the knee to reach the ground
constexpr double kNear = 0.01;       // m: the hip or knee within this of the ground bears load

enum Flag : std::uint8_t { kFeasible = 1, kReleases = 2, kSitting = 4 };

// Poses on a grid of shin lean, knee, hip, shoulder and the elbow root (two per pose).
struct Grid {
  double lean_step = 2.0, step = 4.0;  // degrees
  int n[5] = {};
  long stride[5] = {};
  long total = 0;
  std::vector<std::uint8_t> cell;  // Flags of each pose; 0: it does not pass
  std::vector<float> elbow;        // the elbow angle that puts the hand on the ground

  Grid(double lean, double joints) : lean_step(lean), step(joints) {
    n[0] = static_cast<int>((90.0 - kLeanLow) / lean_step) + 1;
    n[1] = static_cast<int>(150 / step) + 1;
    n[2] = static_cast<int>(170 / step) + 1;
    n[3] = static_cast<int>(240 / step) + 1;
    n[4] = 2;
    stride[4] = 1;
    for (int d = 3; d >= 0; --d) stride[d] = stride[d + 1] * n[d + 1];
    total = stride[0] * n[0];
    cell.assign(total, 0);
    elbow.assign(total, -1.0f);
  }
};

// The flags of a pose with the hand on the ground (0 when nothing holds it up).
std::uint8_t Classify(const robot::RobotModel& model, const Eigen::VectorXd& q) {
  const kinematics::Kinematics kk(model, q);
  for (int c = 0; c < model.num_contacts(); ++c) {
    if (kk.ContactPosition(c).y() < -1e-9) return 0;
  }
  const double com = kk.CenterOfMass().x();
  const double hand = kk.ContactPosition(s5::kHandContact).x();
  const double heel = kk.ContactPosition(s5::kHeel).x(), toe = kk.ContactPosition(s5::kToe).x();
  const Eigen::Vector2d hip = kk.ContactPosition(s5::kHipContact),
                        knee = kk.ContactPosition(s5::kKneeContact);
  // On the ground: the heel when the shin leans back, the toe when it leans forward, both flat.
  const bool flat = std::abs(q[2]) < 1e-9;
  double lo = hand, hi = hand;
  if (q[2] >= 0) lo = std::min(lo, heel), hi = std::max(hi, heel);
  if (q[2] <= 0) lo = std::min(lo, toe), hi = std::max(hi, toe);
  const bool kneel = q[2] < 0 && knee.y() < kNear;
  if (kneel) lo = std::min(lo, knee.x()), hi = std::max(hi, knee.x());
  const bool sits = q[2] > 0 && hip.y() < kNear;
  if (sits) lo = std::min(lo, hip.x()), hi = std::max(hi, hip.x());
  if (com < lo || com > hi) return 0;
  std::uint8_t v = kFeasible;
  if ((flat && com >= heel && com <= toe) ||
      (kneel && com >= std::min(toe, knee.x()) && com <= std::max(toe, knee.x()))) {
    v |= kReleases;
  }
  if (sits) v |= kSitting;
  return v;
}

// Every grid pose, the foot on the ground and the elbow at each root that lays the hand down.
void Fill(const robot::RobotModel& model, Grid& g) {
  long feasible = 0, sitting = 0, releasing = 0;
  for (int l = 0; l < g.n[0]; ++l)
    for (int k = 0; k < g.n[1]; ++k)
      for (int h = 0; h < g.n[2]; ++h)
        for (int s = 0; s < g.n[3]; ++s) {
          Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
          q[2] = (kLeanLow + l * g.lean_step) * kDeg;
          q[3] = k * g.step * kDeg;
          q[4] = s5::kHipLower + h * g.step * kDeg;
          q[5] = s5::kShoulderLower + s * g.step * kDeg;
          {
            const kinematics::Kinematics k0(model, q);
            q[1] = -std::min(k0.ContactPosition(s5::kHeel).y(), k0.ContactPosition(s5::kToe).y());
          }
          const kinematics::Kinematics k0(model, q);
          // hand = elbow + L (cos(a + e), sin(a + e)): the elbow angles that put it on the ground.
          const Eigen::Vector2d el = k0.ContactPosition(s5::kElbowContact),
                                h0 = k0.ContactPosition(s5::kHandContact);
          const double length = (h0 - el).norm(), a = std::atan2(h0.y() - el.y(), h0.x() - el.x());
          const double sine = -el.y() / length;
          if (std::abs(sine) > 1.0) continue;
          const double roots[2] = {std::asin(sine), std::numbers::pi - std::asin(sine)};
          for (int b = 0; b < 2; ++b) {
            const double e = std::remainder(roots[b] - a, 2 * std::numbers::pi);
            if (e < s5::kElbowLower || e > s5::kElbowUpper) continue;
            q[6] = e;
            const std::uint8_t v = Classify(model, q);
            if (v == 0) continue;
            const long c =
                l * g.stride[0] + k * g.stride[1] + h * g.stride[2] + s * g.stride[3] + b;
            g.cell[c] = v;
            g.elbow[c] = static_cast<float>(e);
            ++feasible;
            sitting += (v & kSitting) != 0;
            releasing += (v & kReleases) != 0;
          }
        }
  std::cout << g.total << " grid cells (lean " << g.lean_step << " deg, joints " << g.step
            << " deg): " << feasible << " poses pass, " << sitting << " sit, " << releasing
            << " could let go of the hand\n";
}

// Breadth first from every sitting pose through neighbours whose elbow stays continuous.
void FloodFromSitting(const Grid& g) {
  std::vector<std::uint8_t> seen(g.total, 0);
  std::queue<long> open;
  for (long c = 0; c < g.total; ++c) {
    if (g.cell[c] & kSitting) {
      seen[c] = 1;
      open.push(c);
    }
  }
  long reached = 0, released = 0;
  double forward = 90.0;
  while (!open.empty()) {
    const long c = open.front();
    open.pop();
    ++reached;
    released += (g.cell[c] & kReleases) != 0;
    forward = std::min(forward, kLeanLow + static_cast<double>(c / g.stride[0]) * g.lean_step);
    for (int d = 0; d < 4; ++d) {
      const int i = static_cast<int>((c / g.stride[d]) % g.n[d]);
      for (int move : {-1, 1}) {
        if (i + move < 0 || i + move >= g.n[d]) continue;
        for (int b = 0; b < 2; ++b) {
          const long m = c - c % 2 + move * g.stride[d] + b;
          if (!g.cell[m] || seen[m] || std::abs(g.elbow[m] - g.elbow[c]) > 2 * g.step * kDeg) {
            continue;
          }
          seen[m] = 1;
          open.push(m);
        }
      }
    }
  }
  std::cout << "from sitting: " << reached << " poses reached (shin lean down to " << forward
            << " deg: onto the knees), " << released << " of them could let go of the hand\n";
}

}  // namespace

int main(int argc, char** argv) {
  double lean_step = 2.0, step = 4.0;
  tools::ToolInputs inputs;
  CLI::App app("Flood fill from sitting, one foot and the hand on flat ground.",
               "recovery_supine_flood");
  tools::AddInputFlags(app, inputs, /*with_ground=*/false);
  app.add_option("--lean-step", lean_step, "grid step of the shin lean (degrees)")
      ->capture_default_str();
  app.add_option("--joint-step", step, "grid step of knee, hip, shoulder (degrees)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const robot::RobotModel model = tools::OrExit(tools::LoadRobot(inputs), "robot");
  Grid grid(lean_step, step);
  Fill(model, grid);
  FloodFromSitting(grid);
  return 0;
}
