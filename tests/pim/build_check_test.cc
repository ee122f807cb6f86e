// Issue 15, defect 4: `--build-limit elbow=1e20` built 64 vertices instead of about 1 133 and
// prone had no path. Build parameters have ranges, checked before anything is built.
#include "core/pim/internal/build_check.h"

#include <limits>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "test_data.h"

namespace foothold::pim {
namespace {

using ::testing::HasSubstr;

std::string Refusal(const robot::RobotModel& model, const geometry::Surface& ground,
                    const RecoveryBuildParams& params) {
  absl::StatusOr<Roadmap> map = BuildRoadmap(model, ground, params);
  EXPECT_FALSE(map.ok());
  EXPECT_EQ(map.status().code(), absl::StatusCode::kInvalidArgument) << map.status();
  return map.ok() ? "" : std::string(map.status().message());
}

TEST(BuildCheck, HugeOrSpreadBuildLimitsAreRefusedBeforeBuilding) {
  const robot::RobotModel model = LoadSkeleton5();
  const geometry::Surface flat = LoadGround("flat");
  RecoveryBuildParams params;
  params.sampling.step = 0.3;
  params.build_limits = model.torque_limits();
  params.build_limits[3] = 1e20;
  EXPECT_THAT(Refusal(model, flat, params),
              HasSubstr("build limit of joint 'elbow' (Nm) must be in [0.001, 10000], got 1e+20"));
  params.build_limits[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(Refusal(model, flat, params), HasSubstr("joint 'elbow' (Nm) must be in"));
  params.build_limits = model.torque_limits();
  params.build_limits[0] = 0.005;  // 100 Nm elsewhere: a spread of 2e4
  EXPECT_THAT(Refusal(model, flat, params),
              HasSubstr("build limits span more than a factor 10000 (joint 'hip' at 100 Nm, joint "
                        "'knee' at 0.005 Nm)"));
  params.build_limits[0] = 0.01;  // a spread of exactly 1e4 is within
  EXPECT_TRUE(CheckBuildParams(model, flat, params).ok());
}

TEST(BuildCheck, EveryParameterHasARange) {
  const robot::RobotModel model = LoadSkeleton5();
  const geometry::Surface flat = LoadGround("flat");
  auto refused = [&](auto change, const std::string& mention) {
    RecoveryBuildParams params;
    params.sampling.step = 0.3;
    change(params);
    const absl::Status s = CheckBuildParams(model, flat, params);
    EXPECT_FALSE(s.ok()) << mention;
    EXPECT_THAT(std::string(s.message()), HasSubstr(mention));
  };
  refused([](RecoveryBuildParams& p) { p.sampling.step = 1e-9; },
          "lattice step (m) must be in [0.001, 10]");
  refused([](RecoveryBuildParams& p) { p.sampling.step = 1e300; }, "lattice step");
  refused([](RecoveryBuildParams& p) { p.reach.resolution = 0; }, "reach.resolution");
  refused([](RecoveryBuildParams& p) { p.select.per_sample = 100000; }, "select.per_sample");
  refused([](RecoveryBuildParams& p) { p.select.random_candidates = -1; },
          "select.random_candidates");
  refused([](RecoveryBuildParams& p) { p.transition_links = 1 << 30; }, "transition_links");
  refused([](RecoveryBuildParams& p) { p.build_limits = Eigen::VectorXd::Ones(2); },
          "build limits: expected 4 values, got 2");
  const geometry::Surface room = LoadGround("thesis-room");
  RecoveryBuildParams params;
  EXPECT_THAT(std::string(CheckBuildParams(model, room, params).message()),
              HasSubstr("a recovery map needs a single open ground profile"));
}

}  // namespace
}  // namespace foothold::pim
