// Off-plan contact changes as intervals: made, broken, links; chatter merged.
#include "sim/contact_watch.h"

#include <gtest/gtest.h>

#include "tests/pim/test_data.h"

namespace foothold::sim {
namespace {

TEST(ContactWatch, MadeBrokenAndLinkEventsWithChatterMerged) {
  const robot::RobotModel model = pim::LoadSkeleton5();
  ContactWatch watch(model, 0.05);
  const pim::ContactState feet = 3u, hand = 1u << 6;
  // Feet loaded and touching: nothing. The hand touches where the plan does not let it, twice
  // 30 ms apart (one event), then again 200 ms later (another). The toe lifts once. The torso
  // (link 2) brushes the ground.
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.01 * i;
    const bool hand_down = (i >= 10 && i < 20) || (i >= 23 && i < 30) || (i >= 50 && i < 55);
    const bool toe_up = i >= 60 && i < 70;
    const pim::ContactState touching = (toe_up ? 1u : feet) | (hand_down ? hand : 0u);
    watch.Observe(t, i / 10, touching, i == 80 ? (1u << 2) : 0u, feet, feet);
  }
  const std::vector<OffPlanContact>& e = watch.events();
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].kind, OffPlanKind::kMade);
  EXPECT_EQ(e[0].name, "hand");
  EXPECT_DOUBLE_EQ(e[0].start, 0.10);
  EXPECT_DOUBLE_EQ(e[0].end, 0.29);
  EXPECT_EQ(e[0].waypoint, 1);
  EXPECT_EQ(e[1].kind, OffPlanKind::kMade);
  EXPECT_DOUBLE_EQ(e[1].start, 0.50);
  EXPECT_EQ(e[2].kind, OffPlanKind::kBroken);
  EXPECT_EQ(e[2].name, "toe");
  EXPECT_DOUBLE_EQ(e[2].end, 0.69);
  EXPECT_EQ(e[3].kind, OffPlanKind::kLink);
  EXPECT_EQ(e[3].name, "torso");
  EXPECT_STREQ(OffPlanKindName(e[3].kind), "link");
}

}  // namespace
}  // namespace foothold::sim
