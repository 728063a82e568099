// The top wall's servo (engine/protocol/top_wall_servo.hpp): the approach before the wall
// touches the bed lands it within 0.01 d_m of the contact distance from any start, in a
// bounded number of steps, and the servo in contact moves towards the target, proportionally
// and within its cap.
#include "engine/protocol/top_wall_servo.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace claydem::engine {
namespace {

constexpr double kDm = 0.9;  // d_m [nm]

TopWallServo servo() {
  TopWallServo s;
  s.gain = 0.5;
  s.area = 1.14e7;  // (3.377 um)^2 [nm^2]
  s.mechanicalGap = kDm;
  s.inContactCap = kDm;
  s.freeStep = 5.0;
  return s;
}

// A platelet at rest below the wall: the wall's distance to it after each approach step. The
// contact starts below d_m, and it must never start deeper than 0.01 d_m (a 600 N/m contact
// then carries at most 5.4e3 pN, half the 1 kPa level's load on this area).
TEST(TopWallServo, TheApproachLandsWithinOnePercentOfDmFromAnyStart) {
  for (const double start : {0.905, 0.95, 1.0, 1.2, 1.5, 1.79, 1.8, 1.81, 2.0, 3.0, 10.0, 500.0}) {
    double distance = start;
    int steps = 0;
    while (distance >= kDm) {
      const double step = topWallStep(servo(), 1e-3, 0.0, 0.0, distance);
      ASSERT_LT(step, 0.0) << "the approach moves the wall down";
      ASSERT_LE(-step, 5.0 + 1e-12) << "at most free_step";
      distance += step;
      ASSERT_LT(++steps, 1000) << "from " << start << " nm the approach does not end";
    }
    EXPECT_GT(distance, kDm - 0.01 * kDm - 1e-12)
        << "from " << start << " nm the first contact overlaps by " << kDm - distance << " nm";
  }
}

// Halving the distance itself (the servo before 2026-12-18) started contacts up to d_m deep:
// from 1.2 nm it stepped 0.6 nm, to an overlap of 0.3 nm.
TEST(TopWallServo, AnApproachFromCloseRangeTakesOnlyTheGapBeyondDm) {
  EXPECT_NEAR(topWallStep(servo(), 1e-3, 0.0, 0.0, 1.2), -0.15, 1e-12);
  EXPECT_NEAR(topWallStep(servo(), 1e-3, 0.0, 0.0, kDm + 1e-6), -0.01 * kDm, 1e-12);
}

// In contact: gain (target - p) A / k_top, down when the wall carries too little and up when
// it carries too much, never more than the cap.
TEST(TopWallServo, InContactTheStepIsProportionalToTheStressErrorAndCapped) {
  const TopWallServo s = servo();
  const double k = 6e5;  // one 600 N/m contact [pN/nm]
  // 1 kPa short: 0.5 * 1e-3 MPa * 1.14e7 nm^2 / 6e5 pN/nm = 9.5e-3 nm down.
  EXPECT_NEAR(topWallStep(s, 2e-3, 1e-3, k, 0.5), -9.5e-3, 1e-12);
  EXPECT_NEAR(topWallStep(s, 1e-3, 2e-3, k, 0.5), 9.5e-3, 1e-12);
  EXPECT_EQ(topWallStep(s, 1e-3, 1e-3, k, 0.5), 0.0);
  // 1 MPa short: 9.5 nm, capped at d_m.
  EXPECT_DOUBLE_EQ(topWallStep(s, 1.001, 1e-3, k, 0.5), -kDm);
  EXPECT_DOUBLE_EQ(topWallStep(s, 1e-3, 1.001, k, 0.5), kDm);
}

}  // namespace
}  // namespace claydem::engine
