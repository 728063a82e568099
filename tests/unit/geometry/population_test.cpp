// geometry/population: templates drawn from a size distribution (issue 13). Each template's
// area is pi d^2 / 4 and its thickness the law's; aspect ratios lie in their range; random
// polygons are strictly convex with a vertex count in range; a seed gives bitwise the same
// templates and another seed others; many drawn diameters reproduce the truncated
// log-normal's median and log-standard deviation, and a table's fractions, within a few
// standard errors of the sampling (fixed seeds: the test is deterministic).
#include "geometry/population.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace claydem::geometry {
namespace {

constexpr double kTolerance = 4.0;  // standard errors allowed between sample and distribution

std::vector<PopulationTemplate> draw(const PopulationSpec& spec) {
  Result<std::vector<PopulationTemplate>> drawn = drawPopulation(spec);
  EXPECT_TRUE(drawn.ok()) << drawn.error();
  return drawn.ok() ? std::move(drawn).value() : std::vector<PopulationTemplate>{};
}

// The polygon's extents along x and along y.
Vec2 extents(const ConvexPolygon& polygon) {
  std::vector<double> xs, ys;
  for (const Vec2& p : polygon.vertices()) {
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  const auto [x0, x1] = std::minmax_element(xs.begin(), xs.end());
  const auto [y0, y1] = std::minmax_element(ys.begin(), ys.end());
  return {*x1 - *x0, *y1 - *y0};
}

PopulationSpec randomConvexSpec() {
  PopulationSpec spec;
  spec.shape = PopulationShape::RandomConvex;
  spec.minVertices = 3;
  spec.maxVertices = kMaxPopulationVertices;
  spec.minAspectRatio = 1.0;
  spec.maxAspectRatio = 3.0;
  spec.thickness = {
      .powerLaw = true, .reference = 40.0, .referenceDiameter = 900.0, .exponent = 0.8};
  spec.templateCount = 400;
  spec.seed = 11;
  return spec;
}

TEST(Population, AreaThicknessAndAspectRatioOfEveryTemplate) {
  for (const PopulationShape shape : {PopulationShape::Octagon, PopulationShape::RandomConvex}) {
    PopulationSpec spec = randomConvexSpec();
    spec.shape = shape;
    for (const PopulationTemplate& t : draw(spec)) {
      const double area = std::numbers::pi * t.diameter * t.diameter / 4.0;
      EXPECT_NEAR(t.polygon.area(), area, 1e-9 * area);
      EXPECT_EQ(t.thickness, 40.0 * std::pow(t.diameter / 900.0, 0.8));
      EXPECT_GE(t.diameter, spec.diameter.min);
      EXPECT_LE(t.diameter, spec.diameter.max);
      EXPECT_GE(t.aspectRatio, spec.minAspectRatio);
      EXPECT_LE(t.aspectRatio, spec.maxAspectRatio);
      // The aspect ratio is the bounding box's: the stretched extent over the other.
      const Vec2 e = extents(t.polygon);
      const double measured = t.alongY ? e.y() / e.x() : e.x() / e.y();
      EXPECT_NEAR(measured, t.aspectRatio, 1e-12 * t.aspectRatio);
      EXPECT_NEAR(t.polygon.centroid().norm(), 0.0, 1e-9 * t.diameter);
    }
  }
}

TEST(Population, FixedThicknessAndFixedAspectRatio) {
  PopulationSpec spec;
  spec.minAspectRatio = spec.maxAspectRatio = 1.25;
  spec.thickness.reference = 33.0;
  for (const PopulationTemplate& t : draw(spec)) {
    EXPECT_EQ(t.thickness, 33.0);
    EXPECT_EQ(t.aspectRatio, 1.25);
    EXPECT_EQ(t.polygon.size(), 8);
  }
}

TEST(Population, RandomPolygonsAreStrictlyConvexWithTheirVertexCountsInRange) {
  const std::vector<PopulationTemplate> templates = draw(randomConvexSpec());
  int fewest = kMaxPopulationVertices, most = 0;
  for (const PopulationTemplate& t : templates) {
    const std::vector<Vec2>& v = t.polygon.vertices();
    const int n = static_cast<int>(v.size());
    fewest = std::min(fewest, n);
    most = std::max(most, n);
    for (int i = 0; i < n; ++i) {
      // Counter-clockwise with every turn strictly to the left (sine of the turn > 0).
      const Vec2 a = v[(i + 1) % n] - v[i], b = v[(i + 2) % n] - v[(i + 1) % n];
      const double sine = (a.x() * b.y() - a.y() * b.x()) / (a.norm() * b.norm());
      EXPECT_GT(sine, 1e-6) << "template with " << n << " vertices, vertex " << i;
    }
  }
  EXPECT_EQ(fewest, 3);
  EXPECT_EQ(most, kMaxPopulationVertices);
}

TEST(Population, TheSeedGivesBitwiseTheSameTemplatesAndAnotherSeedOthers) {
  for (const PopulationShape shape : {PopulationShape::Octagon, PopulationShape::RandomConvex}) {
    PopulationSpec spec = randomConvexSpec();
    spec.shape = shape;
    spec.templateCount = 30;
    const std::vector<PopulationTemplate> a = draw(spec), b = draw(spec);
    spec.seed = 12;
    const std::vector<PopulationTemplate> c = draw(spec);
    spec.seed = 11;
    spec.templateCount = 10;  // the first templates do not depend on how many follow
    const std::vector<PopulationTemplate> prefix = draw(spec);
    ASSERT_EQ(a.size(), 30u);
    int differing = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].polygon.vertices(), b[k].polygon.vertices());
      EXPECT_EQ(a[k].thickness, b[k].thickness);
      if (k < prefix.size()) {
        EXPECT_EQ(a[k].polygon.vertices(), prefix[k].polygon.vertices());
      }
      if (a[k].diameter != c[k].diameter) ++differing;
    }
    EXPECT_EQ(differing, 30);
  }
}

// Standard normal density and distribution function.
double phi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }
double Phi(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// ln d of a log-normal truncated to [min, max] is a normal truncated to [a, b] (standardised):
// its mean, standard deviation and median (textbook truncated-normal moments), compared with
// 20,000 draws. Standard errors: sd / sqrt(n) for the mean, sd / sqrt(2 n) for the standard
// deviation (exact for a normal, larger than the truth for the lighter-tailed truncated one),
// 1 / (2 f(median) sqrt(n)) for the median.
void expectTruncatedLogNormal(double medianNm, double sigma, double minNm, double maxNm) {
  PopulationSpec spec;
  spec.diameter.median = medianNm;
  spec.diameter.sigmaLn = sigma;
  spec.diameter.min = minNm;
  spec.diameter.max = maxNm;
  spec.templateCount = 20000;
  spec.seed = 5;
  std::vector<double> logs;
  for (const PopulationTemplate& t : draw(spec)) {
    ASSERT_GE(t.diameter, minNm);
    ASSERT_LE(t.diameter, maxNm);
    logs.push_back(std::log(t.diameter));
  }
  const double n = static_cast<double>(logs.size());
  double mean = 0, square = 0;
  for (const double x : logs) mean += x / n;
  for (const double x : logs) square += (x - mean) * (x - mean) / (n - 1);
  const double sampleSd = std::sqrt(square);

  const double mu = std::log(medianNm);
  const double a = (std::log(minNm) - mu) / sigma, b = (std::log(maxNm) - mu) / sigma;
  const double mass = Phi(b) - Phi(a);
  EXPECT_NEAR(logNormalMassWithin(spec.diameter), mass, 1e-15);
  const double shift = (phi(a) - phi(b)) / mass;
  const double trueMean = mu + sigma * shift;
  const double trueSd = sigma * std::sqrt(1.0 + (a * phi(a) - b * phi(b)) / mass - shift * shift);
  double low = a, high = b;  // Phi(z) = Phi(a) + mass / 2 by bisection
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (low + high);
    (Phi(mid) < Phi(a) + 0.5 * mass ? low : high) = mid;
  }
  const double zMedian = 0.5 * (low + high);
  const double trueMedian = mu + sigma * zMedian;
  const double density = phi(zMedian) / (sigma * mass);  // of ln d at its median

  EXPECT_NEAR(mean, trueMean, kTolerance * trueSd / std::sqrt(n));
  EXPECT_NEAR(sampleSd, trueSd, kTolerance * trueSd / std::sqrt(2.0 * n));
  EXPECT_NEAR(median(logs), trueMedian, kTolerance / (2.0 * density * std::sqrt(n)));
}

TEST(Population, LogNormalDiametersReproduceTheDistribution) {
  expectTruncatedLogNormal(900.0, 0.5, 100.0, 4000.0);  // the illite-like scenario's: mild
  expectTruncatedLogNormal(900.0, 0.8, 600.0, 1500.0);  // a truncation that dominates
}

TEST(Population, ZeroSpreadGivesTheMedian) {
  PopulationSpec spec;
  spec.diameter.sigmaLn = 0;
  for (const PopulationTemplate& t : draw(spec)) EXPECT_EQ(t.diameter, spec.diameter.median);
}

TEST(Population, TableFractionsAreReproducedAndEachEntryIsAPointMass) {
  PopulationSpec spec;
  spec.diameter.law = DiameterLaw::Table;
  spec.diameter.diameters = {200.0, 500.0, 1000.0, 2000.0};
  spec.diameter.fractions = {1.0, 3.0, 4.0, 2.0};  // normalised by their sum
  spec.templateCount = 20000;
  std::vector<int> counts(4, 0);
  for (const PopulationTemplate& t : draw(spec)) {
    const auto it =
        std::find(spec.diameter.diameters.begin(), spec.diameter.diameters.end(), t.diameter);
    ASSERT_NE(it, spec.diameter.diameters.end()) << t.diameter;
    ++counts[static_cast<std::size_t>(it - spec.diameter.diameters.begin())];
  }
  const double n = spec.templateCount;
  for (std::size_t k = 0; k < 4; ++k) {
    const double p = spec.diameter.fractions[k] / 10.0;
    EXPECT_NEAR(counts[k] / n, p, kTolerance * std::sqrt(p * (1 - p) / n)) << "entry " << k;
  }
}

TEST(Population, SpecsOutOfRangeAreRefusedWithTheValue) {
  const auto refused = [](PopulationSpec spec, const std::string& fragment) {
    const Result<std::vector<PopulationTemplate>> drawn = drawPopulation(spec);
    ASSERT_FALSE(drawn.ok());
    EXPECT_NE(drawn.error().find(fragment), std::string::npos) << drawn.error();
  };
  PopulationSpec spec;
  spec.diameter.median = -1;
  refused(spec, "median must be > 0 nm, got -1");
  spec = {};
  spec.diameter.min = 5000;
  refused(spec, "min <= max");
  spec.diameter.min = 3900;  // keeps ~5e-4 of the log-normal
  refused(spec, "of the log-normal (at least 0.001 needed)");
  spec = {};
  spec.minAspectRatio = 0.9;
  refused(spec, "aspect ratio");
  spec = {};
  spec.shape = PopulationShape::RandomConvex;
  spec.maxVertices = 65;
  refused(spec, "vertex range");
  spec = {};
  spec.diameter.law = DiameterLaw::Table;
  spec.diameter.diameters = {100, 200};
  spec.diameter.fractions = {1, 0};
  refused(spec, "fractions must be > 0, got 0 at entry 1");
  spec.diameter.fractions = {1};
  refused(spec, "as many fractions as diameters");
  spec = {};
  spec.thickness = {.powerLaw = true, .reference = 40, .referenceDiameter = 900, .exponent = 1e6};
  refused(spec, "the thickness law gives t = ");
}

}  // namespace
}  // namespace claydem::geometry
