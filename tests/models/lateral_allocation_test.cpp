// The lateral law's aileron and rudder at their stops: what a stop clips takes the other
// surface's share with it, so that the pair still makes the yaw (or roll) moment the law asked
// for with the surface that is there; within the stops nothing changes.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "fdi/models/lateral_allocation.hpp"

namespace fdi {
namespace lateral_allocation_test {

// d(p_dot, r_dot)/d(aileron, rudder) of the B747 clean at 250 kt CAS near 1 500 m, as the
// autopilot measured it (CR-2144 FC 6 data, body axes): the rudder rolls the aircraft about as
// hard as the aileron does, the aileron yaws it a little.
Eigen::Matrix2d b747_lateral() {
  Eigen::Matrix2d b;
  b << -0.0627, 0.0878, -0.0071, -0.1835;
  return b;
}

const Eigen::Vector2d kLo(-0.698, -0.436), kHi(0.698, 0.436);

// Independent check: the inverse's columns, each divided by its own surface's entry.
TEST(LateralAllocation, SharesAreTheInverseColumnsPerUnitOfTheirSurface) {
  const Eigen::Matrix2d b = b747_lateral(), inv = b.inverse();
  const Eigen::Matrix2d s = lateral_cross_shares(b);
  EXPECT_NEAR(s(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(s(1, 1), 1.0, 1e-15);
  EXPECT_NEAR(s(1, 0), inv(1, 0) / inv(0, 0), 1e-12);
  EXPECT_NEAR(s(0, 1), inv(0, 1) / inv(1, 1), 1e-12);
  // A pure roll demand through the shares makes no yaw, a pure yaw demand no roll.
  EXPECT_NEAR((b * s.col(0)).y(), 0.0, 1e-15);
  EXPECT_NEAR((b * s.col(1)).x(), 0.0, 1e-15);
}

TEST(LateralAllocation, WithinTheStopsTheCommandIsUnchanged) {
  const Eigen::Vector2d command(0.3, -0.1), extra(0.05, 0.02);
  const LateralAtStops at = lateral_at_stops(b747_lateral(), command, extra, kLo, kHi);
  EXPECT_EQ(at.command, command);
  EXPECT_EQ(at.clipped, Eigen::Vector2d::Zero());
}

// The motivating case: a roll demand the aileron cannot meet, with a small yaw demand. The
// inverse's rudder cancels the yaw of the whole commanded aileron (several times its travel);
// at the stops the rudder cancels only the yaw of the aileron that is there, so the pair makes
// the yaw the law asked for.
TEST(LateralAllocation, AnAileronOnItsStopTakesItsRudderShareWithIt) {
  const Eigen::Matrix2d b = b747_lateral();
  const Eigen::Vector2d demand(-0.2, 0.01);  // roll, yaw accelerations, 1/s^2
  const Eigen::Vector2d command = b.inverse() * demand;
  ASSERT_GT(command.x(), 4.0 * kHi.x());
  const Eigen::Vector2d extra(0.0, 0.0);
  const LateralAtStops at = lateral_at_stops(b, command, extra, kLo, kHi);
  const Eigen::Vector2d flown = at.command.cwiseMax(kLo).cwiseMin(kHi);
  EXPECT_EQ(flown.x(), kHi.x());
  EXPECT_NEAR((b * flown).y(), demand.y(), 1e-12);
  // Without it the pair's yaw would miss the demand by more than the demand itself.
  EXPECT_GT(std::abs((b * command.cwiseMax(kLo).cwiseMin(kHi)).y() - demand.y()), std::abs(demand.y()));
  // The back-calculation pulls the aileron's integrator by what the stop clips and the rudder's
  // by its share of it.
  EXPECT_NEAR(at.clipped.x(), kHi.x() - at.command.x(), 1e-15);
  EXPECT_NEAR(at.clipped.y(), lateral_cross_shares(b)(1, 0) * at.clipped.x(), 1e-15);
}

// The same the other way: a rudder on its stop, and the aileron that cancelled its roll.
TEST(LateralAllocation, ARudderOnItsStopTakesItsAileronShareWithIt) {
  const Eigen::Matrix2d b = b747_lateral();
  const Eigen::Vector2d demand(0.03, -0.1);
  const Eigen::Vector2d command = b.inverse() * demand;
  ASSERT_GT(command.y(), kHi.y());
  ASSERT_LT(std::abs(command.x()), kHi.x());
  const LateralAtStops at = lateral_at_stops(b, command, Eigen::Vector2d::Zero(), kLo, kHi);
  const Eigen::Vector2d flown = at.command.cwiseMax(kLo).cwiseMin(kHi);
  EXPECT_EQ(flown.y(), kHi.y());
  EXPECT_NEAR((b * flown).x(), demand.x(), 1e-12);
}

// The open-loop inputs count towards the stops: the law's command alone is within them.
TEST(LateralAllocation, TheOpenLoopInputCountsTowardsTheStop) {
  const Eigen::Vector2d command(0.6, 0.0), extra(0.2, 0.0);
  const LateralAtStops at = lateral_at_stops(b747_lateral(), command, extra, kLo, kHi);
  EXPECT_NEAR(at.clipped.x(), kHi.x() - (at.command.x() + extra.x()), 1e-15);
  EXPECT_NE(at.command.y(), 0.0);
}

}  // namespace lateral_allocation_test
}  // namespace fdi
