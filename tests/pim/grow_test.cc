// Growing a recovery map around a start (internal/grower.h, RecoveryMap::PlanGrowing): what
// it keeps, what it adds, its checks at the boundary, its determinism. Growth where a start
// really fails is tested on the curved ground's map (recovery_test.cc), whose build the
// curved-ground test already pays for.
#include <gtest/gtest.h>

#include <iostream>

#include "core/pim/internal/grower.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/query.h"
#include "core/pim/internal/recovery_map_data.h"
#include "tests/pim/test_data.h"
#include "tools/recovery/map_cut.h"
#include "tools/recovery/perturbed_starts.h"

namespace foothold::pim {
namespace {

const World& Flat() { return SharedWorld("flat", 0.3, SelectParams{}.per_sample); }

// A resting fallen pose off the map's postures (perturbed_starts.h).
Eigen::VectorXd OffLatticeStart(const World& w) {
  const Eigen::VectorXd prone = *NamedPose(w.model, w.ground, "prone");
  const std::vector<Eigen::VectorXd> starts = PerturbedProneStarts(w.model, w.ground, prone, 3, 11);
  EXPECT_EQ(starts.size(), 3u);
  return starts.back();
}

absl::StatusOr<Growth> GrowOn(const World& w, const Eigen::VectorXd& start,
                              const Termination& stop = {}) {
  const PoseChecker poses(w.model, w.ground, w.map.info().build_limits,
                          w.map.info().stability_margin);
  return GrowAround(w.map, w.model, w.ground, start, poses.Touching(start), {}, stop);
}

TEST(Grow, KeepsTheMapAndAddsVerticesAroundTheStart) {
  const World& w = Flat();
  const Eigen::VectorXd start = OffLatticeStart(w);
  absl::StatusOr<Growth> g = GrowOn(w, start);
  ASSERT_TRUE(g.ok()) << g.status();
  ASSERT_GT(g->vertices_added, 0);
  std::cout << "grew " << g->vertices_added << " vertices and " << g->edges_added << " edges onto "
            << w.map.vertices().size() << " and " << w.map.edges().size() << "\n";
  const Roadmap& grown = g->map;
  const int n = static_cast<int>(w.map.vertices().size());
  ASSERT_EQ(grown.vertices().size(), w.map.vertices().size() + g->vertices_added);
  ASSERT_EQ(grown.edges().size(), w.map.edges().size() + g->edges_added);
  for (int v = 0; v < n; ++v) {
    EXPECT_EQ(grown.vertices()[v].state, w.map.vertices()[v].state);
    EXPECT_EQ(grown.vertices()[v].q, w.map.vertices()[v].q);
  }
  // Every old edge is still there, unchanged; every new one touches a new vertex.
  std::vector<const Edge*> old_edges;
  for (const Edge& e : grown.edges()) {
    if (e.from < n && e.to < n) {
      old_edges.push_back(&e);
    } else {
      EXPECT_TRUE(e.from >= n || e.to >= n);
    }
  }
  ASSERT_EQ(old_edges.size(), w.map.edges().size());
  for (std::size_t i = 0; i < old_edges.size(); ++i) {
    EXPECT_EQ(old_edges[i]->from, w.map.edges()[i].from);
    EXPECT_EQ(old_edges[i]->to, w.map.edges()[i].to);
    EXPECT_EQ(old_edges[i]->kind, w.map.edges()[i].kind);
  }
  // Every new vertex rests in its state under the build limits with the map's margin.
  const PoseChecker poses(w.model, w.ground, w.map.info().build_limits,
                          w.map.info().stability_margin);
  for (int v = n; v < static_cast<int>(grown.vertices().size()); ++v) {
    EXPECT_TRUE(poses.Feasible(grown.vertices()[v].q, grown.vertices()[v].state)) << v;
  }
  // The grown bytes read back as the same map.
  absl::StatusOr<Roadmap> back = Roadmap::Deserialize(grown.Serialize());
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->Serialize(), grown.Serialize());
}

TEST(Grow, TheSameMapAndStartGiveTheSameBytes) {
  const World& w = Flat();
  const Eigen::VectorXd start = OffLatticeStart(w);
  absl::StatusOr<Growth> a = GrowOn(w, start);
  absl::StatusOr<Growth> b = GrowOn(w, start);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->map.Serialize(), b->map.Serialize());
}

// A sequence of growths, each on the map the one before grew (as the service stores them, one
// version after another), gives the same bytes every time it is replayed: issue 13's
// determinism, over more than one step.
TEST(Grow, TheSameSequenceOfStartsGivesTheSameBytes) {
  const World& w = Flat();
  const Eigen::VectorXd prone = *NamedPose(w.model, w.ground, "prone");
  const std::vector<Eigen::VectorXd> starts = PerturbedProneStarts(w.model, w.ground, prone, 3, 11);
  ASSERT_EQ(starts.size(), 3u);
  const PoseChecker poses(w.model, w.ground, w.map.info().build_limits,
                          w.map.info().stability_margin);
  auto grow_all = [&] {
    Roadmap map = w.map;
    std::vector<std::string> versions;
    for (const Eigen::VectorXd& start : starts) {
      absl::StatusOr<Growth> g =
          GrowAround(map, w.model, w.ground, start, poses.Touching(start), {}, {});
      EXPECT_TRUE(g.ok()) << g.status();
      if (!g.ok()) break;
      map = std::move(g->map);
      versions.push_back(map.Serialize());
    }
    return versions;
  };
  const std::vector<std::string> first = grow_all();
  const std::vector<std::string> second = grow_all();
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first, second);
  // Each growth added something: the sequence is not three copies of one map.
  EXPECT_LT(first[0].size(), first[1].size());
  EXPECT_LT(first[1].size(), first[2].size());
}

TEST(Grow, ThePlanFromTheStartStillPassesOnTheGrownMap) {
  const World& w = Flat();
  const Eigen::VectorXd start = OffLatticeStart(w);
  absl::StatusOr<Growth> g = GrowOn(w, start);
  ASSERT_TRUE(g.ok()) << g.status();
  QueryParams q;
  q.limits = Eigen::VectorXd::Constant(4, 100.0);
  absl::StatusOr<RecoveryPlan> plan = RecoveryPlanner(g->map, w.model, w.ground)
                                          .Plan(start, std::nullopt, *StandingFor(w.model), q);
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_TRUE(plan->feasible) << plan->reason;
}

TEST(Grow, ChecksItsStartAndHonoursItsTermination) {
  const World& w = Flat();
  const Eigen::VectorXd start = OffLatticeStart(w);
  Eigen::VectorXd nan = start;
  nan[3] = std::nan("");
  EXPECT_EQ(GrowOn(w, nan).status().code(), absl::StatusCode::kInvalidArgument);
  Eigen::VectorXd floating = start;
  floating[1] += 0.2;  // in the air: it rests on nothing
  EXPECT_EQ(GrowAround(w.map, w.model, w.ground, floating, 1, {}, {}).status().code(),
            absl::StatusCode::kFailedPrecondition);
  const CancelFlag flag;
  flag.Cancel();
  EXPECT_EQ(GrowOn(w, start, Termination().WithFlag(flag)).status().code(),
            absl::StatusCode::kCancelled);
}

// The facade plans first and grows only for a start that failed (GrowthCouldHelp): a start
// that plans leaves the map as it is, and growth that does not make a start plan is not kept.
TEST(Grow, PlanGrowingLeavesAMapThatAnswersAlone) {
  const World& w = Flat();
  const RecoveryMap map = internal::RecoveryMapData::Wrap(w.map, w.model, w.ground);
  RecoveryQuery query;
  query.start = OffLatticeStart(w);
  absl::StatusOr<RecoveryMap::GrownAnswer> a = map.PlanGrowing(query);
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_TRUE(a->answer.plan.feasible) << a->answer.plan.reason;
  EXPECT_FALSE(a->growth.grew);
  EXPECT_EQ(a->map, nullptr);
  EXPECT_FALSE(a->growth.tried);
  // Supine has no way up on this map (skeleton5's knee: recovery_test.cc): growth around it is
  // tried, finds none either, and is not kept.
  query.start = std::string("supine");
  absl::StatusOr<RecoveryMap::GrownAnswer> b = map.PlanGrowing(query);
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_FALSE(b->answer.plan.feasible);
  EXPECT_EQ(b->answer.plan.failure, Failure::kNoPath);
  EXPECT_TRUE(b->growth.tried);
  EXPECT_FALSE(b->growth.grew);
  EXPECT_EQ(b->map, nullptr);
}

// The hole tests and experiments cut around a start (map_cut.h) is refused on a flat map: its
// poses sit in frames of their own, where the hole would land elsewhere.
TEST(Grow, AHoleAroundAStartNeedsAMapWithAbsolutePlacements) {
  const World& w = Flat();
  ASSERT_TRUE(w.map.info().translation_invariant);
  const Eigen::VectorXd start = OffLatticeStart(w);
  const PoseChecker touching(w.model, w.ground, w.map.info().build_limits, 0.0);
  EXPECT_EQ(
      WithoutVerticesNear(w.map, touching, start, touching.Touching(start), 0.7).status().code(),
      absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace foothold::pim
