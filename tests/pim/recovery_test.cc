// Recovery queries on a flat-ground map, every plan re-checked by an independent checker that
// uses only kinematics: the static equation with the plan's own torques and forces, friction
// cones, torque limits, contacts on the ground, no penetration, one contact change at a time,
// and the stated resolution.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <iostream>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/ik/ik.h"
#include "core/ik/penetration.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/builder.h"
#include "core/pim/frontier.h"
#include "core/pim/pose_check.h"
#include "core/pim/named_poses.h"
#include "core/pim/query.h"
#include "core/pim/standing.h"
#include "tests/pim/test_data.h"

namespace foothold::pim {
namespace {

Eigen::VectorXd Prone(const robot::RobotModel& model, const geometry::Surface& ground) {
  absl::StatusOr<Eigen::VectorXd> q = NamedPose(model, ground, "prone");
  EXPECT_TRUE(q.ok()) << q.status();
  return q.ok() ? *q : Eigen::VectorXd::Zero(model.num_dofs());
}

TEST(NamedPoses, RestOnFlatAndInclinedGround) {
  const robot::RobotModel model = LoadSkeleton5();
  for (const std::string ground : {"flat", "incline10", "curved"}) {
    const geometry::Surface g = LoadGround(ground);
    const PoseChecker poses(model, g, model.torque_limits());
    // Each pose rests on (at least) the contacts its layout puts on the ground.
    const std::map<std::string, std::vector<std::string>> lying_on = {
        {"prone", {"toe", "knee", "hip", "shoulder", "elbow", "hand"}},
        {"supine", {"heel", "knee", "hip", "shoulder", "elbow", "hand"}},
        {"curled", {"toe", "knee", "elbow", "hand"}}};
    ASSERT_EQ(PoseNames().size(), lying_on.size());
    for (const std::string& name : PoseNames()) {
      absl::StatusOr<Eigen::VectorXd> q = NamedPose(model, g, name);
      if (ground == "curved" && name == "supine") {
        // Measured: no layout of the supine pose (all contacts, or one or two off the ground)
        // converges in the curved valley; the answer is an error that says so.
        EXPECT_EQ(q.status().code(), absl::StatusCode::kFailedPrecondition) << q.status();
        continue;
      }
      ASSERT_TRUE(q.ok()) << ground << " " << name << ": " << q.status();
      const ContactState touching = poses.Touching(*q);
      int missing = 0;
      for (const std::string& c : lying_on.at(name)) missing += !Has(touching, *model.FindContact(c));
      // A curved ground may leave inner contacts off the ground (the knee cannot bend into a
      // valley); straight ones none.
      EXPECT_LE(missing, ground == "curved" ? 2 : 0) << ground << " " << name;
      EXPECT_TRUE(poses.Feasible(*q, touching)) << ground << " " << name;
    }
  }
  EXPECT_EQ(NamedPose(model, LoadGround("flat"), "sideways").status().code(), absl::StatusCode::kInvalidArgument);
  // A planar robot has no side to lie on: a clear error that names the nearest pose it has.
  const absl::Status side = NamedPose(model, LoadGround("flat"), "side").status();
  EXPECT_EQ(side.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(side.message().find("curled"), std::string_view::npos) << side;
}

void CheckPlan(const RecoveryPlan& plan, const robot::RobotModel& model, const geometry::Surface& ground,
               const Eigen::VectorXd& start, const Eigen::VectorXd& limits, double resolution,
               double upright_tolerance = 10.0 * std::numbers::pi / 180.0) {
  ASSERT_TRUE(plan.feasible) << plan.reason;
  ASSERT_GE(plan.waypoints.size(), 2u);
  for (std::size_t i = 1; i < plan.waypoints.size(); ++i) {
    const Waypoint& a = plan.waypoints[i - 1];
    const Waypoint& b = plan.waypoints[i];
    EXPECT_TRUE(a.state != b.state || (a.q - b.q).norm() > 0.0) << "waypoint " << i << " repeats the one before";
  }
  const PoseChecker poses(model, ground, limits);
  EXPECT_LT(poses.Travel(plan.waypoints.front().q, start), 1e-9);
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    const Waypoint& w = plan.waypoints[i];
    const kinematics::Kinematics k(model, w.q);
    // G(q) = tau + sum J^T f, with the plan's own numbers.
    Eigen::VectorXd residual = k.GravityVector();
    residual.tail(model.num_joints()) -= w.torque;
    ASSERT_EQ(w.contacts, ActiveContacts(w.state));
    for (std::size_t c = 0; c < w.contacts.size(); ++c) {
      residual -= k.ContactJacobian(w.contacts[c]).transpose() * w.forces[c];
      const geometry::SurfacePoint p = ground.ClosestPoint(k.ContactPosition(w.contacts[c]));
      EXPECT_LT((p.position - k.ContactPosition(w.contacts[c])).norm(), 1e-6) << "waypoint " << i;
      const double fn = w.forces[c].dot(p.normal), ft = w.forces[c].dot(p.tangent);
      EXPECT_GE(fn, -1e-6) << "waypoint " << i << ": the ground pulls";
      EXPECT_LE(std::abs(ft), ground.friction(p.loop) * fn + 1e-6) << "waypoint " << i << ": outside the cone";
    }
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-6) << "waypoint " << i << " is not in equilibrium";
    for (int j = 0; j < model.num_joints(); ++j) {
      EXPECT_LE(std::abs(w.torque[j]), limits[j] * (1 + 1e-9) + 1e-9) << "waypoint " << i << " joint " << j;
    }
    std::vector<int> touching;
    for (int c = 0; c < model.num_contacts(); ++c) {
      if (std::abs(ground.SignedDistance(k.ContactPosition(c))) <= 1e-6) touching.push_back(c);
    }
    const ik::BodyCheck body = ik::CheckBodyAgainstSurface(k, ground, touching, 1e-6);
    EXPECT_TRUE(body.ok) << "waypoint " << i << ": " << body.reason;
    if (i == 0) continue;
    const Waypoint& prev = plan.waypoints[i - 1];
    if (prev.state == w.state) {
      EXPECT_LE(poses.Travel(prev.q, w.q), resolution * (1 + 1e-9)) << "waypoint " << i;
    } else {
      EXPECT_EQ(NumActive(prev.state ^ w.state), 1) << "waypoint " << i << " changes two contacts";
      EXPECT_LT(poses.Travel(prev.q, w.q), 1e-9) << "a contact changes while moving";
    }
  }
  // It ends standing: feet only, torso upright, hip up.
  const Waypoint& last = plan.waypoints.back();
  const kinematics::Kinematics k(model, last.q);
  EXPECT_EQ(last.state, (1u << 0) | (1u << 1));
  const int torso = *model.FindLink("torso");
  EXPECT_LE(std::abs(std::remainder(k.link_frame(torso).angle, 2 * std::numbers::pi)), upright_tolerance + 1e-12);
  EXPECT_GE(ground.SignedDistance(k.ContactPosition(3)), 0.4);
}

class RecoveryOnFlat : public ::testing::Test {
 protected:
  void SetUp() override {
    const World& world = SharedWorld("flat", 0.3, SelectParams{}.per_sample);
    model_ = &world.model;
    flat_ = &world.ground;
    map_ = &world.map;
  }
  absl::StatusOr<RecoveryPlan> Plan(const Eigen::VectorXd& start, const Eigen::VectorXd& limits) const {
    QueryParams q;
    q.limits = limits;
    return RecoveryPlanner(*map_, *model_, *flat_).Plan(start, std::nullopt, *StandingFor(*model_), q);
  }
  const robot::RobotModel* model_ = nullptr;
  const geometry::Surface* flat_ = nullptr;
  const Roadmap* map_ = nullptr;
};

TEST_F(RecoveryOnFlat, ProneGetsUpAtFullTorque) {
  const Eigen::VectorXd prone = Prone(*model_, *flat_);
  const Eigen::VectorXd limits = Eigen::VectorXd::Constant(4, 100.0);
  absl::StatusOr<RecoveryPlan> plan = Plan(prone, limits);
  ASSERT_TRUE(plan.ok()) << plan.status();
  CheckPlan(*plan, *model_, *flat_, prone, limits, 0.02);
  EXPECT_GE(plan->contact_changes, 3);
}

TEST_F(RecoveryOnFlat, AWeakElbowIsMaskedNotRebuilt) {
  const Eigen::VectorXd prone = Prone(*model_, *flat_);
  Eigen::VectorXd limits = Eigen::VectorXd::Constant(4, 50.0);
  limits[3] = 12.5;  // the elbow motor at a quarter
  absl::StatusOr<RecoveryPlan> plan = Plan(prone, limits);
  ASSERT_TRUE(plan.ok()) << plan.status();
  CheckPlan(*plan, *model_, *flat_, prone, limits, 0.02);
}

TEST_F(RecoveryOnFlat, TooWeakToStandIsAnAnswerWithAReason) {
  const Eigen::VectorXd prone = Prone(*model_, *flat_);
  const auto t0 = std::chrono::steady_clock::now();
  absl::StatusOr<RecoveryPlan> plan = Plan(prone, Eigen::VectorXd::Constant(4, 5.0));
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_FALSE(plan->feasible);
  EXPECT_NE(plan->failure, Failure::kNone);
  EXPECT_FALSE(plan->reason.empty());
  EXPECT_LT(ms, 200.0);
}

// The thesis's experiments 2-4 (4.4) on this robot: the lowest uniform limit at which the map
// plans, that limit with a damaged elbow (the same map, masked), and just below it.
TEST_F(RecoveryOnFlat, TheFrontierIsTheLowestUniformLimitAndTheBottleneckNeedsAllOfIt) {
  const Eigen::VectorXd prone = Prone(*model_, *flat_);
  const RecoveryPlanner planner(*map_, *model_, *flat_);
  const StandingGoal standing = *StandingFor(*model_);
  const double tolerance = 0.0025;
  absl::StatusOr<UniformFrontier> f =
      FindUniformFrontier(planner, map_->info().build_limits, prone, std::nullopt, standing, {}, tolerance);
  ASSERT_TRUE(f.ok()) << f.status();
  ASSERT_TRUE(f->exists) << f->at.reason;
  // Well below the 100 Nm build limits, well above nothing (this robot must lift its torso).
  EXPECT_GT(f->fraction, 0.1);
  EXPECT_LT(f->fraction, 0.6);
  CheckPlan(f->at, *model_, *flat_, prone, f->limits, 0.02);
  // At the frontier some waypoint needs (nearly) all of its joint's limit: otherwise a lower
  // limit would have planned too.
  const Waypoint& worst = f->at.waypoints[f->bottleneck_waypoint];
  EXPECT_GT(std::abs(worst.torque[f->bottleneck_joint]) / f->limits[f->bottleneck_joint], 1.0 - 2 * tolerance / f->fraction);
  // Just below: no plan, and the reason says which part failed.
  EXPECT_FALSE(f->below.feasible);
  EXPECT_EQ(f->below.failure, Failure::kNoPath) << f->below.reason;
  absl::StatusOr<RecoveryPlan> lower = Plan(prone, 0.9 * f->limits);
  ASSERT_TRUE(lower.ok());
  EXPECT_FALSE(lower->feasible);

  // The damaged elbow: a quarter of the frontier, from the same map. The plan may need more of
  // the other joints but holds the elbow within its quarter.
  Eigen::VectorXd weak = f->limits;
  weak[3] /= 4.0;
  absl::StatusOr<RecoveryPlan> damaged = Plan(prone, weak);
  ASSERT_TRUE(damaged.ok()) << damaged.status();
  CheckPlan(*damaged, *model_, *flat_, prone, weak, 0.02);
  double elbow_peak = 0.0, elbow_peak_before = 0.0;
  for (const Waypoint& w : damaged->waypoints) elbow_peak = std::max(elbow_peak, std::abs(w.torque[3]));
  for (const Waypoint& w : f->at.waypoints) elbow_peak_before = std::max(elbow_peak_before, std::abs(w.torque[3]));
  EXPECT_LE(elbow_peak, weak[3] * (1 + 1e-9));
  EXPECT_LT(elbow_peak, elbow_peak_before);
}

// After a motor failure the operator wants to know which motor is the problem.
TEST_F(RecoveryOnFlat, BlockingJointsNameTheWeakMotorThatStopsIt) {
  const Eigen::VectorXd prone = Prone(*model_, *flat_);
  const RecoveryPlanner planner(*map_, *model_, *flat_);
  QueryParams q;
  q.limits = Eigen::VectorXd::Constant(4, 100.0);
  q.limits[1] = 20.0;  // the hip
  absl::StatusOr<RecoveryPlan> plan = planner.Plan(prone, std::nullopt, *StandingFor(*model_), q);
  ASSERT_TRUE(plan.ok());
  ASSERT_FALSE(plan->feasible);
  absl::StatusOr<std::vector<int>> blocking =
      BlockingJoints(planner, map_->info().build_limits, prone, std::nullopt, *StandingFor(*model_), q);
  ASSERT_TRUE(blocking.ok()) << blocking.status();
  EXPECT_EQ(*blocking, std::vector<int>{1});
  q.limits = Eigen::VectorXd::Constant(4, 10.0);  // all weak: raising any one alone is not enough
  blocking = BlockingJoints(planner, map_->info().build_limits, prone, std::nullopt, *StandingFor(*model_), q);
  ASSERT_TRUE(blocking.ok());
  EXPECT_TRUE(blocking->empty());
}

TEST_F(RecoveryOnFlat, CurledGetsUpAndSupineFindsNoPath) {
  absl::StatusOr<Eigen::VectorXd> curled = NamedPose(*model_, *flat_, "curled");
  ASSERT_TRUE(curled.ok()) << curled.status();
  const Eigen::VectorXd limits = Eigen::VectorXd::Constant(4, 100.0);
  absl::StatusOr<RecoveryPlan> plan = Plan(*curled, limits);
  ASSERT_TRUE(plan.ok()) << plan.status();
  CheckPlan(*plan, *model_, *flat_, *curled, limits, 0.02);
  // Supine: the map holds the supine side and the standing side but no motion between them
  // (see README, "Supine"); the answer is "no path", quickly, not an error.
  absl::StatusOr<Eigen::VectorXd> supine = NamedPose(*model_, *flat_, "supine");
  ASSERT_TRUE(supine.ok()) << supine.status();
  const auto t0 = std::chrono::steady_clock::now();
  absl::StatusOr<RecoveryPlan> none = Plan(*supine, limits);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(none.ok()) << none.status();
  EXPECT_FALSE(none->feasible);
  EXPECT_EQ(none->failure, Failure::kNoPath) << none->reason;
  EXPECT_LT(ms, 200.0);
}

// Onboard callers have deadlines: a deadline that passes is DEADLINE_EXCEEDED, never an
// "infeasible" answer (a steering cut short proves nothing), and the query stops soon after it.
TEST_F(RecoveryOnFlat, APassedDeadlineIsAnErrorNotAnAnswer) {
  const Eigen::VectorXd prone = Prone(*model_, *flat_);
  const RecoveryPlanner planner(*map_, *model_, *flat_);
  QueryParams q;
  q.deadline = std::chrono::steady_clock::now() - std::chrono::milliseconds(1);
  absl::StatusOr<RecoveryPlan> late = planner.Plan(prone, std::nullopt, *StandingFor(*model_), q);
  EXPECT_EQ(late.status().code(), absl::StatusCode::kDeadlineExceeded) << late.status();
  for (int i = 0; i < 20; ++i) {
    q.deadline = std::chrono::steady_clock::now() + std::chrono::microseconds(50 * i);
    absl::StatusOr<RecoveryPlan> plan = planner.Plan(prone, std::nullopt, *StandingFor(*model_), q);
    const auto after = std::chrono::steady_clock::now() - *q.deadline;
    if (plan.ok()) {
      EXPECT_TRUE(plan->feasible) << plan->reason;  // in time: the real answer
    } else {
      EXPECT_EQ(plan.status().code(), absl::StatusCode::kDeadlineExceeded) << plan.status();
      EXPECT_LT(after, std::chrono::milliseconds(20));  // polled between steps, not at the end
    }
  }
}

TEST_F(RecoveryOnFlat, BadRequestsAreErrorsNamingTheField) {
  const Eigen::VectorXd prone = Prone(*model_, *flat_);
  Eigen::VectorXd nan = prone;
  nan[4] = std::nan("");
  EXPECT_EQ(Plan(nan, Eigen::VectorXd::Constant(4, 100.0)).status().code(), absl::StatusCode::kInvalidArgument);
  absl::StatusOr<RecoveryPlan> above = Plan(prone, Eigen::VectorXd::Constant(4, 150.0));
  ASSERT_EQ(above.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(std::string(above.status().message()).find("knee"), std::string::npos);
  EXPECT_EQ(Plan(prone, Eigen::VectorXd::Constant(3, 50.0)).status().code(), absl::StatusCode::kInvalidArgument);
  // Off the ground, the message says which way: floating, or sunk (not "nothing touches").
  Eigen::VectorXd floating = prone;
  floating[1] += 1.0;
  const absl::Status up = Plan(floating, Eigen::VectorXd::Constant(4, 100.0)).status();
  EXPECT_EQ(up.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(up.message().find("above it"), std::string_view::npos) << up;
  Eigen::VectorXd sunk = prone;
  sunk[1] -= 0.05;
  const absl::Status down = Plan(sunk, Eigen::VectorXd::Constant(4, 100.0)).status();
  EXPECT_EQ(down.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(down.message().find("below the ground"), std::string_view::npos) << down;
}

// Fallen poses around prone: the lying layout jittered along the ground, the arm anywhere it
// can rest on the floor or in the air, the head end tipped up or down; each settled by IK onto
// the ground and kept only if it is a real resting pose (contacts down, in equilibrium, nothing
// through the floor). The success rate is the share of them the planner gets up.
TEST_F(RecoveryOnFlat, SuccessRateFromPerturbedProneStarts) {
  const std::vector<Eigen::VectorXd> starts = PerturbedProneStarts(*model_, *flat_, Prone(*model_, *flat_), 60, 2026);
  ASSERT_GE(starts.size(), 50u) << "could not make 50 resting poses";
  int planned = 0;
  for (const Eigen::VectorXd& start : starts) {
    absl::StatusOr<RecoveryPlan> plan = Plan(start, Eigen::VectorXd::Constant(4, 100.0));
    ASSERT_TRUE(plan.ok()) << plan.status();
    if (plan->feasible) {
      ++planned;
      CheckPlan(*plan, *model_, *flat_, start, Eigen::VectorXd::Constant(4, 100.0), 0.02);
    }
  }
  const double rate = static_cast<double>(planned) / starts.size();
  std::cout << "success rate from perturbed prone starts: " << planned << " / " << starts.size() << " = " << rate << "\n";
  EXPECT_GE(rate, 0.9);  // measured: 60 of 60 on the step-0.3 map
}

// The daemon answers from one map on several planning threads at once: every answer must be
// the one a lone query gets (no state shared between queries).
TEST_F(RecoveryOnFlat, ConcurrentQueriesOnOneMapGiveTheLoneAnswers) {
  const Eigen::VectorXd prone = Prone(*model_, *flat_);
  auto limits_for = [](int i) {
    Eigen::VectorXd limits = Eigen::VectorXd::Constant(4, 100.0);
    limits[3] = 3.0 + i % 97;  // the elbow, weak to whole
    return limits;
  };
  const int n = 96;
  std::vector<RecoveryPlan> lone;
  for (int i = 0; i < n; ++i) {
    absl::StatusOr<RecoveryPlan> plan = Plan(prone, limits_for(i));
    ASSERT_TRUE(plan.ok()) << plan.status();
    lone.push_back(*std::move(plan));
  }
  std::atomic<int> differ{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < n; ++k) {
        const int i = (k + 13 * t) % n;
        absl::StatusOr<RecoveryPlan> plan = Plan(prone, limits_for(i));
        if (!plan.ok() || plan->feasible != lone[i].feasible || plan->states != lone[i].states ||
            plan->length != lone[i].length || plan->waypoints.size() != lone[i].waypoints.size()) {
          ++differ;
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(differ.load(), 0) << "of " << 8 * n << " concurrent answers";
}

// Without an ankle the shin stands square to the ground: on a 10 degree slope, facing uphill
// (a planar robot cannot turn round), it leans 10 degrees back, knee flexion only moves the hip
// further back, so an upright torso puts the centre of mass behind the heel. No pose stands
// within 10 degrees of upright there; on flat ground several do.
TEST(Standing, UprightIsImpossibleOnTheInclineWithoutAnAnkle) {
  const robot::RobotModel model = LoadSkeleton5();
  const StandingGoal standing = *StandingFor(model);
  EXPECT_FALSE(StandingPoses(model, LoadGround("flat"), standing, 0.3).empty());
  EXPECT_TRUE(StandingPoses(model, LoadGround("incline10"), standing, 0.3).empty());
}

// Leaning into the slope (the torso within 35 degrees of upright) it gets up from prone.
// Prone, at the build limits, to `standing` on the world's map; the plan checked independently.
void ExpectProneGetsUp(const World& world, const StandingGoal& standing) {
  const Eigen::VectorXd prone = Prone(world.model, world.ground);
  QueryParams q;
  q.limits = Eigen::VectorXd::Constant(4, 100.0);
  absl::StatusOr<RecoveryPlan> plan =
      RecoveryPlanner(world.map, world.model, world.ground).Plan(prone, std::nullopt, standing, q);
  ASSERT_TRUE(plan.ok()) << plan.status();
  CheckPlan(*plan, world.model, world.ground, prone, q.limits, 0.02, standing.upright_tolerance);
}

TEST(Recovery, ProneGetsUpOnTheIncline) {
  const World& world = SharedWorld("incline10", 0.3, SelectParams{}.per_sample);
  StandingGoal standing = *StandingFor(world.model);
  standing.upright_tolerance = 35.0 * std::numbers::pi / 180.0;
  ExpectProneGetsUp(world, standing);
}

// The curved ground (deploy/surfaces/curved.json: valleys and crests, no translation
// invariance, so the anchor runs over the whole profile): prone and curled in the middle valley
// get up, moving to where the valley is flat enough to stand upright (measured: step 0.3,
// 15 251 vertices, 94 s to build on 2 threads). Off the lattice, a start must slide onto it;
// of perturbed prone starts 29 of 40 plan (13 of 40 before steering tried the vertex's posture
// first and 32 vertices instead of 8); the rest lie on toe+knee+hip+hand and no slide reaches
// a vertex of that state or of one with a contact fewer.
TEST(Recovery, ProneAndCurledGetUpOnCurvedGround) {
  const World& world = SharedWorld("curved", 0.3, SelectParams{}.per_sample);
  EXPECT_FALSE(world.map.info().translation_invariant);
  const StandingGoal standing = *StandingFor(world.model);
  ExpectProneGetsUp(world, standing);
  const Eigen::VectorXd curled = *NamedPose(world.model, world.ground, "curled");
  QueryParams q;
  q.limits = Eigen::VectorXd::Constant(4, 100.0);
  const RecoveryPlanner planner(world.map, world.model, world.ground);
  absl::StatusOr<RecoveryPlan> plan = planner.Plan(curled, std::nullopt, standing, q);
  ASSERT_TRUE(plan.ok()) << plan.status();
  CheckPlan(*plan, world.model, world.ground, curled, q.limits, 0.02);

  const std::vector<Eigen::VectorXd> starts =
      PerturbedProneStarts(world.model, world.ground, Prone(world.model, world.ground), 40, 2026);
  ASSERT_EQ(starts.size(), 40u);
  int planned = 0;
  for (const Eigen::VectorXd& start : starts) {
    absl::StatusOr<RecoveryPlan> p = planner.Plan(start, std::nullopt, standing, q);
    ASSERT_TRUE(p.ok()) << p.status();
    if (!p->feasible) continue;
    ++planned;
    CheckPlan(*p, world.model, world.ground, start, q.limits, 0.02);
  }
  std::cout << "curved ground, perturbed prone starts: " << planned << " of 40 planned\n";
  EXPECT_GE(planned, 28);
}

// Supine (README, "Supine"): skeleton5's human-like ranges allow no way up, but the same
// skeleton with the knee folding to 170 degrees (deploy/robots/skeleton5-deep-knee) gets up on a
// step-0.05 map: it bridges up, props itself on the forearm, kneels sitting back on its heels
// and stands. The plan folds the knee past skeleton5's 150 degrees, which is why the
// human-like robot cannot follow it. Measured: 16 contact changes, 9 ms; about 10 000 vertices
// built in 22 s on 2 threads.
TEST(Recovery, SupineGetsUpWhenTheKneeFoldsTo170Degrees) {
  const robot::RobotModel model = LoadDeployRobot("skeleton5-deep-knee");
  const geometry::Surface flat = LoadGround("flat");
  RecoveryBuildParams params;
  params.sampling.step = 0.05;
  params.threads = 2;
  absl::StatusOr<Roadmap> map = BuildRoadmap(model, flat, params);
  ASSERT_TRUE(map.ok()) << map.status();
  const Eigen::VectorXd supine = *NamedPose(model, flat, "supine");
  QueryParams q;
  q.limits = Eigen::VectorXd::Constant(4, 100.0);
  absl::StatusOr<RecoveryPlan> plan =
      RecoveryPlanner(*map, model, flat).Plan(supine, std::nullopt, *StandingFor(model), q);
  ASSERT_TRUE(plan.ok()) << plan.status();
  ASSERT_TRUE(plan->feasible) << plan->reason;
  CheckPlan(*plan, model, flat, supine, q.limits, 0.02);
  double deepest_knee = 0.0;
  for (const Waypoint& w : plan->waypoints) deepest_knee = std::max(deepest_knee, w.q[robot::kBaseDofs]);
  EXPECT_GT(deepest_knee, 150.0 * std::numbers::pi / 180.0);
}

}  // namespace
}  // namespace foothold::pim
