// The parallel, output-sensitive build against the previous one (reference_build.h): the same
// arrays bit for bit, stage by stage and through Map, for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "absl/strings/str_format.h"
#include "core/geometry/surface_json.h"
#include "core/kstep/angles.h"
#include "core/kstep/assignment.h"
#include "core/kstep/free_pairs.h"
#include "core/kstep/map.h"
#include "core/kstep/map_data.h"
#include "core/kstep/trajectory_set.h"
#include "core/kstep/worker_team.h"
#include "tests/kstep/reference_build.h"
#include "tests/kstep/test_surfaces.h"

namespace foothold::kstep {
namespace {

using geometry::Vec2;

struct Instance {
  std::string name;
  geometry::Surface surface;
  MapParams params;
};

// A room of 64 wavy edges with two obstacles: enough primitives for a grid of many cells.
geometry::Surface WavyRoom() {
  std::string room, obstacle;
  for (int c = 0; c < 64; ++c) {
    const double a = 2 * kPi * c / 64;
    const double r = 5.0 * (1.0 + 0.12 * std::sin(5 * a));
    room += absl::StrFormat("%s[%.9f,%.9f]", c ? "," : "", r * std::cos(a), 0.6 * r * std::sin(a));
  }
  for (int c = 0; c < 9; ++c) {
    const double a = -2 * kPi * c / 9;
    obstacle += absl::StrFormat("%s[%.9f,%.9f]", c ? "," : "", -1.5 + 0.8 * std::cos(a),
                                0.3 + 0.5 * std::sin(a));
  }
  return testing::ParseOrDie(R"({"name": "wavy", "theta_max_deg": 12, "loops": [
      {"polygon": [)" + room +
                             R"(], "free": "inside"},
      {"polygon": [)" + obstacle +
                             R"(], "free": "outside", "theta_max_deg": 25},
      {"circle": {"center": [2.2, -0.4], "radius": 0.6}, "free": "outside"}]})");
}

std::vector<Instance> Instances() {
  std::vector<Instance> out;
  for (double ds : {1.0, 0.5, 0.25, 0.1}) {
    out.push_back(
        {"thesis ds=" + std::to_string(ds), testing::ThesisRoom(), testing::ThesisParams(ds)});
  }
  MapParams narrow = testing::ThesisParams(0.3);
  narrow.theta_max_rad = 4.0 * kPi / 180.0;
  out.push_back({"thesis theta=4deg", testing::ThesisRoom(), narrow});
  for (double ds : {0.45, 0.2}) {
    MapParams params;
    params.ds = ds;
    params.goal = testing::LRoomGoal();
    out.push_back({"l-room ds=" + std::to_string(ds), testing::LRoom(), params});
  }
  MapParams wavy;
  wavy.ds = 0.15;
  wavy.goal = Goal{Vec2(3.0, 1.2), 0.3};
  out.push_back({"wavy room", WavyRoom(), wavy});
  int trial = 0;
  for (auto& [surface, params] : testing::RandomRooms(12, 77)) {
    out.push_back({"random room " + std::to_string(trial++), surface, params});
  }
  return out;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every stage's arrays against the reference, exact costs included.
void ExpectSameStages(const Instance& instance, int threads) {
  absl::StatusOr<reference::ReferenceMap> ref =
      reference::BuildReference(instance.surface, instance.params, false);
  ASSERT_TRUE(ref.ok()) << ref.status();
  absl::StatusOr<std::unique_ptr<internal::MapData>> data =
      internal::PrepareMapData(instance.surface, instance.params, BuildOptions{}.max_bytes);
  ASSERT_TRUE(data.ok()) << data.status();
  internal::MapData& d = **data;
  WorkerTeam team(threads);
  BuildOptions options;
  BuildProgress progress(options);
  absl::StatusOr<FreePairs> pairs = FindFreePairs(d.surface, d.points, team, progress, 0, 1);
  ASSERT_TRUE(pairs.ok()) << pairs.status();
  ASSERT_EQ(pairs->words(), ref->pairs.words()) << "free pairs differ";
  TrajectoryLinks links;
  TrajectorySet set = MakeTrajectorySet(d.points, *pairs, team, &links);
  const Array<int32_t>& reverse = links.reverse;
  ASSERT_EQ(set.out_begin, ref->out_begin);
  ASSERT_EQ(set.by_angle, ref->by_angle);
  ASSERT_EQ(set.by_angle_value.size(), ref->by_angle_value.size());
  for (size_t x = 0; x < set.by_angle_value.size(); ++x) {
    ASSERT_TRUE(SameBits(set.by_angle_value[x], ref->by_angle_value[x])) << x;
  }
  for (size_t id = 0; id < reverse.size(); ++id) {
    const Trajectory& t = set.trajectories[id];
    const Trajectory& r = set.trajectories[reverse[id]];
    ASSERT_TRUE(t.from == r.to && t.to == r.from) << id;
  }
  for (size_t x = 0; x < set.by_angle.size(); ++x) {
    const int32_t slot = reverse[set.by_angle[x]];
    ASSERT_EQ(links.arrival_position[slot], static_cast<int32_t>(x));
    ASSERT_TRUE(SameBits(links.arrival_angle[slot], set.by_angle_value[x]));
  }
  absl::StatusOr<AssignmentResult> assignment =
      AssignKSteps(d.points, d.bounce, instance.params.goal, set, links, team, progress, 0, 1);
  ASSERT_TRUE(assignment.ok()) << assignment.status();
  EXPECT_EQ(assignment->k_max, ref->k_max);
  EXPECT_EQ(assignment->num_unreachable, ref->num_unreachable);
  ASSERT_EQ(set.trajectories.size(), ref->trajectories.size());
  for (size_t id = 0; id < set.trajectories.size(); ++id) {
    const Trajectory& t = set.trajectories[id];
    const Trajectory& r = ref->trajectories[id];
    ASSERT_EQ(t.from, r.from);
    ASSERT_EQ(t.to, r.to);
    ASSERT_EQ(t.k, r.k) << "trajectory " << id;
    ASSERT_TRUE(SameBits(t.cost_to_go, r.cost_to_go) || t.k == kUnreachable) << id;
    if (t.k != kUnreachable) {
      ASSERT_TRUE(SameBits(assignment->cost_to_go[id], ref->cost_to_go[id])) << id;
    }
  }
}

TEST(kstepReference, EveryStageMatchesThePreviousBuildBitForBit) {
  for (const Instance& instance : Instances()) {
    for (int threads : {1, 2, 3}) {
      SCOPED_TRACE(instance.name + ", " + std::to_string(threads) + " threads");
      ExpectSameStages(instance, threads);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

TEST(kstepReference, MapsMatchThePreviousBuildForAnyThreadCount) {
  for (const Instance& instance : Instances()) {
    SCOPED_TRACE(instance.name);
    absl::StatusOr<reference::ReferenceMap> ref =
        reference::BuildReference(instance.surface, instance.params, true);
    ASSERT_TRUE(ref.ok()) << ref.status();
    std::string first_bytes;
    for (int threads : {1, 2, 4}) {
      BuildOptions options;
      options.threads = threads;
      absl::StatusOr<Map> map = Map::Build(instance.surface, instance.params, options);
      ASSERT_TRUE(map.ok()) << map.status();
      ASSERT_EQ(map->trajectories().size(), ref->trajectories.size());
      for (size_t id = 0; id < ref->trajectories.size(); ++id) {
        const Trajectory& t = map->trajectories()[id];
        ASSERT_EQ(t.from, ref->trajectories[id].from);
        ASSERT_EQ(t.to, ref->trajectories[id].to);
        ASSERT_EQ(t.k, ref->trajectories[id].k);
        ASSERT_EQ(map->BestSuccessor(static_cast<int>(id)), ref->best_successor[id]) << id;
      }
      EXPECT_EQ(map->k_max(), ref->k_max);
      EXPECT_EQ(map->num_unreachable(), ref->num_unreachable);
      // The stored bytes are the free-pair triangle the trajectories came from.
      const std::string bytes = map->Serialize();
      if (first_bytes.empty()) first_bytes = bytes;
      EXPECT_EQ(bytes, first_bytes) << threads << " threads";
      absl::StatusOr<Map> loaded = Map::Deserialize(bytes, instance.surface, threads);
      ASSERT_TRUE(loaded.ok()) << loaded.status();
      for (size_t id = 0; id < ref->trajectories.size(); id += 7) {
        ASSERT_EQ(loaded->BestSuccessor(static_cast<int>(id)), ref->best_successor[id]);
      }
    }
  }
}

TEST(kstepReference, ALargeMapIsTheSameOnOneThreadAndMany) {
  const MapParams params = testing::ThesisParams(0.05);
  std::string bytes;
  std::vector<Trajectory> trajectories;
  for (int threads : {1, 2, 5}) {
    BuildOptions options;
    options.threads = threads;
    absl::StatusOr<Map> map = Map::Build(testing::ThesisRoom(), params, options);
    ASSERT_TRUE(map.ok()) << map.status();
    if (bytes.empty()) {
      bytes = map->Serialize();
      trajectories.assign(map->trajectories().begin(), map->trajectories().end());
      continue;
    }
    EXPECT_EQ(map->Serialize(), bytes) << threads << " threads";
    ASSERT_EQ(map->trajectories().size(), trajectories.size());
    for (size_t id = 0; id < trajectories.size(); ++id) {
      ASSERT_EQ(map->trajectories()[id].k, trajectories[id].k) << id;
      ASSERT_EQ(map->trajectories()[id].cost_to_go, trajectories[id].cost_to_go) << id;
    }
  }
}

}  // namespace
}  // namespace foothold::kstep
