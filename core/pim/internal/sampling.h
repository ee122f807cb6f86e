// Samples within contact states (thesis 3.2.2): where along the ground each active contact sits.
//
// Design (thesis 6.1 leaves sampling open; this is ours):
//  * Ground profiles only (the recovery planner's surfaces); arc length s along the profile.
//  * The first active contact in chain order is the anchor. On a straight profile (flat,
//    incline) the map is translation invariant, so the anchor sits at one reference point and
//    every pose stands for all its translates along the line; on a curved profile the anchor
//    runs over the lattice along the whole profile: positions every h, or adaptive ones, fine
//    where the ground bends and coarse where it is straight (arc_lattice.h).
//  * Two contacts fixed on one rigid link (heel, toe and knee on the shin; knee and hip on the
//    thigh, since a joint point belongs to both links it joins; ...) are a fixed distance apart,
//    so a 1-D ground pins one to the two points at that chord distance from the other. Contacts
//    joined so, directly or through others, form a rigid group: one member (its leader) is
//    placed on the lattice, the others are "dependent" and contribute a sign, not a lattice
//    coordinate. This is what keeps over-constrained states (lying flat: every link on the
//    ground) exactly sampled.
//  * On a curved profile the other members of each group lead in turn, one group at a time
//    (the rest led by their first members; those samples first), so that a contact a
//    neighbouring state holds on the lattice is on the lattice here too and making or breaking
//    a contact lands on this state's samples. Without it a foot put down from toe+hand had its
//    heel off the lattice of heel+toe+hand, and the feet that heel+toe+hand leaves standing
//    their toe off heel+toe's heel-led lattice: a level ground with a 0.5 mm kink had no way
//    up at all. A contact change alters one group, so one group at a time is enough, and the
//    samples add up over the groups instead of multiplying. On a straight profile the
//    anchor's group slides freely (translation invariance) and only the first members lead.
//  * A leader after the anchor's is "sampled": on a straight profile s = s_anchor + k h over
//    every integer k, on another one every position of the lattice, whose chord to each
//    contact placed before it is within the chain's reach between them.
//  * A state with more than `max_per_state` samples has its step doubled until it fits, or
//    until the step spans the whole ground (its dependents alone may outnumber the limit). An
//    adaptive lattice doubles its finest spacing and keeps its coarsest, so the straight
//    stretches lose nothing until the two meet (a regular lattice of the state's step from
//    then on). Each doubled lattice's positions are positions of the one before: a rule-2
//    split of an interval wider than the doubled step is the same in both, and rule 3 only
//    adds positions to a finer partition (arc_lattice.h).
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_SAMPLING_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_SAMPLING_H_

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "core/pim/contact_state.h"
#include "core/pim/internal/arc_lattice.h"
#include "core/robot/model.h"

namespace foothold::pim {

inline constexpr int kDependent = INT32_MIN;

struct Sample {
  ContactState state = 0;
  std::vector<int> contacts;  // ActiveContacts(state)
  std::vector<double> s;      // arc length of each active contact
  // Per active contact: the lattice index k (anchor: its own lattice index, 0 on straight
  // ground), or kDependent; and for dependents the chord side (+1 or -1) from the contact it
  // was placed from.
  std::vector<int> lattice;
  std::vector<std::int8_t> side;
  // The lattice step used for this state (on an adaptive lattice, its finest spacing).
  double step = 0.0;
};

struct SamplingParams {
  double step = 0.05;  // m: the lattice step (of an adaptive lattice, its finest spacing)
  // m: at least 2 * step, an adaptive lattice on profiles that are not straight, whose spacing
  // widens up to this on straight stretches (arc_lattice.h); otherwise the regular lattice.
  double coarsest_step = 0.0;
  int max_per_state = 4000;
};

// Facts about the robot that sampling needs, computed once.
class ContactGeometry {
 public:
  explicit ContactGeometry(const robot::RobotModel& model);
  // The link both contacts are fixed to, if any, and the distance between them.
  std::optional<double> RigidDistance(int a, int b) const;
  // Upper bound on the distance between two contacts over all configurations.
  double Reach(int a, int b) const;

 private:
  std::vector<std::vector<int>> links_;              // per contact: links it is fixed to
  std::vector<std::vector<Eigen::Vector2d>> local_;  // its position in each of those frames
  std::vector<std::vector<double>> reach_;
};

// Whether the profile is one straight line (so the map can be translation invariant).
bool IsStraightProfile(const geometry::Surface& surface);

// The point on the profile at chord distance d from arc length s0, going in direction `side`
// (+1: increasing s), or nullopt past the profile's end (or when s0 or d is not finite).
std::optional<double> ChordPoint(const geometry::Surface& surface, double s0, double d, int side);

// Arc length of the anchor's home on a straight profile (the lattice origin there).
double AnchorHome(const geometry::Surface& surface);

// The level-0 lattice of `params` on `surface`: adaptive when params ask for it and the profile
// is not straight, otherwise regular (on a straight profile, for its spacing only: its samples
// sit around the anchor's home).
ArcLattice LatticeFor(const geometry::Surface& surface, const SamplingParams& params);

// Every sample of one contact state, in a deterministic order. Once `stop` says stop it returns
// early with some of them (the caller checks `stop`).
std::vector<Sample> SampleState(ContactState state, const ContactGeometry& geometry,
                                const geometry::Surface& surface, const SamplingParams& params,
                                const Termination& stop = Termination::Never());

// Lattice neighbours within one state's samples: those that differ by +1 or -1 in exactly one
// sampled coordinate (same dependent sides).
class LatticeIndex {
 public:
  explicit LatticeIndex(const std::vector<Sample>& samples);
  // (neighbour index, position of the coordinate that differs) for sample a.
  std::vector<std::pair<int, int>> Neighbours(int a) const;
  // The sample with exactly these lattice indices and sides, or -1.
  int Find(const std::vector<int>& lattice, const std::vector<std::int8_t>& side) const;

 private:
  const std::vector<Sample>* samples_;
  std::map<std::pair<std::vector<int>, std::vector<std::int8_t>>, int> index_;
};

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_SAMPLING_H_
