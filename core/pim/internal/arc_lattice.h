// Where along a ground profile the sampled contacts may sit: the lattice of arc lengths every
// contact state of a map shares (thesis 3.2.2; 6.1, adaptive sampling).
//
// A regular lattice has a position every `step` metres from the profile's start. An adaptive
// one (coarsest_step at least twice step) keeps that spacing where the ground bends and widens
// it, by halvings of coarsest_step, where the ground is straight. The rule:
//  1. Cut the fine lattice k * step into intervals of the coarsest spacing (the last one
//     shorter).
//  2. Split an interval in two while the profile over it and one interval of its width either
//     side strays more than kStraightWithin from the straight line through the span's ends:
//     a contact between two positions is then on ground that is one line to within it, and a
//     bend or a kink is sampled finely on both sides, not only from the interval that holds it.
//  3. Split while an interval is more than twice as wide as a neighbour, so that lattice
//     neighbours differ in density by at most a factor of two. What rule 1 leaves at the end
//     is as narrow as the profile's length makes it, and sets no neighbour's width.
// Every position is a point of the fine lattice. A ground that bends everywhere therefore gets
// the regular lattice exactly, and since every contact state samples these same positions, a
// contact made or broken lands on the neighbouring state's samples.
//
// A straight profile's maps are translation invariant and sample a regular lattice around the
// anchor's home (sampling.h); there this class gives only the spacing (sampling.h LatticeFor).
//
// Immutable once made; const methods are safe on many threads.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_ARC_LATTICE_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_ARC_LATTICE_H_

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/geometry/surface.h"

namespace foothold::pim {

// Rule 2's tolerance (m): a few millimetres, far less than a foot's length, so that a contact
// placed anywhere between two positions rests on the ground as it would on the line through
// them; and more than the 0.5 mm kinks of a surveyed level floor, which stays coarse.
inline constexpr double kStraightWithin = 0.005;

class ArcLattice {
 public:
  // The lattice on `surface`. Preconditions: step > 0, and the surface is not empty.
  // coarsest_step below twice step gives the regular lattice.
  ArcLattice(const geometry::Surface& surface, double step, double coarsest_step);

  const std::vector<double>& positions() const { return positions_; }
  // The step it was made with: the spacing of a regular lattice, the finest of an adaptive one.
  double nominal_step() const { return nominal_step_; }
  bool regular() const { return regular_; }

  // The widest gap of this lattice at arc length s: that of the interval holding s, the wider
  // of the two beside it when s is a position, the end gap beyond the ends. Two placements of
  // one contact are lattice neighbours when they are at most this apart (with slack for
  // rounding); on a regular lattice it is nominal_step() everywhere.
  double SpacingAt(double s) const;
  // Whether one contact at arc length a and at b is at most one lattice spacing apart (1 %
  // slack for rounding): the partners a transition vertex is joined to (builder.h, grower.h).
  bool WithinOneSpacing(double a, double b) const {
    return std::abs(a - b) <= 1.01 * std::max(SpacingAt(a), SpacingAt(b));
  }

 private:
  std::vector<double> positions_;
  double nominal_step_ = 0.0;
  bool regular_ = true;
};

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_ARC_LATTICE_H_
