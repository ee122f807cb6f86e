// Which vertices of its own contact state a new vertex is joined to (the builder's transition
// vertices, builder.h step 3; the grower's new vertices, grower.h step 5): those at the same
// contacts (a posture change) and those with one contact moved at most a lattice step (a slide),
// the nearest in configuration first.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_PARTNERS_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_PARTNERS_H_

#include <vector>

namespace foothold::pim {

struct Partner {
  double distance;  // PoseChecker::Travel between the two poses
  int w;            // the partner vertex
  int coordinate;   // the contact that slides (index into the placement); -1: posture change
};

// `partners` ordered by distance (ties by vertex) and cut to the `links` nearest, posture
// changes and slides in one budget. Counting the two kinds apart (the `links` nearest of each)
// was tried: it joins a crouch to a far upright pose at the same feet, and on 6 cm bumps took
// perturbed prone starts from 0 to 53 of 60 planned; but in MuJoCo every bumps plan fell, and
// on curved ground 4 of 6 prone plans that stand on this rule's map did not stand on that one
// (docs/recovery.md, "Bumps"; tests/sim/curved_replay_test.cc guards it).
void KeepNearest(std::vector<Partner>& partners, int links);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_PARTNERS_H_
