// Platelet populations (issue 13): templates drawn from a diameter distribution, an
// aspect-ratio range and a thickness law, reproducibly from a seed. The construction and its
// convexity argument are in population.hpp.
#include "geometry/population.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include "geometry/templates.hpp"

namespace claydem::geometry {
namespace {

// alpha: the angular jitter of a random convex polygon's vertices, as a fraction of their
// mean spacing. Below 1/2 (the convexity bound needs g (1 - alpha) > g alpha); 0.3 leaves
// visible irregularity in the angles and a radial jitter of up to 11% at n = 6.
constexpr double kAngularJitter = 0.3;

std::string text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Uniform and normal deviates from std::mt19937_64, with conversions of our own so that a
// seed gives the same numbers with every standard library.
class Deviates {
 public:
  explicit Deviates(std::uint64_t seed) : engine_(seed) {}

  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  bool bit() { return (engine_() >> 63) != 0; }
  // Uniform integer in [low, high], unbiased (draws at or above a multiple of the span are
  // drawn again).
  int between(int low, int high) {
    const auto span = static_cast<std::uint64_t>(high - low) + 1;
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() / span * span;
    std::uint64_t x = engine_();
    while (x >= limit) x = engine_();
    return low + static_cast<int>(x % span);
  }
  // Standard normal (Box-Muller, the cosine branch only; 1 - u keeps the logarithm finite).
  double normal() {
    const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform()));
    return radius * std::cos(2.0 * std::numbers::pi * uniform());
  }

 private:
  std::mt19937_64 engine_;
};

bool finitePositive(double x) { return std::isfinite(x) && x > 0; }

// Empty if the spec is drawable, else what is wrong with it.
std::string problemWith(const PopulationSpec& spec) {
  if (spec.templateCount < 1)
    return "the template count must be >= 1, got " + std::to_string(spec.templateCount);
  const DiameterDistribution& d = spec.diameter;
  if (d.law == DiameterLaw::LogNormal) {
    if (!finitePositive(d.median)) return "the median must be > 0 nm, got " + text(d.median);
    if (!(std::isfinite(d.sigmaLn) && d.sigmaLn >= 0))
      return "sigma_ln must be >= 0, got " + text(d.sigmaLn);
    if (!finitePositive(d.min) || !finitePositive(d.max) || !(d.min <= d.max))
      return "the truncation needs 0 < min <= max, got [" + text(d.min) + ", " + text(d.max) +
             "] nm";
    const double mass = logNormalMassWithin(d);
    if (!(mass >= kMinTruncatedMass))
      return "[min, max] = [" + text(d.min) + ", " + text(d.max) + "] nm keeps " + text(mass) +
             " of the log-normal (at least " + text(kMinTruncatedMass) + " needed)";
  } else {
    if (d.diameters.empty() || d.diameters.size() != d.fractions.size())
      return "the table needs as many fractions as diameters (at least one), got " +
             std::to_string(d.diameters.size()) + " and " + std::to_string(d.fractions.size());
    for (std::size_t k = 0; k < d.diameters.size(); ++k) {
      if (!finitePositive(d.diameters[k]) || (k > 0 && !(d.diameters[k] > d.diameters[k - 1])))
        return "table diameters must be > 0 and strictly increasing, got " + text(d.diameters[k]) +
               " nm at entry " + std::to_string(k);
      if (!finitePositive(d.fractions[k]))
        return "table fractions must be > 0, got " + text(d.fractions[k]) + " at entry " +
               std::to_string(k);
    }
  }
  if (!(spec.minAspectRatio >= 1 && spec.minAspectRatio <= spec.maxAspectRatio &&
        spec.maxAspectRatio <= kMaxAspectRatio))
    return "the aspect ratio range needs 1 <= min <= max <= " + std::to_string(kMaxAspectRatio) +
           ", got [" + text(spec.minAspectRatio) + ", " + text(spec.maxAspectRatio) + "]";
  if (spec.shape == PopulationShape::RandomConvex &&
      !(spec.minVertices >= 3 && spec.minVertices <= spec.maxVertices &&
        spec.maxVertices <= kMaxPopulationVertices))
    return "the vertex range needs 3 <= min <= max <= " + std::to_string(kMaxPopulationVertices) +
           ", got [" + std::to_string(spec.minVertices) + ", " + std::to_string(spec.maxVertices) +
           "]";
  const ThicknessLaw& t = spec.thickness;
  if (!finitePositive(t.reference) ||
      (t.powerLaw && (!finitePositive(t.referenceDiameter) || !std::isfinite(t.exponent))))
    return "the thickness law needs a reference thickness and diameter > 0 and a finite "
           "exponent";
  return {};
}

double drawDiameter(const DiameterDistribution& d, Deviates& deviates) {
  if (d.law == DiameterLaw::Table) {
    double total = 0;
    for (const double f : d.fractions) total += f;
    const double u = deviates.uniform() * total;
    double cumulative = 0;
    for (std::size_t k = 0; k + 1 < d.fractions.size(); ++k) {
      cumulative += d.fractions[k];
      if (u < cumulative) return d.diameters[k];
    }
    return d.diameters.back();
  }
  if (d.sigmaLn == 0) return d.median;
  // Rejection: problemWith made sure that at least kMinTruncatedMass of the draws are kept.
  while (true) {
    const double diameter = d.median * std::exp(d.sigmaLn * deviates.normal());
    if (diameter >= d.min && diameter <= d.max) return diameter;
  }
}

// A random strictly convex n-gon inscribed in the unit circle (population.hpp).
Result<ConvexPolygon> randomConvexPolygon(int n, Deviates& deviates) {
  const double spacing = 2.0 * std::numbers::pi / n;
  const double chordRadius =
      std::cos(spacing * (1.0 - kAngularJitter)) / std::cos(spacing * kAngularJitter);
  const double radialJitter = 0.5 * (1.0 - chordRadius);
  const double phase = deviates.uniform();
  std::vector<Vec2> vertices;
  vertices.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double angle = spacing * (k + phase + kAngularJitter * (deviates.uniform() - 0.5));
    const double radius = 1.0 - radialJitter * deviates.uniform();
    vertices.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
  }
  return ConvexPolygon::create(std::move(vertices));
}

Vec2 extents(const ConvexPolygon& polygon) {
  Vec2 lo = polygon.vertices().front(), hi = lo;
  for (const Vec2& p : polygon.vertices()) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return hi - lo;
}

}  // namespace

double ThicknessLaw::at(double diameter) const {
  return powerLaw ? reference * std::pow(diameter / referenceDiameter, exponent) : reference;
}

double logNormalMassWithin(const DiameterDistribution& d) {
  if (d.sigmaLn == 0) return d.min <= d.median && d.median <= d.max ? 1.0 : 0.0;
  // Phi(z) = erfc(-z / sqrt 2) / 2 of the standardised ln d at both ends.
  const auto below = [&](double bound) {
    const double z = (std::log(bound) - std::log(d.median)) / d.sigmaLn;
    return 0.5 * std::erfc(-z / std::numbers::sqrt2);
  };
  return below(d.max) - below(d.min);
}

Result<std::vector<PopulationTemplate>> drawPopulation(const PopulationSpec& spec) {
  using Failure = Result<std::vector<PopulationTemplate>>;
  if (const std::string problem = problemWith(spec); !problem.empty())
    return Failure::failure("population: " + problem);
  const ConvexPolygon octagon = unitOctagon();
  Deviates deviates(spec.seed);
  std::vector<PopulationTemplate> out;
  out.reserve(static_cast<std::size_t>(spec.templateCount));
  for (int k = 0; k < spec.templateCount; ++k) {
    const double diameter = drawDiameter(spec.diameter, deviates);
    const double s =
        spec.minAspectRatio + (spec.maxAspectRatio - spec.minAspectRatio) * deviates.uniform();
    const bool alongY = deviates.bit();
    std::optional<ConvexPolygon> base;
    if (spec.shape == PopulationShape::Octagon) {
      base = octagon;
    } else {
      Result<ConvexPolygon> drawn =
          randomConvexPolygon(deviates.between(spec.minVertices, spec.maxVertices), deviates);
      if (!drawn)
        return Failure::failure("population template " + std::to_string(k) + ": " + drawn.error());
      base = std::move(drawn).value();
    }
    // Extents in the ratio s along the chosen axis, then the area pi d^2 / 4.
    const Vec2 e = extents(*base);
    const ConvexPolygon stretched =
        (alongY ? base->scaled(1.0 / e.x(), s / e.y()) : base->scaled(s / e.x(), 1.0 / e.y()))
            .recentred();
    const double area = 0.25 * std::numbers::pi * diameter * diameter;
    const double factor = std::sqrt(area / stretched.area());
    Result<ConvexPolygon> polygon =
        ConvexPolygon::create(stretched.scaled(factor, factor).vertices());
    const double thickness = spec.thickness.at(diameter);
    if (!polygon || !finitePositive(thickness)) {
      return Failure::failure(
          "population template " + std::to_string(k) + " (d = " + text(diameter) + " nm): " +
          (polygon ? "the thickness law gives t = " + text(thickness) + " nm" : polygon.error()));
    }
    out.push_back({std::move(polygon).value(), thickness, diameter, s, alongY});
  }
  return Result<std::vector<PopulationTemplate>>::success(std::move(out));
}

}  // namespace claydem::geometry
