// A recovery map with a hole around a start: what a batch map looks like where its samples did
// not reach. Experiments and tests use it to make a start that no map vertex reaches, then ask
// whether growth (thesis 6.1) answers it.
#ifndef FOOTHOLD_TOOLS_RECOVERY_MAP_CUT_H_
#define FOOTHOLD_TOOLS_RECOVERY_MAP_CUT_H_

#include <Eigen/Core>
#include <cmath>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "core/pim/contact_state.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/roadmap.h"

namespace foothold::pim {

// `map` without the vertices of `state` and of the states one contact smaller whose contacts
// all lie within `radius` (m, along the ground) of where `start`'s same contacts touch, and
// without every edge that touched them. The others keep their order, so the cut map is
// deterministic. InvalidArgument for a translation-invariant map (a flat one): it stores its
// poses in frames of their own, where the hole would land elsewhere.
inline absl::StatusOr<Roadmap> WithoutVerticesNear(const Roadmap& map, const PoseChecker& poses,
                                                   const Eigen::VectorXd& start, ContactState state,
                                                   double radius) {
  if (map.info().translation_invariant) {
    return absl::InvalidArgumentError(
        "a hole around a start needs a map with absolute placements, not a translation-invariant "
        "one");
  }
  const std::vector<double> at_start = ArcLengths(poses, start, state);
  const std::vector<int> contacts = ActiveContacts(state);
  std::vector<int> index(map.vertices().size(), -1);
  std::vector<Vertex> vertices;
  for (std::size_t v = 0; v < map.vertices().size(); ++v) {
    const Vertex& x = map.vertices()[v];
    const bool smaller = (x.state & state) == x.state && Adjacent(x.state, state);
    bool near = x.state == state || smaller;
    if (near) {
      const std::vector<double> s = ArcLengths(poses, x.q, x.state);
      std::size_t k = 0;  // x's contacts are some of the start's, in the same order
      for (std::size_t i = 0; i < contacts.size() && near; ++i) {
        if (!Has(x.state, contacts[i])) continue;
        near = std::abs(s[k++] - at_start[i]) < radius;
      }
    }
    if (near) continue;
    index[v] = static_cast<int>(vertices.size());
    vertices.push_back(x);
  }
  std::vector<Edge> edges;
  for (Edge e : map.edges()) {
    if (index[e.from] < 0 || index[e.to] < 0) continue;
    e.from = index[e.from];
    e.to = index[e.to];
    edges.push_back(std::move(e));
  }
  return Roadmap(map.info(), std::move(vertices), std::move(edges));
}

}  // namespace foothold::pim

#endif  // FOOTHOLD_TOOLS_RECOVERY_MAP_CUT_H_
