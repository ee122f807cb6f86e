// Issue 15 through the client library against a real footholdd: what the CLI cannot send (raw
// bytes, invalid UTF-8, streams held open) and what a stored blob can do to the daemon.
#include <signal.h>

#include <chrono>
#include <iostream>
#include <string>
#include <thread>

#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>

#include "foothold/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "testing/process.h"

namespace foothold {
namespace {

using ::testing::HasSubstr;
using testing::Daemon;
using testing::TempDir;

std::unique_ptr<Client> Connect(const Daemon& d) {
  absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(d.address());
  EXPECT_TRUE(c.ok()) << c.status();
  return *std::move(c);
}

v1::BuildMapRequest Room(const std::string& name) {
  v1::BuildMapRequest r;
  r.set_name(name);
  r.set_surface("thesis-room");
  v1::KStepParams* p = r.mutable_spec()->mutable_kstep();
  p->set_ds(0.25);
  p->mutable_goal()->mutable_center()->set_x(8.5);
  p->mutable_goal()->mutable_center()->set_y(1.0);
  p->mutable_goal()->set_radius(0.5);
  return r;
}

v1::PlanBatchItem Item(const std::string& id) {
  v1::PlanBatchItem item;
  item.set_id(id);
  item.mutable_request()->set_map("room");
  item.mutable_request()->mutable_kstep()->mutable_start()->set_x(1);
  item.mutable_request()->mutable_kstep()->mutable_start()->set_y(1);
  item.mutable_request()->mutable_kstep()->mutable_direction()->set_x(1);
  item.mutable_request()->mutable_kstep()->mutable_direction()->set_y(0.3);
  return item;
}

// Defect 7: an open plan-batch stream held shutdown for the whole grace period and then ended
// with gRPC's generic UNAVAILABLE. Now it ends at once with the daemon's own status.
TEST(HardeningServer, AnOpenBatchStreamEndsAtShutdownWithTheDaemonsStatus) {
  TempDir dir("harden-batch");
  Daemon d(dir.File("foothold.db"), dir.path().string(), {"--grace-seconds", "10"});
  auto c = Connect(d);
  ASSERT_TRUE(c->AddSurface(testing::ThesisRoomJson()).ok());
  ASSERT_TRUE(c->BuildMap(Room("room")).ok());
  std::unique_ptr<PlanBatchStream> stream = c->OpenPlanBatch();
  ASSERT_TRUE(stream->Send(Item("a")));
  v1::PlanBatchResult result;
  ASSERT_TRUE(stream->Receive(&result));
  EXPECT_TRUE(result.plan().has_kstep());
  // The stream stays open and idle: SIGTERM.
  const auto t0 = std::chrono::steady_clock::now();
  std::thread stop([&] { EXPECT_EQ(d.Stop(SIGTERM, std::chrono::seconds(20)), 0); });
  EXPECT_FALSE(stream->Receive(&result));
  const absl::Status finished = stream->Finish();
  stop.join();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "an idle batch stream: the daemon exited " << took * 1e3 << " ms after SIGTERM ("
            << finished << ")\n";
  EXPECT_LT(took, 2.0);
  EXPECT_EQ(finished.code(), absl::StatusCode::kUnavailable);
  EXPECT_THAT(std::string(finished.message()), HasSubstr("footholdd is shutting down"));
}

}  // namespace
}  // namespace foothold
