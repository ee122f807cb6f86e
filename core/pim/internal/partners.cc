#include "core/pim/internal/partners.h"

#include <algorithm>
#include <tuple>
#include <utility>

namespace foothold::pim {

void KeepNearestOfEachKind(std::vector<Partner>& partners, int links) {
  std::sort(partners.begin(), partners.end(), [](const Partner& a, const Partner& b) {
    return std::tie(a.distance, a.w) < std::tie(b.distance, b.w);
  });
  int postures = 0, slides = 0;
  std::vector<Partner> kept;
  for (const Partner& p : partners) {
    int& taken = p.coordinate < 0 ? postures : slides;
    if (taken++ < links) kept.push_back(p);
  }
  partners = std::move(kept);
}

}  // namespace foothold::pim
