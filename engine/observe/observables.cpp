// Observables of SPEC 11 (paper section 3): void ratio, fabric tensor and index (Eq. 20),
// inclination distribution, coordination numbers (Eq. 19), the Love-Weber contact stress,
// the void index (Eq. 17), Burland's intrinsic compression line (Eq. 18; Burland 1990,
// Geotechnique 40(3), doi:10.1680/geot.1990.40.3.329) and the compression index.
#include "engine/observe/observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "physics/units.hpp"

namespace claydem::engine {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Relative slack on pressure comparisons: stress levels such as 1e-3 * 10^(k/4) MPa land a
// few ulp away from 0.1 and 1 MPa.
constexpr double kPressureSlack = 1e-9;

// The usable points (p > 0 and finite, e finite), sorted by p (stable).
std::vector<CurvePoint> usableSorted(const std::vector<CurvePoint>& curve) {
  std::vector<CurvePoint> points;
  points.reserve(curve.size());
  for (const CurvePoint& c : curve) {
    if (std::isfinite(c.pressure) && c.pressure > 0 && std::isfinite(c.voidRatio)) {
      points.push_back(c);
    }
  }
  std::stable_sort(points.begin(), points.end(), [](const CurvePoint& a, const CurvePoint& b) {
    return a.pressure < b.pressure;
  });
  return points;
}

}  // namespace

double solidVolume(const std::vector<geometry::Prism>& templates, const Configuration& config) {
  double volume = 0;
  for (std::size_t i = 0; i < config.templateIds.size(); ++i) {
    const int id = config.templateIds[i];
    if (id < 0 || static_cast<std::size_t>(id) >= templates.size()) {
      throw std::out_of_range("solidVolume: platelet " + std::to_string(i) + " has template " +
                              std::to_string(id) + ", but there are " +
                              std::to_string(templates.size()) + " templates");
    }
    volume += templates[id].massProperties().volume;
  }
  return volume;
}

double voidRatio(double boxVolume, double solidVolume) {
  return (boxVolume - solidVolume) / solidVolume;
}

double voidRatio(const std::vector<geometry::Prism>& templates, const Configuration& config) {
  return voidRatio(config.box.volume(), solidVolume(templates, config));
}

Mat3 fabricTensor(const Configuration& config) {
  Mat3 fabric = Mat3::Zero();
  const std::size_t n = config.size();
  if (n == 0) return fabric;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 normal = config.normal(k).normalized();
    fabric += normal * normal.transpose();
  }
  return fabric / static_cast<double>(n);
}

double fabricIndex(const Mat3& fabric) {
  const Mat3 deviator = fabric - (fabric.trace() / 3.0) * Mat3::Identity();
  const double j2 = 0.5 * (deviator * deviator).trace();
  return std::sqrt(std::max(0.0, 3.0 * j2));
}

double inclinationDegrees(const Vec3& normal) {
  const double length = normal.norm();
  const double cosine = std::min(1.0, std::abs(normal.z()) / length);
  return std::acos(cosine) / units::kDegree;
}

std::array<int, 9> inclinationHistogram(const Configuration& config) {
  std::array<int, 9> bins{};
  for (std::size_t k = 0; k < config.size(); ++k) {
    const double angle = inclinationDegrees(config.normal(k));
    const int bin = std::clamp(static_cast<int>(std::floor(angle / 10.0)), 0, 8);
    ++bins[bin];
  }
  return bins;
}

CoordinationCounts coordination(const std::vector<PairSample>& pairs, int plateletCount) {
  constexpr double kFaceToFace = 10.0 * units::kDegree;
  constexpr double kEdgeToFace = 70.0 * units::kDegree;
  CoordinationCounts counts;
  for (const PairSample& pair : pairs) {
    if (pair.contact) ++counts.contacts;
    if (!(pair.interacting || pair.contact)) continue;
    ++counts.interacting;
    if (pair.theta < kFaceToFace) {
      ++counts.faceToFace;
    } else if (pair.theta > kEdgeToFace) {
      ++counts.edgeToFace;
    } else {
      ++counts.other;
    }
  }
  if (plateletCount > 0) {
    counts.cn = 2.0 * counts.interacting / plateletCount;
    counts.cnContact = 2.0 * counts.contacts / plateletCount;
  }
  return counts;
}

Mat3 contactStress(const std::vector<PairSample>& pairs, const std::vector<WallSample>& walls,
                   double volume) {
  Mat3 sum = Mat3::Zero();
  for (const PairSample& pair : pairs) sum += pair.force1 * pair.branch.transpose();
  for (const WallSample& wall : walls) sum += wall.force * (wall.centroid - wall.point).transpose();
  return sum / volume;
}

double interpolateVoidRatio(const std::vector<CurvePoint>& curve, double pressure) {
  if (!(std::isfinite(pressure) && pressure > 0)) return kNaN;
  const std::vector<CurvePoint> points = usableSorted(curve);
  if (points.empty()) return kNaN;
  const CurvePoint& first = points.front();
  const CurvePoint& last = points.back();
  if (pressure <= first.pressure) {
    return pressure >= first.pressure * (1 - kPressureSlack) ? first.voidRatio : kNaN;
  }
  if (pressure >= last.pressure) {
    if (pressure > last.pressure * (1 + kPressureSlack)) return kNaN;
    // The first of the points sharing the largest pressure.
    const auto it = std::lower_bound(points.begin(), points.end(), last.pressure,
                                     [](const CurvePoint& c, double p) { return c.pressure < p; });
    return it->voidRatio;
  }
  // first.pressure < pressure < last.pressure: hi is the first point with p_hi >= pressure.
  const auto hi = std::lower_bound(points.begin(), points.end(), pressure,
                                   [](const CurvePoint& c, double p) { return c.pressure < p; });
  if (hi->pressure == pressure) return hi->voidRatio;
  const auto lo = hi - 1;
  const double x0 = std::log10(lo->pressure);
  const double x1 = std::log10(hi->pressure);
  const double w = (std::log10(pressure) - x0) / (x1 - x0);
  return lo->voidRatio + w * (hi->voidRatio - lo->voidRatio);
}

std::vector<double> voidIndex(const std::vector<CurvePoint>& curve) {
  const double e100 = interpolateVoidRatio(curve, 0.1);
  const double e1000 = interpolateVoidRatio(curve, 1.0);
  std::vector<double> iv(curve.size(), kNaN);
  const double range = e100 - e1000;
  if (!(std::isfinite(range) && range != 0)) return iv;
  for (std::size_t k = 0; k < curve.size(); ++k) iv[k] = (curve[k].voidRatio - e100) / range;
  return iv;
}

double burlandIcl(double pressure) {
  const double x = std::log10(pressure * 1e3);  // p [MPa] -> p / kPa
  return 2.45 - 1.285 * x + 0.015 * x * x * x;
}

double compressionIndex(const std::vector<CurvePoint>& curve) {
  const double threshold = 0.1 * (1 - kPressureSlack);
  std::vector<double> xs;
  std::vector<double> ys;
  for (const CurvePoint& c : usableSorted(curve)) {
    if (c.pressure < threshold) continue;
    xs.push_back(std::log10(c.pressure));
    ys.push_back(c.voidRatio);
  }
  if (xs.size() < 2) return kNaN;
  double xMean = 0;
  double yMean = 0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    xMean += xs[k];
    yMean += ys[k];
  }
  xMean /= static_cast<double>(xs.size());
  yMean /= static_cast<double>(xs.size());
  double sxy = 0;
  double sxx = 0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    sxy += (xs[k] - xMean) * (ys[k] - yMean);
    sxx += (xs[k] - xMean) * (xs[k] - xMean);
  }
  if (!(sxx > 0)) return kNaN;
  return -sxy / sxx;
}

}  // namespace claydem::engine
