// Why the map finds no way up from supine (README, "Supine"): facts about skeleton5 on flat
// ground, checked by brute force over its joint ranges with forward kinematics and the centre of
// mass alone (independent of the map, its sampling and the statics solver). Static equilibrium
// needs the centre of mass above the span of the loaded contacts.
//  1. Sitting (heel and hip down), the centre of mass is always at least 16 cm behind the heel:
//     the hip can only be lifted onto a hand further behind, never onto the feet or onto a hand
//     in front.
//  2. Feet flat with the hand resting behind the heel, the poses split into two families by the
//     knee: crouched (knee 54 degrees and more: the weight far behind the heel) and jack-knifed
//     (knee 30 and less: legs straight, torso folded forward, the only ones that can let go of
//     the hand). Between them no pose rests a hand behind the heel at all, so the robot cannot
//     change family with its feet flat and the hand down.
// These are necessary conditions on poses, not a proof that no motion exists; the backward roll
// over the shoulder, the other way round, needs a balance on the shoulder point alone.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "core/kinematics/kinematics.h"
#include "core/robot/skeleton5.h"
#include "tests/pim/test_data.h"

namespace foothold::pim {
namespace {

namespace s5 = robot::skeleton5;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kResting = 0.01;  // m: a point this close to the ground could bear load

bool Penetrates(const robot::RobotModel& model, const kinematics::Kinematics& k) {
  for (int c = 0; c < model.num_contacts(); ++c) {
    if (k.ContactPosition(c).y() < -1e-9) return true;
  }
  return false;
}

// Calls visit(k) for every pose of the grid over hip, shoulder and elbow at this knee and pitch,
// heel at the origin, that does not go into the ground.
template <typename Visit>
void SweepUpperBody(const robot::RobotModel& model, double pitch, double knee, Visit visit) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_dofs());
  q[2] = pitch;
  for (double hip = s5::kHipLower; hip <= s5::kHipUpper + 1e-9; hip += 2 * kDeg) {
    for (double shoulder = s5::kShoulderLower; shoulder <= s5::kShoulderUpper + 1e-9;
         shoulder += 2 * kDeg) {
      for (double elbow = s5::kElbowLower; elbow <= s5::kElbowUpper + 1e-9; elbow += 3 * kDeg) {
        q.tail(4) << knee, hip, shoulder, elbow;
        const kinematics::Kinematics k(model, q);
        if (!Penetrates(model, k)) visit(k);
      }
    }
  }
}

TEST(SupineAnalysis, SittingKeepsTheWeightBehindTheHeel) {
  const robot::RobotModel model = LoadSkeleton5();
  // Heel at the origin and hip on the ground: shin and thigh are equally long, so the shin leans
  // back from upright by half the knee's supplement: a base pitch of 90 - knee/2 degrees.
  ASSERT_DOUBLE_EQ(s5::kShin, s5::kThigh);
  long poses = 0;
  double max_com_x = -std::numeric_limits<double>::infinity();
  for (double knee = s5::kKneeLower; knee <= s5::kKneeUpper + 1e-9; knee += 6 * kDeg) {
    SweepUpperBody(model, std::numbers::pi / 2 - knee / 2, knee,
                   [&](const kinematics::Kinematics& k) {
                     EXPECT_NEAR(k.ContactPosition(s5::kHipContact).y(), 0.0, 1e-9);
                     ++poses;
                     max_com_x = std::max(max_com_x, k.CenterOfMass().x());
                   });
  }
  std::cout << poses << " sitting poses; the centre of mass at most " << max_com_x
            << " m from the heel\n";
  ASSERT_GT(poses, 100000);  // measured: 7.3 million
  EXPECT_LT(max_com_x, -0.15);
}

TEST(SupineAnalysis, FlatFeetWithTheHandBehindSplitIntoTwoFamilies) {
  const robot::RobotModel model = LoadSkeleton5();
  // Per knee angle (feet flat, pitch 0): poses resting the hand at least 5 cm behind the heel
  // with the centre of mass no further forward than the toe, and the best of them for letting
  // go of the hand (the most forward centre of mass).
  struct Band {
    long poses = 0;
    double max_com_x = -std::numeric_limits<double>::infinity();
  };
  std::map<int, Band> bands;
  for (int knee_deg = 0; knee_deg <= 150; knee_deg += 6) {
    Band& band = bands[knee_deg];
    SweepUpperBody(model, 0.0, knee_deg * kDeg, [&](const kinematics::Kinematics& k) {
      const Eigen::Vector2d hand = k.ContactPosition(s5::kHandContact);
      const double com = k.CenterOfMass().x();
      if (hand.y() > kResting || hand.x() > -0.05 || com > s5::kSole) return;
      ++band.poses;
      band.max_com_x = std::max(band.max_com_x, com);
    });
  }
  for (const auto& [knee, band] : bands) {
    std::cout << "knee " << knee << ": " << band.poses << " poses, centre of mass at most "
              << band.max_com_x << "\n";
    if (knee <= 30) {
      ASSERT_GT(band.poses, 0) << knee;
      EXPECT_GT(band.max_com_x, 0.05) << knee;  // jack-knifed: over the sole, the hand can go
    } else if (knee < 54) {
      EXPECT_EQ(band.poses, 0) << knee;  // the gap
    } else {
      ASSERT_GT(band.poses, 0) << knee;
      EXPECT_LT(band.max_com_x, -0.15) << knee;  // crouched: far behind the heel
    }
  }
}

}  // namespace
}  // namespace foothold::pim
