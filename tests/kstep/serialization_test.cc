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

// Re-seals edited bytes with a fresh checksum (FNV-1a 64 over all but the last 8 bytes), so
// the structural checks behind the checksum get exercised.
std::string Reseal(std::string bytes) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (size_t i = 0; i + 8 < bytes.size(); ++i) {
    hash ^= static_cast<uint8_t>(bytes[i]);
    hash *= 0x100000001b3ull;
  }
  for (int b = 0; b < 8; ++b) bytes[bytes.size() - 8 + b] = static_cast<char>(hash >> (8 * b));
  return bytes;
}

void PutU32(std::string& bytes, size_t at, uint32_t v) {
  for (int b = 0; b < 4; ++b) bytes[at + b] = static_cast<char>(v >> (8 * b));
}

TEST(kstepSerialize, ResealedCorruptionIsStillRejected) {
  const Map map = BuildOrDie(testing::ThesisRoom(), testing::ThesisParams(1.0));
  const std::string bytes = map.Serialize();
  ASSERT_TRUE(Map::Deserialize(Reseal(bytes), testing::ThesisRoom()).ok());
  // Offsets: magic 8, version 4, ds 8, theta flag 1 + 8, goal 24, loops 4, 2 counts x 8,
  // N 4, 40 points x 16, free-pair count 8, word count 8, words.
  const size_t version_at = 8, theta_flag_at = 20, ds_at = 12, loops_at = 53;
  const size_t words_count_at = loops_at + 4 + 16 + 4 + 40 * 16 + 8;
  struct Case {
    std::string name;
    std::string bytes;
    absl::StatusCode code;
  };
  std::vector<Case> cases;
  {
    std::string b = bytes;
    PutU32(b, version_at, 2);
    cases.push_back({"version", Reseal(b), absl::StatusCode::kInvalidArgument});
  }
  {
    std::string b = bytes;
    b[theta_flag_at] = 2;
    cases.push_back({"theta flag", Reseal(b), absl::StatusCode::kDataLoss});
  }
  {
    std::string b = bytes;
    b[ds_at + 7] = static_cast<char>(0xff);  // ds becomes NaN
    cases.push_back({"ds", Reseal(b), absl::StatusCode::kInvalidArgument});
  }
  {
    std::string b = bytes;
    PutU32(b, loops_at, 3);
    cases.push_back({"loop count", Reseal(b), absl::StatusCode::kInvalidArgument});
  }
  {
    std::string b = bytes;
    b[words_count_at] = static_cast<char>(b[words_count_at] + 1);
    cases.push_back({"word count", Reseal(b), absl::StatusCode::kDataLoss});
  }
  {
    std::string b = bytes;
    b[b.size() - 9] = static_cast<char>(0x80);  // a padding bit past the last pair
    cases.push_back({"padding", Reseal(b), absl::StatusCode::kDataLoss});
  }
  {
    std::string b = bytes;
    b[words_count_at + 8] = static_cast<char>(b[words_count_at + 8] ^ 1);  // one pair flipped
    cases.push_back({"pair count", Reseal(b), absl::StatusCode::kDataLoss});
  }
  for (const Case& c : cases) {
    const absl::StatusOr<Map> loaded = Map::Deserialize(c.bytes, testing::ThesisRoom());
    ASSERT_FALSE(loaded.ok()) << c.name;
    EXPECT_EQ(loaded.status().code(), c.code) << c.name << ": " << loaded.status();
  }
}

TEST(kstepSerialize, RandomResealedMutationsNeverCrash) {
  const Map map = BuildOrDie(testing::ThesisRoom(), testing::ThesisParams(1.0));
  const std::string bytes = map.Serialize();
  std::mt19937 rng(99);
  std::uniform_int_distribution<size_t> where(0, bytes.size() - 9);
  std::uniform_int_distribution<int> value(0, 255), count(1, 4);
  int loaded = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::string b = bytes;
    for (int m = count(rng); m > 0; --m) b[where(rng)] = static_cast<char>(value(rng));
    if (trial % 10 == 0) b.resize(where(rng) + 8);  // truncated, then resealed
    const absl::StatusOr<Map> result = Map::Deserialize(Reseal(b), testing::ThesisRoom());
    if (!result.ok()) continue;
    // Whatever loads is a consistent map (k is recomputed): its plans still pass basic sanity.
    ++loaded;
    const absl::StatusOr<Plan> plan = result->PlanFrom(Vec2(2, 1), Vec2(1, 0.2));
    ASSERT_TRUE(plan.ok()) << plan.status();
  }
  EXPECT_LT(loaded, 2000);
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
