// The public face of core/pim (recovery_map.h): a RecoveryMap built, checked, planned on from
// many threads, written and read back; bytes for another robot, or for the same robot since
// changed, are refused naming it; maps stored before the fingerprint (formats 1, 2) still load.
#include "core/pim/recovery_map.h"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/common/byte_io.h"
#include "core/pim/internal/recovery_map_data.h"
#include "tests/pim/test_data.h"

namespace foothold::pim {
namespace {

// The facade's parameters that make the same map as SharedWorld("flat", 0.3, ...).
RecoveryMapParams FlatParams() {
  RecoveryMapParams params;
  params.lattice_step = 0.3;
  params.threads = 2;
  return params;
}

class RecoveryMapTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const World& world = SharedWorld("flat", 0.3, SelectParams{}.per_sample);
    map_ = new RecoveryMap(internal::RecoveryMapData::Wrap(world.map, world.model, world.ground));
  }
  static void TearDownTestSuite() { delete map_; }
  static RecoveryMap* map_;
};
RecoveryMap* RecoveryMapTest::map_ = nullptr;

// The same map in format 2 (core/pim/README.md): no fingerprint after the stability margin.
std::string AsFormat2(const std::string& v3) {
  auto u32 = [&v3](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<std::uint8_t>(v3[at + i]);
    return static_cast<std::size_t>(v);
  };
  std::size_t at = 6;
  at += 4 + u32(at);        // robot
  at += 4 + u32(at);        // surface
  at += 4 + 8 * u32(at);    // build limits
  at += 8 + 8 + 1 + 8 + 8;  // lattice step, resolution, translation invariant, seed, margin
  std::string v2 = v3.substr(0, at) + v3.substr(at + 8, v3.size() - 8 - (at + 8));
  v2[5] = 2;
  ByteWriter checksum;
  checksum.U64(Fnv1a64(v2));
  return v2 + checksum.bytes();
}

RecoveryQuery Prone() {
  RecoveryQuery q;
  q.start = std::string("prone");
  return q;
}

TEST_F(RecoveryMapTest, BuildMakesTheBuildersMapWithTheRobotsFingerprint) {
  const World& world = SharedWorld("flat", 0.3, SelectParams{}.per_sample);
  absl::StatusOr<RecoveryMap> built = RecoveryMap::Build(world.model, world.ground, FlatParams());
  ASSERT_TRUE(built.ok()) << built.status();
  EXPECT_EQ(built->Serialize(), map_->Serialize());
  EXPECT_NE(built->info().model_fingerprint, 0u);
  EXPECT_EQ(built->info().robot, "skeleton5");
  EXPECT_EQ(built->num_vertices(), static_cast<int>(world.map.vertices().size()));
  EXPECT_EQ(built->num_edges(), static_cast<int>(world.map.edges().size()));
  int vertices = 0, edges = 0;
  for (const StateSummary& s : built->states()) {
    EXPECT_GT(s.vertices, 0);
    vertices += s.vertices;
    edges += s.edges;
  }
  EXPECT_EQ(vertices, built->num_vertices());
  EXPECT_EQ(edges, built->num_edges());
  EXPECT_EQ(built->memory_bytes(), world.map.memory_bytes() + 4096);
}

TEST_F(RecoveryMapTest, CheckRefusesWhatBuildWouldBeforeBuilding) {
  const World& world = SharedWorld("flat", 0.3, SelectParams{}.per_sample);
  EXPECT_TRUE(RecoveryMap::Check(world.model, world.ground, FlatParams()).ok());
  RecoveryMapParams bad = FlatParams();
  bad.lattice_step = -1.0;
  absl::Status s = RecoveryMap::Check(world.model, world.ground, bad);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
  EXPECT_NE(s.message().find("lattice"), absl::string_view::npos) << s;
  s = RecoveryMap::Check(world.model, world.ground, FlatParams(), /*max_bytes=*/1000);
  EXPECT_EQ(s.code(), absl::StatusCode::kResourceExhausted) << s;
  absl::StatusOr<RecoveryMap> refused = RecoveryMap::Build(world.model, world.ground, bad);
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument) << refused.status();
}

TEST_F(RecoveryMapTest, PlansFromManyThreadsAtOnceAsFromOne) {
  absl::StatusOr<RecoveryAnswer> one = map_->Plan(Prone());
  ASSERT_TRUE(one.ok()) << one.status();
  ASSERT_TRUE(one->plan.feasible) << one->plan.reason;
  const RecoveryMap copy = *map_;  // copies share the map
  std::vector<std::size_t> sizes(4, 0);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < sizes.size(); ++t) {
    threads.emplace_back([&, t] {
      absl::StatusOr<RecoveryAnswer> a = copy.Plan(Prone());
      if (a.ok() && a->plan.feasible) sizes[t] = a->plan.waypoints.size();
    });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t size : sizes) EXPECT_EQ(size, one->plan.waypoints.size());
}

TEST_F(RecoveryMapTest, ABadQueryNamesItsField) {
  RecoveryQuery q = Prone();
  q.torque_limits["tail"] = 1.0;
  absl::StatusOr<RecoveryAnswer> a = map_->Plan(q);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(IsQueryFieldError(a.status())) << a.status();
}

TEST_F(RecoveryMapTest, BytesRoundTripForTheSameRobot) {
  const std::string bytes = map_->Serialize();
  absl::StatusOr<RecoveryMap> back =
      RecoveryMap::Deserialize(bytes, map_->model(), map_->surface());
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->Serialize(), bytes);
  EXPECT_EQ(back->info().model_fingerprint, map_->info().model_fingerprint);
  absl::StatusOr<RecoveryAnswer> a = back->Plan(Prone());
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_TRUE(a->plan.feasible) << a->plan.reason;
}

TEST_F(RecoveryMapTest, BytesForAnotherRobotAreRefusedNamingIt) {
  const robot::RobotModel& model = map_->model();
  absl::StatusOr<robot::RobotModel> renamed = robot::MakeRobotModel(
      "other", model.links(), model.joints(), model.contacts(), model.default_friction());
  ASSERT_TRUE(renamed.ok()) << renamed.status();
  absl::StatusOr<RecoveryMap> back =
      RecoveryMap::Deserialize(map_->Serialize(), *renamed, map_->surface());
  EXPECT_EQ(back.status().code(), absl::StatusCode::kFailedPrecondition) << back.status();
  EXPECT_NE(back.status().message().find("built for robot 'skeleton5', not for robot 'other'"),
            absl::string_view::npos)
      << back.status();
}

TEST_F(RecoveryMapTest, BytesForARobotThatHasChangedSinceAreRefused) {
  // The same name, a knee that bends less: the map's poses are not this robot's.
  const robot::RobotModel& model = map_->model();
  std::vector<robot::Joint> joints = model.joints();
  joints[*model.FindJoint("knee")].upper = std::numbers::pi / 2;
  absl::StatusOr<robot::RobotModel> changed_or = robot::MakeRobotModel(
      model.name(), model.links(), joints, model.contacts(), model.default_friction());
  ASSERT_TRUE(changed_or.ok()) << changed_or.status();
  const robot::RobotModel& changed = *changed_or;
  absl::StatusOr<RecoveryMap> back =
      RecoveryMap::Deserialize(map_->Serialize(), changed, map_->surface());
  EXPECT_EQ(back.status().code(), absl::StatusCode::kFailedPrecondition) << back.status();
  EXPECT_NE(back.status().message().find("another model of robot 'skeleton5'"),
            absl::string_view::npos)
      << back.status();
  EXPECT_NE(back.status().message().find("build the map again"), absl::string_view::npos);
}

TEST_F(RecoveryMapTest, MapsStoredBeforeTheFingerprintStillLoadAndPlan) {
  const std::string old = AsFormat2(map_->Serialize());
  ASSERT_EQ(old[5], 2);
  absl::StatusOr<RecoveryMap> loaded =
      RecoveryMap::Deserialize(old, map_->model(), map_->surface());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->info().model_fingerprint, 0u);
  EXPECT_EQ(loaded->num_edges(), map_->num_edges());
  absl::StatusOr<RecoveryAnswer> a = loaded->Plan(Prone());
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_TRUE(a->plan.feasible) << a->plan.reason;
  // Written again it is format 3, still without the fingerprint it never had.
  const std::string again = loaded->Serialize();
  EXPECT_EQ(again[5], 3);
  EXPECT_EQ(again.size(), old.size() + 8);
  // An old map is still checked by name.
  absl::StatusOr<robot::RobotModel> renamed =
      robot::MakeRobotModel("other", map_->model().links(), map_->model().joints(),
                            map_->model().contacts(), map_->model().default_friction());
  ASSERT_TRUE(renamed.ok()) << renamed.status();
  EXPECT_EQ(RecoveryMap::Deserialize(old, *renamed, map_->surface()).status().code(),
            absl::StatusCode::kFailedPrecondition);
}

TEST_F(RecoveryMapTest, TheStoredSeedsOfEveryFormatLoad) {
  // tests/fuzz/corpus: a cut-down skeleton5 map stored before the stability margin (format 1),
  // before the fingerprint (format 2) and now (format 3: make_seeds.cc writes it again when the
  // robot changes, which this test would show).
  const std::pair<const char*, int> seeds[] = {
      {"skeleton5_small_v1", 1}, {"skeleton5_small_v2", 2}, {"skeleton5_small", 3}};
  for (const auto& [name, version] : seeds) {
    std::ifstream in(
        std::string(FOOTHOLD_DEPLOY_DIR) + "/../tests/fuzz/corpus/fuzz_recovery_blob/" + name,
        std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    ASSERT_GT(bytes.str().size(), 6u) << name;
    ASSERT_EQ(bytes.str()[5], version) << name;
    absl::StatusOr<RecoveryMap> old =
        RecoveryMap::Deserialize(bytes.str(), map_->model(), map_->surface());
    ASSERT_TRUE(old.ok()) << name << ": " << old.status();
    EXPECT_EQ(old->info().model_fingerprint, version >= 3 ? map_->info().model_fingerprint : 0u)
        << name;
    if (version == 1) {
      EXPECT_EQ(old->info().stability_margin, 0.0);
    }
    EXPECT_GT(old->num_vertices(), 0) << name;
  }
}

}  // namespace
}  // namespace foothold::pim
