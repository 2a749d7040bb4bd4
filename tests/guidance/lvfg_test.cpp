// LVFG against lvfg_vector.json (equations.md section 5).
#include "guidance/lvfg.h"

#include <cmath>

#include <gtest/gtest.h>

#include "guidance/angles.h"
#include "support/test_data.h"

namespace standoff::guidance {
namespace {

constexpr double kTol = 1e-9;

nlohmann::json vectors() { return test::loadJson("vectors/lvfg_vector.json"); }

class LvfgVectorTest : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    const nlohmann::json all = vectors();
    options_.vd = all.at("vd");
    options_.rd = all.at("rd");
    c_ = all.at("cases").at(GetParam());
    delta_ = test::toVector(c_.at("delta"));
    target_velocity_ = test::toVector(c_.at("target_vel"));
  }
  LvfgOptions options_;
  nlohmann::json c_;
  Eigen::Vector2d delta_, target_velocity_;
};

TEST_P(LvfgVectorTest, FieldMatchesVector) {
  const Eigen::Vector2d field = lvfgField(delta_, options_.vd, options_.rd);
  const Eigen::Vector2d expected = test::toVector(c_.at("field"));
  EXPECT_LT((field - expected).norm(), kTol * options_.vd);
  EXPECT_NEAR(std::atan2(field.y(), field.x()), c_.at("psi_d_field").get<double>(), kTol);
}

TEST_P(LvfgVectorTest, SpeedScaleIsThePositiveRootOfEq64) {
  const Eigen::Vector2d field = lvfgField(delta_, options_.vd, options_.rd);
  EXPECT_NEAR(lvfgSpeedScale(field, target_velocity_, options_.vd), c_.at("alpha_s").get<double>(),
              kTol);
}

// A UAV flying exactly along the compensated field: the heading error is zero, so the turn-rate
// command is the feed-forward psi_d_dot alone, printed or exact.
TEST_P(LvfgVectorTest, DesiredHeadingAndHeadingRateMatchVector) {
  const Eigen::Vector2d target(15.0, -7.0);
  const Eigen::Vector2d v_dn = test::toVector(c_.at("v_dn"));
  const double psi_d = c_.at("psi_d");
  UavState uav;
  uav << target.x() + delta_.x(), target.y() + delta_.y(), psi_d, 40.0, 0.0;
  AircraftLimits soft;
  soft.hard = false;
  const LvfgCommand printed = lvfgCommand(uav, target, target_velocity_, kPi, kPi, options_, soft);
  EXPECT_NEAR(printed.desired_heading, psi_d, kTol);
  EXPECT_NEAR(std::atan2(v_dn.y(), v_dn.x()), psi_d, kTol);
  EXPECT_NEAR(printed.u(1), c_.at("psi_d_dot_eq62_printed").get<double>(), kTol);
  EXPECT_FALSE(printed.target_faster_than_uav);
  if (target_velocity_.squaredNorm() == 0.0) {
    // The exact rate along the field's own flow (static target, UAV on the field at speed vd).
    LvfgOptions exact = options_;
    exact.exact_heading_rate = true;
    const LvfgCommand e = lvfgCommand(uav, target, target_velocity_, kPi, kPi, exact, soft);
    EXPECT_NEAR(e.u(1), c_.at("psi_d_dot_exact_on_field_static_target").get<double>(), kTol);
  }
}

INSTANTIATE_TEST_SUITE_P(AllCases, LvfgVectorTest, ::testing::Values(0, 1, 2));

TEST(LvfgTest, ExactHeadingRateOnTheCircleIsTheOrbitRate) {
  // Case 1 of the vector (r = rd): both forms give vd / rd = 0.08 for a static target.
  LvfgOptions options;
  options.exact_heading_rate = true;
  const Eigen::Vector2d delta(300.0, -400.0);
  const Eigen::Vector2d field = lvfgField(delta, 40.0, 500.0);
  UavState uav;
  uav << delta.x(), delta.y(), std::atan2(field.y(), field.x()), 40.0, 0.0;
  AircraftLimits soft;
  soft.hard = false;
  const LvfgCommand c =
      lvfgCommand(uav, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), kPi, kPi, options, soft);
  EXPECT_NEAR(c.u(1), 0.08, kTol);
}

TEST(LvfgTest, PhaseKeepingMatchesVectorForBothUavs) {
  const nlohmann::json pk = vectors().at("phase_keeping");
  LvfgOptions options;
  options.kv = pk.at("kv");
  AircraftLimits soft;
  soft.hard = false;
  const double theta = pk.at("theta"), theta_p = pk.at("theta_p");
  const Eigen::Vector2d own(500.0 * std::cos(theta), 500.0 * std::sin(theta));
  const Eigen::Vector2d partner(500.0 * std::cos(theta_p), 500.0 * std::sin(theta_p));
  const double gap = ccwPhaseGap(own, partner, Eigen::Vector2d::Zero());
  const double partner_gap = ccwPhaseGap(partner, own, Eigen::Vector2d::Zero());
  EXPECT_NEAR(gap, pk.at("dtheta").get<double>(), kTol);
  UavState a, b;
  a << own.x(), own.y(), theta + kPi / 2, 40.0, 0.0;
  b << partner.x(), partner.y(), theta_p + kPi / 2, 40.0, 0.0;
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  EXPECT_NEAR(lvfgCommand(a, zero, zero, gap, kPi, options, soft).u(0), pk.at("uv").get<double>(),
              kTol);
  EXPECT_NEAR(lvfgCommand(b, zero, zero, partner_gap, kPi, options, soft).u(0),
              pk.at("upv").get<double>(), kTol);
}

// With heading_for_speed the heading is solved for the airspeed the phase loop commands: that
// airspeed along the heading, less the target's velocity, runs along the field (the relative
// motion follows it). Solved for vd, as the paper does, it does not once the loop speeds up.
TEST(LvfgTest, HeadingForTheCommandedSpeedKeepsTheRelativeMotionOnTheField) {
  AircraftLimits hard;
  const Eigen::Vector2d target_velocity(12.0, -5.0);
  UavState uav;
  uav << 300.0, -450.0, 0.3, 40.0, 0.0;
  // The neighbour is 0.4 rad further than the desired pi: the loop asks for 40 + 0.12 * 0.4 *
  // 500 = 64 m/s, flown at the limit, 50 m/s.
  const double gap = kPi + 0.4;
  auto crossWithField = [&](bool for_speed, double flown_speed) {
    LvfgOptions options;
    options.heading_for_speed = for_speed;
    const LvfgCommand c =
        lvfgCommand(uav, Eigen::Vector2d::Zero(), target_velocity, gap, kPi, options, hard);
    EXPECT_DOUBLE_EQ(c.u(0), 50.0);
    const Eigen::Vector2d field = lvfgField(uav.head<2>(), options.vd, options.rd).normalized();
    const Eigen::Vector2d relative =
        flown_speed * Eigen::Vector2d(std::cos(c.desired_heading), std::sin(c.desired_heading)) -
        target_velocity;
    EXPECT_GT(relative.dot(field), 0.0);
    return field.x() * relative.y() - field.y() * relative.x();
  };
  EXPECT_NEAR(crossWithField(true, 50.0), 0.0, 1e-9);
  EXPECT_GT(std::abs(crossWithField(false, 50.0)), 1.0);
  // Without a phase correction both solve for vd: the same heading.
  LvfgOptions paper, for_speed;
  for_speed.heading_for_speed = true;
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  EXPECT_NEAR(lvfgCommand(uav, zero, target_velocity, kPi, kPi, paper, hard).desired_heading,
              lvfgCommand(uav, zero, target_velocity, kPi, kPi, for_speed, hard).desired_heading,
              1e-12);
}

TEST(LvfgTest, HardLimitsSaturateTheCommandButReportTheLawsOwn) {
  LvfgOptions options;
  AircraftLimits hard;
  UavState uav;
  uav << 500.0, 0.0, kPi, 40.0, 0.0;  // heading away from the CCW tangent: large turn demand
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  const LvfgCommand c = lvfgCommand(uav, zero, zero, 1.5 * kPi, kPi, options, hard);
  EXPECT_TRUE(hard.within(c.u));
  EXPECT_FALSE(hard.within(c.commanded));
  EXPECT_DOUBLE_EQ(c.u(0), 50.0);
  EXPECT_DOUBLE_EQ(std::abs(c.u(1)), 0.2);
}

TEST(LvfgTest, TargetFasterThanUavFliesTheFieldAtFullSpeed) {
  LvfgOptions options;
  AircraftLimits hard;
  UavState uav;
  uav << 300.0, -400.0, 0.0, 40.0, 0.0;
  const LvfgCommand c = lvfgCommand(uav, Eigen::Vector2d::Zero(), Eigen::Vector2d(45.0, 0.0), kPi,
                                    kPi, options, hard);
  EXPECT_TRUE(c.target_faster_than_uav);
  EXPECT_NEAR(c.desired_heading, 0.6435011087932845, kTol);  // the plain field direction
  EXPECT_DOUBLE_EQ(c.u(0), 50.0);
}

TEST(LvfgTest, HeadingErrorIsWrapped) {
  // psi = psi_d + 2 pi - 0.1 must turn like psi = psi_d - 0.1 (a small left turn).
  LvfgOptions options;
  AircraftLimits soft;
  soft.hard = false;
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  UavState uav;
  uav << 300.0, -400.0, 0.6435011087932845 - 0.1 + kTwoPi, 40.0, 0.0;
  const LvfgCommand c = lvfgCommand(uav, zero, zero, kPi, kPi, options, soft);
  EXPECT_NEAR(c.u(1), 0.08 + 2.0 * 0.1, kTol);
}

TEST(LvfgTest, InvalidOptionsNameTheField) {
  LvfgOptions options;
  options.rd = -1.0;
  EXPECT_EQ(options.validate().rfind("rd", 0), 0u);
  EXPECT_TRUE(LvfgOptions{}.validate().empty());
}

}  // namespace
}  // namespace standoff::guidance
