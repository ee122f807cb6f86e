// The global pseudo-inverse map of one robot on one ground profile (thesis chapter 3): a graph
// whose vertices are statically feasible configurations in some contact state and whose edges
// are checked quasi-static motions between them.
//
// The roadmap is plain data: building it is builder.h's job, searching it query.h's. Every
// vertex and edge carries the TorqueNeed of its poses so a query can mask it (torque_need.h).
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_ROADMAP_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_ROADMAP_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/pim/contact_state.h"
#include "core/pim/internal/torque_need.h"

namespace foothold::pim {

enum class EdgeKind : std::uint8_t {
  kSlide = 0,    // one contact slides along the surface, the others stick (Alg. 2)
  kPosture = 1,  // contacts fixed, the body moves within its self-manifold
  kMake = 2,     // a contact is made: same pose, the new contact starts carrying load
  kBreak = 3,    // a contact is broken: same pose, the contact stops carrying load
};

struct Vertex {
  ContactState state = 0;
  Eigen::VectorXd q;    // full configuration (floating base first)
  TorqueNeed need;      // for this pose in this contact state
  bool lattice = true;  // a lattice sample (Alg. 1) or a pose copied across a transition
};

struct Edge {
  std::int32_t from = 0;
  std::int32_t to = 0;
  EdgeKind kind = EdgeKind::kPosture;
  std::int8_t contact = -1;   // the made / broken contact, or the sliding one that leads
  ContactState sliding = 0;   // kSlide: every contact that slides (a link's worth)
  std::int8_t direction = 0;  // kSlide: +1 towards increasing arc length, -1 decreasing
  float travel = 0.0f;        // the most any designated point moves along the edge, metres
  // Translation along a straight ground profile from `from`'s frame to `to`'s (the map of a
  // straight profile stores poses modulo translation along it; see builder.h). 0 on curves.
  double shift = 0.0;
  TorqueNeed need;  // over every pose of the motion, endpoints included
  // The intermediate poses that were checked, in order from `from` to `to` (in `from`'s frame).
  std::vector<Eigen::VectorXd> path;
};

struct RoadmapInfo {
  std::string robot;
  std::string surface;
  Eigen::VectorXd build_limits;  // per joint, Nm
  double lattice_step = 0.0;     // m
  double resolution = 0.0;       // m: the most a designated point moves between checked poses
  bool translation_invariant = false;
  std::uint64_t seed = 0;
  // m: every vertex and edge holds it under the build limits, and their TorqueNeeds are the
  // needs to hold it (core/statics/margin.h). A query may ask for this margin or less.
  double stability_margin = 0.0;
};

class Roadmap {
 public:
  Roadmap() = default;
  Roadmap(RoadmapInfo info, std::vector<Vertex> vertices, std::vector<Edge> edges);

  const RoadmapInfo& info() const { return info_; }
  const std::vector<Vertex>& vertices() const { return vertices_; }
  const std::vector<Edge>& edges() const { return edges_; }
  // Edges leaving vertex v, as indices into edges() (edges are sorted by (from, to, kind)).
  std::pair<int, int> OutEdges(int v) const { return {offsets_[v], offsets_[v + 1]}; }
  // Vertices of one contact state, in index order.
  const std::vector<int>& VerticesIn(ContactState state) const;

  std::size_t memory_bytes() const;

  // Deterministic little-endian binary form (same roadmap, same bytes).
  std::string Serialize() const;
  static absl::StatusOr<Roadmap> Deserialize(std::string_view bytes);

 private:
  void Index();

  RoadmapInfo info_;
  std::vector<Vertex> vertices_;
  std::vector<Edge> edges_;
  std::vector<int> offsets_;  // CSR: edges of vertex v are [offsets_[v], offsets_[v+1])
  std::vector<std::vector<int>> by_state_;  // indexed by ContactState
};

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_ROADMAP_H_
