#include "engine/protocol/top_wall_servo.hpp"

#include <algorithm>

namespace claydem::engine {

double topWallStep(const TopWallServo& servo, TopWallServoState& state, double target, double pTop,
                   double stiffness, double clearance) {
  const double dm = servo.mechanicalGap;
  if (stiffness <= 0) {
    state.followRate = 0;
    // Halving the distance itself (not the gap beyond d_m) overshot by up to d_m whenever the
    // wall was closer than 2 d_m: on a 600 N/m contact ~5e5 pN, 50 times the 1 kPa level's
    // load on the quick scenario's bed, and the wall hammered the loose top of the bed, in
    // contact one step in three (docs/engine.md, 2026-12-18).
    return -std::clamp(0.5 * (clearance - dm), 0.01 * dm, servo.freeStep);
  }
  // Positive: the wall carries too little and moves down [nm].
  const double error = (target - pTop) * servo.area / stiffness;
  state.followRate =
      std::clamp(state.followRate + servo.integralGain * error, 0.0, servo.inContactCap);
  const double step = state.followRate + servo.gain * error;
  return -std::clamp(step, -servo.inContactCap, servo.inContactCap);
}

}  // namespace claydem::engine
