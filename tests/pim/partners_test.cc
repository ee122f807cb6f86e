// KeepNearest (core/pim/internal/partners.h): the partners a new vertex is joined to.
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

// One budget for both kinds: near slides do take the place of a far posture change.
TEST(Partners, TheNearestOfEitherKindInOrderTiesByVertex) {
  std::vector<Partner> partners = {{0.9, 7, -1}, {0.1, 3, 0},  {0.2, 4, 1},
                                   {0.15, 5, 0}, {0.15, 2, -1}, {0.12, 6, 1}};
  KeepNearest(partners, 4);
  EXPECT_EQ(Vertices(partners), (std::vector<int>{3, 6, 2, 5}));
}

TEST(Partners, FewerThanTheLinksAreAllKept) {
  std::vector<Partner> partners = {{0.2, 1, 0}, {0.1, 2, -1}};
  KeepNearest(partners, 4);
  EXPECT_EQ(Vertices(partners), (std::vector<int>{2, 1}));
  std::vector<Partner> none;
  KeepNearest(none, 4);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace foothold::pim
