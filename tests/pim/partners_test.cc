// KeepNearestOfEachKind (core/pim/internal/partners.h): the partners a new vertex is joined to.
#include "core/pim/internal/partners.h"

#include <gtest/gtest.h>

#include <vector>

namespace foothold::pim {
namespace {

std::vector<int> Vertices(const std::vector<Partner>& partners) {
  std::vector<int> out;
  for (const Partner& p : partners) out.push_back(p.w);
  return out;
}

// Four near slides and one far posture change, two links: the far posture change is kept, since
// it is the only way to that posture at these contacts (a rise from a crouch on bumpy ground).
TEST(Partners, NearSlidesDoNotCrowdOutAFarPostureChange) {
  std::vector<Partner> partners = {
      {0.9, 7, -1}, {0.1, 3, 0}, {0.2, 4, 1}, {0.15, 5, 0}, {0.12, 6, 1}};
  KeepNearestOfEachKind(partners, 2);
  EXPECT_EQ(Vertices(partners), (std::vector<int>{3, 6, 7}));
}

TEST(Partners, EachKindKeepsItsNearestInOrderTiesByVertex) {
  std::vector<Partner> partners = {{0.5, 9, -1}, {0.3, 2, -1}, {0.3, 1, -1}, {0.4, 8, 2},
                                   {0.2, 5, 0},  {0.6, 4, 1},  {0.1, 0, -1}};
  KeepNearestOfEachKind(partners, 2);
  // Postures 0 (0.1) and 1 (0.3, before 2 on the tie); slides 5 (0.2) and 8 (0.4).
  EXPECT_EQ(Vertices(partners), (std::vector<int>{0, 5, 1, 8}));
}

TEST(Partners, FewerThanTheLinksAreAllKept) {
  std::vector<Partner> partners = {{0.2, 1, 0}, {0.1, 2, -1}};
  KeepNearestOfEachKind(partners, 4);
  EXPECT_EQ(Vertices(partners), (std::vector<int>{2, 1}));
  std::vector<Partner> none;
  KeepNearestOfEachKind(none, 4);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace foothold::pim
