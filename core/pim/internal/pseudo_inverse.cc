#include "core/pim/internal/pseudo_inverse.h"

#include <algorithm>
#include <limits>
#include <numbers>
#include <random>

#include "core/ik/ik.h"
#include "core/ik/singular.h"
#include "core/pim/internal/balance.h"

namespace foothold::pim {

std::uint64_t MixSeed(std::uint64_t a, std::uint64_t b) {
  // splitmix64 of the pair: cheap, well mixed, identical on every platform.
  std::uint64_t z = a * 0x9e3779b97f4a7c15ull + b + 0x632be59bd9b4e019ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::vector<Eigen::VectorXd> PseudoInverse::Seeds(const Placement& placement,
                                                  std::uint64_t stream) const {
  const robot::RobotModel& model = poses_->model();
  const Eigen::Vector2d anchor = poses_->surface().PointAt(placement.s[0]).position;
  std::vector<Eigen::VectorXd> seeds;
  // The model's zero pose (for skeleton5: standing) turned to each quarter, then random poses.
  for (double pitch : {0.0, std::numbers::pi / 2, -std::numbers::pi / 2, std::numbers::pi}) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_dofs());
    q[2] = pitch;
    seeds.push_back(ik::AnchorSeed(model, q, placement.contacts[0], anchor));
  }
  std::mt19937_64 rng(MixSeed(seed_, stream));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  for (int r = 0; r < params_.random_candidates; ++r) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_dofs());
    q[2] = (2.0 * unit(rng) - 1.0) * std::numbers::pi;
    for (int j = 0; j < model.num_joints(); ++j) {
      const int d = robot::kBaseDofs + j;
      q[d] = lo[d] + unit(rng) * (hi[d] - lo[d]);
    }
    seeds.push_back(ik::AnchorSeed(model, q, placement.contacts[0], anchor));
  }
  return seeds;
}

std::vector<Eigen::VectorXd> PseudoInverse::SelectOptimal(const Placement& placement,
                                                          std::uint64_t stream,
                                                          const std::vector<Eigen::VectorXd>& kept,
                                                          int count) const {
  const robot::RobotModel& model = poses_->model();
  const std::vector<ik::SurfaceTarget> targets = placement.Targets();
  const std::vector<ik::PointTarget> points = ik::TargetsOnSurface(poses_->surface(), targets);
  if (!ik::CheckReach(model, points, 1e-9).empty()) return {};
  const std::vector<Eigen::VectorXd> seeds = Seeds(placement, stream);

  // Plain IK from every seed; singular candidates then start from the poses it reached (a
  // sample no seed reaches is almost surely out of reach, and costs no more).
  ik::IkOptions options;
  options.max_iterations = params_.ik_iterations;
  std::vector<Eigen::VectorXd> candidates;
  for (const Eigen::VectorXd& seed : seeds) {
    if (stop_->ShouldStop()) return {};
    const ik::IkResult r = ik::SolveIk(model, points, seed, options);
    if (r.converged) candidates.push_back(r.q);
  }
  if (candidates.empty()) return {};
  ik::CandidateOptions singular;
  singular.ik = options;
  singular.max_straight = params_.max_straight;
  singular.stop = stop_;
  const std::vector<Eigen::VectorXd> reached = candidates;
  for (Eigen::VectorXd& q : ik::SingularCandidates(model, points, reached, singular)) {
    candidates.push_back(std::move(q));
  }
  // Balanced candidates: the centre of mass over the support that remains when one contact
  // lets go (the middle of the others' horizontal extent), from the best plain solution.
  if (points.size() >= 2) {
    for (std::size_t drop = 0; drop < points.size(); ++drop) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (i == drop) continue;
        lo = std::min(lo, points[i].position.x());
        hi = std::max(hi, points[i].position.x());
      }
      const std::optional<std::pair<double, double>> window =
          BalanceWindow(lo, hi, poses_->margin());
      if (!window) continue;
      for (const Eigen::VectorXd& from : reached) {
        if (stop_->ShouldStop()) return {};
        if (std::optional<Eigen::VectorXd> q =
                BalanceOver(model, points, from, window->first, window->second)) {
          candidates.push_back(*std::move(q));
        }
      }
    }
  }

  std::vector<std::pair<double, int>> ranked;
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    if (stop_->ShouldStop()) return {};
    double ratio = 0.0;
    if (poses_->Feasible(candidates[i], placement.state, {}, &ratio)) ranked.emplace_back(ratio, i);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::VectorXd> chosen;
  for (const auto& [ratio, i] : ranked) {
    if (static_cast<int>(chosen.size()) >= count) break;
    if (IsDistinct(candidates[i], kept) && IsDistinct(candidates[i], chosen))
      chosen.push_back(candidates[i]);
  }
  return chosen;
}

std::optional<Eigen::VectorXd> PseudoInverse::BalanceInside(const Placement& placement,
                                                            const Eigen::VectorXd& q) const {
  const std::vector<ik::PointTarget> points =
      ik::TargetsOnSurface(poses_->surface(), placement.Targets());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const ik::PointTarget& p : points) {
    lo = std::min(lo, p.position.x());
    hi = std::max(hi, p.position.x());
  }
  const std::optional<std::pair<double, double>> window = BalanceWindow(lo, hi, poses_->margin());
  if (!window) return std::nullopt;
  return BalanceOver(poses_->model(), points, q, window->first, window->second);
}

std::optional<Eigen::VectorXd> PseudoInverse::Continue(const Placement& placement,
                                                       const Eigen::VectorXd& seed) const {
  const ik::IkResult r =
      ik::SolveIkOnSurface(poses_->model(), poses_->surface(), placement.Targets(), seed);
  if (!r.converged) return std::nullopt;
  if (poses_->Feasible(r.q, placement.state)) return r.q;
  // The branch continues, but the support moved under it: shift the centre of mass back
  // inside the support, contacts held, and try again.
  std::optional<Eigen::VectorXd> balanced = BalanceInside(placement, r.q);
  if (!balanced || !poses_->Feasible(*balanced, placement.state)) return std::nullopt;
  return balanced;
}

bool PseudoInverse::IsDistinct(const Eigen::VectorXd& q,
                               const std::vector<Eigen::VectorXd>& others) const {
  for (const Eigen::VectorXd& o : others) {
    if (poses_->Travel(q, o) <= params_.distinct) return false;
  }
  return true;
}

std::vector<std::vector<Eigen::VectorXd>> PseudoInverse::Solve(
    const std::vector<Sample>& samples) const {
  const LatticeIndex index(samples);
  std::vector<std::vector<Eigen::VectorXd>> q(samples.size());
  for (int i = 0; i < static_cast<int>(samples.size()); ++i) {
    if (stop_->ShouldStop()) break;
    const Placement placement = PlacementOf(samples[i], *geometry_);
    // Alg. 1 lines 3-7: IK seeded by the neighbours solved so far. The thesis keeps the first
    // feasible one; we keep every distinct one, so that each branch of the redundancy
    // resolution continues across the lattice instead of only the first, but one place of
    // per_sample (when it has more than one) stays SelectOptimal's: branches that filled every
    // place carried a crouch from the edge of a step along the whole level above it, where no
    // sample then held an upright pose.
    const int continued = params_.per_sample > 1 ? params_.per_sample - 1 : params_.per_sample;
    for (const auto& [n, coordinate] : index.Neighbours(i)) {
      if (n >= i) continue;
      for (const Eigen::VectorXd& seed : q[n]) {
        if (static_cast<int>(q[i].size()) >= continued) break;
        std::optional<Eigen::VectorXd> next = Continue(placement, seed);
        if (next && IsDistinct(*next, q[i])) q[i].push_back(*std::move(next));
      }
    }
    // Line 8, SelectOptimal, for the first configuration when no neighbour gave one, and for
    // the extra postures.
    const int wanted = params_.per_sample - static_cast<int>(q[i].size());
    if (wanted <= 0) continue;
    for (Eigen::VectorXd& extra : SelectOptimal(
             placement, MixSeed(placement.state, static_cast<std::uint64_t>(i)), q[i], wanted)) {
      q[i].push_back(std::move(extra));
    }
  }
  return q;
}

}  // namespace foothold::pim
