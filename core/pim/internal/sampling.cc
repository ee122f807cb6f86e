#include "core/pim/internal/sampling.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <unordered_map>

namespace foothold::pim {

double AnchorHome(const geometry::Surface& surface) { return 0.5 * surface.total_length(); }

ArcLattice LatticeFor(const geometry::Surface& surface, const SamplingParams& params) {
  return ArcLattice(surface, params.step,
                    IsStraightProfile(surface) ? params.step : params.coarsest_step);
}

namespace {

constexpr double kSamePoint = 1e-9;

}  // namespace

ContactGeometry::ContactGeometry(const robot::RobotModel& model) {
  const int n = model.num_contacts();
  const auto& joints = model.joints();
  links_.resize(n);
  local_.resize(n);
  for (int c = 0; c < n; ++c) {
    const robot::ContactPoint& k = model.contacts()[c];
    links_[c].push_back(k.link);
    local_[c].push_back(k.local);
    // A contact at a joint is fixed to both links the joint joins.
    if (k.link < model.num_joints() && (k.local - joints[k.link].origin).norm() <= kSamePoint) {
      links_[c].push_back(k.link + 1);
      local_[c].push_back(Eigen::Vector2d::Zero());
    }
    if (k.link > 0 && k.local.norm() <= kSamePoint) {
      links_[c].push_back(k.link - 1);
      local_[c].push_back(joints[k.link - 1].origin);
    }
  }
  // Reach: along the chain, the sum of straight pieces between the two points.
  auto chain_point = [&](int c) {
    return std::pair{model.contacts()[c].link, model.contacts()[c].local};
  };
  reach_.assign(n, std::vector<double>(n, 0.0));
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      auto [la, pa] = chain_point(a);
      auto [lb, pb] = chain_point(b);
      if (la > lb) {
        std::swap(la, lb);
        std::swap(pa, pb);
      }
      double r = 0.0;
      if (la == lb) {
        r = (pa - pb).norm();
      } else {
        r = (joints[la].origin - pa).norm();
        for (int l = la + 1; l < lb; ++l) r += joints[l].origin.norm();
        r += pb.norm();
      }
      reach_[a][b] = r;
    }
  }
}

std::optional<double> ContactGeometry::RigidDistance(int a, int b) const {
  for (std::size_t i = 0; i < links_[a].size(); ++i) {
    for (std::size_t j = 0; j < links_[b].size(); ++j) {
      if (links_[a][i] == links_[b][j]) return (local_[a][i] - local_[b][j]).norm();
    }
  }
  return std::nullopt;
}

double ContactGeometry::Reach(int a, int b) const { return reach_[a][b]; }

bool IsStraightProfile(const geometry::Surface& surface) {
  if (surface.num_loops() != 1 || surface.loops()[0].shape != geometry::LoopShape::kProfile) {
    return false;
  }
  const auto& v = surface.loops()[0].vertices;
  const Eigen::Vector2d dir = (v.back() - v.front()).normalized();
  for (const auto& p : v) {
    const Eigen::Vector2d w = p - v.front();
    if (std::abs(w.x() * dir.y() - w.y() * dir.x()) > 1e-9) return false;
  }
  return true;
}

std::optional<double> ChordPoint(const geometry::Surface& surface, double s0, double d, int side) {
  const double length = surface.total_length();
  if (!std::isfinite(s0) || !std::isfinite(d)) return std::nullopt;
  const Eigen::Vector2d p0 = surface.PointAt(s0).position;
  auto dist = [&](double s) { return (surface.PointAt(s).position - p0).norm(); };
  // March out until the chord reaches d (chords grow along a gently curved ground), then bisect.
  // The march is counted, not trusted to end: it crosses the whole profile at most once.
  const double step = std::max(1e-3, d / 16.0);
  const double marches = std::ceil(length / step) + 2.0;
  double inner = s0, outer = s0;
  for (double n = 0.0;; n += 1.0) {
    if (n > marches) return std::nullopt;
    outer = inner + side * step;
    if (outer < 0.0 || outer > length) {
      outer = std::clamp(outer, 0.0, length);
      if (dist(outer) < d) return std::nullopt;
      break;
    }
    if (dist(outer) >= d) break;
    inner = outer;
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (inner + outer);
    (dist(mid) < d ? inner : outer) = mid;
  }
  return 0.5 * (inner + outer);
}

namespace {

// The rigid groups of a state's active contacts (indices into them): contacts joined, directly
// or through others, by being fixed on one link. Groups in the order of their first member.
std::vector<std::vector<int>> RigidGroups(const std::vector<int>& contacts,
                                          const ContactGeometry& geometry) {
  const int n = static_cast<int>(contacts.size());
  std::vector<int> group(n, -1);
  std::vector<std::vector<int>> groups;
  for (int i = 0; i < n; ++i) {
    if (group[i] >= 0) continue;
    group[i] = static_cast<int>(groups.size());
    groups.push_back({i});
    // Flood the rigid relation; members kept in chain order.
    for (std::size_t k = 0; k < groups.back().size(); ++k) {
      for (int j = 0; j < n; ++j) {
        if (group[j] < 0 && geometry.RigidDistance(contacts[groups.back()[k]], contacts[j])) {
          group[j] = group[i];
          groups.back().push_back(j);
        }
      }
    }
    std::sort(groups.back().begin(), groups.back().end());
  }
  return groups;
}

// Where each contact is placed from, for one choice of leader per group: the order of placement
// (group by group, the leader first, then its members as they join the ones placed) and each
// member's parent, the first placed contact it is fixed on one link with (-1: the leader).
struct Layout {
  std::vector<int> order;
  std::vector<int> parent;
};

Layout LayoutFor(const std::vector<std::vector<int>>& groups, const std::vector<int>& leaders,
                 const std::vector<int>& contacts, const ContactGeometry& geometry) {
  Layout layout;
  layout.parent.assign(contacts.size(), -1);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::size_t first = layout.order.size();
    layout.order.push_back(groups[g][leaders[g]]);
    while (layout.order.size() - first < groups[g].size()) {
      // The next member in chain order that is fixed with one already placed.
      for (int m : groups[g]) {
        if (std::find(layout.order.begin() + first, layout.order.end(), m) != layout.order.end())
          continue;
        int parent = -1;
        for (std::size_t k = first; k < layout.order.size() && parent < 0; ++k) {
          if (geometry.RigidDistance(contacts[layout.order[k]], contacts[m]))
            parent = layout.order[k];
        }
        if (parent < 0) continue;
        layout.parent[m] = parent;
        layout.order.push_back(m);
        break;
      }
    }
  }
  return layout;
}

// A point of the profile: its arc length and where it is.
struct OnGround {
  double s = 0.0;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
};

// ChordPoint's answers within one SampleState call. Enumerating a state asks the same few
// thousand questions again and again (a dependent from each position of its parent, for every
// placement of the contacts after it); their marches and bisections were 84 % of the time of
// counting the curved ground's samples at step 0.05 (5.0 s; 1.4 s with this memo and the
// placed contacts' points kept, on the 2-core VM beside a build). Memoised on the exact bits,
// so the samples are the ones ChordPoint gives.
class ChordMemo {
 public:
  explicit ChordMemo(const geometry::Surface& surface) : surface_(surface) {}
  const std::optional<OnGround>& Get(double s0, double d, int side) {
    const Key key{std::bit_cast<std::uint64_t>(s0), std::bit_cast<std::uint64_t>(d), side};
    auto [it, fresh] = answers_.try_emplace(key);
    if (fresh) {
      if (const std::optional<double> s = ChordPoint(surface_, s0, d, side))
        it->second = OnGround{*s, surface_.PointAt(*s).position};
    }
    return it->second;
  }

 private:
  struct Key {
    std::uint64_t s0, d;
    int side;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return std::hash<std::uint64_t>()(k.s0 * 0x9e3779b97f4a7c15ull ^ k.d) ^
             static_cast<std::size_t>(k.side);
    }
  };
  const geometry::Surface& surface_;
  std::unordered_map<Key, std::optional<OnGround>, Hash> answers_;
};

struct Enumerator {
  const ContactGeometry& geometry;
  const geometry::Surface& surface;
  std::vector<int> contacts;
  Layout layout;
  // A straight profile samples origin + k * step, the anchor at its home (origin); another one
  // the positions of its lattice (arc_lattice.h).
  double origin = 0.0;
  double step = 0.0;
  const std::vector<double>* positions = nullptr;
  const std::vector<Eigen::Vector2d>* position_points = nullptr;  // where each of them is
  std::size_t limit = 0;
  ChordMemo* chords = nullptr;
  const Termination* stop = &Termination::Never();
  std::vector<Sample>* out = nullptr;
  bool overflow = false;
  bool stopped = false;
  std::size_t visits = 0;

  Sample current;
  std::vector<Eigen::Vector2d> at;  // per active contact placed: where current.s puts it

  // Whether contact `i`, at p, is within reach of every contact placed before it.
  bool ChordsWithinReach(int position, int i, const Eigen::Vector2d& p) const {
    for (int k = 0; k < position; ++k) {
      const int j = layout.order[k];
      if ((p - at[j]).norm() > geometry.Reach(contacts[j], contacts[i]) + 1e-9) return false;
    }
    return true;
  }

  // Places the contact at `position` in the layout's order, then the rest.
  void Place(int position) {
    if (overflow || stopped) return;
    if (++visits % 1024 == 0 && stop->ShouldStop()) {
      stopped = true;
      return;
    }
    if (position == static_cast<int>(contacts.size())) {
      if (out->size() >= limit) {
        overflow = true;
        return;
      }
      out->push_back(current);
      return;
    }
    const int i = layout.order[position];
    const int c = contacts[i];
    // Dependent: fixed on one link with a contact placed before it.
    if (const int j = layout.parent[i]; j >= 0) {
      const double d = *geometry.RigidDistance(contacts[j], c);
      for (int side : {-1, +1}) {
        const std::optional<OnGround>& p = chords->Get(current.s[j], d, side);
        if (!p || !ChordsWithinReach(position, i, p->at)) continue;
        current.s[i] = p->s;
        at[i] = p->at;
        current.lattice[i] = kDependent;
        current.side[i] = static_cast<std::int8_t>(side);
        Place(position + 1);
      }
      return;
    }
    const double length = surface.total_length();
    // On a straight profile the anchor sits at its home (k = 0); later leaders within reach of
    // the contact placed last (arc length >= chord on a profile, so this window is only a
    // superset; ChordsWithinReach decides).
    double from = 0.0, to = length;
    if (position > 0) {
      const int prev_index = layout.order[position - 1];
      const double prev = current.s[prev_index];
      const double reach = geometry.Reach(contacts[prev_index], c);
      from = std::max(0.0, prev - 2.0 * reach);
      to = std::min(length, prev + 2.0 * reach);
    }
    if (positions == nullptr) {
      int lo = 0, hi = 0;
      if (position > 0) {
        lo = static_cast<int>(std::ceil((from - origin) / step));
        hi = static_cast<int>(std::floor((to - origin) / step));
      }
      for (int k = lo; k <= hi; ++k) {
        const double s = origin + k * step;
        if (s >= 0.0 && s <= length) TryLeader(position, i, k, s, surface.PointAt(s).position);
      }
      return;
    }
    // Within [from, to], so on the profile.
    const auto first = std::lower_bound(positions->begin(), positions->end(), from);
    const auto last = std::upper_bound(positions->begin(), positions->end(), to);
    for (auto it = first; it < last; ++it) {
      const int k = static_cast<int>(it - positions->begin());
      TryLeader(position, i, k, *it, (*position_points)[k]);
    }
  }

  // Puts leader i (at `position` in the order) at lattice index k, arc length s (at p), if it
  // fits.
  void TryLeader(int position, int i, int k, double s, const Eigen::Vector2d& p) {
    if (!ChordsWithinReach(position, i, p)) return;
    // Two contacts at one place is not a pose of a chain with non-zero links.
    for (int q = 0; q < position; ++q) {
      if (std::abs(current.s[layout.order[q]] - s) < 1e-9) return;
    }
    current.s[i] = s;
    at[i] = p;
    current.lattice[i] = k;
    current.side[i] = 0;
    Place(position + 1);
  }
};

// The next choice of leaders, or false after the last: first every group led by its first
// member, then each group in turn led by each of its other members, the rest by their first.
// One group at a time is enough: making or breaking a contact changes one group, so a
// transition lands on the first members' samples of its neighbour from a choice that differs
// in that group alone (sampling.h), and the samples add up over the groups instead of
// multiplying.
bool NextLeaders(const std::vector<std::vector<int>>& groups, std::vector<int>& leaders) {
  std::size_t g = 0;
  while (g < groups.size() && leaders[g] == 0) ++g;
  if (g == groups.size())
    g = 0;  // all first: start with group 0's second member
  else if (++leaders[g] < static_cast<int>(groups[g].size()))
    return true;
  else
    leaders[g++] = 0;
  for (; g < groups.size(); ++g) {
    if (groups[g].size() > 1) {
      leaders[g] = 1;
      return true;
    }
  }
  return false;
}

}  // namespace

std::vector<Sample> SampleState(ContactState state, const ContactGeometry& geometry,
                                const geometry::Surface& surface, const SamplingParams& params,
                                const Termination& stop) {
  const bool straight = IsStraightProfile(surface);
  const std::vector<int> contacts = ActiveContacts(state);
  const std::vector<std::vector<int>> groups = RigidGroups(contacts, geometry);
  std::optional<ArcLattice> lattice;
  if (!straight) lattice = LatticeFor(surface, params);
  ChordMemo chords(surface);
  std::vector<Eigen::Vector2d> position_points;
  for (double step = params.step;; step *= 2.0) {
    if (lattice) {
      position_points.clear();
      for (double x : lattice->positions()) position_points.push_back(surface.PointAt(x).position);
    }
    // Once a lattice step spans the whole ground, a coarser one holds the same samples (the
    // dependents' sides alone can outnumber max_per_state): these are the fewest there are.
    const bool coarsest =
        straight ? step > surface.total_length() : lattice->positions().size() <= 1;
    std::vector<Sample> out;
    bool overflow = false, stopped = false;
    std::vector<int> leaders(groups.size(), 0);
    do {
      Enumerator e{geometry, surface, contacts, LayoutFor(groups, leaders, contacts, geometry)};
      e.origin = straight ? AnchorHome(surface) : 0.0;
      e.step = step;
      e.positions = straight ? nullptr : &lattice->positions();
      e.limit = coarsest ? std::numeric_limits<std::size_t>::max()
                         : static_cast<std::size_t>(params.max_per_state);
      e.stop = &stop;
      e.chords = &chords;
      e.position_points = &position_points;
      e.out = &out;
      const std::size_t n = contacts.size();
      e.current.state = state;
      e.current.contacts = contacts;
      e.current.s.assign(n, 0.0);
      e.current.lattice.assign(n, 0);
      e.current.side.assign(n, 0);
      e.at.assign(n, Eigen::Vector2d::Zero());
      e.current.step = step;
      if (straight && n > 0) e.current.s[0] = e.origin;
      e.Place(0);
      overflow = e.overflow;
      stopped = e.stopped;
      // A straight profile's map is translation invariant: its anchor group slides freely, so
      // only the first choice of leaders is sampled there (see sampling.h).
    } while (!straight && !overflow && !stopped && NextLeaders(groups, leaders));
    if (!overflow || stopped) return out;
    // Coarser where the lattice is finest first: an adaptive lattice keeps its coarsest
    // spacing on the straight stretches until the doubled step reaches it.
    if (lattice) {
      const double coarsest =
          params.coarsest_step > 0.0 ? std::max(params.coarsest_step, 2.0 * step) : 0.0;
      lattice = LatticeFor(surface, SamplingParams{2.0 * step, coarsest});
    }
  }
}

LatticeIndex::LatticeIndex(const std::vector<Sample>& samples) : samples_(&samples) {
  for (int i = 0; i < static_cast<int>(samples.size()); ++i) {
    index_[{samples[i].lattice, samples[i].side}] = i;
  }
}

int LatticeIndex::Find(const std::vector<int>& lattice,
                       const std::vector<std::int8_t>& side) const {
  auto it = index_.find({lattice, side});
  return it == index_.end() ? -1 : it->second;
}

std::vector<std::pair<int, int>> LatticeIndex::Neighbours(int a) const {
  std::vector<std::pair<int, int>> out;
  const Sample& s = (*samples_)[a];
  for (int i = 0; i < static_cast<int>(s.lattice.size()); ++i) {
    if (s.lattice[i] == kDependent) continue;
    for (int delta : {-1, +1}) {
      std::vector<int> key = s.lattice;
      key[i] += delta;
      auto it = index_.find({key, s.side});
      if (it != index_.end()) out.emplace_back(it->second, i);
    }
  }
  return out;
}

}  // namespace foothold::pim
