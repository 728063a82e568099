// A floor on separations entering the colloidal kernels. Separations are positive for
// every physical geometry (SPEC 7: below the mechanical cut-off gap they are shifted up to
// d_m); a deep overlap can still make the shifted facet separation reach zero somewhere,
// where the kernels are singular. Clamping the ends of a segment at kMinSeparation keeps
// every kernel finite for every geometry (SPEC 7, last point).
#pragma once

#include <algorithm>

namespace claydem::physics {

inline constexpr double kMinSeparation = 1e-3;  // [nm]

struct SeparationSegment {
  double start = 0;  // separation at u = 0 [nm]
  double slope = 0;  // d separation / du
};

// The linear segment start + slope u on u in [0, length], with both ends floored (the slope
// is kept exactly when neither end is below the floor).
inline SeparationSegment floorSegment(double start, double slope, double length) {
  const double end = start + slope * length;
  if (start >= kMinSeparation && end >= kMinSeparation) return {start, slope};
  const double a = std::max(start, kMinSeparation);
  const double b = std::max(end, kMinSeparation);
  return {a, length > 0 ? (b - a) / length : 0.0};
}

}  // namespace claydem::physics
