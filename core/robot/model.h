// A planar articulated robot with a floating base: a serial chain of rigid links joined by
// revolute joints, with designated contact points fixed on the links.
//
// Conventions (shared by kinematics, statics and IK):
//  * The plane is the URDF x-z plane. World x points right (the robot's forward when upright),
//    z points up, gravity is -z at kGravity. A planar angle is counter-clockwise as seen with x
//    right and z up, which is a rotation about the URDF -y axis.
//  * links[0] is the floating base. Joint j connects links[j] (parent) to links[j + 1] (child).
//  * Configuration q = [x, z, pitch, q_0, ..., q_{n-1}]: (x, z) is the world position of the base
//    frame origin, pitch its planar angle, q_j the value of joint j in the URDF's own sign and
//    units (so limits and efforts keep their URDF meaning; see Joint::direction).
//  * Every point on the robot is given in the frame of the link it is fixed to, as (x, z).
#ifndef FOOTHOLD_CORE_ROBOT_MODEL_H_
#define FOOTHOLD_CORE_ROBOT_MODEL_H_

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace foothold::robot {

using Vec2 = Eigen::Vector2d;

inline constexpr double kGravity = 9.81;  // m/s^2, along -z
inline constexpr int kBaseDofs = 3;       // x, z, pitch

// The physical ranges MakeRobotModel enforces: what a planar robot that uses contact to move
// can be. Beyond them the statics overflow or lose their precision (a 1e308 kg link made every
// torque ratio NaN), or a build cannot finish in useful time (a 1000-joint chain).
inline constexpr int kMaxJoints = 32;
inline constexpr int kMaxContacts = 16;                 // contact states are a bit mask
inline constexpr std::size_t kMaxNameBytes = 64;        // link, joint and contact names
inline constexpr double kMinMass = 1e-6;                // kg, per model link
inline constexpr double kMaxMass = 1e4;                 // kg, per model link
inline constexpr double kMaxInertia = 1e4;              // kg m^2
inline constexpr double kMaxLength = 100.0;             // m: any coordinate of a point on a link
inline constexpr double kMinTorque = 1e-3;              // Nm, a joint's torque limit
inline constexpr double kMaxTorque = 1e4;               // Nm
inline constexpr double kMaxJointAngle = 6.2831853072;  // rad: |limit| of a revolute joint
inline constexpr double kMaxFriction = 10.0;            // Coulomb coefficient

struct Link {
  std::string name;
  double mass = 0.0;        // kg, > 0
  Vec2 com = Vec2::Zero();  // centre of mass in the link frame
  double inertia = 0.0;     // about the centre of mass and the plane normal, kg m^2
};

struct Joint {
  std::string name;
  Vec2 origin = Vec2::Zero();  // child frame origin in the parent frame
  double offset = 0.0;         // planar angle of the child frame in the parent frame at q_j = 0
  // +1 if increasing q_j turns the child counter-clockwise in the plane (URDF axis 0 -1 0),
  // -1 if clockwise (URDF axis 0 1 0).
  double direction = 1.0;
  double lower = 0.0;         // rad, on q_j (may be -inf for a continuous joint)
  double upper = 0.0;         // rad, on q_j (may be +inf)
  double torque_limit = 0.0;  // Nm, > 0
};

// A point of the robot allowed to touch the environment (thesis 3.2: point contact, Coulomb).
struct ContactPoint {
  std::string name;
  int link = 0;
  Vec2 local = Vec2::Zero();
};

// A straight piece of the robot's body between two points of one link, used to test the body
// against the surface. Ends that coincide with a contact point carry its index.
struct BodySegment {
  int link = 0;
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
  int contact_a = -1;
  int contact_b = -1;
};

class RobotModel {
 public:
  RobotModel() = default;

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<ContactPoint>& contacts() const { return contacts_; }
  const std::vector<BodySegment>& body_segments() const { return segments_; }
  double default_friction() const { return default_friction_; }

  int num_links() const { return static_cast<int>(links_.size()); }
  int num_joints() const { return static_cast<int>(joints_.size()); }
  int num_contacts() const { return static_cast<int>(contacts_.size()); }
  int num_dofs() const { return kBaseDofs + num_joints(); }
  double total_mass() const { return total_mass_; }

  std::optional<int> FindLink(std::string_view name) const;
  std::optional<int> FindJoint(std::string_view name) const;
  std::optional<int> FindContact(std::string_view name) const;
  // The contacts' names in index order (what pim::StateName takes).
  std::vector<std::string> contact_names() const;

  // Per-joint torque limits (size num_joints) and per-dof position bounds (size num_dofs; the
  // base dofs are unbounded).
  Eigen::VectorXd torque_limits() const;
  Eigen::VectorXd lower_bounds() const;
  Eigen::VectorXd upper_bounds() const;

  // The point of link `link` farthest from its origin among its child joint and its contact
  // points: where the link "ends" for reach estimates.
  Vec2 distal_point(int link) const;

 private:
  friend absl::StatusOr<RobotModel> MakeRobotModel(std::string name, std::vector<Link> links,
                                                   std::vector<Joint> joints,
                                                   std::vector<ContactPoint> contacts,
                                                   double default_friction);
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<ContactPoint> contacts_;
  std::vector<BodySegment> segments_;
  double default_friction_ = 0.6;
  double total_mass_ = 0.0;
};

// Validate and build a model. Errors (InvalidArgument, naming the item and the range): no
// joints or more than kMaxJoints, links not one more than joints, more than kMaxContacts
// contacts, a name empty, longer than kMaxNameBytes or with control characters, duplicate
// names, a mass, inertia, coordinate, torque limit or friction outside its range above, joint
// limits other than lower <= upper within +-kMaxJointAngle (or both infinite: a continuous
// joint), a contact on a link that does not exist.
absl::StatusOr<RobotModel> MakeRobotModel(std::string name, std::vector<Link> links,
                                          std::vector<Joint> joints,
                                          std::vector<ContactPoint> contacts,
                                          double default_friction);

}  // namespace foothold::robot

#endif  // FOOTHOLD_CORE_ROBOT_MODEL_H_
