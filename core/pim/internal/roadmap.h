// The graph inside a RecoveryMap (recovery_map.h): vertices are statically feasible
// configurations in some contact state, edges checked quasi-static motions between them.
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
#include "core/pim/recovery_map.h"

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

// What one vertex (its pose and torque need) and one edge (its need and path) take in memory,
// malloc's overhead included: the parts Roadmap::memory_bytes adds up, which the builder also
// counts its work in against its memory limit.
std::size_t VertexBytes(const Eigen::VectorXd& q, const TorqueNeed& need);
std::size_t EdgeBytes(const TorqueNeed& need, const std::vector<Eigen::VectorXd>& path);

class Roadmap {
 public:
  Roadmap() = default;
  Roadmap(RecoveryMapInfo info, std::vector<Vertex> vertices, std::vector<Edge> edges);

  const RecoveryMapInfo& info() const { return info_; }
  // Set by RecoveryMap to the fingerprint of the robot it is built for (the builder leaves 0).
  void set_model_fingerprint(std::uint64_t fingerprint) { info_.model_fingerprint = fingerprint; }
  const std::vector<Vertex>& vertices() const { return vertices_; }
  const std::vector<Edge>& edges() const { return edges_; }
  // Edges leaving vertex v, as indices into edges() (edges are sorted by (from, to, kind)).
  std::pair<int, int> OutEdges(int v) const { return {offsets_[v], offsets_[v + 1]}; }
  // Vertices of one contact state, in index order.
  const std::vector<int>& VerticesIn(ContactState state) const;

  std::size_t memory_bytes() const;

  // Deterministic little-endian binary form (same roadmap, same bytes; core/pim/README.md).
  // Deserialize checks the framing, the checksum and that the parts are consistent
  // (roadmap_check.h), not which robot they are for (RecoveryMap::Deserialize does).
  std::string Serialize() const;
  static absl::StatusOr<Roadmap> Deserialize(std::string_view bytes);

 private:
  void Index();

  RecoveryMapInfo info_;
  std::vector<Vertex> vertices_;
  std::vector<Edge> edges_;
  std::vector<int> offsets_;  // CSR: edges of vertex v are [offsets_[v], offsets_[v+1])
  std::vector<std::vector<int>> by_state_;  // indexed by ContactState
};

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_ROADMAP_H_
