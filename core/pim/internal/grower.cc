#include "core/pim/internal/grower.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/partners.h"
#include "core/pim/internal/placement.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/pseudo_inverse.h"
#include "core/pim/internal/reachable.h"
#include "core/pim/internal/sampling.h"

namespace foothold::pim {
namespace {

constexpr double kSame = 1e-6;  // m: contacts this close sit at the same place
// The random stream of SelectOptimal at a start (the build's streams are sample indices).
constexpr std::uint64_t kStartStream = 0x67726f77;  // "grow"

class Grower {
 public:
  Grower(const Roadmap& map, const robot::RobotModel& model, const geometry::Surface& surface,
         const GrowParams& params, const Termination& stop)
      : map_(map),
        surface_(surface),
        params_(params),
        stop_(stop),
        poses_(model, surface, map.info().build_limits, map.info().stability_margin),
        geometry_(model),
        motions_(poses_, ReachParams{map.info().resolution, 0.9, 10, true}, stop),
        inverse_(poses_, geometry_, SelectParams{}, map.info().seed, stop),
        sampling_{map.info().lattice_step, map.info().coarsest_step},
        lattice_(LatticeFor(surface, sampling_)),
        vertices_(map.vertices()),
        old_count_(static_cast<int>(map.vertices().size())) {}

  absl::StatusOr<Growth> Run(const Eigen::VectorXd& start, ContactState state);

 private:
  absl::Status Stopped() const { return stop_.Status("recovery map growth"); }
  // Where a pose of `state` sits, in the map's frame (canonical on a straight profile).
  double FrameOf(const Eigen::VectorXd& q, ContactState state) const {
    return map_.info().translation_invariant
               ? ArcLengths(poses_, q, state)[0] - AnchorHome(surface_)
               : 0.0;
  }
  const Placement& PlacementOfVertex(int v);
  std::vector<int> VerticesIn(ContactState state) const;
  int AddVertex(ContactState state, Eigen::VectorXd q, TorqueNeed need, bool lattice);
  void AddEdge(int from, int to, EdgeKind kind, int contact, Slide slide, double shift,
               Motion motion);
  // The new lattice vertices of `state` around `seed` (a pose in the map's frame of `state`,
  // taken by value: the vertices added may move the one it came from), nearest sample first,
  // each solved from the seed or a neighbour solved before; with `alternatives`, other
  // postures at the seed's own contacts too. Returns the map's own vertices at those samples.
  std::vector<int> SolveAround(Eigen::VectorXd seed, ContactState state, bool alternatives);
  // u joined to the `links` nearest vertices of its state at its contacts or one moved a step.
  void Join(int u);
  // u copied into each smaller state it stays feasible in (a break/make pair); only into
  // `only` when that is set.
  void Unload(int u, ContactState only = 0);
  bool HasBreak(int old_vertex, int contact) const;
  // Removes the new vertices with no way onto the old map. The planner steers a start onto
  // the nearest vertex that it reaches and searches from there: a dead end there would hide
  // the way that the rest of the growth opened.
  void DropDeadEnds();

  const Roadmap& map_;
  const geometry::Surface& surface_;
  const GrowParams& params_;
  const Termination& stop_;
  const PoseChecker poses_;
  const ContactGeometry geometry_;
  const MotionChecker motions_;
  const PseudoInverse inverse_;
  const SamplingParams sampling_;  // the map's lattice, as its build sampled it
  const ArcLattice lattice_;
  std::vector<Vertex> vertices_;
  std::vector<Edge> new_edges_;
  std::map<int, Placement> placements_;  // computed on demand
  const int old_count_;
};

const Placement& Grower::PlacementOfVertex(int v) {
  auto it = placements_.find(v);
  if (it != placements_.end()) return it->second;
  const Vertex& vertex = vertices_[v];
  return placements_
      .emplace(v, PlacementAt(vertex.state, ArcLengths(poses_, vertex.q, vertex.state), geometry_))
      .first->second;
}

std::vector<int> Grower::VerticesIn(ContactState state) const {
  std::vector<int> out = map_.VerticesIn(state);
  for (int v = old_count_; v < static_cast<int>(vertices_.size()); ++v) {
    if (vertices_[v].state == state) out.push_back(v);
  }
  return out;
}

int Grower::AddVertex(ContactState state, Eigen::VectorXd q, TorqueNeed need, bool lattice) {
  vertices_.push_back({state, std::move(q), std::move(need), lattice});
  return static_cast<int>(vertices_.size()) - 1;
}

void Grower::AddEdge(int from, int to, EdgeKind kind, int contact, Slide slide, double shift,
                     Motion motion) {
  Edge e;
  e.from = from;
  e.to = to;
  e.kind = kind;
  e.contact = static_cast<std::int8_t>(contact);
  e.sliding = slide.contacts;
  e.direction = static_cast<std::int8_t>(slide.direction);
  e.shift = shift;
  e.travel = RoundUp(motion.travel);
  e.need = std::move(motion.need);
  e.path = std::move(motion.path);
  new_edges_.push_back(std::move(e));
}

std::vector<int> Grower::SolveAround(Eigen::VectorXd seed, ContactState state, bool alternatives) {
  // Where the seed's contacts of `state` are, touching or not: the samples nearest it first.
  const Placement from = PlacementAt(state, ArcLengths(poses_, seed, state), geometry_);
  const std::vector<Sample> samples = SampleState(state, geometry_, surface_, sampling_, stop_);
  // Nearest first: the largest distance any contact would move, ties in sample order.
  std::vector<std::pair<double, int>> nearest;
  for (int i = 0; i < static_cast<int>(samples.size()); ++i) {
    double d = 0.0;
    for (std::size_t c = 0; c < samples[i].s.size(); ++c)
      d = std::max(d, std::abs(samples[i].s[c] - from.s[c]));
    nearest.emplace_back(d, i);
  }
  std::stable_sort(nearest.begin(), nearest.end());
  if (static_cast<int>(nearest.size()) > params_.max_samples) nearest.resize(params_.max_samples);

  // Other postures at the start's own contacts (SelectOptimal, its balanced candidates among
  // them): a posture change that shifts the weight off a contact, which can then let go.
  const Placement at_start = from;
  std::vector<Eigen::VectorXd> others;
  if (alternatives) {
    others = inverse_.SelectOptimal(at_start, MixSeed(state, kStartStream), {seed},
                                    SelectParams{}.per_sample);
  }
  for (Eigen::VectorXd& q : others) {
    if (stop_.ShouldStop()) return {};
    const PoseVerdict verdict = poses_.Check(q, state);
    if (!verdict.feasible) continue;
    const int v = AddVertex(state, std::move(q), verdict.need, /*lattice=*/false);
    placements_.emplace(v, at_start);
  }

  // Distinct from the map's poses at a sample, not from the copies this growth unloaded there:
  // a copy is a transition vertex, and the lattice vertex solved beside it is what joins the
  // sample to its neighbours (checking against the copies too answered 28 of 60 holed curved
  // prone starts instead of 56, median +21 vertices instead of +51).
  const std::vector<int> old_here = map_.VerticesIn(state);
  std::vector<int> old_at_samples;
  std::map<int, int> solved;  // sample -> its new vertex
  const LatticeIndex index(samples);
  for (const auto& [distance, i] : nearest) {
    if (stop_.ShouldStop()) return {};
    const Placement placement = PlacementOf(samples[i], geometry_);
    std::vector<Eigen::VectorXd> at_sample;
    for (int v : old_here) {
      if (MovingContact(PlacementOfVertex(v), placement, kSame) != -1) continue;
      at_sample.push_back(vertices_[v].q);
      old_at_samples.push_back(v);
    }
    // Seeds: the start, then the new vertices of lattice neighbours solved before.
    std::vector<const Eigen::VectorXd*> seeds = {&seed};
    for (const auto& [n, coordinate] : index.Neighbours(i)) {
      auto it = solved.find(n);
      if (it != solved.end()) seeds.push_back(&vertices_[it->second].q);
    }
    for (const Eigen::VectorXd* from_pose : seeds) {
      std::optional<Eigen::VectorXd> q = inverse_.Continue(placement, *from_pose);
      if (!q || !inverse_.IsDistinct(*q, at_sample)) continue;
      const PoseVerdict verdict = poses_.Check(*q, state);
      if (!verdict.feasible) continue;
      const int v = AddVertex(state, *std::move(q), verdict.need, /*lattice=*/true);
      placements_.emplace(v, placement);
      solved[i] = v;
      break;
    }
  }
  return old_at_samples;
}

void Grower::Join(int u) {
  const Placement pu = PlacementOfVertex(u);
  std::vector<Partner> partners;
  for (int w : VerticesIn(vertices_[u].state)) {
    // Pairs of new vertices are checked once, from the lower index.
    if (w == u || (w >= old_count_ && w < u)) continue;
    if (w % 256 == 0 && stop_.ShouldStop()) return;
    const Placement& pw = PlacementOfVertex(w);
    const int moving = MovingContact(pu, pw, kSame);
    if (moving == -2) continue;
    if (moving >= 0 && !lattice_.WithinOneSpacing(pu.s[moving], pw.s[moving])) continue;
    partners.push_back({poses_.Travel(vertices_[u].q, vertices_[w].q), w, moving});
  }
  KeepNearest(partners, params_.links);
  for (const Partner& p : partners) {
    if (stop_.ShouldStop()) return;
    const Placement pw = PlacementOfVertex(p.w);
    const Eigen::VectorXd& qu = vertices_[u].q;
    const Eigen::VectorXd& qw = vertices_[p.w].q;
    if (p.coordinate < 0) {
      Motion there;
      if (!motions_.Reachable(pu, pw, qu, qw, {}, &there)) continue;
      Motion back = there;
      std::reverse(back.path.begin(), back.path.end());
      AddEdge(u, p.w, EdgeKind::kPosture, -1, {}, 0.0, std::move(there));
      AddEdge(p.w, u, EdgeKind::kPosture, -1, {}, 0.0, std::move(back));
      continue;
    }
    const Slide slide{MovingGroup(pu, p.coordinate),
                      pw.s[p.coordinate] > pu.s[p.coordinate] ? 1 : -1};
    const int contact = std::countr_zero(slide.contacts);
    Motion there, back;
    if (motions_.Reachable(pu, pw, qu, qw, slide, &there))
      AddEdge(u, p.w, EdgeKind::kSlide, contact, slide, 0.0, std::move(there));
    if (motions_.Reachable(pw, pu, qw, qu, slide.Reversed(), &back))
      AddEdge(p.w, u, EdgeKind::kSlide, contact, slide.Reversed(), 0.0, std::move(back));
  }
}

void Grower::DropDeadEnds() {
  // Which new vertices lead to an old one: from the edges into the map, backwards.
  const int added = static_cast<int>(vertices_.size()) - old_count_;
  std::vector<char> leads(added, 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (const Edge& e : new_edges_) {
      if (e.from < old_count_ || leads[e.from - old_count_]) continue;
      if (e.to < old_count_ || leads[e.to - old_count_]) {
        leads[e.from - old_count_] = 1;
        changed = true;
      }
    }
  }
  std::vector<int> index(vertices_.size(), -1);
  for (int v = 0; v < old_count_; ++v) index[v] = v;
  std::vector<Vertex> kept(std::make_move_iterator(vertices_.begin()),
                           std::make_move_iterator(vertices_.begin() + old_count_));
  for (int k = 0; k < added; ++k) {
    if (!leads[k]) continue;
    index[old_count_ + k] = static_cast<int>(kept.size());
    kept.push_back(std::move(vertices_[old_count_ + k]));
  }
  std::vector<Edge> edges;
  for (Edge& e : new_edges_) {
    if (index[e.from] < 0 || index[e.to] < 0) continue;
    e.from = index[e.from];
    e.to = index[e.to];
    edges.push_back(std::move(e));
  }
  vertices_ = std::move(kept);
  new_edges_ = std::move(edges);
  placements_.clear();
}

bool Grower::HasBreak(int old_vertex, int contact) const {
  const auto [begin, end] = map_.OutEdges(old_vertex);
  for (int i = begin; i < end; ++i) {
    const Edge& e = map_.edges()[i];
    if (e.kind == EdgeKind::kBreak && e.contact == contact) return true;
  }
  return false;
}

void Grower::Unload(int u, ContactState only) {
  const ContactState big = vertices_[u].state;
  if (NumActive(big) < 2) return;
  for (int c : ActiveContacts(big)) {
    if (stop_.ShouldStop()) return;
    const ContactState small = Without(big, c);
    if (only != 0 && small != only) continue;
    if (u < old_count_ && HasBreak(u, c)) continue;  // the map copied it there already
    const Eigen::VectorXd q = vertices_[u].q;
    if (!poses_.Feasible(q, small)) continue;
    const double shift = FrameOf(q, small);
    Eigen::VectorXd moved = TranslateAlong(surface_, q, -shift);
    const PoseVerdict verdict = poses_.Check(moved, small);
    if (!verdict.feasible) continue;
    TorqueNeed need = verdict.need;
    need.Absorb(vertices_[u].need);
    const int v = AddVertex(small, std::move(moved), verdict.need, /*lattice=*/false);
    Motion unload, load;
    unload.need = need;
    load.need = std::move(need);
    AddEdge(u, v, EdgeKind::kBreak, c, {}, shift, std::move(unload));
    AddEdge(v, u, EdgeKind::kMake, c, {}, -shift, std::move(load));
  }
}

absl::StatusOr<Growth> Grower::Run(const Eigen::VectorXd& start, ContactState state) {
  if (start.size() != poses_.model().num_dofs() || !start.allFinite() || state == 0) {
    return absl::InvalidArgumentError("the start to grow from is not a pose of the map's robot");
  }
  const Eigen::VectorXd q = TranslateAlong(surface_, start, -FrameOf(start, state));
  PoseVerdict verdict = poses_.Check(q, state);
  if (!verdict.feasible) {
    return absl::FailedPreconditionError(
        absl::StrCat("the start does not rest under the map's build limits: ", verdict.reason));
  }
  const int start_vertex = AddVertex(state, q, std::move(verdict.need), /*lattice=*/false);
  SolveAround(q, state, /*alternatives=*/true);
  if (stop_.ShouldStop()) return Stopped();
  // Every vertex first (the copies too), then the joins: pairs of new vertices are then
  // checked once whichever came first.
  const int solved = static_cast<int>(vertices_.size());
  for (int u = start_vertex; u < solved; ++u) Unload(u);
  if (params_.rings >= 2) {
    // The second ring: where the samples did not reach the start's state, they did not reach
    // the states next to it either. Each state it lets go into is solved around the start's
    // copy there, and its new poses let go in turn, onto the map's own vertices.
    std::vector<int> start_copies;
    for (const Edge& e : new_edges_) {
      if (e.from == start_vertex && e.kind == EdgeKind::kBreak) start_copies.push_back(e.to);
    }
    for (int copy : start_copies) {
      const int first = static_cast<int>(vertices_.size());
      SolveAround(vertices_[copy].q, vertices_[copy].state, /*alternatives=*/true);
      if (stop_.ShouldStop()) return Stopped();
      // The poses it solved, not the copies they make in turn.
      const int last = static_cast<int>(vertices_.size());
      for (int u = first; u < last; ++u) Unload(u);
    }
    // Each state one contact larger that the map holds is solved around the start with that
    // contact put down (seeded from the start), and its new poses let go of it again: the
    // make that leaves the start's state.
    for (int d = 0; d < poses_.model().num_contacts(); ++d) {
      const ContactState big = state | (ContactState{1} << d);
      if (big == state || map_.VerticesIn(big).empty()) continue;
      const int first = static_cast<int>(vertices_.size());
      const std::vector<int> old_there = SolveAround(
          TranslateAlong(surface_, start, -FrameOf(start, big)), big, /*alternatives=*/false);
      if (stop_.ShouldStop()) return Stopped();
      const int last = static_cast<int>(vertices_.size());
      for (int u : old_there) Unload(u, state);
      for (int u = first; u < last; ++u) Unload(u, state);
    }
  }
  for (int u = start_vertex; u < static_cast<int>(vertices_.size()); ++u) {
    Join(u);
    if (stop_.ShouldStop()) return Stopped();
  }
  if (stop_.ShouldStop()) return Stopped();
  DropDeadEnds();
  Growth growth;
  growth.state = state;
  // New vertices that touch no old one are no growth: the map is returned as it was.
  bool joined = false;
  for (const Edge& e : new_edges_) joined = joined || (e.from < old_count_) != (e.to < old_count_);
  if (!joined) {
    growth.map = map_;
    return growth;
  }
  growth.vertices_added = static_cast<int>(vertices_.size()) - old_count_;
  growth.edges_added = static_cast<int>(new_edges_.size());
  std::vector<Edge> edges = map_.edges();
  for (Edge& e : new_edges_) edges.push_back(std::move(e));
  growth.map = Roadmap(map_.info(), std::move(vertices_), std::move(edges));
  return growth;
}

}  // namespace

absl::StatusOr<Growth> GrowAround(const Roadmap& map, const robot::RobotModel& model,
                                  const geometry::Surface& surface, const Eigen::VectorXd& start,
                                  ContactState state, const GrowParams& params,
                                  const Termination& stop) {
  Grower grower(map, model, surface, params, stop);
  return grower.Run(start, state);
}

}  // namespace foothold::pim
