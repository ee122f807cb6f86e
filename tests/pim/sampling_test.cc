#include "core/pim/internal/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "core/geometry/surface_json.h"
#include "core/pim/internal/placement.h"
#include "core/robot/skeleton5.h"

namespace foothold::pim {
namespace {

using robot::skeleton5::kElbowContact;
using robot::skeleton5::kHandContact;
using robot::skeleton5::kHeel;
using robot::skeleton5::kHipContact;
using robot::skeleton5::kKneeContact;
using robot::skeleton5::kShoulderContact;
using robot::skeleton5::kToe;

geometry::Surface LoadSurface(const std::string& name) {
  std::ifstream f(std::string(FOOTHOLD_DEPLOY_DIR) + "/surfaces/" + name + ".json");
  std::stringstream ss;
  ss << f.rdbuf();
  absl::StatusOr<geometry::Surface> s = geometry::ParseSurfaceJson(ss.str());
  EXPECT_TRUE(s.ok()) << s.status();
  return *s;
}

robot::RobotModel Skeleton() {
  absl::StatusOr<robot::RobotModel> m = robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  EXPECT_TRUE(m.ok()) << m.status();
  return *m;
}

ContactState StateOf(std::initializer_list<int> contacts) {
  ContactState s = 0;
  for (int c : contacts) s = With(s, c);
  return s;
}

TEST(ContactGeometry, RigidPairsOfSkeleton5) {
  const ContactGeometry g(Skeleton());
  EXPECT_NEAR(*g.RigidDistance(kHeel, kToe), 0.12, 1e-12);
  EXPECT_NEAR(*g.RigidDistance(kHeel, kKneeContact), 0.25, 1e-12);
  EXPECT_NEAR(*g.RigidDistance(kToe, kKneeContact), std::hypot(0.12, 0.25), 1e-12);
  EXPECT_NEAR(*g.RigidDistance(kKneeContact, kHipContact), 0.25, 1e-12);     // the thigh
  EXPECT_NEAR(*g.RigidDistance(kHipContact, kShoulderContact), 0.5, 1e-12);  // the torso
  EXPECT_FALSE(g.RigidDistance(kHeel, kHipContact).has_value());
  EXPECT_NEAR(g.Reach(kHeel, kHandContact), 1.5, 1e-12);
  EXPECT_NEAR(g.Reach(kHipContact, kHandContact), 1.0, 1e-12);
}

TEST(Sampling, StraightProfilesAreTranslationInvariant) {
  EXPECT_TRUE(IsStraightProfile(LoadSurface("flat")));
  EXPECT_TRUE(IsStraightProfile(LoadSurface("incline10")));
  EXPECT_FALSE(IsStraightProfile(LoadSurface("curved")));
}

TEST(Sampling, StandingOnFlatGroundIsOneSamplePerFootOrientation) {
  const geometry::Surface flat = LoadSurface("flat");
  const std::vector<Sample> feet =
      SampleState(StateOf({kHeel, kToe}), ContactGeometry(Skeleton()), flat, {});
  ASSERT_EQ(feet.size(), 2u);  // toe in front of or behind the heel
  for (const Sample& s : feet) {
    EXPECT_DOUBLE_EQ(s.s[0], 10.0);
    EXPECT_NEAR(std::abs(s.s[1] - s.s[0]), 0.12, 1e-9);
    EXPECT_EQ(s.lattice[1], kDependent);
  }
}

TEST(Sampling, LyingFlatIsSampledExactly) {
  // Supine: every joint point on the ground, links end to end: a chain of dependents.
  const ContactState supine =
      StateOf({kHeel, kKneeContact, kHipContact, kShoulderContact, kElbowContact, kHandContact});
  const std::vector<Sample> samples =
      SampleState(supine, ContactGeometry(Skeleton()), LoadSurface("flat"), {});
  bool stretched = false;
  for (const Sample& s : samples) {
    const double d = s.s[3] - s.s[0];  // shoulder from heel
    if (std::abs(d - 1.0) < 1e-9 && std::abs(s.s[5] - s.s[3] + 0.5) < 1e-9) stretched = true;
  }
  EXPECT_TRUE(stretched) << "the stretched-out supine layout must be a sample";
  EXPECT_LE(samples.size(), 32u);
}

TEST(Sampling, SampledContactsStayWithinReachOnTheLattice) {
  const ContactGeometry g(Skeleton());
  const geometry::Surface flat = LoadSurface("flat");
  const ContactState state = StateOf({kHeel, kToe, kHandContact});
  const std::vector<Sample> samples = SampleState(state, g, flat, {});
  ASSERT_FALSE(samples.empty());
  for (const Sample& s : samples) {
    ASSERT_NE(s.lattice[2], kDependent);
    EXPECT_NEAR(s.s[2], 10.0 + s.lattice[2] * 0.05, 1e-9);
    EXPECT_LE(std::abs(s.s[2] - s.s[0]), g.Reach(kHeel, kHandContact) + 1e-9);
  }
  // 61 hand positions in [-1.5, 1.5] (fewer once the toe's reach also binds), two foot sides.
  EXPECT_GT(samples.size(), 100u);
  EXPECT_LE(samples.size(), 122u);
  const LatticeIndex index(samples);
  int with_two = 0;
  for (int i = 0; i < static_cast<int>(samples.size()); ++i)
    with_two += index.Neighbours(i).size() == 2;
  EXPECT_GT(with_two, 90);
}

TEST(Sampling, CurvedProfileRunsTheAnchorOverTheLattice) {
  const geometry::Surface curved = LoadSurface("curved");
  const std::vector<Sample> samples =
      SampleState(StateOf({kHeel, kToe}), ContactGeometry(Skeleton()), curved, {});
  EXPECT_GT(samples.size(), 200u);
  for (const Sample& s : samples) {
    const Eigen::Vector2d a = curved.PointAt(s.s[0]).position, b = curved.PointAt(s.s[1]).position;
    EXPECT_NEAR((a - b).norm(), 0.12, 1e-9);
  }
}

// On a curved profile each member of a rigid group takes its turn on the lattice, one group at
// a time: a foot put
// down from toe+hand (toe on the lattice) must find heel+toe samples with the toe there, not
// only ones with the heel there and the toe 0.12 m on. Without it a level ground with a 0.5 mm
// kink had no way up at all (docs/recovery.md).
TEST(Sampling, OnACurvedProfileEveryMemberOfARigidGroupLeadsInTurn) {
  const geometry::Surface curved = LoadSurface("curved");
  const double step = SamplingParams{}.step;
  const std::vector<Sample> samples =
      SampleState(StateOf({kHeel, kToe}), ContactGeometry(Skeleton()), curved, {});
  int heel_led = 0, toe_led = 0;
  for (const Sample& s : samples) {
    ASSERT_NE(s.lattice[0] == kDependent, s.lattice[1] == kDependent) << "one leader per group";
    const int leader = s.lattice[0] == kDependent ? 1 : 0;
    (leader == 0 ? heel_led : toe_led)++;
    EXPECT_NEAR(s.s[leader], s.lattice[leader] * step, 1e-9);
    const Eigen::Vector2d a = curved.PointAt(s.s[0]).position, b = curved.PointAt(s.s[1]).position;
    EXPECT_NEAR((a - b).norm(), 0.12, 1e-9);
  }
  // Every heel-led sample first (the first members' samples keep the order they had before
  // the other members led), then the toe-led ones, about as many.
  ASSERT_GT(heel_led, 200);
  EXPECT_NEAR(toe_led, heel_led, 4);
  for (int i = 0; i < heel_led; ++i) EXPECT_NE(samples[i].lattice[0], kDependent);

  // A three-member group (heel, toe, knee on the shin) and a group of one (the hand).
  const std::vector<Sample> three = SampleState(StateOf({kHeel, kToe, kKneeContact, kHandContact}),
                                                ContactGeometry(Skeleton()), curved, {});
  std::set<int> leaders;
  for (const Sample& s : three) {
    EXPECT_NE(s.lattice[3], kDependent) << "the hand alone is always its own leader";
    for (int i = 0; i < 3; ++i)
      if (s.lattice[i] != kDependent) leaders.insert(i);
  }
  EXPECT_EQ(leaders, (std::set<int>{0, 1, 2}));

  // Two groups of two (the foot; the forearm): each group's second member leads with the other
  // group led by its first, never both at once.
  const std::vector<Sample> two = SampleState(StateOf({kHeel, kToe, kElbowContact, kHandContact}),
                                              ContactGeometry(Skeleton()), curved, {});
  int toe_only = 0, hand_only = 0, both = 0;
  for (const Sample& s : two) {
    const bool toe = s.lattice[0] == kDependent, hand = s.lattice[2] == kDependent;
    toe_only += toe && !hand;
    hand_only += hand && !toe;
    both += toe && hand;
  }
  EXPECT_GT(toe_only, 0);
  EXPECT_GT(hand_only, 0);
  EXPECT_EQ(both, 0);
}

// A straight profile keeps its translation-invariant sampling: the anchor's group is led by its
// first member only (its translates are the other placements).
TEST(Sampling, OnAStraightProfileOnlyTheFirstMemberLeads) {
  const std::vector<Sample> samples = SampleState(
      StateOf({kHeel, kToe, kHandContact}), ContactGeometry(Skeleton()), LoadSurface("flat"), {});
  ASSERT_FALSE(samples.empty());
  for (const Sample& s : samples) {
    EXPECT_NE(s.lattice[0], kDependent);
    EXPECT_EQ(s.lattice[1], kDependent);
  }
}

// The contacts that slide with a moving leader are its whole group, whichever member leads.
TEST(Placement, TheMovingGroupIsTheWholeRigidGroup) {
  const ContactGeometry g(Skeleton());
  const ContactState state = StateOf({kHeel, kToe, kHandContact});
  const Placement p = PlacementAt(state, {2.0, 2.12, 3.0}, g);
  EXPECT_EQ(MovingGroup(p, 0), StateOf({kHeel, kToe}));
  EXPECT_EQ(MovingGroup(p, 1), StateOf({kHeel, kToe}));
  EXPECT_EQ(MovingGroup(p, 2), StateOf({kHandContact}));
  const ContactState leg = StateOf({kHeel, kKneeContact, kHipContact, kHandContact});
  const Placement q = PlacementAt(leg, {1.0, 1.25, 1.5, 2.5}, g);
  EXPECT_EQ(MovingGroup(q, 2), StateOf({kHeel, kKneeContact, kHipContact}));
}

TEST(Sampling, StepDoublesWhenAStateWouldHaveTooManySamples) {
  SamplingParams params;
  params.max_per_state = 50;
  const std::vector<Sample> samples =
      SampleState(StateOf({kHeel, kToe, kHandContact}), ContactGeometry(Skeleton()),
                  LoadSurface("flat"), params);
  ASSERT_FALSE(samples.empty());
  EXPECT_LE(samples.size(), 50u);
  EXPECT_DOUBLE_EQ(samples[0].step, 0.2);
}

// A state whose samples come from its dependents alone (heel and toe on one link) has as many
// at every step: doubling the step cannot bring it under max_per_state. It doubled forever, the
// step became infinite, the lattice point 0 * inf a NaN arc length, and ChordPoint marched from
// NaN without end (found building the fuzz seeds with max_per_state 2).
TEST(Sampling, StopsDoublingOnceTheStepSpansTheGround) {
  SamplingParams params;
  params.max_per_state = 1;
  const geometry::Surface flat = LoadSurface("flat");
  const std::vector<Sample> samples =
      SampleState(StateOf({kHeel, kToe}), ContactGeometry(Skeleton()), flat, params);
  ASSERT_EQ(samples.size(), 2u);  // the toe on either side of the heel
  for (const Sample& s : samples) {
    EXPECT_GT(s.step, flat.total_length());
    for (double at : s.s) EXPECT_TRUE(std::isfinite(at));
  }
}

TEST(Sampling, ChordPointFromANonFiniteArcLengthIsNone) {
  const geometry::Surface flat = LoadSurface("flat");
  EXPECT_FALSE(ChordPoint(flat, std::nan(""), 0.25, -1).has_value());
  EXPECT_FALSE(ChordPoint(flat, 10.0, std::nan(""), +1).has_value());
  EXPECT_TRUE(ChordPoint(flat, 10.0, 0.25, +1).has_value());
}

TEST(Sampling, CountsOverAllStates) {
  const robot::RobotModel m = Skeleton();
  const ContactGeometry g(m);
  const geometry::Surface flat = LoadSurface("flat");
  std::size_t total = 0;
  for (ContactState s = 1; s < (1u << m.num_contacts()); ++s)
    total += SampleState(s, g, flat, {}).size();
  std::cout << "flat ground, h = 0.05 m: " << total << " samples over all 127 states\n";
  EXPECT_GT(total, 1000u);
}

}  // namespace
}  // namespace foothold::pim
