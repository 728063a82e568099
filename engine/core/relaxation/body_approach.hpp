// The approach limiter (approach_limiter.hpp) applied to one body of a step: the planes of the
// walls within reach and of every evaluated pair, each with the landing compression that
// carries the body's load on that contact's spring. Used by the block and FIRE relaxations,
// which limit approaches instead of counting a contact's stiffness before it forms.
#pragma once

#include <cstddef>

#include "engine/core/relaxation/relaxation.hpp"

namespace claydem::engine {

// Limits body i's velocity v [nm/ns] and angular velocity omega [rad/ns] for a step h [ns].
void limitBodyApproach(const StepView& view, const Configuration& config, std::size_t i, double h,
                       Vec3& v, Vec3& omega);

}  // namespace claydem::engine
