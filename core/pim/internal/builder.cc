#include "core/pim/internal/builder.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/build_check.h"
#include "core/pim/internal/build_work.h"
#include "core/pim/internal/partners.h"

namespace foothold::pim {
namespace {

using build::LocalEdge;
using build::StateWork;
using build::Transition;

// Runs fn(i) for every i in [0, n) on `threads` threads, the longest items first when `order`
// is given. fn must not touch shared state except through its own index.
void ParallelFor(int n, int threads, const std::vector<int>& order,
                 const std::function<void(int)>& fn, const Termination& stop,
                 const std::function<void()>& tick) {
  std::atomic<int> next{0};
  std::mutex tick_mutex;
  auto worker = [&] {
    for (;;) {
      if (stop.ShouldStop()) return;
      const int k = next.fetch_add(1);
      if (k >= n) return;
      fn(order.empty() ? k : order[k]);
      std::lock_guard<std::mutex> lock(tick_mutex);
      tick();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

std::vector<int> LongestFirst(const std::vector<std::size_t>& sizes) {
  std::vector<int> order(sizes.size());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return sizes[a] > sizes[b]; });
  return order;
}

class Builder {
 public:
  Builder(const robot::RobotModel& model, const geometry::Surface& surface,
          const RecoveryBuildParams& params, const RecoveryBuildOptions& options,
          Eigen::VectorXd limits)
      : model_(model),
        surface_(surface),
        params_(params),
        options_(options),
        geometry_(model),
        poses_(model, surface, std::move(limits), params.stability_margin),
        stop_(Guarded(options, over_)),
        motions_(poses_, params.reach, stop_),
        inverse_(poses_, geometry_, params.select, params.seed, stop_),
        straight_(IsStraightProfile(surface)),
        lattice_(LatticeFor(surface, params.sampling)),
        threads_(params.threads > 0 ? params.threads
                                    : std::max(1u, std::thread::hardware_concurrency())) {}

  absl::StatusOr<Roadmap> Run();
  // Sharded builds (builder.h): the states shard `shard` of `num_shards` owns, and its part.
  std::vector<int> ShardStates(int shard, int num_shards) const;
  absl::StatusOr<build::ShardPart> RunShard(int shard, int num_shards);
  absl::StatusOr<Roadmap> Merge(std::vector<build::ShardPart> parts);

 private:
  int num_states() const { return (1 << model_.num_contacts()) - 1; }
  std::vector<StateWork> FreshWork() const;
  std::vector<std::size_t> SampleCounts() const;
  // Steps 1, 2 and 3a for `states` (indices): their vertices, lattice edges and transitions.
  absl::Status SolveStates(std::vector<StateWork>& work,
                           std::vector<std::vector<Transition>>& found,
                           const std::vector<int>& states);
  // A transition's pair of edges between a vertex of the bigger state and its new vertex in
  // the smaller one (indices within their states).
  struct CrossEdge {
    int big_state, big_vertex, small_state, small_vertex, contact;
    double shift;
    TorqueNeed need;
  };
  // Steps 3b and 3c over every state, then the roadmap with global ids.
  absl::StatusOr<Roadmap> Finish(std::vector<StateWork>& work,
                                 const std::vector<std::vector<Transition>>& found);
  // 3b: transition vertices join their smaller state (deterministic: lattice order).
  std::vector<CrossEdge> JoinTransitions(std::vector<StateWork>& work,
                                         const std::vector<std::vector<Transition>>& found) const;
  // The caller's extra poses (e.g. standing ones) join their states the same way.
  void JoinExtraPoses(std::vector<StateWork>& work) const;
  // States in order, lattice vertices then transition vertices; edges with global ids.
  Roadmap Assemble(std::vector<StateWork>& work, const std::vector<CrossEdge>& cross) const;
  void SolveState(StateWork& work) const;
  void LatticeEdges(StateWork& work) const;
  void ConnectTransitions(StateWork& work, int first_transition) const;
  void Progress(double fraction, const std::string& stage) const {
    if (options_.progress) options_.progress(fraction, stage);
  }
  bool stopped() const { return stop_.ShouldStop(); }
  absl::Status StopStatus() const;
  // The caller's termination, and the memory limit when there is one (`over`: it was passed).
  static Termination Guarded(const RecoveryBuildOptions& options, const std::atomic<bool>& over);
  // Counts a state's vertices and edges against options_.max_bytes (what it holds beyond what
  // was counted for it before): once solved, and once its transitions have joined it. Only the
  // thread working on the state calls it.
  void Account(const StateWork& work);

  const robot::RobotModel& model_;
  const geometry::Surface& surface_;
  const RecoveryBuildParams& params_;
  const RecoveryBuildOptions& options_;
  const ContactGeometry geometry_;
  const PoseChecker poses_;
  std::atomic<bool> over_{false};
  std::atomic<std::size_t> bytes_{0};
  std::vector<std::size_t> accounted_ = std::vector<std::size_t>(num_states(), 0);
  const Termination stop_;
  const MotionChecker motions_;
  const PseudoInverse inverse_;
  const bool straight_;
  const ArcLattice lattice_;  // level 0: how far one lattice step is, wherever on the ground
  const int threads_;
};

Termination Builder::Guarded(const RecoveryBuildOptions& options, const std::atomic<bool>& over) {
  if (options.max_bytes == 0) return options.stop;
  Termination guarded;
  guarded.WithPredicate(
      [outer = options.stop, &over] {
        return over.load(std::memory_order_relaxed) || outer.ShouldStop();
      },
      "the memory limit");
  return guarded;
}

absl::Status Builder::StopStatus() const {
  if (over_.load()) {
    return absl::ResourceExhaustedError(absl::StrFormat(
        "the recovery map passed its limit of %.1f MiB while it was built (%.1f MiB so far); "
        "use a larger lattice step",
        options_.max_bytes / 1048576.0, bytes_.load() / 1048576.0));
  }
  return options_.stop.Status("recovery map build");
}

void Builder::Account(const StateWork& work) {
  if (options_.max_bytes == 0) return;
  std::size_t bytes = 0;
  for (std::size_t v = 0; v < work.q.size(); ++v) bytes += VertexBytes(work.q[v], work.needs[v]);
  for (const LocalEdge& e : work.edges) bytes += EdgeBytes(e.motion.need, e.motion.path);
  std::size_t& before = accounted_[work.state - 1];
  const std::size_t more = bytes > before ? bytes - before : 0;
  before = bytes;
  if (bytes_.fetch_add(more) + more > options_.max_bytes) over_.store(true);
}

void Builder::SolveState(StateWork& work) const {
  work.samples = SampleState(work.state, geometry_, surface_, params_.sampling, stop_);
  const std::vector<std::vector<Eigen::VectorXd>> solved = inverse_.Solve(work.samples);
  for (int i = 0; i < static_cast<int>(solved.size()); ++i) {
    for (const Eigen::VectorXd& q : solved[i]) {
      const PoseVerdict v = poses_.Check(q, work.state);
      if (!v.feasible) continue;  // cannot differ from the pseudo-inverse's verdict; kept safe
      work.q.push_back(q);
      work.placements.push_back(PlacementOf(work.samples[i], geometry_));
      work.needs.push_back(v.need);
      work.sample_of.push_back(i);
    }
  }
}

void Builder::LatticeEdges(StateWork& work) const {
  const LatticeIndex index(work.samples);
  std::vector<std::vector<int>> vertices_of(work.samples.size());
  for (int v = 0; v < static_cast<int>(work.sample_of.size()); ++v)
    vertices_of[work.sample_of[v]].push_back(v);

  auto add = [&](int from, int to, EdgeKind kind, Slide slide, const Placement& a,
                 const Placement& b, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                 double shift) {
    LocalEdge e;
    if (stopped() || !motions_.Reachable(a, b, qa, qb, slide, &e.motion)) return false;
    e.from = from;
    e.to = to;
    e.kind = kind;
    e.slide = slide;
    e.contact = slide.contacts ? std::countr_zero(slide.contacts) : -1;
    e.shift = shift;
    work.edges.push_back(std::move(e));
    return true;
  };

  for (int i = 0; i < static_cast<int>(work.samples.size()); ++i) {
    if (stopped()) return;  // Run() reports it
    const std::vector<int>& here = vertices_of[i];
    if (here.empty()) continue;
    const Placement& pi = work.placements[here[0]];
    // Postures of one sample: contacts fixed, the body moves (symmetric without sliding).
    for (std::size_t a = 0; a < here.size(); ++a) {
      for (std::size_t b = a + 1; b < here.size(); ++b) {
        if (add(here[a], here[b], EdgeKind::kPosture, {}, pi, pi, work.q[here[a]], work.q[here[b]],
                0.0)) {
          LocalEdge back = work.edges.back();
          std::swap(back.from, back.to);
          std::reverse(back.motion.path.begin(), back.motion.path.end());
          work.edges.push_back(std::move(back));
        }
      }
    }
    // One independent contact moves one lattice step; the others stick.
    for (const auto& [n, coordinate] : index.Neighbours(i)) {
      if (n < i || vertices_of[n].empty()) continue;
      const Placement& pn = work.placements[vertices_of[n][0]];
      const Slide slide{MovingGroup(pi, coordinate), pn.s[coordinate] > pi.s[coordinate] ? 1 : -1};
      for (int v : here) {
        for (int u : vertices_of[n]) {
          add(v, u, EdgeKind::kSlide, slide, pi, pn, work.q[v], work.q[u], 0.0);
          add(u, v, EdgeKind::kSlide, slide.Reversed(), pn, pi, work.q[u], work.q[v], 0.0);
        }
      }
    }
    // On a straight profile the anchor slides too: the others shift one step back on the
    // lattice of the canonical frame, which is the anchor moving one step forward.
    if (!straight_) continue;
    std::vector<int> key = work.samples[i].lattice;
    bool moved = false;
    for (std::size_t c = 1; c < key.size(); ++c) {
      if (key[c] == kDependent) continue;
      --key[c];
      moved = true;
    }
    const int n = moved ? index.Find(key, work.samples[i].side) : -1;
    if (n < 0 || vertices_of[n].empty()) continue;
    const double h = work.samples[i].step;
    const Placement& pn = work.placements[vertices_of[n][0]];
    Placement forward = pn;
    for (double& s : forward.s) s += h;
    Placement back = pi;
    for (double& s : back.s) s -= h;
    const Slide slide{MovingGroup(pi, 0), +1};
    for (int v : here) {
      for (int u : vertices_of[n]) {
        add(v, u, EdgeKind::kSlide, slide, pi, forward, work.q[v],
            TranslateAlong(surface_, work.q[u], h), h);
        add(u, v, EdgeKind::kSlide, slide.Reversed(), pn, back, work.q[u],
            TranslateAlong(surface_, work.q[v], -h), -h);
      }
    }
  }
}

// Joins each transition vertex of one state to the vertices holding the same contacts, or the
// same but one moved at most a lattice step.
void Builder::ConnectTransitions(StateWork& work, int first_transition) const {
  const int count = static_cast<int>(work.q.size());
  constexpr double kSame = 1e-6;
  for (int u = first_transition; u < count; ++u) {
    if (stopped()) return;  // Run() reports it
    const Placement& pu = work.placements[u];
    std::vector<Partner> partners;
    for (int w = 0; w < count; ++w) {
      if (w % 256 == 0 && stopped()) return;
      // Pairs of transition vertices are checked once, from the lower index.
      if (w == u || (w >= first_transition && w < u)) continue;
      const Placement& pw = work.placements[w];
      const int moving = MovingContact(pu, pw, kSame);
      if (moving == -2) continue;
      if (moving >= 0 && !lattice_.WithinOneSpacing(pu.s[moving], pw.s[moving])) continue;
      partners.push_back({poses_.Travel(work.q[u], work.q[w]), w, moving});
    }
    KeepNearest(partners, params_.transition_links);
    for (const Partner& p : partners) {
      if (stopped()) return;
      const Placement& pw = work.placements[p.w];
      if (p.coordinate < 0) {
        LocalEdge e;
        if (!motions_.Reachable(pu, pw, work.q[u], work.q[p.w], {}, &e.motion)) continue;
        e.kind = EdgeKind::kPosture;
        LocalEdge back = e;
        std::reverse(back.motion.path.begin(), back.motion.path.end());
        e.from = u;
        e.to = p.w;
        back.from = p.w;
        back.to = u;
        work.edges.push_back(std::move(e));
        work.edges.push_back(std::move(back));
        continue;
      }
      const Slide slide{MovingGroup(pu, p.coordinate),
                        pw.s[p.coordinate] > pu.s[p.coordinate] ? 1 : -1};
      for (const auto& [a, b, s] :
           {std::tuple{u, p.w, slide}, std::tuple{p.w, u, slide.Reversed()}}) {
        LocalEdge e;
        if (!motions_.Reachable(work.placements[a], work.placements[b], work.q[a], work.q[b], s,
                                &e.motion)) {
          continue;
        }
        e.from = a;
        e.to = b;
        e.kind = EdgeKind::kSlide;
        e.slide = s;
        e.contact = std::countr_zero(s.contacts);
        work.edges.push_back(std::move(e));
      }
    }
  }
}

std::vector<StateWork> Builder::FreshWork() const {
  std::vector<StateWork> work(num_states());
  for (int i = 0; i < num_states(); ++i) work[i].state = static_cast<ContactState>(i + 1);
  return work;
}

std::vector<std::size_t> Builder::SampleCounts() const {
  std::vector<std::size_t> sizes(num_states());
  for (int i = 0; i < num_states(); ++i) {
    if (stopped()) break;  // the caller reports it
    sizes[i] =
        SampleState(static_cast<ContactState>(i + 1), geometry_, surface_, params_.sampling, stop_)
            .size();
  }
  return sizes;
}

absl::Status Builder::SolveStates(std::vector<StateWork>& work,
                                  std::vector<std::vector<Transition>>& found,
                                  const std::vector<int>& states) {
  // 1 + 2: every state on its own, the largest first.
  const std::vector<std::size_t> all_sizes = SampleCounts();
  if (stopped()) return StopStatus();
  std::vector<std::size_t> sizes;
  for (int i : states) sizes.push_back(all_sizes[i]);
  std::vector<int> order = LongestFirst(sizes);
  for (int& k : order) k = states[k];
  const int num = static_cast<int>(states.size());
  int done = 0;
  ParallelFor(
      num, threads_, order,
      [&](int i) {
        SolveState(work[i]);
        LatticeEdges(work[i]);
        Account(work[i]);
      },
      stop_, [&] { Progress(0.7 * ++done / num, "contact states"); });
  if (stopped()) return StopStatus();

  // 3a: which lattice poses stay feasible with one contact unloaded.
  std::vector<std::pair<int, int>> lattice_vertices;
  for (int i : states) {
    for (int v = 0; v < static_cast<int>(work[i].q.size()); ++v)
      lattice_vertices.emplace_back(i, v);
  }
  std::vector<std::vector<Transition>> per_vertex(lattice_vertices.size());
  done = 0;
  ParallelFor(
      static_cast<int>(lattice_vertices.size()), threads_, {},
      [&](int k) {
        const auto [i, v] = lattice_vertices[k];
        const ContactState big = work[i].state;
        if (NumActive(big) < 2) return;
        for (int c : ActiveContacts(big)) {
          const ContactState small = Without(big, c);
          const Eigen::VectorXd& q = work[i].q[v];
          if (!poses_.Feasible(q, small)) continue;
          double shift = 0.0;
          if (straight_) {
            shift = ArcLengths(poses_, q, small)[0] - AnchorHome(surface_);
          }
          Transition t{static_cast<int>(small) - 1,         i, v, c, shift,
                       TranslateAlong(surface_, q, -shift), {}};
          const PoseVerdict verdict = poses_.Check(t.q, small);
          if (!verdict.feasible) continue;
          t.need = verdict.need;
          per_vertex[k].push_back(std::move(t));
        }
      },
      stop_,
      [&] {
        if (++done % 256 == 0) Progress(0.7 + 0.1 * done / lattice_vertices.size(), "transitions");
      });
  if (stopped()) return StopStatus();
  // By the larger state, in lattice order: the order in which 3b consumes them.
  for (std::size_t k = 0; k < lattice_vertices.size(); ++k) {
    for (Transition& t : per_vertex[k]) found[lattice_vertices[k].first].push_back(std::move(t));
  }
  return absl::OkStatus();
}

absl::StatusOr<Roadmap> Builder::Run() {
  // model_.num_contacts() is within [1, kMaxContacts]: CheckBuildParams.
  std::vector<StateWork> work = FreshWork();
  std::vector<std::vector<Transition>> found(num_states());
  std::vector<int> all(num_states());
  for (int i = 0; i < num_states(); ++i) all[i] = i;
  if (absl::Status st = SolveStates(work, found, all); !st.ok()) return st;
  return Finish(work, found);
}

std::vector<int> Builder::ShardStates(int shard, int num_shards) const {
  // Longest first to the least loaded shard (ties: the lower shard): deterministic.
  const std::vector<std::size_t> sizes = SampleCounts();
  std::vector<std::size_t> load(num_shards, 0);
  std::vector<int> owned;
  for (int i : LongestFirst(sizes)) {
    const int to = static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin());
    load[to] += std::max<std::size_t>(1, sizes[i]);
    if (to == shard) owned.push_back(i);
  }
  std::sort(owned.begin(), owned.end());
  return owned;
}

absl::StatusOr<build::ShardPart> Builder::RunShard(int shard, int num_shards) {
  build::ShardPart part;
  part.shard = shard;
  part.num_shards = num_shards;
  part.num_states = num_states();
  part.states = ShardStates(shard, num_shards);
  std::vector<StateWork> work = FreshWork();
  std::vector<std::vector<Transition>> found(num_states());
  if (absl::Status st = SolveStates(work, found, part.states); !st.ok()) return st;
  for (int i : part.states) {
    work[i].samples.clear();
    part.work.push_back(std::move(work[i]));
    part.found.push_back(std::move(found[i]));
  }
  Progress(1.0, "done");
  return part;
}

absl::StatusOr<Roadmap> Builder::Merge(std::vector<build::ShardPart> parts) {
  std::vector<StateWork> work = FreshWork();
  std::vector<std::vector<Transition>> found(num_states());
  std::vector<int> owner(num_states(), -1);
  for (build::ShardPart& part : parts) {
    if (part.num_states != num_states()) {
      return absl::InvalidArgumentError(
          absl::StrCat("shard ", part.shard, " is of a build with ", part.num_states,
                       " contact states, this robot has ", num_states()));
    }
    for (std::size_t k = 0; k < part.states.size(); ++k) {
      const int i = part.states[k];
      if (owner[i] >= 0) {
        return absl::InvalidArgumentError(
            absl::StrCat("contact state ", i + 1, " is in shards ", owner[i], " and ", part.shard));
      }
      owner[i] = part.shard;
      work[i] = std::move(part.work[k]);
      found[i] = std::move(part.found[k]);
    }
  }
  for (int i = 0; i < num_states(); ++i) {
    if (owner[i] < 0)
      return absl::InvalidArgumentError(absl::StrCat("no shard holds contact state ", i + 1));
    const int nv = static_cast<int>(work[i].q.size());
    for (const LocalEdge& e : work[i].edges) {
      if (e.from < 0 || e.from >= nv || e.to < 0 || e.to >= nv) {
        return absl::DataLossError(
            absl::StrCat("shard ", owner[i], ": an edge of state ", i + 1, " is out of range"));
      }
    }
    for (const Transition& t : found[i]) {
      if (t.from_state != i || t.from_vertex < 0 || t.from_vertex >= nv || t.state_index < 0 ||
          t.state_index >= num_states() || t.q.size() != model_.num_dofs()) {
        return absl::DataLossError(
            absl::StrCat("shard ", owner[i], ": a transition of state ", i + 1, " is malformed"));
      }
    }
  }
  return Finish(work, found);
}

absl::StatusOr<Roadmap> Builder::Finish(std::vector<StateWork>& work,
                                        const std::vector<std::vector<Transition>>& found) {
  const int num_states = this->num_states();
  std::vector<int> first_transition(num_states);
  for (int i = 0; i < num_states; ++i) first_transition[i] = static_cast<int>(work[i].q.size());
  const std::vector<CrossEdge> cross = JoinTransitions(work, found);
  JoinExtraPoses(work);

  // 3c: transition (and extra) vertices into their state's graph.
  std::vector<std::size_t> transition_counts(num_states);
  for (int i = 0; i < num_states; ++i)
    transition_counts[i] = work[i].q.size() - first_transition[i];
  int done = 0;
  ParallelFor(
      num_states, threads_, LongestFirst(transition_counts),
      [&](int i) {
        ConnectTransitions(work[i], first_transition[i]);
        Account(work[i]);
      },
      stop_, [&] { Progress(0.8 + 0.2 * ++done / num_states, "connectivity"); });
  if (stopped()) return StopStatus();
  Roadmap map = Assemble(work, cross);
  Progress(1.0, "done");
  return map;
}

std::vector<Builder::CrossEdge> Builder::JoinTransitions(
    std::vector<StateWork>& work, const std::vector<std::vector<Transition>>& found) const {
  std::vector<CrossEdge> cross;
  for (const std::vector<Transition>& list : found) {
    for (const Transition& t : list) {
      StateWork& small = work[t.state_index];
      small.q.push_back(t.q);
      small.placements.push_back(
          PlacementAt(small.state, ArcLengths(poses_, t.q, small.state), geometry_));
      small.needs.push_back(t.need);
      small.sample_of.push_back(-1);
      TorqueNeed need = t.need;
      need.Absorb(work[t.from_state].needs[t.from_vertex]);
      cross.push_back({t.from_state, t.from_vertex, t.state_index,
                       static_cast<int>(small.q.size()) - 1, t.contact, t.shift, std::move(need)});
    }
  }
  return cross;
}

void Builder::JoinExtraPoses(std::vector<StateWork>& work) const {
  for (const Eigen::VectorXd& pose : params_.extra_poses) {
    if (pose.size() != model_.num_dofs() || !pose.allFinite()) continue;
    const ContactState state = poses_.Touching(pose);
    if (state == 0) continue;
    const double shift =
        straight_ ? ArcLengths(poses_, pose, state)[0] - AnchorHome(surface_) : 0.0;
    const Eigen::VectorXd q = TranslateAlong(surface_, pose, -shift);
    const PoseVerdict verdict = poses_.Check(q, state);
    if (!verdict.feasible) continue;
    StateWork& w = work[state - 1];
    w.q.push_back(q);
    w.placements.push_back(PlacementAt(state, ArcLengths(poses_, q, state), geometry_));
    w.needs.push_back(verdict.need);
    w.sample_of.push_back(-1);
  }
}

Roadmap Builder::Assemble(std::vector<StateWork>& work, const std::vector<CrossEdge>& cross) const {
  std::vector<Vertex> vertices;
  for (StateWork& w : work) {
    w.first_vertex = static_cast<int>(vertices.size());
    for (std::size_t v = 0; v < w.q.size(); ++v) {
      vertices.push_back({w.state, w.q[v], w.needs[v], w.sample_of[v] >= 0});
    }
  }
  std::vector<Edge> edges;
  auto to_edge = [](int from, int to, EdgeKind kind, int contact, double shift, double travel,
                    TorqueNeed need, std::vector<Eigen::VectorXd> path) {
    Edge e;
    e.from = from;
    e.to = to;
    e.kind = kind;
    e.contact = static_cast<std::int8_t>(contact);
    e.shift = shift;
    e.travel = RoundUp(travel);
    e.need = std::move(need);
    e.path = std::move(path);
    return e;
  };
  for (StateWork& w : work) {
    for (LocalEdge& e : w.edges) {
      Edge& out = edges.emplace_back(to_edge(w.first_vertex + e.from, w.first_vertex + e.to, e.kind,
                                             e.contact, e.shift, e.motion.travel,
                                             std::move(e.motion.need), std::move(e.motion.path)));
      out.sliding = e.slide.contacts;
      out.direction = static_cast<std::int8_t>(e.slide.direction);
    }
  }
  for (const CrossEdge& c : cross) {
    const int big = work[c.big_state].first_vertex + c.big_vertex;
    const int small = work[c.small_state].first_vertex + c.small_vertex;
    edges.push_back(to_edge(big, small, EdgeKind::kBreak, c.contact, c.shift, 0.0, c.need, {}));
    edges.push_back(to_edge(small, big, EdgeKind::kMake, c.contact, -c.shift, 0.0, c.need, {}));
  }
  RecoveryMapInfo info;
  info.robot = model_.name();
  info.surface = surface_.name();
  info.build_limits = poses_.build_limits();
  info.lattice_step = params_.sampling.step;
  info.coarsest_step = lattice_.regular() ? 0.0 : params_.sampling.coarsest_step;
  info.resolution = params_.reach.resolution;
  info.translation_invariant = straight_;
  info.seed = params_.seed;
  info.stability_margin = params_.stability_margin;
  return Roadmap(std::move(info), std::move(vertices), std::move(edges));
}

}  // namespace

Eigen::VectorXd TranslateAlong(const geometry::Surface& surface, const Eigen::VectorXd& q,
                               double shift) {
  if (shift == 0.0) return q;
  Eigen::VectorXd out = q;
  const Eigen::Vector2d t = surface.PointAt(0.0).tangent;
  out[0] += shift * t.x();
  out[1] += shift * t.y();
  return out;
}

namespace {

// The build limits to use, once the inputs are checked (CheckBuildParams).
absl::StatusOr<Eigen::VectorXd> CheckedLimits(const robot::RobotModel& model,
                                              const geometry::Surface& surface,
                                              const RecoveryBuildParams& params) {
  if (absl::Status valid = CheckBuildParams(model, surface, params); !valid.ok()) return valid;
  return params.build_limits.size() == 0 ? model.torque_limits() : params.build_limits;
}

}  // namespace

absl::StatusOr<Roadmap> BuildRoadmap(const robot::RobotModel& model,
                                     const geometry::Surface& surface,
                                     const RecoveryBuildParams& params,
                                     const RecoveryBuildOptions& options) {
  absl::StatusOr<Eigen::VectorXd> limits = CheckedLimits(model, surface, params);
  if (!limits.ok()) return limits.status();
  Builder builder(model, surface, params, options, *std::move(limits));
  return builder.Run();
}

absl::StatusOr<std::string> BuildShard(const robot::RobotModel& model,
                                       const geometry::Surface& surface,
                                       const RecoveryBuildParams& params, int shard, int num_shards,
                                       const RecoveryBuildOptions& options) {
  if (num_shards < 1 || num_shards > kMaxShards || shard < 0 || shard >= num_shards) {
    return absl::InvalidArgumentError(absl::StrCat("shard ", shard, " of ", num_shards,
                                                   ": need 0 <= shard < shards <= ", kMaxShards));
  }
  absl::StatusOr<Eigen::VectorXd> limits = CheckedLimits(model, surface, params);
  if (!limits.ok()) return limits.status();
  Builder builder(model, surface, params, options, *std::move(limits));
  absl::StatusOr<build::ShardPart> part = builder.RunShard(shard, num_shards);
  if (!part.ok()) return part.status();
  return build::EncodeShardPart(*part);
}

absl::StatusOr<Roadmap> MergeShards(const robot::RobotModel& model,
                                    const geometry::Surface& surface,
                                    const RecoveryBuildParams& params,
                                    const std::vector<std::string>& parts,
                                    const RecoveryBuildOptions& options) {
  absl::StatusOr<Eigen::VectorXd> limits = CheckedLimits(model, surface, params);
  if (!limits.ok()) return limits.status();
  std::vector<build::ShardPart> decoded;
  for (const std::string& bytes : parts) {
    absl::StatusOr<build::ShardPart> part = build::DecodeShardPart(bytes);
    if (!part.ok()) return part.status();
    decoded.push_back(*std::move(part));
  }
  Builder builder(model, surface, params, options, *std::move(limits));
  return builder.Merge(std::move(decoded));
}

}  // namespace foothold::pim
