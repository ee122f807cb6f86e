// Queries: every plan goes through the independent checker, and is compared with a
// brute-force continuation search.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>
#include <thread>

#include "core/kstep/angles.h"
#include "core/kstep/map.h"
#include "tests/kstep/naive_map.h"
#include "tests/kstep/plan_checker.h"
#include "tests/kstep/test_surfaces.h"

namespace foothold::kstep {
namespace {

using geometry::Vec2;
using testing::BuildOrDie;
using testing::CheckPlan;

struct Query {
  Vec2 start;
  Vec2 direction;
};

std::vector<Query> RandomQueries(const geometry::Surface& surface, Vec2 lo, Vec2 hi, int count,
                                 uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(lo.x(), hi.x()), y(lo.y(), hi.y()), angle(-kPi, kPi);
  std::vector<Query> out;
  while (static_cast<int>(out.size()) < count) {
    const Vec2 start(x(rng), y(rng));
    if (!surface.InFreeSpace(start, 1e-6)) continue;
    const double a = angle(rng);
    out.push_back({start, Vec2(std::cos(a), std::sin(a))});
  }
  return out;
}

// Best (contacts, length) over continuations straight into the goal (a dense fan) and through
// discretised points, searched by brute force with a conservative angle test (so its options
// are a subset of the map's, up to the fan's resolution).
std::pair<int, double> BruteForceBest(const Map& map, const Query& query) {
  const geometry::Surface& surface = map.surface();
  const auto& points = map.points();
  const auto& trajectories = map.trajectories();
  const auto hit = surface.RayCast(query.start, query.direction);
  std::pair<int, double> best = {1 << 30, INFINITY};
  if (!hit) return best;
  const Vec2 p = hit->point.position;
  const double prefix = (p - query.start).norm();
  const double theta_p = map.params().theta_max_rad ? *map.params().theta_max_rad
                                                    : surface.theta_max_rad(hit->point.loop);
  // Straight into the goal: a dense fan of directions across the cone.
  const Vec2 in = (p - query.start).normalized();
  const Vec2 mirror = in - 2.0 * in.dot(hit->point.normal) * hit->point.normal;
  const double mirror_angle = std::atan2(mirror.y(), mirror.x());
  constexpr int kFan = 4000;
  for (int f = 0; f <= kFan; ++f) {
    const double angle = mirror_angle + theta_p * (2.0 * f / kFan - 1.0) * (1 - 1e-9);
    const Vec2 direction(std::cos(angle), std::sin(angle));
    const Vec2 far = p + 100.0 * direction;
    const auto entry = testing::NaiveDiscEntry(p, far, map.params().goal);
    if (!entry || !surface.SegmentInFreeSpace(p, p + *entry * direction)) continue;
    best = std::min(best, std::make_pair(1, prefix + *entry));
  }
  for (size_t j = 0; j < points.size(); ++j) {
    const Vec2 xj = points[j].position;
    if ((xj - p).norm() < 1e-9) continue;
    if (testing::DeviationFromReflection(p - query.start, hit->point.normal, xj - p) >
        theta_p - 1e-9) {
      continue;
    }
    if (!surface.SegmentInFreeSpace(p, xj)) continue;
    if (auto entry = testing::NaiveDiscEntry(p, xj, map.params().goal)) {
      best = std::min(best, std::make_pair(1, prefix + *entry));
      continue;
    }
    for (const Trajectory& t : trajectories) {
      if (t.from != static_cast<int>(j) || t.k == kUnreachable) continue;
      if (testing::DeviationFromReflection(xj - p, points[j].normal, points[t.to].position - xj) >
          map.theta_at(static_cast<int>(j)) - 1e-9) {
        continue;
      }
      best = std::min(best, std::make_pair(2 + t.k, prefix + (xj - p).norm() + t.cost_to_go));
    }
  }
  return best;
}

TEST(kstepPlan, RandomQueriesInTheThesisRoomPassTheCheckerAndAreMinimal) {
  const MapParams params = testing::ThesisParams(0.5);
  const Map map = BuildOrDie(testing::ThesisRoom(), params);
  int feasible = 0;
  for (const Query& q : RandomQueries(map.surface(), {0, 0}, {10, 5}, 300, 7)) {
    const absl::StatusOr<Plan> plan = map.PlanFrom(q.start, q.direction);
    ASSERT_TRUE(plan.ok()) << plan.status();
    if (!plan->feasible) {
      EXPECT_FALSE(plan->reason.empty());
      EXPECT_EQ(BruteForceBest(map, q).first, 1 << 30) << "brute force found a plan";
      continue;
    }
    ++feasible;
    EXPECT_TRUE(CheckPlan(map.surface(), params, q.start, q.direction, *plan));
    if (plan->contacts == 0) continue;
    const auto [contacts, length] = BruteForceBest(map, q);
    EXPECT_LE(plan->contacts, contacts);
    if (plan->contacts == contacts) {
      EXPECT_LE(plan->length, length + 1e-5 * (1.0 + length));
    }
  }
  EXPECT_GT(feasible, 250);
}

TEST(kstepPlan, RandomQueriesAtFineResolutionPassTheChecker) {
  const MapParams params = testing::ThesisParams(0.1);
  const Map map = BuildOrDie(testing::ThesisRoom(), params);
  int feasible = 0;
  for (const Query& q : RandomQueries(map.surface(), {0, 0}, {10, 5}, 2000, 11)) {
    const absl::StatusOr<Plan> plan = map.PlanFrom(q.start, q.direction);
    ASSERT_TRUE(plan.ok()) << plan.status();
    if (!plan->feasible) continue;
    ++feasible;
    ASSERT_TRUE(CheckPlan(map.surface(), params, q.start, q.direction, *plan));
  }
  EXPECT_GT(feasible, 1900);
}

TEST(kstepPlan, LRoomQueriesPassTheCheckerAndAreMinimal) {
  MapParams params;
  params.ds = 0.4;
  params.goal = testing::LRoomGoal();
  const Map map = BuildOrDie(testing::LRoom(), params);
  int feasible = 0;
  for (const Query& q : RandomQueries(map.surface(), {0, 0}, {8, 6}, 200, 3)) {
    const absl::StatusOr<Plan> plan = map.PlanFrom(q.start, q.direction);
    ASSERT_TRUE(plan.ok()) << plan.status();
    if (!plan->feasible) continue;
    ++feasible;
    EXPECT_TRUE(CheckPlan(map.surface(), params, q.start, q.direction, *plan));
    if (plan->contacts == 0) continue;
    const auto [contacts, length] = BruteForceBest(map, q);
    EXPECT_LE(plan->contacts, contacts);
    if (plan->contacts == contacts) {
      EXPECT_LE(plan->length, length + 1e-5 * (1.0 + length));
    }
  }
  EXPECT_GT(feasible, 150);
}

TEST(kstepPlan, RandomRoomQueriesPassTheCheckerAndAreMinimal) {
  int feasible = 0, total = 0;
  for (const auto& [surface, params] : testing::RandomRooms(8, 77)) {
    const Map map = BuildOrDie(surface, params);
    for (const Query& q : RandomQueries(surface, {-5, -5}, {5, 5}, 60, 13)) {
      ++total;
      const absl::StatusOr<Plan> plan = map.PlanFrom(q.start, q.direction);
      ASSERT_TRUE(plan.ok()) << plan.status();
      const auto [contacts, length] = BruteForceBest(map, q);
      if (!plan->feasible) {
        EXPECT_EQ(contacts, 1 << 30) << "brute force found a plan the query missed";
        continue;
      }
      ++feasible;
      EXPECT_TRUE(CheckPlan(surface, params, q.start, q.direction, *plan));
      if (plan->contacts == 0) continue;
      EXPECT_LE(plan->contacts, contacts);
      if (plan->contacts == contacts) {
        EXPECT_LE(plan->length, length + 1e-5 * (1.0 + length));
      }
    }
  }
  EXPECT_GT(feasible, total / 2);
}

TEST(kstepPlan, StartRayIntoTheGoalIsAZeroContactPlan) {
  const MapParams params = testing::ThesisParams(0.5);
  const Map map = BuildOrDie(testing::ThesisRoom(), params);
  const Vec2 start(8.5, 4.0);
  const Vec2 direction(0.0, -1.0);
  const absl::StatusOr<Plan> plan = map.PlanFrom(start, direction);
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_TRUE(CheckPlan(map.surface(), params, start, direction, *plan));
  EXPECT_EQ(plan->contacts, 0);
  ASSERT_EQ(plan->points.size(), 2u);
  EXPECT_NEAR(plan->points[1].y(), 1.4, 1e-12);
  EXPECT_NEAR(plan->length, 2.6, 1e-12);

  // Already inside the goal.
  const absl::StatusOr<Plan> inside = map.PlanFrom(Vec2(8.6, 1.1), Vec2(1, 0));
  ASSERT_TRUE(inside.ok());
  EXPECT_TRUE(CheckPlan(map.surface(), params, Vec2(8.6, 1.1), Vec2(1, 0), *inside));
  EXPECT_EQ(inside->contacts, 0);
  EXPECT_EQ(inside->length, 0.0);
}

TEST(kstepPlan, OneBounceStraightIntoTheGoal) {
  // Fly down onto the floor at x = 7.5 towards the goal at (8.5, 1): the reflection heads up
  // and right, and the cone reaches the disc directly.
  const MapParams params = testing::ThesisParams(0.5);
  const Map map = BuildOrDie(testing::ThesisRoom(), params);
  const Vec2 start(6.9, 1.2);
  const Vec2 direction = Vec2(0.6, -1.2);
  const absl::StatusOr<Plan> plan = map.PlanFrom(start, direction);
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(CheckPlan(map.surface(), params, start, direction, *plan));
  EXPECT_EQ(plan->contacts, 1);
}

TEST(kstepPlan, InfeasibleWhenThetaIsTiny) {
  MapParams params = testing::ThesisParams(0.5);
  params.theta_max_rad = 1e-4;
  params.goal.radius = 0.1;
  const Map map = BuildOrDie(testing::ThesisRoom(), params);
  int infeasible = 0;
  for (const Query& q : RandomQueries(map.surface(), {0, 0}, {10, 5}, 100, 5)) {
    const absl::StatusOr<Plan> plan = map.PlanFrom(q.start, q.direction);
    ASSERT_TRUE(plan.ok());
    if (plan->feasible) {
      EXPECT_TRUE(CheckPlan(map.surface(), params, q.start, q.direction, *plan));
      continue;
    }
    ++infeasible;
    EXPECT_NE(plan->reason.find("first contact"), std::string::npos) << plan->reason;
    EXPECT_NE(plan->reason.find("theta_max"), std::string::npos) << plan->reason;
    EXPECT_TRUE(plan->points.empty());
  }
  EXPECT_GT(infeasible, 50);
}

TEST(kstepPlan, InfeasibleWhenTheStartRayEscapes) {
  // Free space outside a lone obstacle is unbounded: a ray can miss everything.
  const geometry::Surface surface = testing::ParseOrDie(R"({
    "name": "pillar", "theta_max_deg": 15, "friction": 0.5,
    "loops": [{"circle": {"center": [0,0], "radius": 1}, "free": "outside"}]})");
  MapParams params;
  params.ds = 0.5;
  params.goal = Goal{Vec2(3, 0), 0.5};
  const Map map = BuildOrDie(surface, params);
  const absl::StatusOr<Plan> plan = map.PlanFrom(Vec2(0, 2), Vec2(0, 1));
  ASSERT_TRUE(plan.ok());
  EXPECT_FALSE(plan->feasible);
  EXPECT_NE(plan->reason.find("never meets"), std::string::npos) << plan->reason;
  // Bouncing off (1, 0) with the reflection 20 degrees below the goal direction: the cone
  // (+-15 degrees) reaches the disc (+-14.5 degrees seen from there).
  const Vec2 start(1.94, 0.342), direction(-0.94, -0.342);
  const absl::StatusOr<Plan> bounce = map.PlanFrom(start, direction);
  ASSERT_TRUE(bounce.ok());
  EXPECT_TRUE(CheckPlan(surface, params, start, direction, *bounce));
  EXPECT_EQ(bounce->contacts, 1);
}

TEST(kstepPlan, BadInputsAreInvalidArgumentNamingTheField) {
  const Map map = BuildOrDie(testing::ThesisRoom(), testing::ThesisParams(1.0));
  struct Case {
    Vec2 start, direction;
    std::string field;
  };
  const double nan = std::nan("");
  const std::vector<Case> cases = {
      {{nan, 1}, {1, 0}, "start"},
      {{1, INFINITY}, {1, 0}, "start"},
      {{5, 2.5}, {1, 0}, "start"},  // inside the obstacle
      {{5, 1.0}, {1, 0}, "start"},  // on the circle
      {{0, 2}, {1, 0}, "start"},    // on the wall
      {{-1, 2}, {1, 0}, "start"},   // outside the room
      {{1, 1}, {0, 0}, "direction"},
      {{1, 1}, {nan, 1}, "direction"},
      {{1, 1}, {INFINITY, 0}, "direction"},
  };
  for (const Case& c : cases) {
    const absl::StatusOr<Plan> plan = map.PlanFrom(c.start, c.direction);
    ASSERT_FALSE(plan.ok()) << c.start.transpose() << " " << c.direction.transpose();
    EXPECT_EQ(plan.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(plan.status().message().find(c.field), std::string::npos) << plan.status();
  }
}

TEST(kstepPlan, DirectionLengthDoesNotMatter) {
  const MapParams params = testing::ThesisParams(0.5);
  const Map map = BuildOrDie(testing::ThesisRoom(), params);
  const Vec2 start(1.3, 3.7);
  const Plan unit = *map.PlanFrom(start, Vec2(0.6, -0.8));
  ASSERT_TRUE(CheckPlan(map.surface(), params, start, Vec2(0.6, -0.8), unit));
  for (double scale : {1e-300, 1e-5, 7.0, 1e300}) {
    const absl::StatusOr<Plan> plan = map.PlanFrom(start, scale * Vec2(0.6, -0.8));
    ASSERT_TRUE(plan.ok()) << scale << ": " << plan.status();
    EXPECT_EQ(plan->contacts, unit.contacts) << scale;
    EXPECT_NEAR(plan->length, unit.length, 1e-9) << scale;
  }
}

TEST(kstepPlan, ContactExactlyOnADiscretisedPoint) {
  // Aim at the floor point (3, 0), which is discretised at ds = 0.5.
  const MapParams params = testing::ThesisParams(0.5);
  const Map map = BuildOrDie(testing::ThesisRoom(), params);
  const Vec2 start(2.0, 1.0);
  const Vec2 direction(1.0, -1.0);
  const absl::StatusOr<Plan> plan = map.PlanFrom(start, direction);
  ASSERT_TRUE(plan.ok());
  ASSERT_TRUE(CheckPlan(map.surface(), params, start, direction, *plan));
  EXPECT_NEAR((plan->points[1] - Vec2(3, 0)).norm(), 0.0, 1e-12);
  // Continuing on the map from (3, 0) directly is at least as good as via another point.
  const auto [contacts, length] = BruteForceBest(map, {start, direction});
  EXPECT_LE(plan->contacts, contacts);
}

TEST(kstepPlan, ConcurrentQueriesAgree) {
  const Map map = BuildOrDie(testing::ThesisRoom(), testing::ThesisParams(0.25));
  const std::vector<Query> queries = RandomQueries(map.surface(), {0, 0}, {10, 5}, 200, 9);
  std::vector<Plan> expected;
  for (const Query& q : queries) expected.push_back(*map.PlanFrom(q.start, q.direction));
  std::vector<std::thread> threads;
  std::atomic<int> mismatches{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (size_t i = 0; i < queries.size(); ++i) {
        const Plan plan = *map.PlanFrom(queries[i].start, queries[i].direction);
        if (plan.points != expected[i].points) ++mismatches;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(mismatches.load(), 0);
}

}  // namespace
}  // namespace foothold::kstep
