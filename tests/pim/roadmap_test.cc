// Properties of a built recovery map that must hold whatever the sampling: determinism, a
// faithful binary form, every edge re-verified independently, and sound torque-limit masks.
#include "core/pim/internal/roadmap.h"

#include <gtest/gtest.h>

#include <random>

#include "core/kinematics/kinematics.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/pose_check.h"
#include "tests/pim/test_data.h"

namespace foothold::pim {
namespace {

class SmallMap : public ::testing::Test {
 protected:
  void SetUp() override {
    const World& world = SharedWorld("flat", 0.3, 2);
    model_ = &world.model;
    flat_ = &world.ground;
    map_ = &world.map;
  }
  const robot::RobotModel* model_ = nullptr;
  const geometry::Surface* flat_ = nullptr;
  const Roadmap* map_ = nullptr;
};

TEST_F(SmallMap, HasVerticesAndEveryKindOfEdge) {
  ASSERT_GT(map_->vertices().size(), 100u);
  int kinds[4] = {0, 0, 0, 0};
  for (const Edge& e : map_->edges()) ++kinds[static_cast<int>(e.kind)];
  for (int k = 0; k < 4; ++k) EXPECT_GT(kinds[k], 0) << "edge kind " << k;
}

TEST_F(SmallMap, SameSeedSameBytes) {
  RecoveryBuildParams params;
  params.sampling.step = 0.3;
  params.select.per_sample = 2;
  params.threads = 1;  // a different schedule must not change the result
  absl::StatusOr<Roadmap> again = BuildRoadmap(*model_, *flat_, params);
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(again->Serialize(), map_->Serialize());
}

TEST_F(SmallMap, BinaryFormRoundTripsAndRejectsCorruption) {
  const std::string bytes = map_->Serialize();
  absl::StatusOr<Roadmap> back = Roadmap::Deserialize(bytes);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->Serialize(), bytes);
  EXPECT_EQ(back->vertices().size(), map_->vertices().size());
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x10;
  EXPECT_EQ(Roadmap::Deserialize(flipped).status().code(), absl::StatusCode::kDataLoss);
  EXPECT_EQ(Roadmap::Deserialize(bytes.substr(0, bytes.size() - 9)).status().code(),
            absl::StatusCode::kDataLoss);
  EXPECT_FALSE(Roadmap::Deserialize("").ok());
}

// Every vertex and every pose of every edge, checked again from scratch under the build
// limits, and consecutive poses of an edge no farther apart than the build's resolution.
TEST_F(SmallMap, EveryVertexAndEdgeReverifies) {
  const PoseChecker poses(*model_, *flat_, map_->info().build_limits);
  for (const Vertex& v : map_->vertices()) {
    std::string why;
    ASSERT_TRUE(poses.Feasible(v.q, v.state, {}, nullptr, &why)) << why;
  }
  const double resolution = map_->info().resolution * (1.0 + 1e-9);
  for (const Edge& e : map_->edges()) {
    const Vertex& from = map_->vertices()[e.from];
    const Vertex& to = map_->vertices()[e.to];
    const Eigen::VectorXd end = TranslateAlong(*flat_, to.q, e.shift);
    if (e.kind == EdgeKind::kMake || e.kind == EdgeKind::kBreak) {
      EXPECT_LT(poses.Travel(from.q, end), 1e-9);
      EXPECT_EQ(NumActive(from.state ^ to.state), 1);
      EXPECT_EQ(from.state ^ to.state, 1u << e.contact);
      continue;
    }
    EXPECT_EQ(from.state, to.state);
    Slide slide;
    if (e.kind == EdgeKind::kSlide) {
      // The sliding contacts really move that way, and every other contact stays put.
      const kinematics::Kinematics ka(*model_, from.q), kb(*model_, end);
      for (int c : ActiveContacts(from.state)) {
        const double sa = flat_->ClosestPoint(ka.ContactPosition(c)).s;
        const double sb = flat_->ClosestPoint(kb.ContactPosition(c)).s;
        if (Has(e.sliding, c)) {
          EXPECT_GT((sb - sa) * e.direction, 0.0);
        } else {
          EXPECT_NEAR(sa, sb, 1e-6);
        }
      }
      slide = {e.sliding, e.direction};
    }
    std::vector<Eigen::VectorXd> chain = {from.q};
    chain.insert(chain.end(), e.path.begin(), e.path.end());
    chain.push_back(end);
    for (std::size_t i = 0; i < chain.size(); ++i) {
      ASSERT_TRUE(poses.Feasible(chain[i], from.state, slide)) << "edge pose " << i;
      if (i > 0) {
        ASSERT_LE(poses.Travel(chain[i - 1], chain[i]), resolution);
      }
    }
  }
}

// A mask decision is never wrong: what the summaries call feasible is feasible, what they call
// infeasible is infeasible, checked with the exact LP on random masks.
TEST_F(SmallMap, MasksAreSound) {
  // The needs are what holding the map's build margin asks.
  const PoseChecker poses(*model_, *flat_, map_->info().build_limits,
                          map_->info().stability_margin);
  ASSERT_GT(map_->info().stability_margin, 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int decided = 0, checks = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd limits(model_->num_joints());
    const double uniform = 0.1 + 0.9 * unit(rng);
    for (int j = 0; j < limits.size(); ++j) limits[j] = map_->info().build_limits[j] * uniform;
    if (trial % 2) limits[trial % limits.size()] *= unit(rng);  // one weak motor
    for (const Vertex& v : map_->vertices()) {
      const MaskVerdict verdict = Classify(v.need, limits, map_->info().build_limits);
      if (verdict == MaskVerdict::kCheck) {
        ++checks;
        continue;
      }
      ++decided;
      ASSERT_EQ(verdict == MaskVerdict::kFeasible, poses.FeasibleUnder(v.q, v.state, limits))
          << "trial " << trial;
    }
  }
  EXPECT_GT(decided, 10 * checks) << "the summaries should decide most masks";
}

// Needs recorded at the build margin prove feasibility at any smaller query margin (a query
// without margin re-solves what they call infeasible, masked_map.h).
TEST_F(SmallMap, NeedsAtTheBuildMarginProveFeasibilityWithoutMargin) {
  const PoseChecker loose(*model_, *flat_, map_->info().build_limits, 0.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int feasible = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd limits = map_->info().build_limits * (0.1 + 0.9 * unit(rng));
    for (const Vertex& v : map_->vertices()) {
      if (Classify(v.need, limits, map_->info().build_limits) != MaskVerdict::kFeasible) continue;
      ++feasible;
      ASSERT_TRUE(loose.FeasibleUnder(v.q, v.state, limits)) << "trial " << trial;
    }
  }
  EXPECT_GT(feasible, 100);
}

}  // namespace
}  // namespace foothold::pim
