#include "core/pim/internal/partners.h"

#include <algorithm>
#include <tuple>

namespace foothold::pim {

void KeepNearest(std::vector<Partner>& partners, int links) {
  std::sort(partners.begin(), partners.end(), [](const Partner& a, const Partner& b) {
    return std::tie(a.distance, a.w) < std::tie(b.distance, b.w);
  });
  if (static_cast<int>(partners.size()) > links) partners.resize(links);
}

}  // namespace foothold::pim
