// A roadmap seen through one query's torque limits (thesis 6.1: prune, do not rebuild). Each
// vertex and edge is decided once, lazily: by its recorded TorqueNeed when that settles it
// (torque_need.h), else by solving its statics exactly under the limits. The needs hold the
// map's build margin; a query keeping a smaller margin (its checker's) takes their
// "feasible" verdicts as they are and re-solves their "infeasible" ones.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_MASKED_MAP_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_MASKED_MAP_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/roadmap.h"
#include "core/pim/internal/torque_need.h"

namespace foothold::pim {

struct EdgeCostParams {
  double contact_change_cost = 0.1;  // m of travel a contact change is worth
  double effort_weight = 0.2;        // x travel x the edge's worst torque ratio under the mask
};

class MaskedMap {
 public:
  // `poses` checks under the query's limits; all must outlive this.
  MaskedMap(const Roadmap& map, const PoseChecker& poses, EdgeCostParams costs);

  const Roadmap& map() const { return *map_; }
  const PoseChecker& poses() const { return *poses_; }
  int exact_checks() const { return exact_checks_; }

  bool VertexOk(int v);
  bool EdgeOk(int edge);
  // An edge that failed a finer check later (densification) is out for this query.
  void Reject(int edge) { edge_ok_[edge] = 0; }

  double EdgeCost(const Edge& e) const;

  static Slide SlideOf(const Edge& e) {
    return e.kind == EdgeKind::kSlide ? Slide{e.sliding, e.direction} : Slide{};
  }

 private:
  bool ExactEdge(const Edge& e);
  // Once per vertex or edge: by its recorded need when that settles it, else by `exact()`.
  template <typename Exact>
  bool Decide(std::int8_t& slot, const TorqueNeed& need, Exact exact) {
    if (slot < 0) {
      const MaskVerdict verdict = Classify(need, poses_->build_limits(), map_->info().build_limits);
      bool ok = verdict == MaskVerdict::kFeasible;
      // Needs recorded at a larger margin than the query's prove feasibility, not the reverse.
      if (verdict == MaskVerdict::kCheck ||
          (verdict == MaskVerdict::kInfeasible && smaller_margin_)) {
        ++exact_checks_;
        ok = exact();
      }
      slot = ok;
    }
    return slot == 1;
  }

  const Roadmap* map_;
  const PoseChecker* poses_;
  EdgeCostParams costs_;
  bool smaller_margin_;  // the query keeps less margin than the needs were recorded at
  std::vector<std::int8_t> vertex_ok_;  // -1 undecided, 0 out, 1 in
  std::vector<std::int8_t> edge_ok_;
  int exact_checks_ = 0;
};

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_MASKED_MAP_H_
