// The top wall's move in a stress-controlled load level (SPEC 10; docs/engine.md, "Protocol"):
// PFC's wall servo once the wall touches the bed, with an integral term that follows a bed
// yielding under it, and a landing approach before it touches.
#pragma once

namespace claydem::engine {

struct TopWallServo {
  double gain = 0.5;          // fraction of the stress error corrected per step
  double integralGain = 0.1;  // fraction of the stress error added to the follow rate per step
  double area = 0;            // the wall's area [nm^2]
  double mechanicalGap = 0;   // d_m: the wall's contact starts at this distance [nm]
  double inContactCap = 0;    // largest move per step while touching [nm]
  double freeStep = 0;        // largest move per step before touching [nm]
};

// What the servo carries from step to step (checkpointed with the protocol).
struct TopWallServoState {
  // The rate at which the bed's surface recedes under the wall, learnt from the stress error
  // that persists while touching [nm per step, >= 0 (down)].
  double followRate = 0;
};

// The wall's step [nm] (negative: down) towards the target stress [MPa], from the last step's
// wall stress pTop [MPa], the summed normal stiffness of its contacts [pN/nm] (0: touching
// nothing) and the lowest distance of any platelet to it [nm].
//  - Touching nothing: half the remaining gap beyond d_m, at least 0.01 d_m (so the approach
//    ends), at most free_step. The gap is beyond d_m because the contact starts at d_m
//    (physics/laws/wall_contact.hpp): the first contact then overlaps by < 0.01 d_m. The
//    follow rate is forgotten: the next contact starts from rest.
//  - Touching: with the error e = (target - p) A / k_top [MPa nm^2 / (pN/nm) = nm], the length
//    by which the wall's own contacts would have to be compressed to carry the target,
//      follow += integral_gain e  (kept within [0, cap]),   step = follow + gain e,
//    within the in-contact cap. The proportional part alone (PFC's servo) lags a surface that
//    recedes by r per step by e = r / gain: a bed yielding under the wall at the quick
//    scenario's low levels carried 30-60 % of the target while it was followed. The follow rate
//    converges to r and removes that lag; on a bed at rest it decays to 0 with the error. k_top
//    counts only the wall's contacts, stiffer than the bed below them in series, so the
//    proportional step under-corrects and does not overshoot.
double topWallStep(const TopWallServo& servo, TopWallServoState& state, double target, double pTop,
                   double stiffness, double clearance);

}  // namespace claydem::engine
