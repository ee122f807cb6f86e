// The per-state pseudo-inverse of thesis Alg. 1 (lines 1-9): a configuration for every sample of
// one contact state, seeded from already-solved lattice neighbours so that neighbouring samples
// get neighbouring configurations (global redundancy resolution), and chosen by SelectOptimal
// (thesis 4.3.2: the least-torque pose among singular and random IK candidates) when no
// neighbour seeds a feasible one.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_PSEUDO_INVERSE_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_PSEUDO_INVERSE_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/termination.h"
#include "core/pim/internal/placement.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/sampling.h"

namespace foothold::pim {

struct SelectParams {
  int random_candidates = 6;  // random seeds besides the model's zero pose at four pitches
  int max_straight = 2;       // singular candidates straighten up to this many joints
  int ik_iterations = 40;     // per candidate: DLS converges in a handful when it converges
  // Configurations kept per sample (our extension of Alg. 1, which keeps one): up to
  // per_sample - 1 continue the branches of the solved neighbours (the thesis's line 3-7, for
  // every branch), and the rest, at least one, are SelectOptimal's best candidates that differ
  // from every kept one by more than `distinct` (m of travel); with per_sample 1, the thesis:
  // the neighbours' branch, else SelectOptimal.
  // Several postures at the same contacts are what lets the map change posture without moving
  // a contact (to shift the weight onto the feet before letting go of the hands).
  int per_sample = 3;
  double distinct = 0.1;
};

class PseudoInverse {
 public:
  // `stop` ends Solve and SelectOptimal early (their results are then partial and the caller,
  // which checks `stop`, discards them). Everything passed by reference must outlive this.
  PseudoInverse(const PoseChecker& poses, const ContactGeometry& geometry, SelectParams params,
                std::uint64_t seed, const Termination& stop = Termination::Never())
      : poses_(&poses), geometry_(&geometry), params_(params), seed_(seed), stop_(&stop) {}

  // Up to `per_sample` configurations per sample (none for an infeasible one), in sample order.
  // Deterministic for a given seed.
  std::vector<std::vector<Eigen::VectorXd>> Solve(const std::vector<Sample>& samples) const;

  // Alg. 1's continuation step: the IK of `placement` from `seed` (a solved neighbour's pose),
  // its centre of mass moved back over the support if the support moved under it; nullopt
  // when that is not feasible.
  std::optional<Eigen::VectorXd> Continue(const Placement& placement,
                                          const Eigen::VectorXd& seed) const;

  // Whether q is more than `distinct` (m of travel) from each of `others`.
  bool IsDistinct(const Eigen::VectorXd& q, const std::vector<Eigen::VectorXd>& others) const;

  // SelectOptimal(w): the feasible candidates by increasing torque ratio, mutually distinct
  // and distinct from `kept`, at most `count` of them.
  std::vector<Eigen::VectorXd> SelectOptimal(const Placement& placement, std::uint64_t stream,
                                             const std::vector<Eigen::VectorXd>& kept,
                                             int count) const;

 private:
  // q with its centre of mass moved inside the horizontal extent of the placement's contacts.
  std::optional<Eigen::VectorXd> BalanceInside(const Placement& placement,
                                               const Eigen::VectorXd& q) const;
  std::vector<Eigen::VectorXd> Seeds(const Placement& placement, std::uint64_t stream) const;

  const PoseChecker* poses_;
  const ContactGeometry* geometry_;
  SelectParams params_;
  std::uint64_t seed_;
  const Termination* stop_;
};

// A reproducible 64-bit mix of the build seed and a position in the build.
std::uint64_t MixSeed(std::uint64_t a, std::uint64_t b);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_PSEUDO_INVERSE_H_
