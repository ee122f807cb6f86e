#include "core/pim/internal/masked_map.h"

#include <algorithm>

#include "core/pim/internal/builder.h"

namespace foothold::pim {

MaskedMap::MaskedMap(const Roadmap& map, const PoseChecker& poses, EdgeCostParams costs)
    : map_(&map),
      poses_(&poses),
      costs_(costs),
      smaller_margin_(poses.margin() < map.info().stability_margin),
      vertex_ok_(map.vertices().size(), -1),
      edge_ok_(map.edges().size(), -1) {}

bool MaskedMap::VertexOk(int v) {
  const Vertex& x = map_->vertices()[v];
  return Decide(vertex_ok_[v], x.need,
                [&] { return poses_->FeasibleUnder(x.q, x.state, poses_->build_limits()); });
}

bool MaskedMap::EdgeOk(int index) {
  const Edge& e = map_->edges()[index];
  return Decide(edge_ok_[index], e.need, [&] { return ExactEdge(e); });
}

double MaskedMap::EdgeCost(const Edge& e) const {
  const Eigen::VectorXd& limits = poses_->build_limits();
  double ratio = 0.0;
  for (int j = 0; j < limits.size(); ++j) {
    ratio = std::max(ratio, e.need.sufficient[j] / std::max(limits[j], 1e-9));
  }
  const bool change = e.kind == EdgeKind::kMake || e.kind == EdgeKind::kBreak;
  return e.travel + (change ? costs_.contact_change_cost : 0.0) +
         costs_.effort_weight * e.travel * std::min(ratio, 10.0);
}

bool MaskedMap::ExactEdge(const Edge& e) {
  const Vertex& from = map_->vertices()[e.from];
  const Vertex& to = map_->vertices()[e.to];
  const Eigen::VectorXd& limits = poses_->build_limits();
  if (e.kind == EdgeKind::kMake || e.kind == EdgeKind::kBreak) {
    // The same pose in both states; the load moves between them (convex in between).
    const Eigen::VectorXd q = TranslateAlong(poses_->surface(), to.q, e.shift);
    return poses_->FeasibleUnder(from.q, from.state, limits) &&
           poses_->FeasibleUnder(q, to.state, limits);
  }
  const Slide slide = SlideOf(e);
  if (!poses_->FeasibleUnder(from.q, from.state, limits, slide)) return false;
  for (const Eigen::VectorXd& q : e.path) {
    if (!poses_->FeasibleUnder(q, from.state, limits, slide)) return false;
  }
  return poses_->FeasibleUnder(TranslateAlong(poses_->surface(), to.q, e.shift), from.state, limits,
                               slide);
}

}  // namespace foothold::pim
