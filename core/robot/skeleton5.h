// The default robot, skeleton5 (thesis 4.4: 5-link symmetric skeleton, links 1:1:2:1:1,
// 100 Nm per joint), shipped as deploy/robots/skeleton5.urdf + skeleton5.contacts.json.
//
// Base frame: the shin is the floating base; its origin is the foot point (the heel), its +z
// runs up the shin to the knee and its +x points forward to the toe. The rigid, massless sole
// runs 0.12 m from the heel (0, 0) to the toe (0.12, 0), at right angles to the shin. At q = 0 the
// robot stands upright facing +x with straight legs and hanging arms; "standing" is heel and toe
// alone in contact, torso upright.
//
// Joint angles are counter-clockwise positive in the x-z plane (x right, z up):
//   knee      [0, 150] deg     flexion positive, 0 = straight (no hyperextension: knee cap)
//   hip       [-140, 30] deg   flexion negative (torso forward), extension to 30
//   shoulder  [-60, 180] deg   flexion positive: 0 hanging, 90 forward, 180 overhead
//   elbow     [0, 150] deg     flexion positive, 0 = straight
// These constants mirror the URDF; a test checks that they agree.
#ifndef FOOTHOLD_CORE_ROBOT_SKELETON5_H_
#define FOOTHOLD_CORE_ROBOT_SKELETON5_H_

#include <numbers>
#include <string>

#include "absl/status/statusor.h"
#include "core/robot/model.h"

namespace foothold::robot::skeleton5 {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline constexpr double kShin = 0.25, kThigh = 0.25, kTorso = 0.50, kUpperArm = 0.25,
                        kForearm = 0.25, kSole = 0.12;
inline constexpr double kShinMass = 2.0, kThighMass = 3.0, kTorsoMass = 8.0, kUpperArmMass = 1.5,
                        kForearmMass = 1.0;
inline constexpr double kTorqueLimit = 100.0;  // Nm, every joint
inline constexpr double kFriction = 0.6;

// Joint indices (q[kBaseDofs + index]) and contact indices, in file order.
enum JointIndex { kKnee = 0, kHip = 1, kShoulder = 2, kElbow = 3 };
enum ContactIndex {
  kHeel = 0,
  kToe = 1,
  kKneeContact = 2,
  kHipContact = 3,
  kShoulderContact = 4,
  kElbowContact = 5,
  kHandContact = 6
};

inline constexpr double kKneeLower = 0.0, kKneeUpper = 150 * kDeg;
inline constexpr double kHipLower = -140 * kDeg, kHipUpper = 30 * kDeg;
inline constexpr double kShoulderLower = -60 * kDeg, kShoulderUpper = 180 * kDeg;
inline constexpr double kElbowLower = 0.0, kElbowUpper = 150 * kDeg;

// Load <deploy_dir>/robots/skeleton5.urdf and skeleton5.contacts.json.
absl::StatusOr<RobotModel> Load(const std::string& deploy_dir);

}  // namespace foothold::robot::skeleton5

#endif  // FOOTHOLD_CORE_ROBOT_SKELETON5_H_
