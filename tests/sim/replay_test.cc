// Replays in MuJoCo (the real engine): plans from the real planner, standing poses with and
// without balance, torque limits cut below need, bad input.
#include "sim/replay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/kinematics/kinematics.h"
#include "tests/sim/sim_test_util.h"

namespace foothold::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The map, for the tests that plan (each test binary process builds it once, about 2 s).
const pim::World& FlatMap() {
  return pim::SharedWorld("flat", 0.4, pim::SelectParams{}.per_sample);
}

// The robot and ground alone, for the tests that do not.
struct Scene {
  robot::RobotModel model = pim::LoadSkeleton5();
  geometry::Surface ground = pim::LoadGround("flat");
};
const Scene& Flat() {
  static const Scene scene;
  return scene;
}

absl::StatusOr<ReplayReport> ReplayOnFlat(const std::vector<pim::Waypoint>& waypoints,
                                          const Eigen::VectorXd& limits,
                                          const ReplayOptions& options = {}) {
  return Replay(Flat().model, Flat().ground, waypoints, limits, *pim::StandingFor(Flat().model),
                options);
}

// What every report must hold, whatever the robot did.
void ExpectWellFormed(const ReplayReport& r, const std::vector<pim::Waypoint>& waypoints) {
  ASSERT_EQ(r.waypoint_times.size(), waypoints.size());
  for (std::size_t i = 1; i < r.waypoint_times.size(); ++i)
    EXPECT_GE(r.waypoint_times[i], r.waypoint_times[i - 1]);
  EXPECT_DOUBLE_EQ(r.waypoint_times.front(), r.plan_start);
  EXPECT_DOUBLE_EQ(r.waypoint_times.back(), r.plan_end);
  EXPECT_TRUE(std::isfinite(r.worst.distance));
  EXPECT_LE(r.worst_in_plan.distance, r.worst.distance);
  EXPECT_FALSE(r.worst.point.empty());
  ASSERT_EQ(r.peak_torque.size(), r.torque_limits.size());
  for (int j = 0; j < r.peak_torque.size(); ++j) {
    EXPECT_LE(r.peak_torque[j], r.torque_limits[j] * (1 + 1e-12))
        << "joint " << j << " beyond its limit";
    EXPECT_LE(r.peak_torque_in_plan[j], r.peak_torque[j]);
  }
  ASSERT_GE(r.samples.size(), 2u);
  EXPECT_NEAR(r.samples[1].time - r.samples[0].time, 1.0 / 30.0, r.timestep);
  EXPECT_NEAR(r.samples.back().time, r.simulated_seconds, 1e-9);
  for (const TrajectorySample& s : r.samples)
    EXPECT_TRUE(s.q.allFinite() && s.planned_q.allFinite());
  if (!r.aborted) {
    EXPECT_NEAR(r.simulated_seconds, r.plan_end + 2.0, r.timestep);
  }
  EXPECT_GT(r.cpu_seconds, 0.0);
  EXPECT_FALSE(r.summary.empty());
}

double HighestHip(const robot::RobotModel& model, const ReplayReport& r) {
  double highest = -1.0;
  for (const TrajectorySample& s : r.samples) {
    highest = std::max(
        highest, kinematics::Kinematics(model, s.q).ContactPosition(*model.FindContact("hip")).y());
  }
  return highest;
}

// How far the replay is from the plan during the plan, split in two: the shift along the flat
// ground (base x), and the shape with that shift taken out (the most any contact point is off).
struct Tracking {
  double shift = 0.0;
  double shape = 0.0;
};
Tracking TrackingOnFlat(const robot::RobotModel& model, const ReplayReport& r) {
  Tracking t;
  for (const TrajectorySample& s : r.samples) {
    if (s.time > r.plan_end) break;
    t.shift = std::max(t.shift, std::abs(s.q[0] - s.planned_q[0]));
    Eigen::VectorXd unshifted = s.q;
    unshifted[0] = s.planned_q[0];
    const kinematics::Kinematics real(model, unshifted), planned(model, s.planned_q);
    for (int c = 0; c < model.num_contacts(); ++c) {
      t.shape = std::max(t.shape, (real.ContactPosition(c) - planned.ContactPosition(c)).norm());
    }
  }
  return t;
}

// Prone to standing at 100 Nm on flat ground, planned with the default stability margin
// (0.02 m): it gets up and stays standing through the hold. Measured (docs/mujoco.md): where
// the plan drags the arms back on toe+elbow+hand (the toe held by friction at the cone's edge in
// the plan) the toe slips forward instead, which only shifts the robot along the flat ground
// (0.25 m); the shape is tracked to 5 cm (0.052 m), the most while the heel lifts for 0.8 s in
// the last rise. The two are bounded apart: a map that changed this plan slipped 0.31 m with the
// same shape, and a bound on the report's worst deviation (their sum) read that as a failure.
TEST(Replay, ProneAt100NmWithItsMarginStands) {
  const pim::World& w = FlatMap();
  ASSERT_EQ(w.map.info().stability_margin, statics::kDefaultMargin);
  const pim::RecoveryPlan plan = PlanFrom(w, "prone", 100.0);
  absl::StatusOr<ReplayReport> r =
      ReplayOnFlat(plan.waypoints, Eigen::VectorXd::Constant(4, 100.0));
  ASSERT_TRUE(r.ok()) << r.status();
  Print("prone, 100 Nm, margin 0.02 m", plan, *r, w.model);
  ExpectWellFormed(*r, plan.waypoints);
  EXPECT_TRUE(r->ends_standing) << r->summary;
  EXPECT_TRUE(r->stays_standing) << r->summary;
  EXPECT_GT(HighestHip(w.model, *r), 0.45);
  const Tracking tracking = TrackingOnFlat(w.model, *r);
  std::cout << "  along the ground " << tracking.shift << " m, shape " << tracking.shape << " m\n";
  EXPECT_LT(tracking.shift, 0.35);
  EXPECT_LT(tracking.shape, 0.07);
}

// The same query on a map built without a margin ends on a knife edge: the last pose has the
// centre of mass exactly over the heel, the toe lifts near the last waypoint and the robot tips
// backwards. One waypoint before it (the centre of mass a few millimetres ahead of the heel)
// the robot stands through the hold.
TEST(Replay, ProneWithoutAMarginTipsBackwardsAtTheKnifeEdgeEnd) {
  const pim::World& w = pim::SharedWorld("flat", 0.4, pim::SelectParams{}.per_sample, 0.0);
  const pim::RecoveryPlan plan = PlanFrom(w, "prone", 100.0);
  absl::StatusOr<ReplayReport> r =
      ReplayOnFlat(plan.waypoints, Eigen::VectorXd::Constant(4, 100.0));
  ASSERT_TRUE(r.ok()) << r.status();
  Print("prone, 100 Nm, margin 0", plan, *r, w.model);
  ExpectWellFormed(*r, plan.waypoints);
  EXPECT_FALSE(r->ends_standing);
  EXPECT_FALSE(r->stays_standing);
  EXPECT_EQ(r->summary.rfind("fell", 0), 0u) << r->summary;
  EXPECT_GT(HighestHip(w.model, *r), 0.45) << "it got up before it fell";
  bool tipped_back = false;
  for (const OffPlanContact& e : r->off_plan) {
    tipped_back |= e.kind == OffPlanKind::kBroken && e.name == "toe" &&
                   e.waypoint + 3 >= static_cast<int>(plan.waypoints.size());
  }
  EXPECT_TRUE(tipped_back) << "the toe lifts at the end: it falls over the heel";
  std::vector<pim::Waypoint> shorter(plan.waypoints.begin(), plan.waypoints.end() - 1);
  const kinematics::Kinematics k(w.model, shorter.back().q);
  const double ahead = k.CenterOfMass().x() - k.ContactPosition(*w.model.FindContact("heel")).x();
  absl::StatusOr<ReplayReport> held = ReplayOnFlat(shorter, Eigen::VectorXd::Constant(4, 100.0));
  ASSERT_TRUE(held.ok()) << held.status();
  std::cout << "  without the last waypoint (centre of mass " << ahead
            << " m ahead of the heel): " << held->summary << "\n";
  EXPECT_GT(ahead, 0.003);
  EXPECT_TRUE(held->stays_standing) << held->summary;
}

// The same plan with every joint limited to 30 % of the plan's own peak torque at that joint:
// the robot cannot do what the plan needs, and the replay says so.
TEST(Replay, TorqueLimitsCutBelowThePlansNeedDoNotStand) {
  const pim::World& w = FlatMap();
  const pim::RecoveryPlan plan = PlanFrom(w, "prone", 100.0);
  Eigen::VectorXd cut = Eigen::VectorXd::Zero(4);
  for (const pim::Waypoint& p : plan.waypoints) cut = cut.cwiseMax(0.3 * p.torque.cwiseAbs());
  absl::StatusOr<ReplayReport> r = ReplayOnFlat(plan.waypoints, cut);
  ASSERT_TRUE(r.ok()) << r.status();
  Print("prone, limits at 30 % of the plan's peaks", plan, *r, w.model);
  ExpectWellFormed(*r, plan.waypoints);
  EXPECT_FALSE(r->ends_standing);
  EXPECT_FALSE(r->stays_standing);
  EXPECT_TRUE(r->summary.rfind("fell", 0) == 0 || r->summary.rfind("does not stand", 0) == 0)
      << r->summary;
  int saturated = 0;
  for (int j = 0; j < 4; ++j) saturated += r->peak_torque[j] >= cut[j] * (1 - 1e-9);
  EXPECT_GE(saturated, 1) << "some joint ran at its limit";
  EXPECT_LT(HighestHip(w.model, *r), 0.4) << "it never got up";
}

// One waypoint: skeleton5 upright on flat ground with the torso leaning `hip` (negative:
// forward) and the arms at `shoulder`; its torques hold it (the feet are on the base link, so
// they are the gravity torques, whatever the feet carry).
std::vector<pim::Waypoint> StandingPose(double hip, double shoulder) {
  const robot::RobotModel& model = Flat().model;
  pim::Waypoint w;
  w.q = Eigen::VectorXd::Zero(model.num_dofs());
  w.q[4] = hip;
  w.q[5] = shoulder;
  w.state = pim::StandingFor(model)->feet;
  w.torque = kinematics::Kinematics(model, w.q).GravityVector().tail(model.num_joints());
  w.contacts = pim::ActiveContacts(w.state);
  w.forces.assign(w.contacts.size(), Eigen::Vector2d::Zero());
  return {w};
}

double CentreAheadOfHeel(const std::vector<pim::Waypoint>& pose) {
  const kinematics::Kinematics k(Flat().model, pose[0].q);
  return k.CenterOfMass().x() - k.ContactPosition(0).x();
}

TEST(Replay, StandingWithTheCentreOfMassMidFootStays) {
  const std::vector<pim::Waypoint> pose = StandingPose(-6.5 * kDeg, 90 * kDeg);
  EXPECT_NEAR(CentreAheadOfHeel(pose), 0.06, 0.005) << "mid-foot (the sole is 0.12 m)";
  absl::StatusOr<ReplayReport> r = ReplayOnFlat(pose, Eigen::VectorXd::Constant(4, 100.0));
  ASSERT_TRUE(r.ok()) << r.status();
  std::cout << "standing, centre of mass mid-foot: " << r->summary << "\n";
  ExpectWellFormed(*r, pose);
  EXPECT_TRUE(r->ends_standing);
  EXPECT_TRUE(r->stays_standing);
  EXPECT_FALSE(r->first_not_standing.has_value());
  EXPECT_TRUE(r->off_plan.empty());
  EXPECT_LT(r->worst.distance, 0.005);
  EXPECT_NEAR(r->simulated_seconds, 2.5, 1e-9) << "0.5 s settling + 2 s hold";
}

TEST(Replay, StandingWithTheCentreOfMassBehindTheHeelFalls) {
  const std::vector<pim::Waypoint> pose = StandingPose(8 * kDeg, -60 * kDeg);
  EXPECT_LT(CentreAheadOfHeel(pose), -0.02) << "behind the heel";
  absl::StatusOr<ReplayReport> r = ReplayOnFlat(pose, Eigen::VectorXd::Constant(4, 100.0));
  ASSERT_TRUE(r.ok()) << r.status();
  std::cout << "standing, centre of mass behind the heel: " << r->summary << "\n";
  ExpectWellFormed(*r, pose);
  EXPECT_FALSE(r->ends_standing);
  EXPECT_FALSE(r->stays_standing);
  bool toe_lifts = false;
  for (const OffPlanContact& e : r->off_plan)
    toe_lifts |= e.kind == OffPlanKind::kBroken && e.name == "toe";
  EXPECT_TRUE(toe_lifts);
}

// The balanced pose again, with the hip given 30 % of the torque that holds the torso: it folds.
TEST(Replay, StandingWithTooWeakAHipFolds) {
  const std::vector<pim::Waypoint> pose = StandingPose(-6.5 * kDeg, 90 * kDeg);
  Eigen::VectorXd limits = Eigen::VectorXd::Constant(4, 100.0);
  limits[1] = 0.3 * std::abs(pose[0].torque[1]);
  absl::StatusOr<ReplayReport> r = ReplayOnFlat(pose, limits);
  ASSERT_TRUE(r.ok()) << r.status();
  std::cout << "standing, hip at " << limits[1] << " Nm of " << pose[0].torque[1] << ": "
            << r->summary << "\n";
  ExpectWellFormed(*r, pose);
  EXPECT_FALSE(r->stays_standing);
  EXPECT_NEAR(r->peak_torque[1], limits[1], 1e-9);
}

// Lying curled in a valley of the curved ground (one box per 0.1 m segment), held: the points
// rest on the boxes as planned, nothing sinks, slides or touches with the body.
TEST(Replay, CurledRestsOnCurvedGround) {
  const robot::RobotModel& model = Flat().model;
  const geometry::Surface curved = pim::LoadGround("curved");
  absl::StatusOr<Eigen::VectorXd> q = pim::NamedPose(model, curved, "curled");
  ASSERT_TRUE(q.ok()) << q.status();
  const pim::PoseChecker poses(model, curved, model.torque_limits());
  pim::Waypoint w;
  w.q = *q;
  w.state = poses.Touching(*q);
  const pim::PoseStatics statics = poses.Solve(*q, w.state, model.torque_limits());
  ASSERT_TRUE(statics.feasible) << statics.reason;
  const statics::EquilibriumResult& eq = statics.equilibrium;
  w.torque = eq.torque;
  w.contacts = pim::ActiveContacts(w.state);
  w.forces = eq.forces;
  absl::StatusOr<ReplayReport> r =
      Replay(model, curved, {w}, model.torque_limits(), *pim::StandingFor(model));
  ASSERT_TRUE(r.ok()) << r.status();
  std::cout << "curled on curved ground, held: " << r->summary << "\n";
  ExpectWellFormed(*r, {w});
  EXPECT_FALSE(r->ends_standing);
  EXPECT_FALSE(r->aborted);
  EXPECT_LT(r->worst.distance, 0.005);
  for (const OffPlanContact& e : r->off_plan) EXPECT_NE(e.kind, OffPlanKind::kLink) << e.name;
}

// Limits at the edges of what is allowed replay: a joint with 0 Nm (a failed motor) hangs limp,
// an enormous limit is no limit. With the shoulder limp the arm swings down from forward and
// takes the centre of mass behind the heel: the robot falls. (The elbow at 0 Nm would not show
// it: the straight forearm rests on its stop, no hyperextension, which MuJoCo's limit holds.)
TEST(Replay, ZeroAndHugeLimitsAreReplayed) {
  const std::vector<pim::Waypoint> pose = StandingPose(-6.5 * kDeg, 90 * kDeg);
  Eigen::VectorXd limits = Eigen::VectorXd::Constant(4, 1e200);
  limits[2] = 0.0;
  absl::StatusOr<ReplayReport> r = ReplayOnFlat(pose, limits);
  ASSERT_TRUE(r.ok()) << r.status();
  std::cout << "standing, the shoulder at 0 Nm: " << r->summary << "\n";
  ExpectWellFormed(*r, pose);
  EXPECT_EQ(r->peak_torque[2], 0.0);
  EXPECT_GT(r->worst.distance, 0.2) << "the arm falls from forward to hanging";
  EXPECT_FALSE(r->stays_standing);
}

// The caller's deadline or cancel ends a replay with its status, polled as the replay runs.
TEST(Replay, ItsTerminationEndsTheReplayWithItsStatus) {
  const std::vector<pim::Waypoint> pose = StandingPose(-6.5 * kDeg, 90 * kDeg);
  auto replay = [&](const ReplayOptions& o) {
    return Replay(Flat().model, Flat().ground, pose, Eigen::VectorXd::Constant(4, 100.0),
                  *pim::StandingFor(Flat().model), o);
  };
  ReplayOptions o;
  int polls = 0;
  o.stop.WithPredicate([&polls] { return ++polls >= 5; }, "the fifth poll");
  absl::StatusOr<ReplayReport> r = replay(o);
  EXPECT_EQ(r.status().code(), absl::StatusCode::kCancelled) << r.status();
  EXPECT_EQ(r.status().message(), "MuJoCo replay stopped: the fifth poll");
  EXPECT_EQ(polls, 5) << "every 16 steps: the fifth is at step 64 of thousands";
  ReplayOptions late;
  late.stop.WithDeadline(std::chrono::steady_clock::now());
  EXPECT_EQ(replay(late).status().code(), absl::StatusCode::kDeadlineExceeded);
  const CancelFlag flag;
  flag.Cancel();
  ReplayOptions cancelled;
  cancelled.stop.WithFlag(flag);
  EXPECT_EQ(replay(cancelled).status().code(), absl::StatusCode::kCancelled);
}

TEST(Replay, BadInputIsInvalidArgumentNamingTheField) {
  const Scene& w = Flat();
  const std::vector<pim::Waypoint> good = StandingPose(-6.5 * kDeg, 90 * kDeg);
  const Eigen::VectorXd limits = Eigen::VectorXd::Constant(4, 100.0);
  const pim::StandingGoal standing = *pim::StandingFor(w.model);
  auto expect = [&](const std::string& field, const std::vector<pim::Waypoint>& wp,
                    const Eigen::VectorXd& lim, const ReplayOptions& o = {},
                    const geometry::Surface* ground = nullptr,
                    const pim::StandingGoal* goal = nullptr) {
    absl::StatusOr<ReplayReport> r =
        Replay(w.model, ground ? *ground : w.ground, wp, lim, goal ? *goal : standing, o);
    EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument) << field << ": " << r.status();
    EXPECT_NE(r.status().message().find(field), std::string::npos) << r.status();
  };
  expect("waypoints", {}, limits);
  std::vector<pim::Waypoint> bad = good;
  bad[0].q.resize(5);
  expect("waypoints[0].q", bad, limits);
  bad = good;
  bad[0].q[5] = std::nan("");
  expect("waypoints[0].q", bad, limits);
  bad = good;
  bad[0].q[0] = 1e300;
  expect("waypoints[0].q", bad, limits);
  bad = good;
  bad[0].forces.pop_back();
  expect("waypoints[0].forces", bad, limits);
  bad = good;
  bad[0].torque[2] = std::numeric_limits<double>::infinity();
  expect("waypoints[0].torque", bad, limits);
  bad = good;
  bad[0].state = 1u << 9;
  expect("waypoints[0].state", bad, limits);
  bad = good;
  bad[0].q[1] = -0.05;
  expect("waypoints[0].q", bad, limits);  // 5 cm below the ground
  bad = {good[0], good[0]};
  bad[1].state = 1u;
  bad[1].q[5] += 0.2;
  expect("waypoints[1]", bad, limits);  // a contact change while moving
  expect("torque_limits", good, Eigen::VectorXd::Constant(3, 100.0));
  Eigen::VectorXd negative = limits;
  negative[1] = -1.0;
  expect("torque_limits[1] (hip)", good, negative);
  negative[1] = std::nan("");
  expect("torque_limits[1] (hip)", good, negative);
  const geometry::Surface room = pim::LoadGround("thesis-room");
  expect("ground", good, limits, {}, &room);
  pim::StandingGoal no_feet = standing;
  no_feet.feet = 0;
  expect("standing.feet", good, limits, {}, nullptr, &no_feet);
  ReplayOptions o;
  o.schedule.point_speed = 0.0;
  expect("options.schedule.point_speed", good, limits, o);
  o = {};
  o.kp = -1.0;
  expect("options.kp", good, limits, o);
  o = {};
  o.sample_rate = std::nan("");
  expect("options.sample_rate", good, limits, o);
  o = {};
  o.mjcf.contact_radius = -1.0;
  expect("contact_radius", good, limits, o);
  // A plan that would take days to play.
  o = {};
  o.schedule.hold = 1e7;
  expect("waypoints", good, limits, o);
}

}  // namespace
}  // namespace foothold::sim
