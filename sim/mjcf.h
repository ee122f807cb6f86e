// MJCF for a planar robot on a ground profile, so that MuJoCo can replay a plan (sim/replay.h).
//
// The model mirrors core/robot/model.h exactly, in MuJoCo's 3-D terms: the robot's plane is the
// world x-z plane and a planar angle turns about -y.
//  * The base link carries three root joints, "base:x" and "base:z" (slides) and "base:pitch"
//    (a hinge about -y through the base origin), so qpos = q = [x, z, pitch, joints...] with the
//    same signs and units; each later link is a child body at its joint's origin, turned by the
//    joint's offset, with a hinge about -y (+1) or +y (-1) named "joint:<name>", limited to the
//    joint's range.
//  * Each link has its mass and centre of mass; its inertia is diagonal with all three moments
//    equal to the model's planar one (the motion is planar, so the out-of-plane moments never act;
//    equal moments keep the tensor valid), at least `min_inertia`.
//  * Each designated contact point is a sphere "point:<name>" of `contact_radius` (with a site of
//    the same name); each body segment (RobotModel::body_segments) is a capsule
//    "link:<link>:<k>" of `link_radius`, thinner than the spheres, so a link touches the ground
//    only where it dips below the real ground (by contact_radius - link_radius, 3 mm; read as
//    touching from 1 mm before that, touch_distance).
//  * The ground is the profile moved `contact_radius` into the ground along its normal: a
//    designated point lying on the real ground is then a sphere resting on the geometry with no
//    penetration, and a point above it is a sphere the same height above. A straight profile is
//    one plane "ground:0", any other one box per segment "ground:<i>" (each in a static body of
//    that name, so the broad phase skips far boxes; `ground_thickness` deep,
//    thinner where a box would reach out of the ground on the other side). Its friction is the
//    profile's, with priority over the robot's geoms; the friction cone is elliptic (Coulomb's,
//    exactly), contacts have condim 3 and MuJoCo's default softness. Pairs closer than
//    `touch_distance` are listed as inactive contacts (margin = gap), so a reader can tell a point
//    resting on the ground from one lifted off it without changing the physics.
//  * The robot does not collide with itself (the model is planar: links pass each other).
//  * One torque motor "motor:<joint>" per joint, ctrlrange +-torque limit (unlimited where the
//    limit is 0, which MuJoCo cannot express; the replay clips every command itself anyway).
#ifndef FOOTHOLD_SIM_MJCF_H_
#define FOOTHOLD_SIM_MJCF_H_

#include <Eigen/Core>
#include <string>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/robot/model.h"

namespace foothold::sim {

struct MjcfOptions {
  double contact_radius = 0.005;  // m, > 0
  double link_radius = 0.002;     // m, in (0, contact_radius)
  double ground_thickness = 0.1;  // m, > 0: the boxes of a non-straight profile
  // m, >= 0: robot-ground pairs closer than this are listed in mjData::contact (inactive, no
  // force, until they touch: margin = gap), so "touching" can be read with this tolerance.
  double touch_distance = 0.001;
  double min_inertia = 1e-5;  // kg m^2, > 0: floor for a link whose planar inertia is 0
  double timestep = 0.001;    // s, > 0: the integration step (semi-implicit Euler)
  // Per joint, Nm, each >= 0 and finite; empty: the model's own limits.
  Eigen::VectorXd torque_limits;
};

// Names of the MJCF elements, for code that reads a loaded model back.
std::string PointName(const std::string& contact);  // sphere geom and site
std::string JointName(const std::string& joint);
std::string MotorName(const std::string& joint);
std::string LinkBodyName(const std::string& link);
std::string LinkCapsuleName(const std::string& link, int k);
std::string GroundName(int k);

// The MJCF text. `ground` must be a single open profile (recovery grounds are). Errors
// (InvalidArgument, naming the field): another ground, options out of range, torque_limits of
// the wrong size or negative or not finite.
absl::StatusOr<std::string> MjcfFor(const robot::RobotModel& model, const geometry::Surface& ground,
                                    const MjcfOptions& options = {});

}  // namespace foothold::sim

#endif  // FOOTHOLD_SIM_MJCF_H_
