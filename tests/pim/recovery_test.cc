// Recovery queries on a flat-ground map, every plan re-checked by an independent checker that
// uses only kinematics (plan_checker.h): the static equation with the plan's own torques and
// forces, friction cones, torque limits, contacts on the ground, no penetration, one contact
// change at a time, the stated resolution and the stability margin.
#include <gtest/gtest.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "core/ik/ik.h"
#include "core/ik/penetration.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/frontier.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/query.h"
#include "core/pim/internal/recovery_map_data.h"
#include "core/pim/internal/standing.h"
#include "tests/pim/plan_checker.h"
#include "tests/pim/test_data.h"
#include "tools/recovery/map_cut.h"

namespace foothold::pim {
namespace {

Eigen::VectorXd Prone(const robot::RobotModel& model, const geometry::Surface& ground) {
  absl::StatusOr<Eigen::VectorXd> q = NamedPose(model, ground, "prone");
  EXPECT_TRUE(q.ok()) << q.status();
  return q.ok() ? *q : Eigen::VectorXd::Zero(model.num_dofs());
}

// Fallen poses are derived from each robot's own chain (named_poses.h): skeleton5, its
// deep-knee variant and ankle6 (an ankle, other proportions) lie on flat, inclined and curved
// ground, on the contacts their layout puts down, and rest there.
TEST(NamedPoses, EveryRobotLiesOnFlatInclinedAndCurvedGround) {
  for (const std::string robot : {"skeleton5", "skeleton5-deep-knee", "ankle6"}) {
    const robot::RobotModel model = LoadDeployRobot(robot);
    for (const std::string ground : {"flat", "incline10", "curved"}) {
      const geometry::Surface g = LoadGround(ground);
      const PoseChecker poses(model, g, model.torque_limits());
      // Each pose rests on (at least) the contacts its layout puts on the ground.
      const std::map<std::string, std::vector<std::string>> lying_on = {
          {"prone", {"toe", "knee", "hip", "shoulder", "elbow", "hand"}},
          {"supine", {"heel", "hip", "shoulder", "elbow", "hand"}},
          {"curled", {"toe", "knee", "elbow", "hand"}}};
      ASSERT_EQ(PoseNames().size(), lying_on.size());
      for (const std::string& name : PoseNames()) {
        absl::StatusOr<Eigen::VectorXd> q = NamedPose(model, g, name);
        ASSERT_TRUE(q.ok()) << robot << " " << ground << " " << name << ": " << q.status();
        const ContactState touching = poses.Touching(*q);
        int missing = 0;
        for (const std::string& c : lying_on.at(name))
          missing += !Has(touching, *model.FindContact(c));
        // A curved ground may leave inner contacts off the ground (the knee cannot bend into a
        // valley, the arm lies along the body instead of overhead); straight ones none.
        EXPECT_LE(missing, ground == "curved" ? 3 : 0) << robot << " " << ground << " " << name;
        EXPECT_TRUE(poses.Feasible(*q, touching)) << robot << " " << ground << " " << name;
      }
    }
  }
  const robot::RobotModel model = LoadSkeleton5();
  EXPECT_EQ(NamedPose(model, LoadGround("flat"), "sideways").status().code(),
            absl::StatusCode::kInvalidArgument);
  // A planar robot has no side to lie on: a clear error that names the nearest pose it has.
  const absl::Status side = NamedPose(model, LoadGround("flat"), "side").status();
  EXPECT_EQ(side.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(side.message().find("curled"), std::string_view::npos) << side;
}

// A robot whose parts have other names gets its standing goal from its chain: the feet on the
// base link, the heaviest link upright, the contact nearest its origin as the height point.
TEST(NamedPoses, AnyChainHasAStandingGoalAndFallenPoses) {
  const robot::RobotModel s5 = LoadSkeleton5();
  std::vector<robot::ContactPoint> contacts = s5.contacts();
  std::vector<robot::Link> links = s5.links();
  for (robot::ContactPoint& c : contacts) c.name = "p_" + c.name;
  for (robot::Link& l : links) l.name = "l_" + l.name;
  absl::StatusOr<robot::RobotModel> renamed =
      robot::MakeRobotModel("renamed", links, s5.joints(), contacts, s5.default_friction());
  ASSERT_TRUE(renamed.ok()) << renamed.status();
  const absl::StatusOr<StandingGoal> generic = StandingFor(*renamed);
  ASSERT_TRUE(generic.ok()) << generic.status();
  const StandingGoal named = *StandingFor(s5);
  EXPECT_EQ(generic->feet, named.feet);
  EXPECT_EQ(generic->upright_link, named.upright_link);  // the torso is the heaviest link
  EXPECT_EQ(generic->height_point, named.height_point);  // the hip sits at the torso's origin
  EXPECT_DOUBLE_EQ(generic->min_height, named.min_height);
  EXPECT_NEAR(named.min_height, 0.4, 1e-12);
  for (const std::string& name : PoseNames()) {
    absl::StatusOr<Eigen::VectorXd> a = NamedPose(*renamed, LoadGround("flat"), name);
    absl::StatusOr<Eigen::VectorXd> b = NamedPose(s5, LoadGround("flat"), name);
    ASSERT_TRUE(a.ok() && b.ok()) << name;
    EXPECT_LT((*a - *b).norm(), 1e-9) << name << ": the names change nothing";
  }
  // A chain whose base holds one contact cannot stand: the poses say why.
  std::vector<robot::ContactPoint> one_foot;
  for (const robot::ContactPoint& c : contacts) {
    if (c.name != "p_toe" && c.name != "p_knee") one_foot.push_back(c);
  }
  absl::StatusOr<robot::RobotModel> hopper =
      robot::MakeRobotModel("hopper", links, s5.joints(), one_foot, s5.default_friction());
  ASSERT_TRUE(hopper.ok());
  const absl::Status none = NamedPose(*hopper, LoadGround("flat"), "prone").status();
  EXPECT_EQ(none.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(none.message().find("two contacts"), std::string_view::npos) << none;
}

// The independent checker (plan_checker.h) with the standing goal of skeleton5 and the map's
// default stability margin.
void CheckPlan(const RecoveryPlan& plan, const robot::RobotModel& model,
               const geometry::Surface& ground, const Eigen::VectorXd& start,
               const Eigen::VectorXd& limits, double resolution,
               double upright_tolerance = 10.0 * std::numbers::pi / 180.0,
               double margin = statics::kDefaultMargin) {
  PlanClaims claims;
  claims.limits = limits;
  claims.resolution = resolution;
  claims.margin = margin;
  claims.standing = *StandingFor(model);
  claims.standing.upright_tolerance = upright_tolerance;
  ExpectValidPlan(plan, model, ground, start, claims);
}

// How many of `starts` plan under `q`, each plan that does passing the independent checker
// (the standing goal's upright tolerance, the default margin).
int PlannedAndChecked(const RecoveryPlanner& planner, const std::vector<Eigen::VectorXd>& starts,
                      const StandingGoal& standing, const QueryParams& q) {
  int planned = 0;
  for (const Eigen::VectorXd& start : starts) {
    absl::StatusOr<RecoveryPlan> p = planner.Plan(start, std::nullopt, standing, q);
    EXPECT_TRUE(p.ok()) << p.status();
    if (!p.ok() || !p->feasible) continue;
    ++planned;
    CheckPlan(*p, planner.model(), planner.surface(), start, q.limits, 0.02,
              standing.upright_tolerance);
  }
  return planned;
}

class RecoveryOnFlat : public ::testing::Test {
 protected:
  void SetUp() override {
    const World& world = SharedWorld("flat", 0.3, SelectParams{}.per_sample);
    model_ = &world.model;
    flat_ = &world.ground;
    map_ = &world.map;
  }
  absl::StatusOr<RecoveryPlan> Plan(const Eigen::VectorXd& start,
                                    const Eigen::VectorXd& limits) const {
    QueryParams q;
    q.limits = limits;
    return RecoveryPlanner(*map_, *model_, *flat_)
        .Plan(start, std::nullopt, *StandingFor(*model_), q);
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
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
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
  absl::StatusOr<UniformFrontier> f = FindUniformFrontier(planner, map_->info().build_limits, prone,
                                                          std::nullopt, standing, {}, tolerance);
  ASSERT_TRUE(f.ok()) << f.status();
  ASSERT_TRUE(f->exists) << f->at.reason;
  // Well below the 100 Nm build limits, well above nothing (this robot must lift its torso).
  EXPECT_GT(f->fraction, 0.1);
  EXPECT_LT(f->fraction, 0.6);
  CheckPlan(f->at, *model_, *flat_, prone, f->limits, 0.02);
  // At the frontier some waypoint needs (nearly) all of its joint's limit to hold the margin:
  // otherwise a lower limit would have planned too.
  ASSERT_GE(f->bottleneck_joint, 0);
  EXPECT_GT(f->bottleneck_ratio, 1.0 - 2 * tolerance / f->fraction);
  EXPECT_LE(f->bottleneck_ratio, 1.0 + 1e-9);
  // Just below: no plan, and the reason says which part failed.
  EXPECT_FALSE(f->below.feasible);
  EXPECT_EQ(f->below.failure, Failure::kNoPath) << f->below.reason;
  absl::StatusOr<RecoveryPlan> lower = Plan(prone, 0.9 * f->limits);
  ASSERT_TRUE(lower.ok());
  EXPECT_FALSE(lower->feasible);

  // The damaged elbow, from the same map: the weakest elbow that still plans with the other
  // joints at the frontier (bisection on the planner). The plan may need more of the other
  // joints but holds the elbow within its limit. Measured on this map: 10.4 Nm, a third of the
  // frontier, with the 0.02 m margin (1.4 Nm without a margin: the margin costs the elbow most).
  double elbow_ok = f->limits[3], elbow_fails = 0.0;
  for (int i = 0; i < 6; ++i) {
    Eigen::VectorXd probe = f->limits;
    probe[3] = 0.5 * (elbow_ok + elbow_fails);
    absl::StatusOr<RecoveryPlan> p = Plan(prone, probe);
    ASSERT_TRUE(p.ok()) << p.status();
    (p->feasible ? elbow_ok : elbow_fails) = probe[3];
  }
  EXPECT_LT(elbow_ok, 0.5 * f->limits[3]) << "masking should let a much weaker elbow plan";
  Eigen::VectorXd weak = f->limits;
  weak[3] = elbow_ok;
  absl::StatusOr<RecoveryPlan> damaged = Plan(prone, weak);
  ASSERT_TRUE(damaged.ok()) << damaged.status();
  CheckPlan(*damaged, *model_, *flat_, prone, weak, 0.02);
  double elbow_peak = 0.0, elbow_peak_before = 0.0;
  for (const Waypoint& w : damaged->waypoints)
    elbow_peak = std::max(elbow_peak, std::abs(w.torque[3]));
  for (const Waypoint& w : f->at.waypoints)
    elbow_peak_before = std::max(elbow_peak_before, std::abs(w.torque[3]));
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
  absl::StatusOr<std::vector<int>> blocking = BlockingJoints(
      planner, map_->info().build_limits, prone, std::nullopt, *StandingFor(*model_), q);
  ASSERT_TRUE(blocking.ok()) << blocking.status();
  EXPECT_EQ(*blocking, std::vector<int>{1});
  q.limits = Eigen::VectorXd::Constant(4, 10.0);  // all weak: raising any one alone is not enough
  blocking = BlockingJoints(planner, map_->info().build_limits, prone, std::nullopt,
                            *StandingFor(*model_), q);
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
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(none.ok()) << none.status();
  EXPECT_FALSE(none->feasible);
  EXPECT_EQ(none->failure, Failure::kNoPath) << none->reason;
  EXPECT_LT(ms, 200.0);
}

// Onboard callers have deadlines: a deadline that passes is DEADLINE_EXCEEDED, never an
// "infeasible" answer (a steering cut short proves nothing), and the query stops soon after it.
// CPU time of the calling thread: what a call did, whatever else the machine ran meanwhile.
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

TEST_F(RecoveryOnFlat, APassedDeadlineIsAnErrorNotAnAnswer) {
  const Eigen::VectorXd prone = Prone(*model_, *flat_);
  const RecoveryPlanner planner(*map_, *model_, *flat_);
  QueryParams q;
  q.stop.WithDeadline(std::chrono::steady_clock::now() - std::chrono::milliseconds(1));
  absl::StatusOr<RecoveryPlan> late = planner.Plan(prone, std::nullopt, *StandingFor(*model_), q);
  EXPECT_EQ(late.status().code(), absl::StatusCode::kDeadlineExceeded) << late.status();
  // A caller that cancelled is told so, not answered.
  const CancelFlag gone;
  gone.Cancel();
  QueryParams cancelled;
  cancelled.stop.WithFlag(gone);
  absl::StatusOr<RecoveryPlan> dropped =
      planner.Plan(prone, std::nullopt, *StandingFor(*model_), cancelled);
  EXPECT_EQ(dropped.status().code(), absl::StatusCode::kCancelled) << dropped.status();
  EXPECT_EQ(dropped.status().message(), "recovery query cancelled");
  // What a whole plan costs, to compare the late answers with (CPU time, so that a loaded
  // machine descheduling the thread does not count).
  double full = INFINITY;
  for (int i = 0; i < 3; ++i) {
    const double c0 = ThreadCpuSeconds();
    ASSERT_TRUE(planner.Plan(prone, std::nullopt, *StandingFor(*model_), QueryParams{}).ok());
    full = std::min(full, ThreadCpuSeconds() - c0);
  }
  int late_answers = 0;
  for (int i = 0; i < 20; ++i) {
    q.stop = Termination().WithTimeout(std::chrono::microseconds(50 * i));
    const double c0 = ThreadCpuSeconds();
    absl::StatusOr<RecoveryPlan> plan = planner.Plan(prone, std::nullopt, *StandingFor(*model_), q);
    const double cpu = ThreadCpuSeconds() - c0;
    if (plan.ok()) {
      EXPECT_TRUE(plan->feasible) << plan->reason;  // in time: the real answer
    } else {
      ++late_answers;
      EXPECT_EQ(plan.status().code(), absl::StatusCode::kDeadlineExceeded) << plan.status();
      // Polled between steps, not at the end: a late answer stops well before a whole plan's work.
      EXPECT_LT(cpu, 0.8 * full) << "whole plan " << full << " s";
    }
  }
  EXPECT_GT(late_answers, 0);
}

TEST_F(RecoveryOnFlat, BadRequestsAreErrorsNamingTheField) {
  const Eigen::VectorXd prone = Prone(*model_, *flat_);
  Eigen::VectorXd nan = prone;
  nan[4] = std::nan("");
  EXPECT_EQ(Plan(nan, Eigen::VectorXd::Constant(4, 100.0)).status().code(),
            absl::StatusCode::kInvalidArgument);
  absl::StatusOr<RecoveryPlan> above = Plan(prone, Eigen::VectorXd::Constant(4, 150.0));
  ASSERT_EQ(above.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(std::string(above.status().message()).find("knee"), std::string::npos);
  EXPECT_EQ(Plan(prone, Eigen::VectorXd::Constant(3, 50.0)).status().code(),
            absl::StatusCode::kInvalidArgument);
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
  const std::vector<Eigen::VectorXd> starts =
      PerturbedProneStarts(*model_, *flat_, Prone(*model_, *flat_), 60, 2026);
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
  std::cout << "success rate from perturbed prone starts: " << planned << " / " << starts.size()
            << " = " << rate << "\n";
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

// The smallest margin a plan holds before its last contact state (standing), m.
double TightestBeforeStanding(const RecoveryPlan& plan) {
  double tightest = INFINITY;
  for (const Waypoint& w : plan.waypoints) {
    if (w.state != plan.waypoints.back().state) tightest = std::min(tightest, w.margin);
  }
  return tightest;
}

// Growth where a batch map's samples did not reach (issue 13), on the curved map with a hole
// around each of 10 perturbed prone starts (map_cut.h: every vertex of the start's contact
// state and of the states one contact smaller whose contacts lie within 0.7 m of the start's).
// Measured (docs/recovery.md): 9 of the 10 then do not plan (steering cannot reach past the
// hole), and growth, solving the start's state and the states next to it around it
// (grower.h), answers all 9, each plan through the independent checker at the map's margin;
// 56 of 60 over 60 starts. Growing the start's own state alone (rings 1) answered none, and
// until growth dropped the vertices that lead nowhere, the start steered onto its own copy, a
// dead end, and none planned either.
// (Called from the curved test below: ctest runs every case in a process of its own, and the
// map is four minutes of building.)
void ExpectGrowthAnswersStartsTheMapNoLongerReaches(const World& world) {
  const std::vector<Eigen::VectorXd> starts =
      PerturbedProneStarts(world.model, world.ground, Prone(world.model, world.ground), 10, 2026);
  ASSERT_EQ(starts.size(), 10u);
  const PoseChecker touching(world.model, world.ground, world.map.info().build_limits, 0.0);
  const StandingGoal standing = *StandingFor(world.model);
  int unanswered = 0, rescued = 0;
  for (const Eigen::VectorXd& start : starts) {
    absl::StatusOr<Roadmap> holed =
        WithoutVerticesNear(world.map, touching, start, touching.Touching(start), 0.7);
    ASSERT_TRUE(holed.ok()) << holed.status();
    const RecoveryMap map =
        internal::RecoveryMapData::Wrap(*std::move(holed), world.model, world.ground);
    RecoveryQuery query;
    query.start = start;
    absl::StatusOr<RecoveryAnswer> before = map.Plan(query);
    ASSERT_TRUE(before.ok()) << before.status();
    if (before->plan.feasible) continue;  // a way around the hole: not a growth case
    ++unanswered;
    absl::StatusOr<RecoveryMap::GrownAnswer> a = map.GrowAfter(query, *before);
    ASSERT_TRUE(a.ok()) << a.status();
    EXPECT_TRUE(a->growth.tried);
    if (!a->growth.grew) {
      EXPECT_FALSE(a->growth.reason.empty());
      std::cout << "not answered after growth: " << a->growth.reason << "\n";
      continue;
    }
    ++rescued;
    ASSERT_NE(a->map, nullptr);
    EXPECT_EQ(a->map->num_vertices(), map.num_vertices() + a->growth.vertices_added);
    ASSERT_TRUE(a->answer.plan.feasible);
    CheckPlan(a->answer.plan, world.model, world.ground, start, a->answer.limits, 0.02,
              standing.upright_tolerance);
  }
  std::cout << "starts a 0.7 m hole leaves unanswered: " << unanswered << " of 10, answered after "
            << "growth: " << rescued << "\n";
  EXPECT_GE(unanswered, 7);
  EXPECT_GE(rescued, unanswered - 1);
}

// The curved ground (deploy/surfaces/curved.json: valleys and crests, no translation
// invariance, so the anchor runs over the whole profile), on the step-0.3 map that keeps the
// default 0.02 m margin (about 27 000 vertices, 4 minutes on two threads). Measured
// (docs/recovery.md): prone and curled get up out of the middle valley holding at least 0.025 m
// of margin, 60 of 60 perturbed prone starts plan. Until every member of a rigid group took
// its turn on the lattice and one posture per sample stayed SelectOptimal's (sampling.h,
// pseudo_inverse.cc), this map had no way up at all and only the margin-0 map planned, through
// poses that held 0.05-0.3 mm: knife edges. Off the lattice, a start must slide onto it.
TEST(Recovery, OnCurvedGroundProneAndCurledGetUpKeepingTheMargin) {
  const World& world = SharedWorld("curved", 0.3, SelectParams{}.per_sample);
  EXPECT_FALSE(world.map.info().translation_invariant);
  EXPECT_EQ(world.map.info().stability_margin, statics::kDefaultMargin);
  const StandingGoal standing = *StandingFor(world.model);
  QueryParams q;
  q.limits = Eigen::VectorXd::Constant(4, 100.0);
  const RecoveryPlanner planner(world.map, world.model, world.ground);
  for (const std::string pose : {"prone", "curled"}) {
    const Eigen::VectorXd start = *NamedPose(world.model, world.ground, pose);
    absl::StatusOr<RecoveryPlan> plan = planner.Plan(start, std::nullopt, standing, q);
    ASSERT_TRUE(plan.ok()) << plan.status();
    ASSERT_TRUE(plan->feasible) << pose << ": " << plan->reason;
    CheckPlan(*plan, world.model, world.ground, start, q.limits, 0.02, standing.upright_tolerance);
    EXPECT_GE(TightestBeforeStanding(*plan), statics::kDefaultMargin) << pose;
  }
  // A margin the map was not built for is refused, not approximated.
  QueryParams with_margin = q;
  with_margin.stability_margin = 0.03;
  EXPECT_EQ(planner.Plan(Prone(world.model, world.ground), std::nullopt, standing, with_margin)
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);

  const std::vector<Eigen::VectorXd> starts =
      PerturbedProneStarts(world.model, world.ground, Prone(world.model, world.ground), 40, 2026);
  ASSERT_EQ(starts.size(), 40u);
  const int planned = PlannedAndChecked(planner, starts, standing, q);
  std::cout << "curved ground, perturbed prone starts: " << planned << " of 40 planned\n";
  EXPECT_GE(planned, 38);
  ExpectGrowthAnswersStartsTheMapNoLongerReaches(world);
}

// Level ground with a 0.5 mm kink in its middle (3 m): flat to the eye, but not one straight
// line, so its map keeps absolute placements, as curved ground does. Until every member of a
// rigid group took its turn on the lattice (sampling.h) and one posture of each sample stayed
// SelectOptimal's (pseudo_inverse.cc), such a map had no way up at all: 0 of 30 perturbed
// prone starts, where the translation-invariant flat map plans 60 of 60 (docs/recovery.md).
// Measured now: 30 of 30, and the named prone and curled poses, every plan holding the 0.02 m
// margin; about 21 000 vertices in 45 s on two threads.
TEST(Recovery, OnLevelGroundWithAKinkProneGetsUpKeepingTheMargin) {
  const robot::RobotModel model = LoadSkeleton5();
  absl::StatusOr<geometry::Surface> ground = geometry::ParseSurfaceJson(
      R"({"name": "level-kink", "loops": [{"profile": [[-1.5, 0.0], [0.0, 0.0005], [1.5, 0.0]]}],
          "friction": 0.6, "theta_max_deg": 15})");
  ASSERT_TRUE(ground.ok()) << ground.status();
  RecoveryBuildParams params;
  params.sampling.step = 0.3;
  params.threads = 2;
  absl::StatusOr<Roadmap> map = BuildRoadmap(model, *ground, params);
  ASSERT_TRUE(map.ok()) << map.status();
  EXPECT_FALSE(map->info().translation_invariant);
  const StandingGoal standing = *StandingFor(model);
  const RecoveryPlanner planner(*map, model, *ground);
  QueryParams q;
  q.limits = Eigen::VectorXd::Constant(4, 100.0);
  for (const std::string pose : {"prone", "curled"}) {
    const Eigen::VectorXd start = *NamedPose(model, *ground, pose);
    absl::StatusOr<RecoveryPlan> plan = planner.Plan(start, std::nullopt, standing, q);
    ASSERT_TRUE(plan.ok()) << plan.status();
    ASSERT_TRUE(plan->feasible) << pose << ": " << plan->reason;
    CheckPlan(*plan, model, *ground, start, q.limits, 0.02);
  }
  const std::vector<Eigen::VectorXd> starts =
      PerturbedProneStarts(model, *ground, Prone(model, *ground), 20, 2026);
  ASSERT_EQ(starts.size(), 20u);
  const int planned = PlannedAndChecked(planner, starts, standing, q);
  std::cout << "level ground with a kink, perturbed prone starts: " << planned << " of 20\n";
  EXPECT_GE(planned, 19);
}

// Supine (README, "Supine"): skeleton5's human-like ranges allow no way up, but the same
// skeleton with the knee folding to 170 degrees (deploy/robots/skeleton5-deep-knee) gets up on a
// step-0.05 map without a margin: it bridges up, props itself on the forearm, kneels sitting
// back on its heels and stands, folding the knee past skeleton5's 150 degrees. That way passes
// a knife edge: on toe+hand, its centre of mass exactly over a support point (margin 1e-14 m),
// so with any margin (0.01 and 0.02 m measured, docs/margins.md) this lattice has no way up
// from supine. Measured at margin 0: 16 contact changes; about 10 000 vertices built in 32 s.
TEST(Recovery, SupineGetsUpWhenTheKneeFoldsTo170DegreesOnlyThroughAKnifeEdge) {
  const robot::RobotModel model = LoadDeployRobot("skeleton5-deep-knee");
  const geometry::Surface flat = LoadGround("flat");
  RecoveryBuildParams params;
  params.sampling.step = 0.05;
  params.stability_margin = 0.0;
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
  CheckPlan(*plan, model, flat, supine, q.limits, 0.02, 10.0 * std::numbers::pi / 180.0, 0.0);
  double deepest_knee = 0.0;
  for (const Waypoint& w : plan->waypoints)
    deepest_knee = std::max(deepest_knee, w.q[robot::kBaseDofs]);
  EXPECT_GT(deepest_knee, 150.0 * std::numbers::pi / 180.0);
  EXPECT_LT(TightestBeforeStanding(*plan), 1e-6);
}

}  // namespace
}  // namespace foothold::pim
