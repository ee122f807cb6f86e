// The LRU map cache: byte budget, least recently used evicted first, a lone oversize map kept.
#include "server/map_cache.h"

#include "core/geometry/surface_json.h"
#include "gtest/gtest.h"
#include "testing/process.h"

namespace foothold::server {
namespace {

class MapCacheTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    absl::StatusOr<geometry::Surface> s = geometry::ParseSurfaceJson(testing::ThesisRoomJson());
    ASSERT_TRUE(s.ok()) << s.status();
    surface_ = new std::shared_ptr<const geometry::Surface>(
        std::make_shared<const geometry::Surface>(*std::move(s)));
    kstep::MapParams params;
    params.ds = 1.0;
    params.goal.center = geometry::Vec2(8.5, 1.0);
    params.goal.radius = 0.5;
    absl::StatusOr<kstep::Map> map = kstep::Map::Build(**surface_, params);
    ASSERT_TRUE(map.ok()) << map.status();
    map_ = new kstep::Map(*std::move(map));
  }
  static void TearDownTestSuite() {
    delete map_;
    delete surface_;
  }

  // The cache charges what LoadedMap::bytes says, so the same small map can stand for any size.
  static std::shared_ptr<const LoadedMap> Entry(int64_t id, std::size_t bytes,
                                                int64_t version = 1) {
    return std::make_shared<const LoadedMap>(
        LoadedMap{id, "m" + std::to_string(id), *surface_, AnyMap(*map_), bytes, version});
  }

  static std::shared_ptr<const geometry::Surface>* surface_;
  static kstep::Map* map_;
};

std::shared_ptr<const geometry::Surface>* MapCacheTest::surface_ = nullptr;
kstep::Map* MapCacheTest::map_ = nullptr;

// A load that read version 1 before a growth stored version 2 must not put 1 back.
TEST_F(MapCacheTest, AnOlderVersionNeverReplacesANewerOne) {
  MapCache cache(1000);
  cache.Put(Entry(1, 10, 2));
  cache.Put(Entry(1, 20, 1));
  EXPECT_EQ(cache.Get(1)->version, 2);
  EXPECT_EQ(cache.bytes(), 10u);
  cache.Put(Entry(1, 30, 3));
  EXPECT_EQ(cache.Get(1)->version, 3);
  EXPECT_EQ(cache.bytes(), 30u);
}

TEST_F(MapCacheTest, EvictsLeastRecentlyUsedOverBudget) {
  MapCache cache(250);
  cache.Put(Entry(1, 100));
  cache.Put(Entry(2, 100));
  EXPECT_EQ(cache.bytes(), 200u);
  ASSERT_NE(cache.Get(1), nullptr);  // 1 is now the most recent
  cache.Put(Entry(3, 100));
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.Get(2), nullptr);
  EXPECT_NE(cache.Get(1), nullptr);
  EXPECT_NE(cache.Get(3), nullptr);
  EXPECT_EQ(cache.bytes(), 200u);
}

TEST_F(MapCacheTest, KeepsALoneOversizeMapAndReplacesById) {
  MapCache cache(50);
  cache.Put(Entry(1, 10));
  cache.Put(Entry(2, 500));
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_NE(cache.Get(2), nullptr);
  cache.Put(Entry(2, 20));  // same id: replaced, not double-charged
  EXPECT_EQ(cache.bytes(), 20u);
  cache.Erase(2);
  EXPECT_EQ(cache.bytes(), 0u);
  EXPECT_EQ(cache.Get(2), nullptr);
}

TEST_F(MapCacheTest, EvictedMapStaysAliveForItsUsers) {
  MapCache cache(100);
  cache.Put(Entry(1, 100));
  std::shared_ptr<const LoadedMap> in_use = cache.Get(1);
  cache.Put(Entry(2, 100));
  EXPECT_EQ(cache.Get(1), nullptr);
  ASSERT_NE(in_use, nullptr);
  EXPECT_GT(std::get<kstep::Map>(in_use->map).points().size(), 0u);
}

}  // namespace
}  // namespace foothold::server
