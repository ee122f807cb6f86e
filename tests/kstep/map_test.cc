// The map against a brute-force reference, and the properties the thesis proves about it.
#include "core/kstep/map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/geometry/surface_json.h"
#include "core/kstep/angles.h"
#include "tests/kstep/naive_map.h"
#include "tests/kstep/plan_checker.h"
#include "tests/kstep/test_surfaces.h"

namespace foothold::kstep {
namespace {

using geometry::Vec2;
using testing::BuildNaiveMap;
using testing::BuildOrDie;

struct Instance {
  std::string name;
  const geometry::Surface* surface;
  MapParams params;
};

std::vector<Instance> SmallInstances() {
  std::vector<Instance> out;
  for (double ds : {1.0, 0.7, 0.5}) {
    out.push_back(
        {"thesis ds=" + std::to_string(ds), &testing::ThesisRoom(), testing::ThesisParams(ds)});
  }
  MapParams narrow = testing::ThesisParams(0.6);
  narrow.theta_max_rad = 4.0 * kPi / 180.0;  // overrides the room's 15 degrees
  out.push_back({"thesis theta=4deg", &testing::ThesisRoom(), narrow});
  for (double ds : {0.8, 0.45}) {
    MapParams params;
    params.ds = ds;
    params.goal = testing::LRoomGoal();
    out.push_back({"l-room ds=" + std::to_string(ds), &testing::LRoom(), params});
  }
  return out;
}

TEST(kstepBruteForce, TrajectorySetKAndCostMatchTheNaiveAlgorithm) {
  for (const Instance& instance : SmallInstances()) {
    SCOPED_TRACE(instance.name);
    const Map map = BuildOrDie(*instance.surface, instance.params);
    const testing::NaiveMap naive = BuildNaiveMap(*instance.surface, map);
    ASSERT_EQ(naive.num_near_ties, 0) << "reference and map may round differently";
    const auto& trajectories = map.trajectories();
    ASSERT_EQ(trajectories.size(), naive.trajectories.size());
    int reachable = 0;
    for (size_t e = 0; e < trajectories.size(); ++e) {
      const Trajectory& t = trajectories[e];
      ASSERT_EQ(t.from, naive.trajectories[e].first);
      ASSERT_EQ(t.to, naive.trajectories[e].second);
      ASSERT_EQ(t.k, naive.k[e]) << "trajectory " << t.from << " -> " << t.to;
      if (t.k == kUnreachable) continue;
      ++reachable;
      EXPECT_NEAR(t.cost_to_go, naive.cost[e], 1e-5 * (1.0 + naive.cost[e]));
    }
    EXPECT_EQ(map.num_unreachable(), static_cast<int>(trajectories.size()) - reachable);
    EXPECT_GT(reachable, 0);
    EXPECT_GE(map.k_max(), 2);  // a non-trivial instance
  }
}

TEST(kstepBruteForce, RandomRoomsMatchTheNaiveAlgorithm) {
  int trial = 0, deep = 0;
  for (const auto& [surface, params] : testing::RandomRooms(12, 2024)) {
    SCOPED_TRACE("random room " + std::to_string(trial++) + ": " +
                 geometry::SurfaceToJson(surface));
    const Map map = BuildOrDie(surface, params);
    deep += map.k_max() >= 3;
    const testing::NaiveMap naive = BuildNaiveMap(surface, map);
    ASSERT_EQ(naive.num_near_ties, 0);
    ASSERT_EQ(map.trajectories().size(), naive.trajectories.size());
    for (size_t e = 0; e < naive.k.size(); ++e) {
      const Trajectory& t = map.trajectories()[e];
      ASSERT_EQ(t.k, naive.k[e]) << "trajectory " << t.from << " -> " << t.to;
      if (t.k != kUnreachable) {
        EXPECT_NEAR(t.cost_to_go, naive.cost[e], 1e-5 * (1.0 + naive.cost[e]));
      }
    }
  }
  EXPECT_GE(deep, 6) << "most random rooms should need several contacts";
}

TEST(kstepBruteForce, EveryKIsTheFewestContactsOfAnEnumeratedPlan) {
  // Forward enumeration, independent of any backward pass: the set of trajectories reachable
  // from r with exactly d contacts, grown breadth-first until one enters the goal.
  const Instance instance = SmallInstances()[0];
  const Map map = BuildOrDie(*instance.surface, instance.params);
  const auto& points = map.points();
  const auto& trajectories = map.trajectories();
  const int size = static_cast<int>(trajectories.size());
  std::vector<std::vector<int>> leaving(points.size());
  for (int o = 0; o < size; ++o) leaving[trajectories[o].from].push_back(o);
  auto enters_goal = [&](int e) {
    return testing::NaiveDiscEntry(points[trajectories[e].from].position,
                                   points[trajectories[e].to].position, map.params().goal)
        .has_value();
  };
  const int depth_limit = map.k_max() + 2;
  for (int e = 0; e < size; e += 7) {
    std::vector<char> seen(size, 0);
    std::vector<int> frontier = {e};
    seen[e] = 1;
    int found = kUnreachable;
    for (int depth = 0; depth <= depth_limit && !frontier.empty(); ++depth) {
      bool hit = false;
      for (int f : frontier) hit = hit || enters_goal(f);
      if (hit) {
        found = depth;
        break;
      }
      std::vector<int> next;
      for (int f : frontier) {
        const Trajectory& in = trajectories[f];
        for (int o : leaving[in.to]) {
          const Trajectory& out = trajectories[o];
          const double deviation = testing::DeviationFromReflection(
              points[in.to].position - points[in.from].position, points[in.to].normal,
              points[out.to].position - points[out.from].position);
          if (deviation <= map.theta_at(in.to) && !seen[o]) {
            seen[o] = 1;
            next.push_back(o);
          }
        }
      }
      frontier.swap(next);
    }
    EXPECT_EQ(trajectories[e].k, found) << "trajectory " << e;
  }
}

TEST(kstepProperties, Proposition3AndCostToGoConsistency) {
  for (const Instance& instance : SmallInstances()) {
    SCOPED_TRACE(instance.name);
    const Map map = BuildOrDie(*instance.surface, instance.params);
    const auto& points = map.points();
    const auto& trajectories = map.trajectories();
    std::vector<std::vector<int>> leaving(points.size());
    for (size_t o = 0; o < trajectories.size(); ++o) {
      leaving[trajectories[o].from].push_back(static_cast<int>(o));
    }
    for (size_t e = 0; e < trajectories.size(); ++e) {
      const Trajectory& t = trajectories[e];
      const double length = (points[t.to].position - points[t.from].position).norm();
      if (t.k == kUnreachable) {
        EXPECT_EQ(map.BestSuccessor(static_cast<int>(e)), -1);
        continue;
      }
      if (t.k == 0) {
        EXPECT_LE(t.cost_to_go, length + 1e-5);
        EXPECT_EQ(map.BestSuccessor(static_cast<int>(e)), -1);
        continue;
      }
      // Some reachable successor has k - 1; none has less; the best one sets the cost.
      int with_k_minus_1 = 0;
      double best_cost = INFINITY;
      for (int o : leaving[t.to]) {
        const Trajectory& s = trajectories[o];
        const double deviation = testing::DeviationFromReflection(
            points[t.to].position - points[t.from].position, points[t.to].normal,
            points[s.to].position - points[s.from].position);
        if (deviation > map.theta_at(t.to) || s.k == kUnreachable) continue;
        EXPECT_GE(s.k, t.k - 1);
        if (s.k == t.k - 1) {
          ++with_k_minus_1;
          best_cost = std::min<double>(best_cost, s.cost_to_go);
        }
      }
      ASSERT_GT(with_k_minus_1, 0) << "Proposition 3 fails for trajectory " << e;
      EXPECT_NEAR(t.cost_to_go, length + best_cost, 1e-5 * (1.0 + t.cost_to_go));
      const int successor = map.BestSuccessor(static_cast<int>(e));
      ASSERT_GE(successor, 0);
      EXPECT_EQ(trajectories[successor].from, t.to);
      EXPECT_EQ(trajectories[successor].k, t.k - 1);
      EXPECT_NEAR(trajectories[successor].cost_to_go, best_cost, 1e-5 * (1.0 + best_cost));
    }
  }
}

TEST(kstepProperties, TrajectoriesAreFreeDistinctAndSorted) {
  const Map map = BuildOrDie(testing::ThesisRoom(), testing::ThesisParams(0.5));
  const auto& trajectories = map.trajectories();
  for (size_t e = 0; e < trajectories.size(); ++e) {
    const Trajectory& t = trajectories[e];
    EXPECT_NE(t.from, t.to);
    if (e > 0) {
      const Trajectory& prev = trajectories[e - 1];
      EXPECT_TRUE(prev.from < t.from || (prev.from == t.from && prev.to < t.to));
    }
  }
  // No trajectory slides along a wall: points on the same straight edge never pair up.
  const auto& points = map.points();
  for (const Trajectory& t : trajectories) {
    const Vec2 a = points[t.from].position, b = points[t.to].position;
    const bool same_bottom_edge = a.y() == 0.0 && b.y() == 0.0;
    EXPECT_FALSE(same_bottom_edge) << a.transpose() << " -> " << b.transpose();
  }
}

TEST(kstepProperties, PerLoopThetaIsUsedUnlessOverridden) {
  MapParams params;
  params.ds = 0.8;
  params.goal = testing::LRoomGoal();
  const Map map = BuildOrDie(testing::LRoom(), params);
  for (size_t i = 0; i < map.points().size(); ++i) {
    const double expected = map.points()[i].loop == 0 ? 20.0 : 35.0;
    EXPECT_NEAR(map.theta_at(static_cast<int>(i)), expected * kPi / 180.0, 1e-15);
  }
  params.theta_max_rad = 0.1;
  const Map overridden = BuildOrDie(testing::LRoom(), params);
  for (size_t i = 0; i < overridden.points().size(); ++i) {
    EXPECT_EQ(overridden.theta_at(static_cast<int>(i)), 0.1);
  }
}

TEST(kstepProperties, ThetaZeroLeavesMostTrajectoriesUnreachable) {
  MapParams params = testing::ThesisParams(0.5);
  params.theta_max_rad = 0.0;
  const Map map = BuildOrDie(testing::ThesisRoom(), params);
  int unreachable = 0;
  for (const Trajectory& t : map.trajectories()) unreachable += t.k == kUnreachable;
  EXPECT_EQ(map.num_unreachable(), unreachable);
  EXPECT_GT(map.num_unreachable(), static_cast<int>(map.trajectories().size()) / 2);
}

}  // namespace
}  // namespace foothold::kstep
