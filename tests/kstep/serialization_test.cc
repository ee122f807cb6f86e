#include <gtest/gtest.h>

#include <random>

#include "core/kstep/angles.h"
#include "core/kstep/map.h"
#include "tests/kstep/test_surfaces.h"

namespace foothold::kstep {
namespace {

using geometry::Vec2;
using testing::BuildOrDie;

void ExpectSameMap(const Map& a, const Map& b) {
  ASSERT_EQ(a.trajectories().size(), b.trajectories().size());
  for (size_t e = 0; e < a.trajectories().size(); ++e) {
    const Trajectory& x = a.trajectories()[e];
    const Trajectory& y = b.trajectories()[e];
    ASSERT_EQ(x.from, y.from);
    ASSERT_EQ(x.to, y.to);
    ASSERT_EQ(x.k, y.k);
    ASSERT_EQ(x.cost_to_go, y.cost_to_go);
  }
  EXPECT_EQ(a.k_max(), b.k_max());
  EXPECT_EQ(a.num_unreachable(), b.num_unreachable());
  EXPECT_EQ(a.params().ds, b.params().ds);
  EXPECT_EQ(a.params().theta_max_rad, b.params().theta_max_rad);
  EXPECT_EQ(a.params().goal.center, b.params().goal.center);
  EXPECT_EQ(a.params().goal.radius, b.params().goal.radius);
}

TEST(kstepSerialize, RoundTripGivesTheSameMapPlansAndBytes) {
  MapParams params = testing::ThesisParams(0.25);
  params.theta_max_rad = 0.3;
  const Map map = BuildOrDie(testing::ThesisRoom(), params);
  const std::string bytes = map.Serialize();
  const absl::StatusOr<Map> loaded = Map::Deserialize(bytes, testing::ThesisRoom());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  ExpectSameMap(map, *loaded);
  EXPECT_EQ(loaded->Serialize(), bytes);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(0.1, 9.9), y(0.1, 4.9), a(-kPi, kPi);
  for (int q = 0; q < 100; ++q) {
    const Vec2 start(x(rng), y(rng));
    const double angle = a(rng);
    const Vec2 direction(std::cos(angle), std::sin(angle));
    const absl::StatusOr<Plan> p1 = map.PlanFrom(start, direction);
    const absl::StatusOr<Plan> p2 = loaded->PlanFrom(start, direction);
    ASSERT_EQ(p1.ok(), p2.ok());
    if (!p1.ok()) continue;
    EXPECT_EQ(p1->points, p2->points);
    EXPECT_EQ(p1->reason, p2->reason);
  }
}

TEST(kstepSerialize, IsCompact) {
  const Map map = BuildOrDie(testing::ThesisRoom(), testing::ThesisParams(0.25));
  const size_t n = map.points().size();
  // Header, 16 bytes per point, one bit per unordered pair.
  EXPECT_LT(map.Serialize().size(), 200 + 16 * n + n * (n - 1) / 16 + 16);
}

TEST(kstepSerialize, BuildsAreDeterministic) {
  MapParams params;
  params.ds = 0.3;
  params.goal = testing::LRoomGoal();
  const Map a = BuildOrDie(testing::LRoom(), params);
  const Map b = BuildOrDie(testing::LRoom(), params);
  ExpectSameMap(a, b);
  EXPECT_EQ(a.Serialize(), b.Serialize());
}

TEST(kstepSerialize, EveryTruncationIsRejected) {
  const Map map = BuildOrDie(testing::ThesisRoom(), testing::ThesisParams(1.0));
  const std::string bytes = map.Serialize();
  for (size_t length = 0; length < bytes.size(); ++length) {
    const absl::StatusOr<Map> loaded =
        Map::Deserialize(std::string_view(bytes).substr(0, length), testing::ThesisRoom());
    ASSERT_FALSE(loaded.ok()) << "length " << length;
    EXPECT_TRUE(loaded.status().code() == absl::StatusCode::kDataLoss ||
                loaded.status().code() == absl::StatusCode::kInvalidArgument)
        << loaded.status();
  }
}

TEST(kstepSerialize, EveryFlippedByteIsRejected) {
  const Map map = BuildOrDie(testing::ThesisRoom(), testing::ThesisParams(1.0));
  const std::string bytes = map.Serialize();
  for (size_t at = 0; at < bytes.size(); ++at) {
    std::string corrupt = bytes;
    corrupt[at] = static_cast<char>(corrupt[at] ^ 0x5a);
    const absl::StatusOr<Map> loaded = Map::Deserialize(corrupt, testing::ThesisRoom());
    ASSERT_FALSE(loaded.ok()) << "byte " << at;
  }
  std::string extended = bytes + "x";
  EXPECT_FALSE(Map::Deserialize(extended, testing::ThesisRoom()).ok());
  EXPECT_EQ(Map::Deserialize("hello", testing::ThesisRoom()).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(kstepSerialize, AnotherSurfaceIsRejected) {
  const Map map = BuildOrDie(testing::ThesisRoom(), testing::ThesisParams(0.5));
  const geometry::Surface moved = testing::ParseOrDie(R"({
    "name": "thesis-room-moved", "friction": 0.6, "theta_max_deg": 15,
    "loops": [{"polygon": [[0,0],[10,0],[10,5],[0,5]], "free": "inside"},
              {"circle": {"center": [5,2.6], "radius": 1.5}, "free": "outside"}]})");
  const absl::StatusOr<Map> loaded = Map::Deserialize(map.Serialize(), moved);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(loaded.status().message().find("another surface"), std::string::npos)
      << loaded.status();
  const absl::StatusOr<Map> other = Map::Deserialize(map.Serialize(), testing::LRoom());
  EXPECT_FALSE(other.ok());
}

}  // namespace
}  // namespace foothold::kstep
