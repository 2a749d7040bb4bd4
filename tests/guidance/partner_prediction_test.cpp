// A partner's predicted positions from its message: the shifted plan rolled from its state, and
// past the message's age when it is old.
#include <gtest/gtest.h>

#include "guidance/nmpc_controller.h"

namespace standoff::guidance {
namespace {

struct Fixture {
  NmpcOptions options;
  UavState state;
  ControlSequence plan;
  Fixture() {
    state << 100, -50, 0.3, 38, 0.02;
    plan.resize(2, options.horizon);
    for (int k = 0; k < options.horizon; ++k) plan.col(k) = Control(35 + k, 0.01 * k);
  }
};

TEST(PartnerPrediction, FreshMessageIsTheShiftedPlanRolledFromTheState) {
  Fixture f;
  const NmpcController controller(f.options);
  ControlSequence shifted = f.plan;
  NmpcController::shiftWarmStart(shifted);
  PositionSequence from_shifted, from_message;
  controller.predictPartner(f.state, shifted, from_shifted);
  controller.predictPartner(f.state, f.plan, 0, from_message);
  ASSERT_EQ(from_message.cols(), f.options.horizon + 1);
  EXPECT_EQ(from_message, from_shifted);  // bit for bit: the same computation
}

TEST(PartnerPrediction, OldMessageIsRolledPastItsAge) {
  Fixture f;
  const NmpcController controller(f.options);
  const int age = 3, N = f.options.horizon;
  PositionSequence aged;
  controller.predictPartner(f.state, f.plan, age, aged);
  // The same controls over age + N steps from the message's state; now is column `age`.
  ControlSequence controls(2, age + N);
  for (int k = 0; k < age + N; ++k) controls.col(k) = f.plan.col(std::min(k + 1, N - 1));
  PositionSequence all;
  predictPositions(f.state, controls, age + N, controller.model(), all);
  EXPECT_EQ(aged, all.rightCols(N + 1));
  EXPECT_NE(aged.col(0), f.state.head<2>());  // the partner did move on
}

TEST(PartnerPrediction, NoPlanFliesNominalSpeedStraight) {
  Fixture f;
  const NmpcController controller(f.options);
  PositionSequence out;
  controller.predictPartner(f.state, ControlSequence(2, 0), 0, out);
  ASSERT_EQ(out.cols(), f.options.horizon + 1);
  EXPECT_EQ(out.col(0), f.state.head<2>());
  EXPECT_TRUE(out.allFinite());
}

}  // namespace
}  // namespace standoff::guidance
