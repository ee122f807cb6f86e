// footholdd integration: a real daemon on an ephemeral loopback port with a real database
// file, driven through the client library.
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <thread>

#include "foothold/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "testing/process.h"

namespace foothold {
namespace {

using testing::Daemon;
using ::testing::HasSubstr;
using testing::TempDir;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

v1::BuildMapRequest KStepRequest(const std::string& name, double ds = 0.25) {
  v1::BuildMapRequest r;
  r.set_name(name);
  r.set_surface("thesis-room");
  v1::KStepParams* p = r.mutable_spec()->mutable_kstep();
  p->set_ds(ds);
  p->set_theta_max_deg(15);
  p->mutable_goal()->mutable_center()->set_x(8.5);
  p->mutable_goal()->mutable_center()->set_y(1.0);
  p->mutable_goal()->set_radius(0.5);
  return r;
}

// A build that takes long enough to be caught in flight (seconds, not milliseconds).
v1::BuildMapRequest SlowRequest(const std::string& name) { return KStepRequest(name, 0.01); }

// Starts of the plans compared across restarts: a spread over the free part of the room.
std::vector<std::pair<Point2, Point2>> Queries() {
  std::vector<std::pair<Point2, Point2>> q;
  for (double x : {1.0, 2.0, 8.0, 9.0}) {
    for (double y : {1.0, 4.0}) {
      for (double a : {0.3, 1.2, 2.5, 4.0}) q.push_back({{x, y}, {std::cos(a), std::sin(a)}});
    }
  }
  return q;
}

class ServerTest : public ::testing::Test {
 protected:
  ServerTest() : dir_("server"), db_(dir_.File("foothold.db")) {}

  std::unique_ptr<Client> Connect(const Daemon& d, ClientOptions options = {}) {
    absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(d.address(), options);
    EXPECT_TRUE(c.ok()) << c.status();
    return *std::move(c);
  }

  void AddRoom(Client& c) {
    absl::StatusOr<v1::AddSurfaceResponse> added = c.AddSurface(testing::ThesisRoomJson());
    ASSERT_TRUE(added.ok()) << added.status();
  }

  v1::MapRecord BuildOrDie(Client& c, const v1::BuildMapRequest& r) {
    absl::StatusOr<v1::BuildMapEvent> built = c.BuildMap(r);
    EXPECT_TRUE(built.ok()) << built.status();
    if (!built.ok()) return {};
    EXPECT_EQ(built->map().state(), v1::MAP_STATE_READY);
    return built->map();
  }

  // Waits until the map is in `state` (or 60 s pass).
  v1::MapRecord WaitFor(Client& c, const std::string& name, v1::MapState state) {
    v1::MapRecord last;
    for (int i = 0; i < 6000; ++i) {
      absl::StatusOr<v1::MapRecord> r = c.GetMap(name);
      if (r.ok()) {
        last = *r;
        if (r->state() == state) return last;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << "map " << name << " never reached state " << state << "; last "
                  << last.ShortDebugString();
    return last;
  }

  TempDir dir_;
  std::string db_;
};

TEST_F(ServerTest, HealthServing) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  EXPECT_TRUE(c->Health().ok());
}

// Server reflection answers list_services (request field 7) with our services. The
// reflection .proto is not installed on Debian, so the call is made with raw bytes.
TEST_F(ServerTest, ReflectionListsServices) {
  Daemon d(db_, dir_.path().string());
  auto channel = grpc::CreateChannel(d.address(), grpc::InsecureChannelCredentials());
  grpc::GenericStub stub(channel);
  grpc::CompletionQueue cq;
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  auto call =
      stub.PrepareCall(&ctx, "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", &cq);
  auto await = [&](intptr_t want) {
    void* tag = nullptr;
    bool ok = false;
    EXPECT_TRUE(cq.Next(&tag, &ok));
    EXPECT_EQ(reinterpret_cast<intptr_t>(tag), want);
    return ok;
  };
  call->StartCall(reinterpret_cast<void*>(1));
  ASSERT_TRUE(await(1));
  const std::string request("\x3a\x00", 2);  // list_services: ""
  grpc::Slice slice(request);
  grpc::ByteBuffer out(&slice, 1);
  call->Write(out, reinterpret_cast<void*>(2));
  ASSERT_TRUE(await(2));
  call->WritesDone(reinterpret_cast<void*>(3));
  ASSERT_TRUE(await(3));
  grpc::ByteBuffer in;
  call->Read(&in, reinterpret_cast<void*>(4));
  ASSERT_TRUE(await(4));
  grpc::Status status;
  call->Finish(&status, reinterpret_cast<void*>(5));
  await(5);
  EXPECT_TRUE(status.ok()) << status.error_message();
  std::vector<grpc::Slice> slices;
  ASSERT_TRUE(in.Dump(&slices).ok());
  std::string text;
  for (const grpc::Slice& s : slices)
    text.append(reinterpret_cast<const char*>(s.begin()), s.size());
  for (const char* service : {"foothold.v1.Registry", "foothold.v1.Maps", "foothold.v1.Planner",
                              "grpc.health.v1.Health"}) {
    EXPECT_THAT(text, HasSubstr(service));
  }
  cq.Shutdown();
  void* tag;
  bool ok;
  while (cq.Next(&tag, &ok)) {
  }
}

TEST_F(ServerTest, BuildPlanRestartServesSamePlansWithoutRebuild) {
  std::vector<std::string> before;
  v1::MapRecord built;
  {
    Daemon d(db_, dir_.path().string());
    auto c = Connect(d);
    AddRoom(*c);
    built = BuildOrDie(*c, KStepRequest("room"));
    EXPECT_GT(built.build_seconds(), 0.0);
    EXPECT_GT(built.blob_bytes(), 0);
    EXPECT_GT(built.kstep_stats().num_trajectories(), 0);
    int feasible = 0;
    for (const auto& [start, dir] : Queries()) {
      absl::StatusOr<v1::KStepPlan> p = c->PlanKStep("room", start, dir);
      ASSERT_TRUE(p.ok()) << p.status();
      feasible += p->feasible();
      before.push_back(p->SerializeAsString());
    }
    EXPECT_GT(feasible, 0);
    // Asking again, under any name, returns the same map.
    absl::StatusOr<v1::BuildMapEvent> again = c->BuildMap(KStepRequest("other-name"));
    ASSERT_TRUE(again.ok()) << again.status();
    EXPECT_TRUE(again->existing());
    EXPECT_EQ(again->map().id(), built.id());
    EXPECT_EQ(d.Stop(SIGTERM), 0);
  }
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  std::vector<std::string> after;
  for (const auto& [start, dir] : Queries()) {
    absl::StatusOr<v1::KStepPlan> p = c->PlanKStep("room", start, dir);
    ASSERT_TRUE(p.ok()) << p.status();
    after.push_back(p->SerializeAsString());
  }
  EXPECT_EQ(before, after);
  absl::StatusOr<v1::MapRecord> r = c->GetMap("room");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->id(), built.id());
  EXPECT_EQ(r->state(), v1::MAP_STATE_READY);
  EXPECT_THAT(d.log(), ::testing::Not(HasSubstr("build ready")));
  EXPECT_THAT(d.log(), HasSubstr("loaded from the store"));
}

TEST_F(ServerTest, BuildWhileEightClientsKeepPlanning) {
  Daemon d(db_, dir_.path().string());
  auto admin = Connect(d);
  AddRoom(*admin);
  BuildOrDie(*admin, KStepRequest("room"));

  std::atomic<bool> stop{false};
  std::atomic<int> plans{0}, errors{0};
  std::vector<std::thread> clients;
  for (int i = 0; i < 8; ++i) {
    clients.emplace_back([&, i] {
      ClientOptions o;
      o.own_connection = true;
      auto c = Connect(d, o);
      const auto queries = Queries();
      for (std::size_t n = static_cast<std::size_t>(i); !stop.load(); ++n) {
        const auto& [start, dir] = queries[n % queries.size()];
        absl::StatusOr<v1::KStepPlan> p = c->PlanKStep("room", start, dir);
        (p.ok() ? plans : errors).fetch_add(1);
      }
    });
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const int before_build = plans.load();
  absl::StatusOr<v1::BuildMapEvent> second = admin->BuildMap(KStepRequest("finer", 0.03));
  const int during_build = plans.load() - before_build;
  stop = true;
  for (std::thread& t : clients) t.join();
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_EQ(second->map().state(), v1::MAP_STATE_READY);
  EXPECT_EQ(errors.load(), 0);
  EXPECT_GT(during_build, 100) << "plans answered while the build ran";
}

// A surface reaches clients as geometry (its loops as the planners see them), not only as JSON.
TEST_F(ServerTest, SurfacesCarryTheirGeometry) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  AddRoom(*c);
  absl::StatusOr<v1::Surface> room = c->GetSurface("thesis-room");
  ASSERT_TRUE(room.ok()) << room.status();
  ASSERT_EQ(room->geometry().loops_size(), 2);
  EXPECT_EQ(room->num_loops(), 2);
  const v1::SurfaceLoop& walls = room->geometry().loops(0);
  ASSERT_TRUE(walls.has_polygon());
  EXPECT_EQ(walls.polygon().points_size(), 4);
  EXPECT_TRUE(walls.free_inside());
  EXPECT_DOUBLE_EQ(walls.friction(), 0.6);
  EXPECT_DOUBLE_EQ(walls.theta_max_deg(), 15);
  double xmax = 0;
  for (const v1::Vec2& p : walls.polygon().points()) xmax = std::max(xmax, p.x());
  EXPECT_DOUBLE_EQ(xmax, 10);
  const v1::SurfaceLoop& pillar = room->geometry().loops(1);
  ASSERT_TRUE(pillar.has_circle());
  EXPECT_DOUBLE_EQ(pillar.circle().center().x(), 5);
  EXPECT_DOUBLE_EQ(pillar.circle().center().y(), 2.5);
  EXPECT_DOUBLE_EQ(pillar.circle().radius(), 1.5);
  EXPECT_FALSE(pillar.free_inside());
  absl::StatusOr<std::vector<v1::Surface>> all = c->ListSurfaces();
  ASSERT_TRUE(all.ok()) << all.status();
  for (const v1::Surface& s : *all) {
    EXPECT_EQ(s.geometry().loops_size(), s.num_loops()) << s.name();
  }
}

TEST_F(ServerTest, BadSurfaceInputs) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  struct Case {
    std::string json, name;
    absl::StatusCode code;
    std::string mentions;
  };
  const std::vector<Case> cases = {
      {"", "", absl::StatusCode::kInvalidArgument, "json is empty"},
      {"{not json", "", absl::StatusCode::kInvalidArgument, "json"},
      {"[1,2,3]", "", absl::StatusCode::kInvalidArgument, "json"},
      {R"({"name":"x","loops":[{"polygon":[[0,0],[NaN,0],[1,1]],"free":"inside"}]})", "",
       absl::StatusCode::kInvalidArgument, "json"},
      {R"({"name":"x","loops":[{"circle":{"center":[0,0],"radius":-1},"free":"inside"}]})", "",
       absl::StatusCode::kInvalidArgument, "radius"},
      {testing::ThesisRoomJson(), "bad name!", absl::StatusCode::kInvalidArgument, "name"},
      {testing::ThesisRoomJson(), std::string(300, 'a'), absl::StatusCode::kInvalidArgument,
       "name"},
  };
  for (const Case& k : cases) {
    absl::StatusOr<v1::AddSurfaceResponse> r = c->AddSurface(k.json, k.name);
    ASSERT_FALSE(r.ok()) << k.json;
    EXPECT_EQ(r.status().code(), k.code) << r.status();
    EXPECT_THAT(std::string(r.status().message()), HasSubstr(k.mentions));
  }
  // Same name, other content.
  ASSERT_TRUE(c->AddSurface(testing::ThesisRoomJson()).ok());
  const std::string other =
      R"({"name":"thesis-room","loops":[{"polygon":[[0,0],[4,0],[4,4],[0,4]],"free":"inside"}]})";
  EXPECT_EQ(c->AddSurface(other).status().code(), absl::StatusCode::kAlreadyExists);
  // Identical re-add is idempotent.
  absl::StatusOr<v1::AddSurfaceResponse> same = c->AddSurface(testing::ThesisRoomJson());
  ASSERT_TRUE(same.ok());
  EXPECT_FALSE(same->created());
  // Huge: over the server's message limit, refused cleanly.
  EXPECT_FALSE(c->AddSurface(std::string(20 << 20, ' ')).ok());
  EXPECT_TRUE(c->Health().ok());
}

TEST_F(ServerTest, BadBuildInputs) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  AddRoom(*c);
  struct Case {
    std::function<void(v1::BuildMapRequest&)> edit;
    absl::StatusCode code;
    std::string mentions;
  };
  const std::vector<Case> cases = {
      {[](auto& r) { r.set_name(""); }, absl::StatusCode::kInvalidArgument, "name"},
      {[](auto& r) { r.set_name("has space"); }, absl::StatusCode::kInvalidArgument, "name"},
      {[](auto& r) { r.set_surface("nope"); }, absl::StatusCode::kNotFound, "nope"},
      {[](auto& r) { r.clear_spec(); }, absl::StatusCode::kInvalidArgument, "spec"},
      {[](auto& r) { r.mutable_spec()->mutable_kstep()->set_ds(kNaN); },
       absl::StatusCode::kInvalidArgument, "spec.kstep.ds"},
      {[](auto& r) { r.mutable_spec()->mutable_kstep()->set_ds(-1); },
       absl::StatusCode::kInvalidArgument, "spec.kstep.ds"},
      {[](auto& r) { r.mutable_spec()->mutable_kstep()->set_ds(1e-9); },
       absl::StatusCode::kResourceExhausted, "would need about"},
      {[](auto& r) { r.mutable_spec()->mutable_kstep()->mutable_goal()->set_radius(100); },
       absl::StatusCode::kInvalidArgument, "spec.kstep: goal disc"},
      {[](auto& r) { r.mutable_spec()->mutable_kstep()->set_theta_max_deg(90); },
       absl::StatusCode::kInvalidArgument, "theta_max_deg"},
      {[](auto& r) { r.mutable_spec()->mutable_kstep()->mutable_goal()->set_radius(0); },
       absl::StatusCode::kInvalidArgument, "goal.radius"},
      {[](auto& r) {
         r.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_x(5.0);
         r.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_y(2.5);
       },
       absl::StatusCode::kInvalidArgument, "goal.center"},  // inside the obstacle
      {[](auto& r) {
         r.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_x(kNaN);
       },
       absl::StatusCode::kInvalidArgument, "goal.center.x"},
  };
  for (const Case& k : cases) {
    v1::BuildMapRequest r = KStepRequest("m");
    k.edit(r);
    absl::StatusOr<v1::BuildMapEvent> e = c->BuildMap(r);
    ASSERT_FALSE(e.ok()) << r.ShortDebugString();
    EXPECT_EQ(e.status().code(), k.code) << e.status();
    EXPECT_THAT(std::string(e.status().message()), HasSubstr(k.mentions));
  }
  BuildOrDie(*c, KStepRequest("m"));
  absl::StatusOr<v1::BuildMapEvent> taken = c->BuildMap(KStepRequest("m", 0.5));
  EXPECT_EQ(taken.status().code(), absl::StatusCode::kAlreadyExists);
  EXPECT_THAT(std::string(taken.status().message()), HasSubstr("'m'"));
}

TEST_F(ServerTest, BadPlanInputs) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  AddRoom(*c);
  BuildOrDie(*c, KStepRequest("room"));
  struct Case {
    std::string map;
    Point2 start, dir;
    absl::StatusCode code;
    std::string mentions;
  };
  const std::vector<Case> cases = {
      {"nope", {1, 1}, {1, 0}, absl::StatusCode::kNotFound, "nope"},
      {"", {1, 1}, {1, 0}, absl::StatusCode::kInvalidArgument, "map"},
      {"room", {kNaN, 1}, {1, 0}, absl::StatusCode::kInvalidArgument, "kstep.start.x"},
      {"room", {1, 1}, {0, kNaN}, absl::StatusCode::kInvalidArgument, "kstep.direction.y"},
      {"room", {1, 1}, {0, 0}, absl::StatusCode::kInvalidArgument, "kstep.direction"},
      {"room", {1e308, 1}, {1, 0}, absl::StatusCode::kInvalidArgument, ""},
      {"room", {5, 2.5}, {1, 0}, absl::StatusCode::kInvalidArgument, ""},  // in the obstacle
      {"room", {-3, 1}, {1, 0}, absl::StatusCode::kInvalidArgument, ""},   // outside the room
  };
  for (const Case& k : cases) {
    absl::StatusOr<v1::KStepPlan> p = c->PlanKStep(k.map, k.start, k.dir);
    ASSERT_FALSE(p.ok()) << k.map << " " << k.start.x << "," << k.start.y;
    EXPECT_EQ(p.status().code(), k.code) << p.status();
    EXPECT_THAT(std::string(p.status().message()), HasSubstr(k.mentions));
  }
  v1::PlanRequest no_query;
  no_query.set_map("room");
  EXPECT_EQ(c->Plan(no_query).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(c->Health().ok());
}

TEST_F(ServerTest, BuildingMapIsFailedPreconditionAndCancelWorks) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  AddRoom(*c);
  absl::StatusOr<v1::BuildMapEvent> started = c->StartBuild(SlowRequest("slow"));
  ASSERT_TRUE(started.ok()) << started.status();
  EXPECT_FALSE(started->existing());
  absl::StatusOr<v1::KStepPlan> p = c->PlanKStep("slow", {1, 1}, {1, 0});
  EXPECT_EQ(p.status().code(), absl::StatusCode::kFailedPrecondition) << p.status();
  EXPECT_THAT(std::string(p.status().message()), HasSubstr("slow"));
  EXPECT_EQ(c->ExportMap("slow").status().code(), absl::StatusCode::kFailedPrecondition);
  // A watcher sees the cancellation as the end of its stream.
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_TRUE(c->CancelBuild("slow").ok());
  });
  absl::StatusOr<v1::BuildMapEvent> watched = c->WatchMap("slow");
  canceller.join();
  EXPECT_EQ(watched.status().code(), absl::StatusCode::kCancelled) << watched.status();
  v1::MapRecord r = WaitFor(*c, "slow", v1::MAP_STATE_CANCELLED);
  EXPECT_THAT(r.error(), HasSubstr("cancelled"));
  EXPECT_EQ(c->CancelBuild("slow").status().code(), absl::StatusCode::kFailedPrecondition);
  // The name is free again for a real build.
  BuildOrDie(*c, KStepRequest("slow"));
}

TEST_F(ServerTest, FullBuildQueueIsResourceExhausted) {
  Daemon d(db_, dir_.path().string(), {"--build-threads", "1", "--max-queued-builds", "1"});
  auto c = Connect(d);
  AddRoom(*c);
  ASSERT_TRUE(c->StartBuild(SlowRequest("a")).ok());
  ASSERT_TRUE(c->StartBuild(KStepRequest("b", 0.011)).ok());
  absl::StatusOr<v1::BuildMapEvent> full = c->StartBuild(KStepRequest("c", 0.012));
  EXPECT_EQ(full.status().code(), absl::StatusCode::kResourceExhausted) << full.status();
  // An existing map is still answered while the queue is full.
  absl::StatusOr<v1::BuildMapEvent> same = c->StartBuild(SlowRequest("a"));
  ASSERT_TRUE(same.ok()) << same.status();
  EXPECT_TRUE(same->existing());
  EXPECT_EQ(c->GetMap("b")->state(), v1::MAP_STATE_QUEUED);
  ASSERT_TRUE(c->DeleteMap("b").ok());
  ASSERT_TRUE(c->DeleteMap("a").ok());
  EXPECT_EQ(c->GetMap("a").status().code(), absl::StatusCode::kNotFound);
}

TEST_F(ServerTest, DeadlinesAreHonoured) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  AddRoom(*c);
  BuildOrDie(*c, KStepRequest("room"));
  absl::StatusOr<v1::KStepPlan> p =
      c->PlanKStep("room", {1, 1}, {1, 0}, std::chrono::milliseconds(-1));
  EXPECT_EQ(p.status().code(), absl::StatusCode::kDeadlineExceeded) << p.status();
  // Waiting on a build with a short deadline gives up waiting; the build itself goes on.
  absl::StatusOr<v1::BuildMapEvent> w =
      c->BuildMap(KStepRequest("finer", 0.02), {}, std::chrono::milliseconds(50));
  EXPECT_EQ(w.status().code(), absl::StatusCode::kDeadlineExceeded) << w.status();
  WaitFor(*c, "finer", v1::MAP_STATE_READY);
  EXPECT_TRUE(c->PlanKStep("finer", {1, 1}, {1, 0}).ok());
}

TEST_F(ServerTest, BatchAnswersInOrderWithPerItemErrors) {
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  AddRoom(*c);
  BuildOrDie(*c, KStepRequest("room"));
  std::vector<v1::PlanBatchItem> items;
  for (int i = 0; i < 200; ++i) {
    v1::PlanBatchItem item;
    item.set_id("q" + std::to_string(i));
    item.mutable_request()->set_map(i == 7 ? "missing" : "room");
    auto* q = item.mutable_request()->mutable_kstep();
    q->mutable_start()->set_x(i == 3 ? kNaN : 1.0 + (i % 7));
    q->mutable_start()->set_y(1.0);
    q->mutable_direction()->set_x(std::cos(i));
    q->mutable_direction()->set_y(std::sin(i));
    items.push_back(item);
  }
  std::vector<v1::PlanBatchResult> results;
  ASSERT_TRUE(
      c->PlanBatch(items, [&](const v1::PlanBatchResult& r) { results.push_back(r); }).ok());
  ASSERT_EQ(results.size(), items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(results[i].id(), items[i].id());
    if (i == 3 || i == 7) {
      EXPECT_TRUE(results[i].has_error()) << i;
    }
  }
  EXPECT_EQ(results[3].error().code(), static_cast<int>(absl::StatusCode::kInvalidArgument));
  EXPECT_EQ(results[7].error().code(), static_cast<int>(absl::StatusCode::kNotFound));
  EXPECT_TRUE(results[0].has_plan());
}

TEST_F(ServerTest, SigtermWithConnectedIdleClientIsQuick) {
  Daemon d(db_, dir_.path().string(), {"--grace-seconds", "5"});
  auto c = Connect(d);
  AddRoom(*c);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(d.Stop(SIGTERM), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2)) << d.log();
}

TEST_F(ServerTest, SigtermDuringBuildCancelsItCleanly) {
  {
    Daemon d(db_, dir_.path().string(), {"--grace-seconds", "5"});
    auto c = Connect(d);
    AddRoom(*c);
    ASSERT_TRUE(c->StartBuild(SlowRequest("slow")).ok());
    WaitFor(*c, "slow", v1::MAP_STATE_BUILDING);
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(d.Stop(SIGTERM), 0);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5)) << d.log();
    EXPECT_THAT(d.log(), HasSubstr("build cancelled"));
    EXPECT_THAT(d.log(), HasSubstr("stopped cleanly"));
  }
  Daemon d(db_, dir_.path().string());
  auto c = Connect(d);
  absl::StatusOr<v1::MapRecord> r = c->GetMap("slow");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->state(), v1::MAP_STATE_CANCELLED);
  EXPECT_THAT(r->error(), HasSubstr("shutting down"));
}

TEST_F(ServerTest, SigtermLetsARunningBatchFinish) {
  Daemon d(db_, dir_.path().string(), {"--grace-seconds", "10"});
  auto c = Connect(d);
  AddRoom(*c);
  BuildOrDie(*c, KStepRequest("room"));
  std::unique_ptr<PlanBatchStream> stream = c->OpenPlanBatch();
  v1::PlanBatchItem item;
  item.set_id("a");
  item.mutable_request()->set_map("room");
  item.mutable_request()->mutable_kstep()->mutable_start()->set_x(1);
  item.mutable_request()->mutable_kstep()->mutable_start()->set_y(1);
  item.mutable_request()->mutable_kstep()->mutable_direction()->set_x(1);
  ASSERT_TRUE(stream->Send(item));
  v1::PlanBatchResult result;
  ASSERT_TRUE(stream->Receive(&result));
  ::kill(d.pid(), SIGTERM);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // New calls are refused while the batch in flight is still served.
  EXPECT_EQ(c->PlanKStep("room", {1, 1}, {1, 0}).status().code(), absl::StatusCode::kUnavailable);
  item.set_id("b");
  ASSERT_TRUE(stream->Send(item));
  ASSERT_TRUE(stream->Receive(&result));
  EXPECT_EQ(result.id(), "b");
  EXPECT_TRUE(result.has_plan());
  stream->CloseSend();
  EXPECT_FALSE(stream->Receive(&result));
  EXPECT_TRUE(stream->Finish().ok());
  EXPECT_EQ(d.Stop(0), 0);  // already exiting: just reap it
}

TEST_F(ServerTest, TokenGuardsCallsThatChangeState) {
  testing::WriteFile(dir_.File("token"), "s3cret\n");
  Daemon d(db_, dir_.path().string(), {"--token-file", dir_.File("token")});
  auto anonymous = Connect(d);
  absl::StatusOr<v1::AddSurfaceResponse> refused = anonymous->AddSurface(testing::ThesisRoomJson());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kUnauthenticated) << refused.status();
  EXPECT_THAT(std::string(refused.status().message()), HasSubstr("token"));
  ClientOptions wrong;
  wrong.token = "guess";
  EXPECT_EQ(Connect(d, wrong)->AddSurface(testing::ThesisRoomJson()).status().code(),
            absl::StatusCode::kUnauthenticated);
  ClientOptions right;
  right.token = "s3cret";
  auto admin = Connect(d, right);
  AddRoom(*admin);
  EXPECT_EQ(anonymous->BuildMap(KStepRequest("room")).status().code(),
            absl::StatusCode::kUnauthenticated);
  BuildOrDie(*admin, KStepRequest("room"));
  // Reads and plans need no token.
  EXPECT_TRUE(anonymous->Health().ok());
  EXPECT_TRUE(anonymous->ListMaps().ok());
  EXPECT_TRUE(anonymous->PlanKStep("room", {1, 1}, {1, 0.3}).ok());
  EXPECT_EQ(anonymous->DeleteMap("room").code(), absl::StatusCode::kUnauthenticated);
  EXPECT_TRUE(admin->DeleteMap("room").ok());
}

TEST_F(ServerTest, TooBigAMapIsRefusedUpFrontWithResourceExhausted) {
  Daemon d(db_, dir_.path().string(), {"--map-max-mb", "1"});
  auto c = Connect(d);
  AddRoom(*c);
  absl::StatusOr<v1::BuildMapEvent> big = c->BuildMap(KStepRequest("big", 0.02));
  EXPECT_EQ(big.status().code(), absl::StatusCode::kResourceExhausted) << big.status();
  EXPECT_THAT(std::string(big.status().message()), HasSubstr("spec.kstep.ds"));
  EXPECT_THAT(std::string(big.status().message()), HasSubstr("would need about"));
  // Refused before any record was made: nothing failed is left behind.
  EXPECT_EQ(c->GetMap("big").status().code(), absl::StatusCode::kNotFound);
  // The daemon is fine and the name can be used again.
  BuildOrDie(*c, KStepRequest("big", 0.5));
}

TEST_F(ServerTest, CacheBudgetEvictsAndReloads) {
  // Two maps of ~10 MiB each in a 12 MiB cache: asking them in turn reloads each time.
  Daemon d(db_, dir_.path().string(), {"--cache-mb", "12"});
  auto c = Connect(d);
  AddRoom(*c);
  BuildOrDie(*c, KStepRequest("a", 0.05));
  BuildOrDie(*c, KStepRequest("b", 0.051));
  for (int i = 0; i < 3; ++i) {
    for (const char* map : {"a", "b"}) {
      absl::StatusOr<v1::KStepPlan> p = c->PlanKStep(map, {1, 1}, {1, 0.3});
      ASSERT_TRUE(p.ok()) << p.status();
    }
  }
  const std::string log = d.log();
  std::size_t loads = 0;
  for (std::size_t at = 0; (at = log.find("loaded from the store", at)) != std::string::npos;
       ++at) {
    ++loads;
  }
  EXPECT_GE(loads, 4u) << log;
}

TEST_F(ServerTest, ServesTlsWhenConfigured) {
  if (::access("/usr/bin/openssl", X_OK) != 0) GTEST_SKIP() << "no openssl to make a certificate";
  const std::string cert = dir_.File("cert.pem"), key = dir_.File("key.pem");
  testing::RunResult made =
      testing::Run({"/usr/bin/openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout",
                    key, "-out", cert, "-days", "2", "-subj", "/CN=localhost", "-addext",
                    "subjectAltName=IP:127.0.0.1,DNS:localhost"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  Daemon d(db_, dir_.path().string(), {"--tls-cert", cert, "--tls-key", key});
  ClientOptions tls;
  tls.tls_root_pem = testing::ReadFile(cert);
  auto secure = Connect(d, tls);
  EXPECT_TRUE(secure->Health().ok());
  AddRoom(*secure);
  ClientOptions plain;
  plain.max_attempts = 1;
  EXPECT_EQ(Connect(d, plain)->Health().code(), absl::StatusCode::kUnavailable);
}

TEST_F(ServerTest, RetriesUntilTheServerIsUp) {
  // With nobody listening, UNAVAILABLE naming the address.
  ClientOptions o;
  o.max_attempts = 1;
  auto dead = Client::Connect("127.0.0.1:1", o);
  ASSERT_TRUE(dead.ok());
  absl::Status s = (*dead)->Health();
  EXPECT_EQ(s.code(), absl::StatusCode::kUnavailable);
  EXPECT_THAT(std::string(s.message()), HasSubstr("127.0.0.1:1"));

  // A client whose server restarts rides it out: it fails while the server is down, and the
  // first call after the server is back gets through within its retries (100 + 200 ms). Over
  // the old channel it did not, even seconds later: gRPC 1.51's pick_first stayed in
  // TRANSIENT_FAILURE, so a retry goes over a fresh channel.
  std::string address;
  {
    Daemon first(db_, dir_.path().string());
    address = first.address();
  }
  ClientOptions retrying;
  retrying.max_attempts = 3;
  retrying.initial_backoff = std::chrono::milliseconds(100);
  auto client = Client::Connect(address, retrying);
  ASSERT_TRUE(client.ok());
  EXPECT_EQ((*client)->Health().code(), absl::StatusCode::kUnavailable);
  Daemon again(db_, dir_.path().string(), {"--listen", address});
  ASSERT_EQ(again.address(), address);
  const auto t0 = std::chrono::steady_clock::now();
  const absl::Status back = (*client)->Health();
  EXPECT_TRUE(back.ok()) << back;
  std::cout
      << "first call after the restart answered in "
      << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()
      << " ms\n";
}

}  // namespace
}  // namespace foothold
