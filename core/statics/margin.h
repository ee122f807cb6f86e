// Stability margin: a pose a robot can hold is not on the edge of its support.
//
// A pose holds margin m under torque limits L when it stays in static equilibrium (friction
// cones, L) with its whole mass distribution displaced horizontally by any delta in [-m, m]
// (every link's centre of mass moved by delta along world x; G(q) changes by
// delta * Kinematics::GravityShiftRate()). The equilibria of one pose and contact set form a
// convex set in (delta, forces), so the two ends delta = +m and delta = -m decide it: between
// them the average of the two end equilibria balances. On the feet alone on flat ground this is
// "the centre of mass lies inside the heel-toe support by at least m".
//
// A margin of 0 is plain equilibrium (one LP); m > 0 costs one LP per end.
#ifndef FOOTHOLD_CORE_STATICS_MARGIN_H_
#define FOOTHOLD_CORE_STATICS_MARGIN_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/statics/equilibrium.h"

namespace foothold::statics {

// The product's default margin (a plan a robot can hold) and the largest one accepted: a human
// foot is about 0.25 m long, so a margin beyond 0.2 m asks for more than any foot gives.
inline constexpr double kDefaultMargin = 0.02;  // m
inline constexpr double kMaxMargin = 0.2;       // m

// The problems whose equilibria decide margin `margin` (>= 0): the problem itself when the
// margin is 0, else its two displaced ends (+margin first).
std::vector<StaticsProblem> MarginEnds(const StaticsProblem& problem, double margin);

// Which way an end is displaced, for messages: "forward" (+x) or "back" (-x); "" for margin 0.
const char* MarginEndName(int end, double margin);

// The largest symmetric margin the pose holds under `limits`, up to `cap` (m): the smaller of
// the largest displacements each way; nullopt when it is not in equilibrium at all.
std::optional<double> LargestMargin(const StaticsProblem& problem, const Eigen::VectorXd& limits,
                                    double cap, LpBackend backend = LpBackend::kDenseSimplex);

}  // namespace foothold::statics

#endif  // FOOTHOLD_CORE_STATICS_MARGIN_H_
