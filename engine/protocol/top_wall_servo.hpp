// The top wall's move in a stress-controlled load level (SPEC 10; docs/engine.md, "Protocol"):
// PFC's wall servo once the wall touches the bed, and a landing approach before it does.
#pragma once

namespace claydem::engine {

struct TopWallServo {
  double gain = 0.5;         // fraction of the stress error corrected per step
  double area = 0;           // the wall's area [nm^2]
  double mechanicalGap = 0;  // d_m: the wall's contact starts at this distance [nm]
  double inContactCap = 0;   // largest move per step while touching [nm]
  double freeStep = 0;       // largest move per step before touching [nm]
};

// The wall's step [nm] (negative: down) towards the target stress [MPa], from the last step's
// wall stress pTop [MPa], the summed normal stiffness of its contacts [pN/nm] (0: touching
// nothing) and the lowest distance of any platelet to it [nm].
//  - Touching nothing: half the remaining gap beyond d_m, at least 0.01 d_m (so the approach
//    ends), at most free_step. The gap is beyond d_m because the contact starts at d_m
//    (physics/laws/wall_contact.hpp): the first contact then overlaps by < 0.01 d_m.
//  - Touching: the step that corrects `gain` of the stress error if the wall's own contacts
//    alone deformed, gain (target - p) A / k_top [MPa nm^2 / (pN/nm) = nm], within the
//    in-contact cap. k_top counts only the wall's contacts, stiffer than the bed below them in
//    series, so the step under-corrects and the servo does not overshoot.
double topWallStep(const TopWallServo& servo, double target, double pTop, double stiffness,
                   double clearance);

}  // namespace claydem::engine
