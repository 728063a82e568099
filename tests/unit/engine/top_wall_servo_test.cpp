// The top wall's servo (engine/protocol/top_wall_servo.hpp): the approach before the wall
// touches the bed lands it within 0.01 d_m of the contact distance from any start, in a
// bounded number of steps; the servo in contact moves towards the target, proportionally
// and within its cap; its follow rate carries the target onto a bed that yields under it,
// where the proportional servo alone lags by r / gain, and it stays stable when the bed stops.
#include "engine/protocol/top_wall_servo.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace claydem::engine {
namespace {

constexpr double kDm = 0.9;  // d_m [nm]

TopWallServo servo(double integralGain = 0.1) {
  TopWallServo s;
  s.gain = 0.5;
  s.integralGain = integralGain;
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
  TopWallServoState fresh;
  for (const double start : {0.905, 0.95, 1.0, 1.2, 1.5, 1.79, 1.8, 1.81, 2.0, 3.0, 10.0, 500.0}) {
    double distance = start;
    int steps = 0;
    while (distance >= kDm) {
      const double step = topWallStep(servo(), fresh, 1e-3, 0.0, 0.0, distance);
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
  TopWallServoState fresh;
  EXPECT_NEAR(topWallStep(servo(), fresh, 1e-3, 0.0, 0.0, 1.2), -0.15, 1e-12);
  EXPECT_NEAR(topWallStep(servo(), fresh, 1e-3, 0.0, 0.0, kDm + 1e-6), -0.01 * kDm, 1e-12);
}

// In contact: gain (target - p) A / k_top, down when the wall carries too little and up when
// it carries too much, never more than the cap.
TEST(TopWallServo, InContactTheStepIsProportionalToTheStressErrorAndCapped) {
  const TopWallServo p = servo(0.0);  // the proportional part alone
  TopWallServoState fresh;
  const double k = 6e5;  // one 600 N/m contact [pN/nm]
  // 1 kPa short: 0.5 * 1e-3 MPa * 1.14e7 nm^2 / 6e5 pN/nm = 9.5e-3 nm down.
  EXPECT_NEAR(topWallStep(p, fresh, 2e-3, 1e-3, k, 0.5), -9.5e-3, 1e-12);
  EXPECT_NEAR(topWallStep(p, fresh, 1e-3, 2e-3, k, 0.5), 9.5e-3, 1e-12);
  EXPECT_EQ(topWallStep(p, fresh, 1e-3, 1e-3, k, 0.5), 0.0);
  // 1 MPa short: 9.5 nm, capped at d_m.
  EXPECT_DOUBLE_EQ(topWallStep(p, fresh, 1.001, 1e-3, k, 0.5), -kDm);
  EXPECT_DOUBLE_EQ(topWallStep(p, fresh, 1e-3, 1.001, k, 0.5), kDm);
}

// The loop as the protocol runs it: the step taken in step j is decided from step j-1's wall
// stress, and step j's stress is measured before the wall moves (a delay of one step). The bed
// is a surface receding by `recession(j)` per step behind one 600 N/m contact (the quick
// scenario's area, the 1 kPa level). Returns the wall stress of each step [MPa].
std::vector<double> followBed(const TopWallServo& s, double target, int steps,
                              const std::function<double(int)>& recession,
                              TopWallServoState* final = nullptr) {
  const double k = 6e5;  // [pN/nm]
  TopWallServoState state;
  double wall = 0.0, surface = 0.0, pPrevious = 0.0;  // overlap = wall - surface [nm]
  std::vector<double> p;
  for (int j = 0; j < steps; ++j) {
    const double step = j == 0 ? 0.0 : topWallStep(s, state, target, pPrevious, k, 0.0);
    const double force = k * std::max(wall - surface, 0.0);  // [pN]; 1 MPa = 1 pN/nm^2
    p.push_back(force / s.area);
    wall -= step;  // the servo's step is negative downwards; here down is +
    surface += recession(j);
    pPrevious = p.back();
  }
  if (final) *final = state;
  return p;
}

double meanOver(const std::vector<double>& p, std::size_t from, std::size_t to) {
  double sum = 0;
  for (std::size_t j = from; j < to; ++j) sum += p[j];
  return sum / static_cast<double>(to - from);
}

// A bed yielding under the wall at 0.005 nm per step (the quick scenario's 1 kPa level,
// 2026-12-18): the proportional servo carries target - r k / (gain A), 47 % of the target; with the
// follow rate the wall carries the target within 0.1 % once the rate is learnt.
TEST(TopWallServo, TheFollowRateCarriesTheTargetOntoAYieldingBed) {
  const double target = 1e-3, r = 0.005, k = 6e5;
  const auto recede = [&](int) { return r; };
  const std::vector<double> proportional = followBed(servo(0.0), target, 2000, recede);
  const double lag = r * k / (0.5 * servo().area);  // [MPa]
  EXPECT_NEAR(meanOver(proportional, 1000, 2000), target - lag, 1e-3 * target);
  EXPECT_LT(meanOver(proportional, 1000, 2000), 0.5 * target);

  TopWallServoState state;
  const std::vector<double> following = followBed(servo(0.1), target, 2000, recede, &state);
  EXPECT_NEAR(meanOver(following, 1000, 2000), target, 1e-3 * target);
  EXPECT_NEAR(state.followRate, r, 1e-3 * r) << "the follow rate is the surface's recession";
}

// When the bed stops yielding the follow rate decays and the stress settles at the target,
// without a growing oscillation, for the default and for half and twice it (SPEC 10's knob
// range), and the overshoot when the bed stops stays below twice the target.
TEST(TopWallServo, WhenTheBedStopsTheServoSettlesAtTheTarget) {
  const double target = 1e-3, r = 0.005;
  for (const double gi : {0.05, 0.1, 0.2}) {
    TopWallServoState state;
    const std::vector<double> p = followBed(
        servo(gi), target, 3000, [&](int j) { return j < 1000 ? r : 0.0; }, &state);
    double peak = 0;
    for (std::size_t j = 1000; j < p.size(); ++j) peak = std::max(peak, p[j]);
    EXPECT_LT(peak, 2.0 * target) << "integral gain " << gi;
    for (std::size_t j = 2500; j < p.size(); ++j)
      ASSERT_NEAR(p[j], target, 1e-6 * target) << "integral gain " << gi << ", step " << j;
    EXPECT_LT(state.followRate, 1e-9) << "integral gain " << gi;
  }
}

// The follow rate is never negative (an overloaded wall only backs off by the proportional
// part), and it is forgotten when the wall loses contact: the next approach starts from rest.
TEST(TopWallServo, TheFollowRateIsNonNegativeAndForgottenOffContact) {
  const TopWallServo s = servo(0.1);
  TopWallServoState state;
  const double k = 6e5;
  EXPECT_GT(topWallStep(s, state, 1e-3, 2e-3, k, 0.5), 0.0) << "too much load: the wall rises";
  EXPECT_EQ(state.followRate, 0.0);
  for (int j = 0; j < 10; ++j) topWallStep(s, state, 2e-3, 1e-3, k, 0.5);
  EXPECT_GT(state.followRate, 0.0);
  const double before = state.followRate;
  // Short by 1 kPa: the step is the follow rate plus the proportional 9.5e-3 nm.
  const double step = topWallStep(s, state, 2e-3, 1e-3, k, 0.5);
  EXPECT_NEAR(-step, before + 0.1 * 1.9e-2 + 9.5e-3, 1e-12);
  topWallStep(s, state, 2e-3, 0.0, 0.0, 5.0);  // the wall touches nothing
  EXPECT_EQ(state.followRate, 0.0);
}

}  // namespace
}  // namespace claydem::engine
