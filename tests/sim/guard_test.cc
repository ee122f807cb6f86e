// MuJoCo's process-wide error and warning handlers, routed per thread, and replays running
// concurrently: each gets exactly the answer it gets alone.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <string>
#include <thread>
#include <vector>

#include "sim/mjcf.h"
#include "sim/mujoco_guard.h"
#include "sim/mujoco_model.h"
#include "sim/replay.h"
#include "tests/sim/sim_test_util.h"

namespace foothold::sim {
namespace {

TEST(Guard, AnEngineErrorIsAStatusNotAnExit) {
  // MuJoCo's own check inside a C function: a virtual file of size 0 is an mju_error.
  mjVFS* vfs = new mjVFS;
  mj_defaultVFS(vfs);
  const absl::Status s = RunGuarded([&] { mj_makeEmptyFileVFS(vfs, "x.xml", 0); }, nullptr);
  mj_deleteVFS(vfs);
  delete vfs;
  EXPECT_EQ(s.code(), absl::StatusCode::kInternal);
  EXPECT_NE(s.message().find("filesize"), std::string::npos) << s;
  // And the guard is left as it was: the next call is fine.
  EXPECT_TRUE(RunGuarded([] {}, nullptr).ok());
}

TEST(Guard, WarningsGoToTheCallOnTheirOwnThread) {
  std::vector<std::string> a, b;
  auto warn = [](const std::string& text, int times, std::vector<std::string>* out) {
    return RunGuarded(
        [&] {
          for (int i = 0; i < times; ++i) mju_warning(text.c_str());
        },
        out);
  };
  std::thread first([&] { EXPECT_TRUE(warn("from a", 200, &a).ok()); });
  std::thread second([&] { EXPECT_TRUE(warn("from b", 300, &b).ok()); });
  first.join();
  second.join();
  ASSERT_EQ(a.size(), 200u);
  ASSERT_EQ(b.size(), 300u);
  for (const std::string& w : a) EXPECT_EQ(w, "from a");
  for (const std::string& w : b) EXPECT_EQ(w, "from b");
  // Nested: the inner call gets its own, the outer what came before and after.
  std::vector<std::string> outer, inner;
  EXPECT_TRUE(RunGuarded(
                  [&] {
                    mju_warning("outer 1");
                    EXPECT_TRUE(RunGuarded([] { mju_warning("inner"); }, &inner).ok());
                    mju_warning("outer 2");
                  },
                  &outer)
                  .ok());
  EXPECT_EQ(outer, (std::vector<std::string>{"outer 1", "outer 2"}));
  EXPECT_EQ(inner, (std::vector<std::string>{"inner"}));
}

bool SameReport(const ReplayReport& x, const ReplayReport& y) {
  if (x.samples.size() != y.samples.size() || x.off_plan.size() != y.off_plan.size()) return false;
  for (std::size_t i = 0; i < x.samples.size(); ++i) {
    if (x.samples[i].time != y.samples[i].time || x.samples[i].q != y.samples[i].q) return false;
  }
  return x.worst.distance == y.worst.distance && x.peak_torque == y.peak_torque &&
         x.stays_standing == y.stays_standing;
}

// Two replays (the first 80 waypoints of a plan, under two limits), each on two threads at
// once while the main thread loads models: every replay equals the lone one, bit for bit
// (MuJoCo is deterministic).
TEST(Guard, ConcurrentReplaysGiveTheLoneAnswers) {
  const pim::World& w = pim::SharedWorld("flat", 0.4, pim::SelectParams{}.per_sample);
  pim::RecoveryPlan plan = PlanFrom(w, "curled", 100.0);
  plan.waypoints.resize(std::min<std::size_t>(plan.waypoints.size(), 80));
  const Eigen::VectorXd full = Eigen::VectorXd::Constant(4, 100.0),
                        weak = Eigen::VectorXd::Constant(4, 10.0);
  auto replay = [&](const Eigen::VectorXd& limits) {
    absl::StatusOr<ReplayReport> r =
        Replay(w.model, w.ground, plan.waypoints, limits, *pim::StandingFor(w.model));
    EXPECT_TRUE(r.ok()) << r.status();
    return r.ok() ? *std::move(r) : ReplayReport{};
  };
  const ReplayReport lone_full = replay(full), lone_weak = replay(weak);
  Print("curled, 100 Nm", plan, lone_full, w.model);
  Print("curled, 10 Nm", plan, lone_weak, w.model);
  ASSERT_FALSE(SameReport(lone_full, lone_weak))
      << "the two replays must differ for this test to mean anything";
  std::vector<ReplayReport> got(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] { got[i] = replay(i % 2 ? weak : full); });
  for (int i = 0; i < 20; ++i) {
    absl::StatusOr<std::string> xml = MjcfFor(w.model, w.ground);
    ASSERT_TRUE(xml.ok());
    EXPECT_TRUE(MujocoModel::FromMjcf(*xml).ok());
  }
  for (std::thread& t : threads) t.join();
  for (int i = 0; i < 4; ++i)
    EXPECT_TRUE(SameReport(got[i], i % 2 ? lone_weak : lone_full)) << "replay " << i;
}

}  // namespace
}  // namespace foothold::sim
