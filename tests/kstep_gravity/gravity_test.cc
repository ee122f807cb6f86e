// The gravity K-step map: closed-form pieces, the g = 0 equivalence with the first kind,
// every trajectory and plan re-integrated by RK4, serialisation and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <thread>

#include "core/kstep/angles.h"
#include "core/kstep/map.h"
#include "core/kstep_gravity/ballistic.h"
#include "core/kstep_gravity/flight.h"
#include "core/kstep_gravity/map.h"
#include "core/kstep_gravity/polynomial.h"
#include "tests/kstep/test_surfaces.h"
#include "tests/kstep_gravity/ode_checker.h"

namespace foothold::kstep_gravity {
namespace {

using geometry::Vec2;
using kstep::testing::LRoom;
using kstep::testing::ThesisRoom;

MapParams GravityParams(double ds, int bins) {
  MapParams p;
  p.ds = ds;
  p.goal = kstep::testing::ThesisGoal();
  p.speed_bins = bins;
  p.speed_min = 5.0;
  p.speed_max = bins == 1 ? 5.0 : 11.0;
  p.dv_max = 3.0;
  p.gravity = Vec2(0.0, -9.81);
  return p;
}

MapParams StraightParams(const kstep::MapParams& first) {
  MapParams p;
  p.ds = first.ds;
  p.theta_max_rad = first.theta_max_rad;
  p.goal = first.goal;
  p.speed_bins = 1;
  p.speed_min = p.speed_max = 1.0;
  p.dv_max = 0.5;  // any: every speed is 1 (the starts' up to rounding)
  p.gravity = Vec2::Zero();
  return p;
}

Map BuildOrDie(const geometry::Surface& surface, const MapParams& params) {
  absl::StatusOr<Map> map = Map::Build(surface, params);
  EXPECT_TRUE(map.ok()) << map.status();
  return *std::move(map);
}

std::vector<std::pair<Vec2, Vec2>> RandomStarts(const geometry::Surface& surface, int count,
                                                double speed_lo, double speed_hi, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0.2, 9.8), y(0.2, 4.8), angle(-kstep::kPi, kstep::kPi),
      speed(speed_lo, speed_hi);
  std::vector<std::pair<Vec2, Vec2>> out;
  while (static_cast<int>(out.size()) < count) {
    const Vec2 start(x(rng), y(rng));
    if (!surface.InFreeSpace(start, 1e-3)) continue;
    const double a = angle(rng), v = speed(rng);
    out.push_back({start, Vec2(v * std::cos(a), v * std::sin(a))});
  }
  return out;
}

TEST(Polynomial, CubicAndQuarticRoots) {
  // (t - 1)(t - 2)(t - 4) = t^3 - 7t^2 + 14t - 8.
  const internal::Roots roots = internal::CubicRoots(-8.0, 14.0, -7.0, 1.0);
  ASSERT_EQ(roots.size(), 3);
  EXPECT_NEAR(roots[0], 1.0, 1e-12);
  EXPECT_NEAR(roots[1], 2.0, 1e-12);
  EXPECT_NEAR(roots[2], 4.0, 1e-12);
  // (t^2 - 1)(t^2 - 9) crosses 0 first at t = 1 on [0, 5], then at 3.
  const std::array<double, 5> f = {9.0, 0.0, -10.0, 0.0, 1.0};
  EXPECT_NEAR(*internal::FirstQuarticCrossing(f, 0.0, 0.0, 5.0), 1.0, 1e-12);
  EXPECT_NEAR(*internal::FirstQuarticCrossing(f, 0.0, 1.5, 5.0), 3.0, 1e-12);
  EXPECT_FALSE(internal::FirstQuarticCrossing(f, 0.0, 1.2, 2.8).has_value());
  const internal::Range r = internal::QuarticRange(f, 0.0, 5.0);
  EXPECT_NEAR(r.min, -16.0, 1e-9);  // at t = sqrt(5)
  EXPECT_NEAR(r.max, 384.0, 1e-9);
}

TEST(Ballistic, TwoLaunchesHitTheTargetAtTheSpeed) {
  const Vec2 g(0.0, -9.81), from(1.0, 0.0), to(6.0, 2.0);
  const internal::Launches launches = internal::LaunchesThrough(from, to, 9.0, g);
  ASSERT_EQ(launches.size, 2);
  EXPECT_LT(launches.launch[0].time, launches.launch[1].time);
  for (const internal::Launch& l : launches.launch) {
    EXPECT_NEAR(l.velocity.norm(), 9.0, 1e-12);
    EXPECT_NEAR((internal::PositionAt(from, l.velocity, g, l.time) - to).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(internal::LaunchesThrough(from, to, 5.0, g).size, 0);  // out of range
  const internal::Launches straight = internal::LaunchesThrough(from, to, 2.0, Vec2::Zero());
  ASSERT_EQ(straight.size, 1);
  EXPECT_DOUBLE_EQ(straight.launch[0].time, (to - from).norm() / 2.0);
}

TEST(Flight, FirstContactAgainstWallsAndCircle) {
  const geometry::Surface& room = ThesisRoom();
  const Vec2 g(0.0, -9.81);
  // Dropped from rest above the floor: lands at t = sqrt(2h/g).
  auto hit = internal::FirstContact(room, Vec2(2.0, 0.5), Vec2(0.0, 0.0) + Vec2(1e-12, 0), g, 0.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->time, std::sqrt(2.0 * 0.5 / 9.81), 1e-9);
  // Dropped above the circle's top (5, 4): meets it at height 4.
  hit = internal::FirstContact(room, Vec2(5.0, 4.5), Vec2(1e-12, 0.0), g, 0.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->time, std::sqrt(2.0 * 0.5 / 9.81), 1e-7);
  EXPECT_NEAR(hit->point.position.y(), 4.0, 1e-9);
  // A throw above the floor is free until it lands and not beyond.
  const double land = std::sqrt(2.0 * 0.5 / 9.81);
  EXPECT_TRUE(internal::FlightInFreeSpace(room, Vec2(2.0, 0.5), Vec2(0.1, 0.0), g, 0.99 * land));
  EXPECT_FALSE(internal::FlightInFreeSpace(room, Vec2(2.0, 0.5), Vec2(0.1, 0.0), g, 1.01 * land));
}

// With g = 0, one speed bin at speed 1: exactly the first kind, trajectory by trajectory.
void ExpectSameAsFirstKind(const geometry::Surface& surface, const kstep::MapParams& first_params) {
  absl::StatusOr<kstep::Map> first = kstep::Map::Build(surface, first_params);
  ASSERT_TRUE(first.ok()) << first.status();
  const Map second = BuildOrDie(surface, StraightParams(first_params));
  ASSERT_EQ(first->trajectories().size(), second.trajectories().size());
  EXPECT_EQ(first->k_max(), second.k_max());
  EXPECT_EQ(first->num_unreachable(), second.num_unreachable());
  for (size_t id = 0; id < first->trajectories().size(); ++id) {
    const kstep::Trajectory& a = first->trajectories()[id];
    const Trajectory& b = second.trajectories()[id];
    ASSERT_EQ(a.from, b.from);
    ASSERT_EQ(a.to, b.to);
    ASSERT_EQ(a.k, b.k) << "trajectory " << id;
    ASSERT_EQ(a.cost_to_go, static_cast<float>(b.cost_to_go)) << "trajectory " << id;
    ASSERT_EQ(first->BestSuccessor(static_cast<int>(id)),
              second.BestSuccessor(static_cast<int>(id)))
        << "trajectory " << id;
  }
  int feasible = 0;
  for (const auto& [start, v] : RandomStarts(surface, 300, 1.0, 1.0, 7)) {
    const absl::StatusOr<kstep::Plan> p1 = first->PlanFrom(start, v);
    const absl::StatusOr<Plan> p2 = second.PlanFrom(start, v);
    ASSERT_TRUE(p1.ok() && p2.ok());
    ASSERT_EQ(p1->feasible, p2->feasible) << start.transpose() << " " << v.transpose();
    if (!p1->feasible) continue;
    ++feasible;
    ASSERT_EQ(p1->contacts, p2->contacts);
    ASSERT_EQ(p1->points.size(), p2->flights.size() + 1);
    for (size_t i = 0; i < p2->flights.size(); ++i) {
      EXPECT_LT((p1->points[i + 1] - p2->flights[i].to).norm(), 1e-9);
    }
    EXPECT_NEAR(p1->length, p2->time, 1e-9);
  }
  EXPECT_GT(feasible, 100);
}

TEST(ZeroGravity, SameAsFirstKindInThesisRoom) {
  ExpectSameAsFirstKind(ThesisRoom(), kstep::testing::ThesisParams(0.5));
}

TEST(ZeroGravity, SameAsFirstKindInLRoom) {
  kstep::MapParams p;
  p.ds = 0.4;
  p.goal = kstep::testing::LRoomGoal();
  ExpectSameAsFirstKind(LRoom(), p);
}

TEST(Gravity, EveryTrajectoryReintegratedByRk4) {
  const Map map = BuildOrDie(ThesisRoom(), GravityParams(1.0, 3));
  ASSERT_GT(map.trajectories().size(), 500u);
  int k0 = 0;
  for (int id = 0; id < static_cast<int>(map.trajectories().size()); ++id) {
    const std::string error = testing::CheckTrajectoryByOde(map, id);
    ASSERT_TRUE(error.empty()) << error;
    k0 += map.trajectories()[id].k == 0;
  }
  EXPECT_GT(k0, 0);
  EXPECT_GE(map.k_max(), 1);
}

TEST(Gravity, LayeredAssignmentHoldsItsInvariant) {
  const Map map = BuildOrDie(ThesisRoom(), GravityParams(0.5, 4));
  const auto& ts = map.trajectories();
  // Every k >= 1 has a reachable successor with k - 1 and its cost is flight + successor's;
  // nothing reachable has a smaller k than k - 1 (brute force over each point's departures).
  std::vector<std::vector<int>> from(map.points().size());
  for (int id = 0; id < static_cast<int>(ts.size()); ++id) from[ts[id].from].push_back(id);
  for (int id = 0; id < static_cast<int>(ts.size()); id += 3) {
    int best_k = INT32_MAX;
    for (int next : from[ts[id].to]) {
      if (ts[next].k >= 0 && map.Reachable(id, next)) best_k = std::min(best_k, ts[next].k);
    }
    if (ts[id].k == 0) continue;
    if (ts[id].k < 0) {
      ASSERT_EQ(best_k, INT32_MAX) << id;
      continue;
    }
    ASSERT_EQ(best_k, ts[id].k - 1) << id;
    const int next = map.BestSuccessor(id);
    ASSERT_GE(next, 0);
    EXPECT_DOUBLE_EQ(ts[id].cost_to_go, ts[id].flight_time + ts[next].cost_to_go);
  }
}

TEST(Gravity, EveryPlanReintegratedByRk4) {
  const Map map = BuildOrDie(ThesisRoom(), GravityParams(0.5, 4));
  int feasible = 0, bounces = 0;
  for (const auto& [start, v] : RandomStarts(ThesisRoom(), 150, 4.0, 10.0, 11)) {
    const absl::StatusOr<Plan> plan = map.PlanFrom(start, v);
    ASSERT_TRUE(plan.ok()) << plan.status();
    if (!plan->feasible) continue;
    ++feasible;
    bounces += plan->contacts;
    const std::string error = testing::CheckPlanByOde(map, start, v, *plan);
    if (!error.empty()) {
      for (const Flight& f : plan->flights) {
        std::cerr << "flight from " << f.from.transpose() << " u " << f.launch_velocity.transpose()
                  << " T " << f.duration << " to " << f.to.transpose() << "\n";
      }
    }
    ASSERT_TRUE(error.empty()) << error << " from " << start.transpose() << " v " << v.transpose();
  }
  EXPECT_GT(feasible, 75);
  EXPECT_GT(bounces, feasible);
}

TEST(Gravity, SerializeRoundTripsAndBadBlobsAreErrors) {
  const Map map = BuildOrDie(ThesisRoom(), GravityParams(1.0, 3));
  const std::string blob = map.Serialize();
  absl::StatusOr<Map> back = Map::Deserialize(blob, ThesisRoom());
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->trajectories().size(), map.trajectories().size());
  for (size_t i = 0; i < map.trajectories().size(); ++i) {
    ASSERT_EQ(back->trajectories()[i].k, map.trajectories()[i].k);
    ASSERT_EQ(back->trajectories()[i].cost_to_go, map.trajectories()[i].cost_to_go);
  }
  EXPECT_EQ(back->Serialize(), blob);
  EXPECT_FALSE(Map::Deserialize(blob, LRoom()).ok());
  for (size_t cut = 0; cut < blob.size(); cut += 7) {
    EXPECT_FALSE(Map::Deserialize(blob.substr(0, cut), ThesisRoom()).ok()) << cut;
  }
  for (size_t at = 0; at < blob.size(); at += 3) {
    std::string bad = blob;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    EXPECT_FALSE(Map::Deserialize(bad, ThesisRoom()).ok()) << at;
  }
}

TEST(Gravity, BadParametersNameTheField) {
  auto message = [](MapParams p) { return std::string(Map::Check(ThesisRoom(), p).message()); };
  MapParams p = GravityParams(0.5, 4);
  EXPECT_TRUE(Map::Check(ThesisRoom(), p).ok());
  p.speed_min = NAN;
  EXPECT_NE(message(p).find("speed_min"), std::string::npos);
  p = GravityParams(0.5, 4);
  p.speed_max = 1.0;
  EXPECT_NE(message(p).find("speed_max"), std::string::npos);
  p = GravityParams(0.5, 4);
  p.speed_bins = -3;
  EXPECT_NE(message(p).find("speed_bins"), std::string::npos);
  p = GravityParams(0.5, 4);
  p.dv_max = -1.0;
  EXPECT_NE(message(p).find("dv_max"), std::string::npos);
  p = GravityParams(0.5, 4);
  p.gravity = Vec2(0.0, INFINITY);
  EXPECT_NE(message(p).find("gravity"), std::string::npos);
  p = GravityParams(0.001, 64);
  const absl::Status huge = Map::Check(ThesisRoom(), p);
  EXPECT_EQ(huge.code(), absl::StatusCode::kResourceExhausted) << huge;
  EXPECT_EQ(Map::Build(ThesisRoom(), p).status().code(), absl::StatusCode::kResourceExhausted);
  const Map map = BuildOrDie(ThesisRoom(), GravityParams(1.0, 2));
  EXPECT_FALSE(map.PlanFrom(Vec2(NAN, 1.0), Vec2(1.0, 0.0)).ok());
  EXPECT_FALSE(map.PlanFrom(Vec2(1.0, 1.0), Vec2(0.0, 0.0)).ok());
  EXPECT_FALSE(map.PlanFrom(Vec2(5.0, 2.5), Vec2(1.0, 0.0)).ok());  // inside the circle
  EXPECT_FALSE(map.PlanFrom(Vec2(1.0, 1.0), Vec2(1e300, 1e300)).ok());
}

TEST(Gravity, PlansFromManyThreadsAgree) {
  const Map map = BuildOrDie(ThesisRoom(), GravityParams(0.5, 4));
  const auto starts = RandomStarts(ThesisRoom(), 40, 4.0, 10.0, 5);
  std::vector<double> times(starts.size());
  for (size_t i = 0; i < starts.size(); ++i)
    times[i] = map.PlanFrom(starts[i].first, starts[i].second)->time;
  std::vector<std::thread> threads;
  std::atomic<int> mismatches{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (size_t i = 0; i < starts.size(); ++i) {
        if (map.PlanFrom(starts[i].first, starts[i].second)->time != times[i]) ++mismatches;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(mismatches.load(), 0);
}

}  // namespace
}  // namespace foothold::kstep_gravity
