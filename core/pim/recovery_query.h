// What a recovery query says and what it is answered with: the vocabulary the service, the
// simulator and the tools share with core/pim (the map itself is recovery_map.h). A query
// starts from a named fallen pose or a configuration and ends standing or at a configuration,
// under limits by joint name; the answer is a plan of waypoints, each with its contact state,
// torques and contact forces, or the reason there is none.
//
// Plain values: copy them freely. The functions here only read their arguments and are safe to
// call from many threads at once.
#ifndef FOOTHOLD_CORE_PIM_RECOVERY_QUERY_H_
#define FOOTHOLD_CORE_PIM_RECOVERY_QUERY_H_

#include <Eigen/Core>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "core/pim/contact_state.h"
#include "core/robot/model.h"

namespace foothold::pim {

// ---- Standing: the default goal

// "Standing": only the feet in contact, one link upright, one point high enough, the centre of
// mass inside the feet.
struct StandingGoal {
  ContactState feet = 0;
  int upright_link = 0;
  // The upright link's frame angle when the robot stands upright (its reference pose), rad;
  // standing means the link within `upright_tolerance` of it.
  double upright_angle = 0.0;
  double upright_tolerance = 10.0 * std::numbers::pi / 180.0;  // rad
  int height_point = 0;     // a contact index whose height above the ground is tested
  double min_height = 0.4;  // m
  // The centre of mass must lie inside the feet's support (between them along world x) by at
  // least this much, m. The planner sets it to the query's stability margin.
  double support_margin = 0.0;
};

// The standing goal of a robot, from its chain. Which parts: with contacts "heel", "toe",
// "hip" and a link "torso" (skeleton5's names), the feet heel and toe, the torso upright, the
// hip as the height point; for any other robot the feet are the two lowest contacts of the base
// link (in its own frame), the upright link the heaviest, the height point the contact nearest the
// upright link's origin. How much: in the robot's reference pose (ReferencePose: its joints at
// 0, standing upright by the URDF convention) the upright angle is the upright link's angle and
// the minimum height 0.8 of the height point's height (skeleton5: 0.4 m).
// FAILED_PRECONDITION when the base link holds fewer than two contacts.
absl::StatusOr<StandingGoal> StandingFor(const robot::RobotModel& model);

// The pose part of StandingGoal: the upright link within its tolerance of vertical and the
// height point high enough (the contact state is checked separately).
bool UprightAndHigh(const robot::RobotModel& model, const geometry::Surface& surface,
                    const StandingGoal& standing, const Eigen::VectorXd& q);

// ---- Named fallen poses, and what a robot can do

// The named start poses a query may give: prone, supine, curled (core/pim/internal/named_poses.h
// says how each is laid on the ground).
std::vector<std::string> PoseNames();

// What a robot can do, said when it is registered: which named fallen poses it has and
// whether it can stand at all (upright, its centre of mass inside the feet by the margin, in
// equilibrium under its own torque limits). Both on flat ground: a property of the robot, not
// of a terrain.
struct Abilities {
  std::vector<std::string> fallen_poses;   // the named poses that rest on flat ground
  std::vector<std::string> missing_poses;  // "name: why not", one per other named pose
  bool can_stand = false;
  std::string cannot_stand;  // why not, when it cannot
};

// Bounded work for any valid model (the standing grid is sampled for many joints).
Abilities AssessOnFlatGround(const robot::RobotModel& model, double margin);

// ---- The plan

// A contact sliding along the surface during a motion (kinetic friction, thesis Alg. 2).
// Several contacts slide together when they are fixed on one link (the heel and toe of a foot).
struct Slide {
  ContactState contacts = 0;  // 0: nothing slides
  int direction = 0;          // +1: towards increasing arc length, -1: decreasing

  Slide Reversed() const { return {contacts, -direction}; }
};

// How a reported start or goal pose was settled onto the ground (a state estimator is never
// exact: within the query's settle tolerance the nearest resting pose is planned from; see
// core/pim/internal/settle.h).
inline constexpr double kDefaultSettleTolerance = 0.02;  // m
inline constexpr double kMaxSettleTolerance = 0.1;       // m: beyond it, it is another pose

struct Settled {
  bool rests = false;  // false: within the tolerance, but no resting pose (see reason)
  std::string reason;
  Eigen::VectorXd q;          // the resting pose (the input when it already rested)
  ContactState state = 0;     // its contacts on the ground
  double max_move = 0.0;      // m: the most any named point moved
  std::vector<double> moves;  // per kinematics::NamedPoints name, m
};

struct Waypoint {
  Eigen::VectorXd q;
  ContactState state = 0;
  Eigen::VectorXd torque;               // per joint, Nm
  std::vector<int> contacts;            // active contacts, as in `forces`
  std::vector<Eigen::Vector2d> forces;  // world force on the robot at each active contact, N
  double torque_ratio = 0.0;            // max_j |torque_j| / limit_j
  Slide slide;  // contacts sliding into the next waypoint (kinetic friction)
  // The largest horizontal displacement of the centre of mass (m) this pose survives in
  // equilibrium under the plan's limits (capped at PoseChecker::kMarginCap).
  double margin = 0.0;
};

enum class Failure { kNone, kStart, kGoal, kNoPath };

struct RecoveryPlan {
  bool feasible = false;
  Failure failure = Failure::kNone;
  std::string reason;
  std::vector<Waypoint> waypoints;
  std::vector<ContactState> states;  // the contact-state sequence, repeats removed
  int contact_changes = 0;
  double length = 0.0;                 // sum of the most-travelled point's moves, m
  Eigen::VectorXd peak_ratio;          // per joint, max over waypoints of |tau_j| / limit_j
  double stability_margin = 0.0;       // the margin the plan was made to hold, m
  double min_margin = 0.0;             // the smallest waypoint margin, m (>= stability_margin)
  int exact_checks = 0;                // mask decisions that needed an LP
  Settled start_settle;                // how the start was settled (the plan starts from its q)
  std::optional<Settled> goal_settle;  // likewise for a goal configuration
};

// ---- The query and its answer

struct RecoveryQuery {
  // A named fallen pose (PoseNames(): prone, supine, curled) or a configuration (base x, z,
  // pitch, then the joints in the model's order; radians).
  std::variant<std::string, Eigen::VectorXd> start;
  // A goal configuration; unset: standing (StandingFor the robot).
  std::optional<Eigen::VectorXd> goal;
  // Nm by joint name, each in (0, build limit]; joints not named keep the map's build limit.
  std::map<std::string, double> torque_limits;
  std::optional<double> resolution;             // m, in [0.001, 1]; unset 0.02
  std::optional<double> upright_tolerance_deg;  // in (0, 90); unset: the robot's standing goal's
  std::optional<double> stability_margin;  // m, in [0, the map's build margin]; unset: the build's
  std::optional<double> settle_tolerance;  // m, in [0, kMaxSettleTolerance]; unset 0.02
  Termination stop;  // when to give up: the deadline, the caller's cancel (termination.h)
};

struct RecoveryAnswer {
  RecoveryPlan plan;       // a "no path" reason says which weak joints block it, if any do
  Eigen::VectorXd limits;  // per joint, Nm: what the plan was made under
  StandingGoal standing;   // what the end was judged by
  std::vector<int> blocking_joints;  // on "no path": joints that at their build limit would plan
};

// The field a check failed on starts the message of every InvalidArgument RecoveryMap::Plan
// returns for a bad query (not for the planner's own errors): callers that nest the query in a
// message of theirs prefix it (the service writes "recovery.torque_limits[elbow] ...").
bool IsQueryFieldError(const absl::Status& status);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_RECOVERY_QUERY_H_
