// Versions of a recovery map in the server (issue 13): MapManager::PublishVersion stores a grown
// map as the next version, serves it at once and after a restart, and refuses a growth from a
// version that is no longer the newest; MapGrowth's rules (read-only, the vertex bound) answer
// with their reasons. A real SQLite file and a real flat map; the growth itself is core's
// (tests/pim/grow_test.cc).
#include "server/map_growth.h"

#include <chrono>
#include <thread>

#include "core/pim/internal/grower.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/recovery_map_data.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "server/map_manager.h"
#include "server/recovery_kind.h"
#include "server/robots.h"
#include "storage/sha256.h"
#include "testing/process.h"
#include "testing/recovery_requests.h"
#include "tools/recovery/perturbed_starts.h"

namespace foothold::server {
namespace {

using ::testing::HasSubstr;

class MapGrowthTest : public ::testing::Test {
 protected:
  MapGrowthTest() : dir_("map-growth"), db_(dir_.File("foothold.db")) {}

  void SetUp() override {
    store_ = Open();
    ASSERT_TRUE(RegisterDefaults(*store_, FOOTHOLD_DEPLOY_DIR).ok());
    maps_ = std::make_unique<MapManager>(*store_, MapManagerOptions{});
    ASSERT_TRUE(maps_->Init().ok());
    ASSERT_TRUE(maps_->StartBuild(testing::RecoveryBuild("getup", 0.3)).ok());
    for (int i = 0; i < 1200; ++i) {
      absl::StatusOr<v1::MapRecord> r = maps_->Get("getup");
      ASSERT_TRUE(r.ok()) << r.status();
      if (r->state() == v1::MAP_STATE_READY) return;
      ASSERT_NE(r->state(), v1::MAP_STATE_FAILED) << r->error();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    FAIL() << "the flat map did not build in 2 minutes";
  }

  std::unique_ptr<storage::Store> Open() {
    absl::StatusOr<std::unique_ptr<storage::Store>> store = storage::Store::Open(db_);
    EXPECT_TRUE(store.ok()) << store.status();
    return *std::move(store);
  }

  // An off-lattice prone start (it plans on the map as built) and the map grown around it by
  // the core's grower: a real grown map to store.
  static Eigen::VectorXd OffLatticeStart(const pim::RecoveryMap& map) {
    const Eigen::VectorXd prone = *pim::NamedPose(map.model(), map.surface(), "prone");
    return pim::PerturbedProneStarts(map.model(), map.surface(), prone, 3, 11).back();
  }
  static pim::RecoveryMap GrownAround(const pim::RecoveryMap& map, const Eigen::VectorXd& start) {
    const pim::PoseChecker poses(map.model(), map.surface(), map.info().build_limits,
                                 map.info().stability_margin);
    absl::StatusOr<pim::Growth> g =
        pim::GrowAround(pim::internal::RecoveryMapData::RoadmapOf(map), map.model(), map.surface(),
                        start, poses.Touching(start), {}, {});
    EXPECT_TRUE(g.ok()) << g.status();
    EXPECT_GT(g->vertices_added, 0);
    return pim::internal::RecoveryMapData::Wrap(std::move(g->map), map.model(), map.surface());
  }

  testing::TempDir dir_;
  std::string db_;
  std::unique_ptr<storage::Store> store_;
  std::unique_ptr<MapManager> maps_;
};

TEST_F(MapGrowthTest, AGrownVersionIsStoredServedAndKeptAcrossARestart) {
  absl::StatusOr<std::shared_ptr<const LoadedMap>> v1 = maps_->Acquire("getup");
  ASSERT_TRUE(v1.ok()) << v1.status();
  EXPECT_EQ((*v1)->version, 1);
  const pim::RecoveryMap& built = std::get<RecoveryMap>((*v1)->map);
  const pim::RecoveryMap grown = GrownAround(built, OffLatticeStart(built));
  const int added = grown.num_vertices() - built.num_vertices();
  const storage::RecoverySpec spec = std::get<storage::RecoverySpec>(maps_->Row((*v1)->id)->spec);
  absl::StatusOr<BuiltMap> stored = recovery_kind::Grown(grown, spec, 0);
  ASSERT_TRUE(stored.ok()) << stored.status();
  const std::string blob = stored->blob;
  absl::StatusOr<std::shared_ptr<const LoadedMap>> v2 =
      maps_->PublishVersion(**v1, *std::move(stored), "grown for a test", added, 1);
  ASSERT_TRUE(v2.ok()) << v2.status();
  EXPECT_EQ((*v2)->version, 2);

  // Served at once; a plan holding version 1 still has it.
  absl::StatusOr<std::shared_ptr<const LoadedMap>> now = maps_->Acquire("getup");
  ASSERT_TRUE(now.ok());
  EXPECT_EQ((*now)->version, 2);
  EXPECT_EQ(std::get<RecoveryMap>((*now)->map).num_vertices(), grown.num_vertices());
  EXPECT_EQ(built.num_vertices() + added, grown.num_vertices());
  // The record and its history.
  absl::StatusOr<v1::MapRecord> record = maps_->Get("getup");
  ASSERT_TRUE(record.ok());
  EXPECT_EQ(record->version(), 2);
  ASSERT_EQ(record->versions_size(), 2);
  EXPECT_EQ(record->versions(0).origin(), "built");
  EXPECT_EQ(record->versions(1).origin(), "grown");
  EXPECT_EQ(record->versions(1).note(), "grown for a test");
  EXPECT_EQ(record->versions(1).vertices_added(), added);
  EXPECT_EQ(record->versions(1).blob_sha256(), storage::Sha256Hex(blob));
  EXPECT_EQ(record->recovery_stats().num_vertices(), grown.num_vertices());
  // A second growth from version 1 is refused: it would lose version 2.
  absl::StatusOr<BuiltMap> again = recovery_kind::Grown(grown, spec, 0);
  EXPECT_EQ(maps_->PublishVersion(**v1, *std::move(again), "stale", added, 1).status().code(),
            absl::StatusCode::kFailedPrecondition);

  // A restarted manager loads version 2, byte for byte.
  maps_.reset();
  store_.reset();
  store_ = Open();
  maps_ = std::make_unique<MapManager>(*store_, MapManagerOptions{});
  ASSERT_TRUE(maps_->Init().ok());
  absl::StatusOr<std::shared_ptr<const LoadedMap>> reloaded = maps_->Acquire("getup");
  ASSERT_TRUE(reloaded.ok()) << reloaded.status();
  EXPECT_EQ((*reloaded)->version, 2);
  EXPECT_EQ(std::get<RecoveryMap>((*reloaded)->map).Serialize(), blob);
}

TEST_F(MapGrowthTest, GrowthAnswersWithItsReasonsWhenItMayNotGrow) {
  absl::StatusOr<std::shared_ptr<const LoadedMap>> map = maps_->Acquire("getup");
  ASSERT_TRUE(map.ok());
  const Termination never;
  // A read-only daemon does not grow maps, and says so.
  MapGrowth read_only(*maps_, GrowthOptions{.default_on = false, .read_only = true});
  const GrowHook refused = read_only.HookFor(**map, never);
  EXPECT_THAT(refused.refused, HasSubstr("read-only"));
  EXPECT_FALSE(refused.grow);
  EXPECT_EQ(refused.version, 1);

  pim::RecoveryQuery query;
  query.start = OffLatticeStart(std::get<RecoveryMap>((*map)->map));
  // A start that plans as it is: nothing to grow.
  MapGrowth growth(*maps_, GrowthOptions{.default_on = true});
  const GrowHook hook = growth.HookFor(**map, never);
  EXPECT_TRUE(hook.default_on);
  const pim::RecoveryMap& v1_map = std::get<RecoveryMap>((*map)->map);
  absl::StatusOr<GrownPlan> plain = hook.grow(query, *v1_map.Plan(query));
  ASSERT_TRUE(plain.ok()) << plain.status();
  EXPECT_TRUE(plain->answer.plan.feasible);
  EXPECT_FALSE(plain->growth.tried);
  EXPECT_EQ(plain->version, 1);
  // Nothing was tried, so nothing is counted (metrics read these).
  for (MapManager::GrowthOutcome o :
       {MapManager::GrowthOutcome::kStored, MapManager::GrowthOutcome::kNotKept,
        MapManager::GrowthOutcome::kNotStored}) {
    EXPECT_EQ(maps_->growths(o), 0u);
  }

  // Past the vertex bound the map does not grow, and the answer is still given, planned again
  // on the newest version (the empty answer from version 1 is not reused).
  const pim::RecoveryMap& built = std::get<RecoveryMap>((*map)->map);
  const pim::RecoveryMap grown = GrownAround(built, std::get<Eigen::VectorXd>(query.start));
  const storage::RecoverySpec spec = std::get<storage::RecoverySpec>(maps_->Row((*map)->id)->spec);
  ASSERT_TRUE(maps_
                  ->PublishVersion(**map, *recovery_kind::Grown(grown, spec, 0), "test",
                                   grown.num_vertices() - built.num_vertices(), 1)
                  .ok());
  MapGrowth bounded(*maps_, GrowthOptions{.default_on = true, .max_vertices_added = 1});
  absl::StatusOr<GrownPlan> full = bounded.HookFor(**map, never).grow(query, pim::RecoveryAnswer{});
  ASSERT_TRUE(full.ok()) << full.status();
  EXPECT_THAT(full->reason, HasSubstr("--grow-max-vertices"));
  EXPECT_EQ(full->version, 2);  // planned on the newest version
  EXPECT_TRUE(full->answer.plan.feasible);

  // A query whose client went away stops waiting for the map's growth lock... and planning.
  const CancelFlag flag;
  flag.Cancel();
  const Termination cancelled = Termination().WithFlag(flag);
  pim::RecoveryQuery gone = query;
  gone.stop = cancelled;
  absl::StatusOr<GrownPlan> stopped =
      growth.HookFor(**map, cancelled).grow(gone, pim::RecoveryAnswer{});
  EXPECT_EQ(stopped.status().code(), absl::StatusCode::kCancelled) << stopped.status();
}

}  // namespace
}  // namespace foothold::server
