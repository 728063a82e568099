// Platelet populations (issue 13): a finite set of templates drawn from a size distribution,
// for clays whose platelets are not of one size (kaolinite and illite span ~0.1-4 um).
//
// Each template draws, in this order from one generator stream:
//  - its equal-area diameter d = sqrt(4 A / pi) of the face: a log-normal truncated to
//    [min, max] by rejection, or one of a table's diameters with the table's number fractions
//    (each entry a point mass, not a bin);
//  - its aspect ratio s, uniform in [minAspectRatio, maxAspectRatio], and the axis it is
//    stretched along (x or y, one random bit, as the paper's nine templates, SPEC 2);
//  - for random convex shapes, the vertex count and the vertices (below).
// The polygon is then scaled so that its area is pi d^2 / 4 (to round-off) and given the
// thickness t(d) of the thickness law. Template k's draws do not depend on how many come
// after it: raising the count keeps the first templates.
//
// Shapes. An octagon is the paper's construction (eight points equally spaced on a circle,
// first on +x; geometry/templates.hpp) stretched by s. A random convex polygon has n vertices
// at angles 2 pi (k + phase + alpha (u_k - 1/2)) / n on the unit circle pulled in radially by
// up to delta (u uniform in [0, 1)); with alpha = 0.3 every gap between neighbours lies in
// [g (1 - alpha), g (1 + alpha)] (g = 2 pi / n), so the chord between a vertex's neighbours
// crosses its ray at a radius below rho = cos(g (1 - alpha)) / cos(g alpha) < 1, and
// delta = (1 - rho) / 2 keeps every vertex strictly outside it: strictly convex by
// construction (the jitter is small for many vertices: 0.1% of the radius at n = 64). Both
// shapes are then scaled along x and y so that their extents are in the ratio s exactly (an
// affine map keeps strict convexity): the aspect ratio is the bounding-box extent ratio.
//
// Reproducible everywhere from the seed: the generator is std::mt19937_64 (whose output the
// C++ standard specifies), with our own conversions to uniform deviates ((x >> 11) 2^-53) and
// normal deviates (Box-Muller), not std:: distributions, whose algorithms differ between
// standard libraries. The transcendental functions (exp, log, cos, pow) are the platform's.
// Lengths in nm.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/convex_polygon.hpp"
#include "geometry/result.hpp"

namespace claydem::geometry {

enum class DiameterLaw { LogNormal, Table };
enum class PopulationShape { Octagon, RandomConvex };

// The number distribution of the equal-area diameter d = sqrt(4 A / pi).
struct DiameterDistribution {
  DiameterLaw law = DiameterLaw::LogNormal;
  double median = 900.0;          // log-normal: exp of the mean of ln d [nm] (> 0)
  double sigmaLn = 0.5;           // log-normal: standard deviation of ln d (>= 0; 0: d = median)
  double min = 100.0;             // log-normal: truncation by rejection, min <= d <= max [nm]
  double max = 4000.0;            // [nm]
  std::vector<double> diameters;  // table: the point masses [nm], > 0, strictly increasing
  std::vector<double> fractions;  // table: their number fractions, > 0 (normalised by the sum)
  bool operator==(const DiameterDistribution&) const = default;
};

// t(d) = reference (d / referenceDiameter)^exponent for a power law, else `reference`.
struct ThicknessLaw {
  bool powerLaw = false;
  double reference = 40.0;           // t_ref [nm] (the paper's 0.04 um)
  double referenceDiameter = 900.0;  // d_ref [nm] (power law only)
  double exponent = 1.0;             // b (power law only)
  double at(double diameter) const;  // [nm]
  bool operator==(const ThicknessLaw&) const = default;
};

constexpr int kMaxPopulationVertices = 64;
constexpr int kMaxAspectRatio = 100;  // beyond it a platelet is a fibre, not a plate
// The smallest share of the log-normal that [min, max] may keep (rejection then takes at
// most ~1000 draws per template on average).
constexpr double kMinTruncatedMass = 1e-3;

struct PopulationSpec {
  DiameterDistribution diameter;
  double minAspectRatio = 1.0;  // s, the stretched extent over the other, 1 .. kMaxAspectRatio
  double maxAspectRatio = 1.4;  // (the paper's templates span 1.0-1.4)
  ThicknessLaw thickness;
  PopulationShape shape = PopulationShape::Octagon;
  int minVertices = 6;     // random convex polygons: n uniform in [minVertices, maxVertices],
  int maxVertices = 12;    // 3 <= n <= kMaxPopulationVertices
  int templateCount = 64;  // distinct templates drawn (the scenario allows 1 to 1000)
  std::uint64_t seed = 1;
  bool operator==(const PopulationSpec&) const = default;
};

struct PopulationTemplate {
  ConvexPolygon polygon;   // centred on its area centroid, area pi d^2 / 4 [nm]
  double thickness = 0;    // t(d) [nm]
  double diameter = 0;     // the drawn equal-area diameter d [nm]
  double aspectRatio = 1;  // the drawn s: x extent / y extent, or its inverse
  bool alongY = false;     // stretched along y (else x)
};

// Share of the untruncated log-normal within [min, max] (1 or 0 for sigmaLn = 0).
double logNormalMassWithin(const DiameterDistribution& distribution);

// Draws spec.templateCount templates. Fails, with a message naming the value, on a spec out
// of the ranges above (a truncation keeping less than kMinTruncatedMass, a table whose
// lengths differ, ...) or a thickness law giving a thickness that is not finite and > 0.
Result<std::vector<PopulationTemplate>> drawPopulation(const PopulationSpec& spec);

}  // namespace claydem::geometry
