// Which vertices of its own contact state a new vertex is joined to (the builder's transition
// vertices, builder.h step 3; the grower's new vertices, grower.h step 5): those at the same
// contacts (a posture change) and those with one contact moved at most a lattice step (a slide),
// nearest in configuration first.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_PARTNERS_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_PARTNERS_H_

#include <vector>

namespace foothold::pim {

struct Partner {
  double distance;  // PoseChecker::Travel between the two poses
  int w;            // the partner vertex
  int coordinate;   // the contact that slides (index into the placement); -1: posture change
};

// `partners` ordered by distance (ties by vertex) and cut to the `links` nearest of each kind,
// posture changes and slides counted apart. One budget for both let near slide partners crowd
// out every posture change to a far posture at the same contacts, and that far posture is
// where a rise from a crouch to standing starts (on bumpy ground, without it, no prone start
// planned).
void KeepNearestOfEachKind(std::vector<Partner>& partners, int links);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_PARTNERS_H_
