// The adaptive lattice (thesis 6.1): its rule checked against the profile measured
// independently (every millimetre, not at the vertices the lattice looks at), the regular
// lattice it must reduce to, and what the sampler and the blob make of it.
#include "core/pim/internal/arc_lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/geometry/surface_json.h"
#include "core/pim/internal/roadmap.h"
#include "core/pim/internal/sampling.h"
#include "core/robot/skeleton5.h"

namespace foothold::pim {
namespace {

geometry::Surface Profile(const std::string& points) {
  absl::StatusOr<geometry::Surface> s = geometry::ParseSurfaceJson(
      R"({"name": "test", "loops": [{"profile": )" + points + R"(}], "friction": 0.6})");
  EXPECT_TRUE(s.ok()) << s.status();
  return *s;
}

// Level 6 m, then a 0.15 m step up over 0.1 m, level again (tools/recovery/grounds/step15).
geometry::Surface Step15() {
  return Profile("[[-3.0, 0.0], [-0.05, 0.0], [0.05, 0.15], [3.0, 0.15]]");
}

// The most the profile strays from the chord over [a, b], measured every millimetre.
double MeasuredDeviation(const geometry::Surface& surface, double a, double b) {
  const Eigen::Vector2d p = surface.PointAt(a).position;
  const Eigen::Vector2d d = (surface.PointAt(b).position - p).normalized();
  double worst = 0.0;
  for (double s = a; s <= b; s += 1e-3) {
    const Eigen::Vector2d w = surface.PointAt(s).position - p;
    worst = std::max(worst, std::abs(w.x() * d.y() - w.y() * d.x()));
  }
  return worst;
}

TEST(ArcLattice, WithoutACoarsestStepItIsTheRegularLattice) {
  const geometry::Surface ground = Step15();
  const ArcLattice lattice(ground, 0.1, 0.0);
  EXPECT_TRUE(lattice.regular());
  const long last = static_cast<long>(std::floor(ground.total_length() / 0.1));
  ASSERT_EQ(lattice.positions().size(), static_cast<std::size_t>(last + 1));
  for (long k = 0; k <= last; ++k) EXPECT_EQ(lattice.positions()[k], static_cast<double>(k) * 0.1);
  EXPECT_EQ(lattice.SpacingAt(1.234), 0.1);
  // The regular lattice of twice the step (a state's samples that do not fit) is, bit for
  // bit, every second position of it.
  const std::vector<double> coarser = ArcLattice(ground, 0.2, 0.0).positions();
  ASSERT_EQ(coarser.size(), (lattice.positions().size() + 1) / 2);
  for (std::size_t k = 0; k < coarser.size(); ++k)
    EXPECT_EQ(coarser[k], lattice.positions()[2 * k]);
}

TEST(ArcLattice, GroundThatBendsEverywhereKeepsTheFineLattice) {
  // A zigzag: 4 cm up and down every 10 cm, so no span strays less than 5 mm from its chord.
  std::string zigzag = "[";
  for (int i = 0; i <= 40; ++i) {
    zigzag += (i ? ", [" : "[") + std::to_string(0.1 * i) + ", " + (i % 2 ? "0.04" : "0.0") + "]";
  }
  const geometry::Surface ground = Profile(zigzag + "]");
  const ArcLattice adaptive(ground, 0.05, 0.4);
  EXPECT_TRUE(adaptive.regular());
  EXPECT_EQ(adaptive.positions(), ArcLattice(ground, 0.05, 0.0).positions());
}

TEST(ArcLattice, FineAtTheStepCoarseOnTheLevelsAndGraded) {
  const geometry::Surface ground = Step15();
  const double step = 0.05, coarsest = 0.4;
  const ArcLattice lattice(ground, step, coarsest);
  EXPECT_FALSE(lattice.regular());
  const std::vector<double>& s = lattice.positions();
  ASSERT_GE(s.size(), 3u);
  EXPECT_EQ(s.front(), 0.0);
  const double step_edge = 2.95;  // arc length where the step begins
  double widest = 0.0;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double gap = s[i + 1] - s[i];
    widest = std::max(widest, gap);
    // On the fine lattice: a whole number of steps from the start.
    EXPECT_NEAR(s[i] / step, std::round(s[i] / step), 1e-9) << s[i];
    // Graded: a neighbour at most twice as wide (the remainder at the end aside).
    if (i + 3 < s.size()) {
      const double next = s[i + 2] - s[i + 1];
      EXPECT_LE(std::max(gap, next), 2.0 * std::min(gap, next) + 1e-9) << s[i];
    }
    // Rule 2, measured independently: a span wider than the step is straight to within the
    // tolerance together with one span of its width either side.
    if (gap > step + 1e-9) {
      const double a = std::max(0.0, s[i] - gap);
      const double b = std::min(ground.total_length(), s[i + 1] + gap);
      EXPECT_LE(MeasuredDeviation(ground, a, b), kStraightWithin + 1e-6) << s[i] << " " << gap;
    }
  }
  EXPECT_NEAR(widest, coarsest, 1e-9);
  // Around the step's edges the lattice is the fine one.
  for (double at : {step_edge, step_edge + std::hypot(0.1, 0.15)}) {
    EXPECT_NEAR(lattice.SpacingAt(at), step, 1e-9) << at;
  }
  // Far fewer positions than the fine regular lattice's 122.
  EXPECT_LT(s.size(), 60u);
  EXPECT_GT(s.size(), 20u);
}

// A state whose samples do not fit doubles the finest step (sampling.h): contacts it holds
// must still be on the positions of the states that kept the finer lattice.
TEST(ArcLattice, EachDoubledLatticeIsPartOfTheOneBefore) {
  std::string bumps = "[";
  for (int i = 0; i <= 100; ++i) {
    const double x = 0.05 * i;
    bumps += (i ? ", [" : "[") + std::to_string(x) + ", " +
             std::to_string(0.03 * (1.0 - std::cos(2.0 * M_PI * x))) + "]";
  }
  const geometry::Surface grounds[] = {Step15(), Profile(bumps + "]")};
  for (const geometry::Surface& ground : grounds) {
    for (const auto& [step, coarsest] :
         {std::pair{0.05, 0.4}, std::pair{0.1, 0.8}, std::pair{0.15, 0.6}, std::pair{0.02, 0.64}}) {
      std::vector<double> finer = ArcLattice(ground, step, coarsest).positions();
      for (double h = 2.0 * step; h < ground.total_length(); h *= 2.0) {
        const std::vector<double> doubled =
            ArcLattice(ground, h, std::max(coarsest, h)).positions();
        const std::set<double> before(finer.begin(), finer.end());
        for (double x : doubled) EXPECT_TRUE(before.count(x)) << step << " " << h << " " << x;
        EXPECT_LE(doubled.size(), finer.size());
        finer = doubled;
      }
    }
  }
}

TEST(ArcLattice, SpacingAtAPositionIsTheWiderGapBesideIt) {
  const ArcLattice lattice(Step15(), 0.05, 0.4);
  const std::vector<double>& s = lattice.positions();
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    const double left = s[i] - s[i - 1], right = s[i + 1] - s[i];
    EXPECT_NEAR(lattice.SpacingAt(s[i]), std::max(left, right), 1e-12);
    EXPECT_NEAR(lattice.SpacingAt(0.5 * (s[i] + s[i + 1])), right, 1e-12);
    EXPECT_TRUE(lattice.WithinOneSpacing(s[i], s[i + 1]));
    // Two spacings apart is not a neighbour where the lattice is uniform around them.
    if (i >= 2 && i + 2 < s.size() && s[i + 2] - s[i - 2] == 4.0 * right) {
      EXPECT_FALSE(lattice.WithinOneSpacing(s[i - 1], s[i + 1])) << s[i];
    }
  }
}

TEST(ArcLattice, EveryStateSamplesTheSharedPositions) {
  absl::StatusOr<robot::RobotModel> model = robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  ASSERT_TRUE(model.ok()) << model.status();
  const geometry::Surface ground = Step15();
  const ContactGeometry geometry(*model);
  const SamplingParams params{0.1, 0.8};
  const ArcLattice lattice = LatticeFor(ground, params);
  ASSERT_FALSE(lattice.regular());
  const std::set<double> positions(lattice.positions().begin(), lattice.positions().end());
  const ContactState hand = With(0, robot::skeleton5::kHandContact);
  const ContactState toe_hand = With(hand, robot::skeleton5::kToe);
  std::set<double> hand_alone;
  for (const Sample& x : SampleState(hand, geometry, ground, params)) hand_alone.insert(x.s[0]);
  EXPECT_EQ(hand_alone, positions);
  const std::vector<Sample> pairs = SampleState(toe_hand, geometry, ground, params);
  ASSERT_FALSE(pairs.empty());
  for (const Sample& x : pairs) {
    for (std::size_t c = 0; c < x.s.size(); ++c) {
      // Both lead (toe and hand are on no common link): each on a position, so breaking
      // either contact lands on a sample of the state left.
      EXPECT_EQ(x.lattice[c] == kDependent, false);
      EXPECT_TRUE(positions.count(x.s[c])) << x.s[c];
      EXPECT_EQ(lattice.positions()[x.lattice[c]], x.s[c]);
    }
  }
  // Fewer samples than the regular lattice at the fine step.
  EXPECT_LT(pairs.size(), SampleState(toe_hand, geometry, ground, SamplingParams{0.1}).size());
}

TEST(ArcLattice, AdaptiveMapsRecordTheirCoarsestStepRegularOnesKeepFormat3) {
  RecoveryMapInfo info;
  info.robot = "skeleton5";
  info.surface = "step15";
  info.build_limits = Eigen::VectorXd::Constant(5, 60.0);
  info.lattice_step = 0.1;
  info.resolution = 0.02;
  const std::string regular = Roadmap(info, {}, {}).Serialize();
  EXPECT_EQ(regular[5], 3);
  info.coarsest_step = 0.8;
  const std::string adaptive = Roadmap(info, {}, {}).Serialize();
  EXPECT_EQ(adaptive[5], 4);
  absl::StatusOr<Roadmap> back = Roadmap::Deserialize(adaptive);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->info().coarsest_step, 0.8);
  EXPECT_EQ(back->Serialize(), adaptive);
  absl::StatusOr<Roadmap> old = Roadmap::Deserialize(regular);
  ASSERT_TRUE(old.ok()) << old.status();
  EXPECT_EQ(old->info().coarsest_step, 0.0);
}

}  // namespace
}  // namespace foothold::pim
