// Where the active contacts of a pose sit on the ground, and how they constrain each other:
// the IK targets of a sample, and the midpoints Reachable (Alg. 2) bisects towards.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_PLACEMENT_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_PLACEMENT_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry/surface.h"
#include "core/ik/ik.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/contact_state.h"
#include "core/pim/internal/sampling.h"

namespace foothold::pim {

struct Placement {
  ContactState state = 0;
  std::vector<int> contacts;  // active contacts, chain order
  std::vector<double> s;      // arc length of each
  // A contact fixed on one link with an earlier active contact follows it at a chord distance:
  // parent (index into contacts, or -1), that distance, and the side (+1: larger s).
  std::vector<int> parent;
  std::vector<double> chord;
  std::vector<std::int8_t> side;

  std::vector<ik::SurfaceTarget> Targets() const;
};

// The placement of a sample, or of arbitrary arc lengths for a state's contacts.
Placement PlacementOf(const Sample& sample, const ContactGeometry& geometry);
Placement PlacementAt(ContactState state, const std::vector<double>& s,
                      const ContactGeometry& geometry);

// The placement of a pose's `state` contacts nearest to where they are: each independent
// contact at its nearest ground point, a dependent at its chord from its parent (on the side it
// lies on). Nullopt when a chord runs off the profile's end. What settling a reported pose and
// laying a named pose on the ground ask the IK for.
std::optional<Placement> NearestPlacement(ContactState state, const kinematics::Kinematics& k,
                                          const geometry::Surface& surface,
                                          const ContactGeometry& geometry);

// Halfway between two placements of one state: independent contacts at the mean arc length,
// dependents at their chord from their parent. Nullopt if a dependent changes side.
std::optional<Placement> Midpoint(const Placement& a, const Placement& b,
                                  const geometry::Surface& surface);

// The contacts that move with contact `coordinate`: every contact fixed with it on one link,
// directly or through others (its rigid group; an independent contact and its dependents).
ContactState MovingGroup(const Placement& p, int coordinate);

// The independent contact that moves from a to b when exactly one does (by more than tol),
// -1 if none moves, -2 if more than one does or a dependent changes side.
int MovingContact(const Placement& a, const Placement& b, double tol);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_PLACEMENT_H_
