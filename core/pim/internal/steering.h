// Steering a pose onto the map (thesis 3.3): within its own contact state, slide its free
// contacts one at a time onto a vertex's placement, then change posture at fixed contacts (or
// the posture first, then the slides); every motion is Reachable (Alg. 2) under the query's
// limits.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_STEERING_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_STEERING_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/common/termination.h"
#include "core/pim/internal/masked_map.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/reachable.h"
#include "core/pim/internal/sampling.h"

namespace foothold::pim {

// One checked pose of a motion, in the frame it is expressed in.
struct Step {
  Eigen::VectorXd q;
  ContactState state = 0;
  Slide slide;
  int edge = -1;  // the map edge it came from, -1 for steering
};

// A way onto (or off) the map: the poses from the query pose to a vertex, both excluded.
struct Connection {
  int vertex = -1;
  std::vector<Step> steps;
  double cost = 0.0;  // m of travel
};

class Steering {
 public:
  // `candidates`: how many of the nearest admissible vertices to try. All must outlive this.
  Steering(MaskedMap& mask, const MotionChecker& motions, const ContactGeometry& geometry,
           int candidates)
      : mask_(&mask), motions_(&motions), geometry_(&geometry), candidates_(candidates) {}

  // From pose q in `state` onto a vertex of that state. Forward: the motion goes from q to the
  // vertex; backward: from the vertex to q (slides checked that way). `stop` is polled
  // between candidates: once it says stop, nullopt (the caller checks `stop`).
  std::optional<Connection> Steer(const Eigen::VectorXd& q, ContactState state, bool forward,
                                  const Termination& stop);

 private:
  std::vector<int> NearestFirst(const Eigen::VectorXd& q, ContactState state) const;
  // Slides first, then the posture change; failing that, the posture change first. The free
  // contacts slide in chain order, or failing that in the reverse order.
  std::optional<Connection> SteerTo(const Eigen::VectorXd& q, ContactState state, int v,
                                    bool forward) const;
  std::optional<Connection> SteerTo(const Eigen::VectorXd& q, ContactState state, int v,
                                    bool forward, bool posture_first, bool reversed) const;

  MaskedMap* mask_;
  const MotionChecker* motions_;
  const ContactGeometry* geometry_;
  int candidates_;
};

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_STEERING_H_
