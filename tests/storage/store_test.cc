// Storage on real SQLite files in a temp dir: schema and pragmas, migrations, content
// hashes, the idempotent build key, and atomic publish.
#include "storage/store.h"

#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "gtest/gtest.h"
#include "storage/sha256.h"

namespace foothold::storage {
namespace {

namespace fs = std::filesystem;

class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("foothold-store-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "foothold.db").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::unique_ptr<Store> OpenOrDie(const StoreOptions& options = {}) {
    absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path_, options);
    EXPECT_TRUE(store.ok()) << store.status();
    return store.ok() ? *std::move(store) : nullptr;
  }

  // Reads one value with the raw C API, as an outside observer (a second connection).
  std::string Peek(const std::string& sql) {
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    sqlite3_stmt* st = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sql;
    std::string out;
    if (sqlite3_step(st) == SQLITE_ROW && sqlite3_column_text(st, 0) != nullptr) {
      out = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
    }
    sqlite3_finalize(st);
    sqlite3_close(db);
    return out;
  }

  static KStepSpec Spec(double ds = 0.25) {
    KStepSpec s;
    s.ds = ds;
    s.theta_max_deg = 15.0;
    s.goal_x = 8.5;
    s.goal_y = 1.0;
    s.goal_radius = 0.5;
    return s;
  }

  fs::path dir_;
  std::string path_;
};

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_F(StoreTest, OpenSetsPragmasAndSchemaVersion) {
  auto store = OpenOrDie();
  ASSERT_NE(store, nullptr);
  EXPECT_EQ(store->schema_version(), static_cast<int>(DefaultMigrations().size()));
  EXPECT_EQ(Peek("PRAGMA journal_mode"), "wal");
  EXPECT_EQ(Peek("PRAGMA user_version"), std::to_string(DefaultMigrations().size()));
  EXPECT_EQ(*store->IntegrityCheck(), "ok");
  EXPECT_EQ(store->recovered_builds(), 0);
}

TEST_F(StoreTest, MigratesForwardKeepingData) {
  {
    auto store = OpenOrDie();
    ASSERT_TRUE(store->PutSurface("room", "{\"a\":1}").ok());
  }
  // A later release appends a migration; opening the old file applies only that one.
  StoreOptions next;
  next.migrations.push_back({"surface notes", "ALTER TABLE surfaces ADD COLUMN note TEXT"});
  {
    auto store = OpenOrDie(next);
    ASSERT_NE(store, nullptr);
    EXPECT_EQ(store->schema_version(), static_cast<int>(next.migrations.size()));
    ASSERT_TRUE(store->GetSurface("room").ok());
  }
  EXPECT_EQ(Peek("PRAGMA user_version"), std::to_string(next.migrations.size()));
  EXPECT_EQ(Peek("SELECT count(*) FROM pragma_table_info('surfaces') WHERE name = 'note'"), "1");
  // The old binary refuses the newer file instead of guessing.
  absl::StatusOr<std::unique_ptr<Store>> old = Store::Open(path_);
  ASSERT_FALSE(old.ok());
  EXPECT_EQ(old.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(old.status().message().find("newer"), std::string::npos);
}

TEST_F(StoreTest, FailedMigrationLeavesVersionUnchanged) {
  { OpenOrDie(); }
  StoreOptions bad;
  bad.migrations.push_back({"broken", "ALTER TABLE nope ADD COLUMN x TEXT"});
  absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path_, bad);
  ASSERT_FALSE(store.ok());
  EXPECT_NE(store.status().message().find("broken"), std::string::npos);
  EXPECT_EQ(Peek("PRAGMA user_version"), std::to_string(DefaultMigrations().size()));
}

TEST_F(StoreTest, SurfaceContentHashAndIdempotentAdd) {
  auto store = OpenOrDie();
  absl::StatusOr<PutSurfaceResult> first = store->PutSurface("room", "{\"x\":1}");
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_TRUE(first->created);
  EXPECT_EQ(first->surface.content_hash, Sha256Hex("{\"x\":1}"));
  absl::StatusOr<PutSurfaceResult> again = store->PutSurface("room", "{\"x\":1}");
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(again->created);
  EXPECT_EQ(again->surface.id, first->surface.id);
  absl::StatusOr<PutSurfaceResult> other = store->PutSurface("room", "{\"x\":2}");
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.status().code(), absl::StatusCode::kAlreadyExists);
  ASSERT_TRUE(store->PutSurface("hall", "{\"x\":2}").ok());
  EXPECT_EQ(store->ListSurfaces()->size(), 2u);
  EXPECT_EQ(store->GetSurface("nope").status().code(), absl::StatusCode::kNotFound);
}

TEST_F(StoreTest, BuildKeyIsIdempotent) {
  auto store = OpenOrDie();
  ASSERT_TRUE(store->PutSurface("room", "{}").ok());
  absl::StatusOr<BeginBuildResult> a = store->BeginBuild("m1", "room", Spec());
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_FALSE(a->existing);
  EXPECT_EQ(a->map.state, MapState::kBuilding);
  // Same inputs under any name: the live map comes back.
  absl::StatusOr<BeginBuildResult> b = store->BeginBuild("m2", "room", Spec());
  ASSERT_TRUE(b.ok());
  EXPECT_TRUE(b->existing);
  EXPECT_EQ(b->map.id, a->map.id);
  EXPECT_EQ(b->map.name, "m1");
  // Same name, other inputs: refused, naming the name.
  absl::StatusOr<BeginBuildResult> c = store->BeginBuild("m1", "room", Spec(0.5));
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().code(), absl::StatusCode::kAlreadyExists);
  EXPECT_NE(c.status().message().find("m1"), std::string::npos);
  EXPECT_EQ(store->BeginBuild("m3", "nope", Spec()).status().code(), absl::StatusCode::kNotFound);
}

TEST_F(StoreTest, RobotContentHashAndIdempotentAdd) {
  auto store = OpenOrDie();
  absl::StatusOr<PutRobotResult> first = store->PutRobot("bot", "<robot/>", "{\"c\":1}");
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_TRUE(first->created);
  EXPECT_EQ(first->robot.content_hash, Sha256Hex("<robot/>\n{\"c\":1}"));
  absl::StatusOr<PutRobotResult> again = store->PutRobot("bot", "<robot/>", "{\"c\":1}");
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(again->created);
  EXPECT_EQ(again->robot.id, first->robot.id);
  absl::StatusOr<PutRobotResult> other = store->PutRobot("bot", "<robot/>", "{\"c\":2}");
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.status().code(), absl::StatusCode::kAlreadyExists);
  EXPECT_NE(other.status().message().find("bot"), std::string::npos);
  ASSERT_TRUE(store->PutRobot("alpha", "<robot/>", "{}").ok());
  absl::StatusOr<std::vector<RobotRow>> list = store->ListRobots();
  ASSERT_TRUE(list.ok());
  ASSERT_EQ(list->size(), 2u);
  EXPECT_EQ((*list)[0].name, "alpha");
  EXPECT_EQ(store->GetRobot("bot")->contacts_json, "{\"c\":1}");
  EXPECT_EQ(store->GetRobot("nope").status().code(), absl::StatusCode::kNotFound);
}

// A recovery map is keyed by the robot's content, not its name, and its spec round-trips.
TEST_F(StoreTest, RecoveryKeyUsesTheRobotsContent) {
  auto store = OpenOrDie();
  ASSERT_TRUE(store->PutSurface("flat", "{}").ok());
  ASSERT_TRUE(store->PutRobot("bot", "<robot/>", "{}").ok());
  ASSERT_TRUE(store->PutRobot("twin", "<robot/>", "{}").ok());
  ASSERT_TRUE(store->PutRobot("other", "<robot name='o'/>", "{}").ok());
  RecoverySpec spec;
  spec.robot = "bot";
  spec.lattice_step = 0.25;
  spec.build_limits = {{"knee", 100.0}, {"elbow", 12.5}};
  spec.seed = 7;
  absl::StatusOr<BeginBuildResult> a = store->BeginBuild("r1", "flat", spec);
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_FALSE(a->existing);
  EXPECT_EQ(std::get<RecoverySpec>(a->map.spec), spec);
  EXPECT_EQ(KindName(a->map.spec), "recovery");
  RecoverySpec twin = spec;
  twin.robot = "twin";
  absl::StatusOr<BeginBuildResult> b = store->BeginBuild("r2", "flat", twin);
  ASSERT_TRUE(b.ok());
  EXPECT_TRUE(b->existing);
  EXPECT_EQ(b->map.id, a->map.id);
  RecoverySpec other = spec;
  other.robot = "other";
  absl::StatusOr<BeginBuildResult> c = store->BeginBuild("r3", "flat", other);
  ASSERT_TRUE(c.ok());
  EXPECT_FALSE(c->existing);
  RecoverySpec seeded = spec;
  seeded.seed = 8;
  EXPECT_FALSE(store->BeginBuild("r4", "flat", seeded)->existing);
  RecoverySpec missing = spec;
  missing.robot = "ghost";
  absl::StatusOr<BeginBuildResult> d = store->BeginBuild("r5", "flat", missing);
  EXPECT_EQ(d.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(d.status().message().find("ghost"), std::string::npos);
  EXPECT_TRUE(store->FindLiveMap("flat", twin).ok());
  EXPECT_EQ(std::get<RecoverySpec>(store->GetMap("r1")->spec), spec);
}

// A database made before robots existed gains the table and keeps its data.
TEST_F(StoreTest, MigrationTwoAddsRobotsToAnOldFile) {
  {
    StoreOptions v1;
    v1.migrations = {DefaultMigrations()[0]};
    auto store = OpenOrDie(v1);
    ASSERT_TRUE(store->PutSurface("room", "{}").ok());
  }
  EXPECT_EQ(Peek("PRAGMA user_version"), "1");
  auto store = OpenOrDie();
  EXPECT_EQ(store->schema_version(), static_cast<int>(DefaultMigrations().size()));
  EXPECT_TRUE(store->GetSurface("room").ok());
  EXPECT_TRUE(store->PutRobot("bot", "<robot/>", "{}").ok());
}

TEST_F(StoreTest, PublishIsAtomicAndChunked) {
  StoreOptions options;
  options.blob_chunk_bytes = 7;  // many chunks for a small blob
  auto store = OpenOrDie(options);
  ASSERT_TRUE(store->PutSurface("room", "{}").ok());
  const int64_t id = store->BeginBuild("m", "room", Spec())->map.id;
  EXPECT_EQ(store->ReadMapBlob(id).status().code(), absl::StatusCode::kFailedPrecondition);
  const std::string blob = "0123456789abcdefghijklmnopqrstuvwxyz-blob";
  ASSERT_TRUE(store->PublishMap(id, blob, "{\"k_max\":3}", 1.5).ok());
  absl::StatusOr<MapRow> row = store->GetMap("m");
  ASSERT_TRUE(row.ok());
  EXPECT_EQ(row->state, MapState::kReady);
  EXPECT_EQ(row->blob_bytes, static_cast<int64_t>(blob.size()));
  EXPECT_DOUBLE_EQ(row->build_seconds, 1.5);
  EXPECT_EQ(row->stats_json, "{\"k_max\":3}");
  EXPECT_EQ(std::get<KStepSpec>(row->spec), Spec());
  EXPECT_EQ(*store->ReadMapBlob(id), blob);
  EXPECT_EQ(Peek("SELECT count(*) FROM map_blobs"), std::to_string((blob.size() + 6) / 7));
  // Publishing twice is refused and leaves the first blob.
  EXPECT_EQ(store->PublishMap(id, "other", "{}", 1).code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(*store->ReadMapBlob(id), blob);
}

// A database made before versions existed: its ready maps become version 1 with their history
// line (no digest: it was not recorded then), and they grow from there. The growth records the
// digest of the blob it replaces, so an artifact of version 1 is still known as held.
TEST_F(StoreTest, MigrationThreeGivesReadyMapsTheirFirstVersion) {
  {
    StoreOptions v2;
    v2.migrations = {DefaultMigrations()[0], DefaultMigrations()[1]};
    ASSERT_NE(OpenOrDie(v2), nullptr);
  }
  // A ready map as that schema held it (this build's queries name the new column).
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  const std::string sql =
      "INSERT INTO surfaces (name, content_hash, json, created_ms) VALUES ('room', 'h', '{}', 1);"
      "INSERT INTO maps (name, surface_id, kind, params_json, build_key, state, stats_json, "
      "blob_bytes, created_ms, finished_ms) VALUES ('old', 1, 'kstep', '" +
      SpecToJson(MapSpec(Spec())) +
      "', 'key', 'ready', '{}', 8, 1, 2);"
      "INSERT INTO map_blobs (map_id, seq, data) VALUES (1, 0, CAST('old-blob' AS BLOB));";
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK)
      << sqlite3_errmsg(db);
  sqlite3_close(db);
  EXPECT_EQ(Peek("PRAGMA user_version"), "2");
  auto store = OpenOrDie();
  absl::StatusOr<MapRow> row = store->GetMap("old");
  ASSERT_TRUE(row.ok()) << row.status();
  EXPECT_EQ(row->version, 1);
  absl::StatusOr<std::vector<MapVersionRow>> versions = store->ListMapVersions(row->id);
  ASSERT_TRUE(versions.ok()) << versions.status();
  ASSERT_EQ(versions->size(), 1u);
  EXPECT_EQ((*versions)[0].origin, "built");
  EXPECT_EQ((*versions)[0].blob_bytes, 8);
  EXPECT_EQ((*versions)[0].blob_sha256, "");
  EXPECT_EQ(*store->ReadMapBlob(row->id), "old-blob");
  absl::StatusOr<MapRow> grown = store->PublishVersion(row->id, {.grown_from = 1, .blob = "v2"});
  ASSERT_TRUE(grown.ok()) << grown.status();
  EXPECT_EQ(grown->version, 2);
  versions = store->ListMapVersions(row->id);
  ASSERT_TRUE(versions.ok()) << versions.status();
  ASSERT_EQ(versions->size(), 2u);
  EXPECT_EQ((*versions)[0].blob_sha256, Sha256Hex("old-blob"));
  EXPECT_EQ((*versions)[1].blob_sha256, Sha256Hex("v2"));
}

TEST_F(StoreTest, VersionsReplaceTheBlobAtomicallyAndKeepTheirHistory) {
  StoreOptions options;
  options.blob_chunk_bytes = 5;
  auto store = OpenOrDie(options);
  ASSERT_TRUE(store->PutSurface("room", "{}").ok());
  const int64_t id = store->BeginBuild("m", "room", Spec())->map.id;
  // Not ready yet: nothing to grow.
  EXPECT_EQ(store->PublishVersion(id, {.grown_from = 1, .blob = "x"}).status().code(),
            absl::StatusCode::kFailedPrecondition);
  ASSERT_TRUE(store->PublishMap(id, "first-blob", "{\"n\":1}", 1).ok());
  int64_t version = 0;
  EXPECT_EQ(*store->ReadMapBlob(id, &version), "first-blob");
  EXPECT_EQ(version, 1);
  const std::string second = "the-second-version-blob";
  absl::StatusOr<MapRow> row = store->PublishVersion(id, {.grown_from = 1,
                                                          .blob = second,
                                                          .stats_json = "{\"n\":2}",
                                                          .note = "grown in hip",
                                                          .vertices_added = 9,
                                                          .edges_added = 40});
  ASSERT_TRUE(row.ok()) << row.status();
  EXPECT_EQ(row->version, 2);
  EXPECT_EQ(row->blob_bytes, static_cast<int64_t>(second.size()));
  EXPECT_EQ(row->stats_json, "{\"n\":2}");
  EXPECT_EQ(*store->ReadMapBlob(id, &version), second);
  EXPECT_EQ(version, 2);
  // Only the newest blob is kept.
  EXPECT_EQ(Peek("SELECT count(*) FROM map_blobs"), std::to_string((second.size() + 4) / 5));
  // A growth from a version that is no longer the newest writes nothing.
  EXPECT_EQ(store->PublishVersion(id, {.grown_from = 1, .blob = "stale"}).status().code(),
            absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(*store->ReadMapBlob(id), second);
  absl::StatusOr<std::vector<MapVersionRow>> versions = store->ListMapVersions(id);
  ASSERT_TRUE(versions.ok()) << versions.status();
  ASSERT_EQ(versions->size(), 2u);
  EXPECT_EQ((*versions)[0].version, 1);
  EXPECT_EQ((*versions)[0].origin, "built");
  EXPECT_EQ((*versions)[0].blob_sha256, Sha256Hex("first-blob"));
  EXPECT_EQ((*versions)[1].version, 2);
  EXPECT_EQ((*versions)[1].origin, "grown");
  EXPECT_EQ((*versions)[1].note, "grown in hip");
  EXPECT_EQ((*versions)[1].blob_sha256, Sha256Hex(second));
  EXPECT_EQ((*versions)[1].vertices_added, 9);
  EXPECT_EQ((*versions)[1].edges_added, 40);
  // Deleting the map takes its history with it.
  ASSERT_TRUE(store->DeleteMap("m").ok());
  EXPECT_EQ(Peek("SELECT count(*) FROM map_versions"), "0");
  EXPECT_EQ(Peek("SELECT count(*) FROM map_blobs"), "0");
}

// A writer killed with SIGKILL at random moments while it publishes versions of a large map:
// each reopened file holds one whole version, its blob the one its history line describes.
TEST_F(StoreTest, KillDuringPublishVersionLeavesAWholeVersion) {
  {
    auto store = OpenOrDie();
    ASSERT_TRUE(store->PutSurface("room", "{}").ok());
    const int64_t id = store->BeginBuild("m", "room", Spec())->map.id;
    ASSERT_TRUE(store->PublishMap(id, std::string(3 << 20, '1'), "{}", 1).ok());
  }
  for (int round = 0; round < 6; ++round) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path_);
      if (!store.ok()) ::_exit(3);
      absl::StatusOr<MapRow> row = (*store)->GetMap("m");
      if (!row.ok()) ::_exit(4);
      for (int64_t v = row->version;; ++v) {
        // 3 MB per version, a different byte each: a torn write would show.
        const std::string blob(3 << 20, static_cast<char>('a' + v % 26));
        if (!(*store)->PublishVersion(row->id, {.grown_from = v, .blob = blob}).ok()) ::_exit(5);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(40 + 37 * round));
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped by itself: " << status;

    auto store = OpenOrDie();
    ASSERT_NE(store, nullptr);
    EXPECT_EQ(*store->IntegrityCheck(), "ok");
    absl::StatusOr<MapRow> row = store->GetMap("m");
    ASSERT_TRUE(row.ok()) << row.status();
    int64_t version = 0;
    absl::StatusOr<std::string> blob = store->ReadMapBlob(row->id, &version);
    ASSERT_TRUE(blob.ok()) << blob.status();
    EXPECT_EQ(version, row->version);
    absl::StatusOr<std::vector<MapVersionRow>> versions = store->ListMapVersions(row->id);
    ASSERT_TRUE(versions.ok()) << versions.status();
    ASSERT_EQ(static_cast<int64_t>(versions->size()), row->version);
    EXPECT_EQ(versions->back().blob_sha256, Sha256Hex(*blob)) << "round " << round;
    std::cout << "round " << round << ": killed at version " << row->version << "\n";
  }
}

TEST_F(StoreTest, CancelledBuildCannotPublishAndNameIsReusable) {
  auto store = OpenOrDie();
  ASSERT_TRUE(store->PutSurface("room", "{}").ok());
  const int64_t id = store->BeginBuild("m", "room", Spec())->map.id;
  ASSERT_TRUE(store->EndBuild(id, MapState::kCancelled, "cancelled by request", 0.1).ok());
  EXPECT_EQ(store->PublishMap(id, "blob", "{}", 1).code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(Peek("SELECT count(*) FROM map_blobs"), "0");
  EXPECT_EQ(store->GetMap("m")->state, MapState::kCancelled);
  // A new build of the same name and key replaces the cancelled row.
  absl::StatusOr<BeginBuildResult> again = store->BeginBuild("m", "room", Spec());
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_FALSE(again->existing);
  EXPECT_NE(again->map.id, id);
  EXPECT_EQ(store->ListMaps()->size(), 1u);
}

TEST_F(StoreTest, ReopenMarksUnfinishedBuildsFailed) {
  int64_t building = 0;
  {
    auto store = OpenOrDie();
    ASSERT_TRUE(store->PutSurface("room", "{}").ok());
    const int64_t ready = store->BeginBuild("done", "room", Spec(0.5))->map.id;
    ASSERT_TRUE(store->PublishMap(ready, "blob", "{}", 1).ok());
    building = store->BeginBuild("half", "room", Spec())->map.id;
  }  // "crash": the build never finished
  auto store = OpenOrDie();
  EXPECT_EQ(store->recovered_builds(), 1);
  absl::StatusOr<MapRow> half = store->GetMapById(building);
  ASSERT_TRUE(half.ok());
  EXPECT_EQ(half->state, MapState::kFailed);
  EXPECT_NE(half->error.find("interrupted"), std::string::npos);
  EXPECT_EQ(store->GetMap("done")->state, MapState::kReady);
  EXPECT_EQ(*store->IntegrityCheck(), "ok");
}

TEST_F(StoreTest, DeleteMapRemovesBlobs) {
  auto store = OpenOrDie();
  ASSERT_TRUE(store->PutSurface("room", "{}").ok());
  const int64_t id = store->BeginBuild("m", "room", Spec())->map.id;
  ASSERT_TRUE(store->PublishMap(id, std::string(3000000, 'x'), "{}", 1).ok());
  ASSERT_TRUE(store->DeleteMap("m").ok());
  EXPECT_EQ(store->DeleteMap("m").code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(Peek("SELECT count(*) FROM map_blobs"), "0");
}

TEST_F(StoreTest, ManyThreadsShareOneStore) {
  auto store = OpenOrDie();
  ASSERT_TRUE(store->PutSurface("room", "{}").ok());
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 20; ++i) {
        const std::string name = "m" + std::to_string(t) + "-" + std::to_string(i);
        absl::StatusOr<BeginBuildResult> b =
            store->BeginBuild(name, "room", Spec(0.1 + t + i * 0.01));
        ASSERT_TRUE(b.ok()) << b.status();
        ASSERT_TRUE(store->PublishMap(b->map.id, std::string(100 + i, 'b'), "{}", 0.1).ok());
        ASSERT_TRUE(store->ReadMapBlob(b->map.id).ok());
        ASSERT_TRUE(store->ListMaps().ok());
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(store->ListMaps()->size(), 160u);
  EXPECT_EQ(*store->IntegrityCheck(), "ok");
}

TEST_F(StoreTest, RefusesAFileThatIsNotADatabase) {
  {
    FILE* f = std::fopen(path_.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("this is not sqlite, just text that is long enough to look like a header...", f);
    std::fclose(f);
  }
  absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path_);
  ASSERT_FALSE(store.ok());
  EXPECT_EQ(store.status().code(), absl::StatusCode::kDataLoss) << store.status();
}

}  // namespace
}  // namespace foothold::storage
