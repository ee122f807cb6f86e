#include "core/statics/surface_contacts.h"

namespace foothold::statics {

std::vector<ActiveContact> ContactsOnSurface(const kinematics::Kinematics& k,
                                             const geometry::Surface& surface,
                                             const std::vector<int>& contacts) {
  std::vector<ActiveContact> out;
  out.reserve(contacts.size());
  for (int c : contacts) {
    const geometry::SurfacePoint p = surface.ClosestPoint(k.ContactPosition(c));
    out.push_back({c, p.normal, surface.friction(p.loop), 0});
  }
  return out;
}

}  // namespace foothold::statics
