// A footholdd killed with SIGKILL in the middle of a build: the database must reopen with
// integrity intact, the build marked failed, and no partial map visible.
#include <signal.h>

#include <thread>

#include "foothold/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "storage/store.h"
#include "testing/process.h"

namespace foothold {
namespace {

TEST(CrashTest, KillDuringBuildLeavesNoPartialMap) {
  testing::TempDir dir("crash");
  const std::string db = dir.File("foothold.db");
  {
    testing::Daemon d(db, dir.path().string());
    auto c = *Client::Connect(d.address());
    ASSERT_TRUE(c->AddSurface(testing::ThesisRoomJson()).ok());
    v1::BuildMapRequest r;
    r.set_name("doomed");
    r.set_surface("thesis-room");
    r.mutable_spec()->mutable_kstep()->set_ds(0.01);  // several seconds of work
    r.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_x(8.5);
    r.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_y(1.0);
    r.mutable_spec()->mutable_kstep()->mutable_goal()->set_radius(0.5);
    ASSERT_TRUE(c->StartBuild(r).ok());
    // Wait until it is really building, plus a little so the build is mid-way.
    for (int i = 0; i < 500; ++i) {
      absl::StatusOr<v1::MapRecord> m = c->GetMap("doomed");
      if (m.ok() && m->state() == v1::MAP_STATE_BUILDING && m->progress() > 0.0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(c->GetMap("doomed")->state(), v1::MAP_STATE_BUILDING) << "build ended too soon";
    EXPECT_EQ(d.Stop(SIGKILL), 128 + SIGKILL);
  }

  absl::StatusOr<std::unique_ptr<storage::Store>> store = storage::Store::Open(db);
  ASSERT_TRUE(store.ok()) << store.status();
  EXPECT_EQ(*(*store)->IntegrityCheck(), "ok");
  EXPECT_EQ((*store)->recovered_builds(), 1);
  absl::StatusOr<storage::MapRow> row = (*store)->GetMap("doomed");
  ASSERT_TRUE(row.ok());
  EXPECT_EQ(row->state, storage::MapState::kFailed);
  EXPECT_THAT(row->error, ::testing::HasSubstr("interrupted"));
  EXPECT_EQ(row->blob_bytes, 0);
  EXPECT_EQ((*store)->ReadMapBlob(row->id).status().code(), absl::StatusCode::kFailedPrecondition);
  store->reset();

  // A restarted daemon reports it as failed, not as a map.
  testing::Daemon d(db, dir.path().string());
  auto c = *Client::Connect(d.address());
  absl::StatusOr<v1::KStepPlan> p = c->PlanKStep("doomed", {1, 1}, {1, 0});
  EXPECT_EQ(p.status().code(), absl::StatusCode::kFailedPrecondition) << p.status();
  EXPECT_EQ(c->GetMap("doomed")->state(), v1::MAP_STATE_FAILED);
}

}  // namespace
}  // namespace foothold
