// Poisson-Boltzmann mid-plane potential phi_m(zeta; phi0) between two parallel plates at
// constant surface potential (paper Eq. 1-3, Fig. 2; SPEC 4), and the tail integrals of
// the excess osmotic pressure c = cosh phi_m - 1 used by the exact facet integration.
//
// Reference integral. With phi = phi_m + 2 phi_m sinh^2 v = phi_m cosh 2v,
//   cosh phi - cosh phi_m = 2 sinh(a) sinh(b),  a = phi_m cosh^2 v,  b = phi_m sinh^2 v,
// and dphi = 4 phi_m sinh v cosh v dv, so the inverse-square-root singularity cancels:
//   zeta(phi_m) = integral_0^V g dv,  g = 2 / sqrt(S(a) S(b)),  S(x) = sinh(x) / x,
//   V = asinh(sqrt((phi0 - phi_m) / (2 phi_m))).
// g is smooth, equal to 2 - (a^2 + b^2)/6 + O(phi^4) where phi << 1, and decays like
// exp(-phi/2) where phi >> 1. Where phi = phi_m cosh 2v < kPhiLow the O(phi^2) term is
// integrated in closed form; the rest is composite 16-point Gauss-Legendre on panels of
// width <= 0.5 in v (g varies on the scale ~1/4 in v, since phi grows like e^(2v)).
//
// Derivatives (needed for Newton and the Hermite slopes), with s = ln phi_m:
//   d zeta/ds   = -(Q + J/2),  Q = phi0 / sqrt(Delta),  Delta = 2 (cosh phi0 - cosh phi_m),
//   d2 zeta/ds2 = -Q phi_m sinh(phi_m) / Delta + Q (L(a_V) + L(b_V)) / 2 - K/2,
//   J = integral g (L(a) + L(b)) dv,  K = integral g (M(a) + M(b) - (L(a) + L(b))^2 / 2) dv,
// with L(x) = x coth x - 1 = x S'/S, M(x) = x L'(x) and a_V, b_V = (phi0 +- phi_m)/2 (a, b
// at v = V). They follow from differentiating under the integral (a, b are proportional to
// phi_m) plus the moving upper limit V(phi_m), whose term g(V) V' = -Q / phi_m.
#include "physics/poisson_boltzmann.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "physics/gauss_legendre.hpp"

namespace claydem::physics {
namespace {

constexpr double kMaxPhi0 = 40.0;
constexpr double kNegligiblePhi0 = 1e-100;  // below: the double layer is exactly zero
// Below this potential the integrand is 2 - (a^2 + b^2)/6 up to O(phi^4) ~ 1e-12 terms,
// whose integral is < 3e-4 kPhiLow^4 = 3e-16 absolute: integrated in closed form.
constexpr double kPhiLow = 1e-3;
constexpr double kPanelWidth = 0.5;  // in v; agrees with tanh-sinh quadrature to ~1e-14
// The table: cells per segment and the end of the tabulated range.
constexpr int kCellsNearZero = 32;   // segment [0, b], b <= zeta*
constexpr int kCellsPerOctave = 48;  // each octave [b 2^j, b 2^(j+1)] up to zeta = 2
constexpr double kGeometricEnd = 2.0;
constexpr double kUniformStep = 1.0 / 32.0;  // on [2, zetaMax], where c ~ e^(-2 zeta)
// Beyond zetaMax the asymptote's relative error, (alpha - 4 tanh^2(phi0/4) zeta) e^(-2 zeta)
// with |alpha| < 1.5, is < 4e-16.
constexpr double kZetaMax = 20.0;

constexpr int kGaussOrder = 16;
struct GaussLegendre {
  std::array<double, kGaussOrder> node{}, weight{};  // on [-1, 1]
};

GaussLegendre makeGaussLegendre() {
  const GaussLegendreRule general = gaussLegendreRule(kGaussOrder);
  GaussLegendre rule;
  for (int i = 0; i < kGaussOrder; ++i) {
    rule.node[i] = general.nodes[i];
    rule.weight[i] = general.weights[i];
  }
  return rule;
}

const GaussLegendre& gaussLegendre() {
  static const GaussLegendre rule = makeGaussLegendre();
  return rule;
}

// S(x) = sinh(x)/x, and with derivatives L(x) = x coth x - 1, M(x) = x L'(x)
// = x coth x - (x / sinh x)^2, for x >= 0. One expm1 gives sinh and cosh without
// cancellation; L and M use their Taylor series below 0.1 (terms to x^10, error < 1e-15
// relative) where x coth x - 1 would cancel.
struct Hyperbolic {
  double s = 1, l = 0, m = 0;
};

template <bool kWithDerivatives>
Hyperbolic hyperbolic(double x) {
  Hyperbolic r;
  if (!(x > 0)) return r;
  const double e = std::expm1(x);
  const double ep1 = e + 1.0;
  const double sinhX = e * (e + 2.0) / (2.0 * ep1);
  r.s = sinhX / x;
  if constexpr (kWithDerivatives) {
    if (x < 0.1) {
      const double x2 = x * x;
      r.l = x2 * (1.0 / 3 +
                  x2 * (-1.0 / 45 + x2 * (2.0 / 945 + x2 * (-1.0 / 4725 + x2 * (2.0 / 93555)))));
      r.m = x2 * (2.0 / 3 +
                  x2 * (-4.0 / 45 + x2 * (12.0 / 945 + x2 * (-8.0 / 4725 + x2 * (20.0 / 93555)))));
    } else {
      const double coshX = 0.5 * (ep1 + 1.0 / ep1);
      const double xCoth = x * coshX / sinhX;
      const double ratio = x / sinhX;
      r.l = xCoth - 1.0;
      r.m = xCoth - ratio * ratio;
    }
  }
  return r;
}

// zeta, J, K (see the file header) for 0 < phiM < phi0.
template <bool kWithDerivatives>
ZetaDerivatives evaluateZeta(double phiM, double phi0) {
  const double vMax = std::asinh(std::sqrt((phi0 - phiM) / (2.0 * phiM)));
  double vLow = 0, zeta = 0, jIntegral = 0, kIntegral = 0;
  if (phiM < kPhiLow) {
    // On [0, vLow], phi <= phiB: integral of (a^2 + b^2) dv = phi_m^2 (sinh(4v)/16 + 3v/4),
    // with phi_m^2 sinh(4 vLow) / 16 = phiB sqrt(phiB^2 - phi_m^2) / 8.
    const double phiB = std::min(kPhiLow, phi0);
    vLow = phiB == phi0 ? vMax : std::asinh(std::sqrt((phiB - phiM) / (2.0 * phiM)));
    const double p =
        phiB * std::sqrt((phiB - phiM) * (phiB + phiM)) / 8.0 + 0.75 * phiM * phiM * vLow;
    zeta = 2.0 * vLow - p / 6.0;
    jIntegral = 2.0 * p / 3.0;  // g (L(a) + L(b)) = 2 (a^2 + b^2)/3 + O(phi^4)
    kIntegral = 4.0 * p / 3.0;  // g (M(a) + M(b)) = 4 (a^2 + b^2)/3 + O(phi^4)
  }
  const double span = vMax - vLow;
  if (span > 0) {
    const GaussLegendre& rule = gaussLegendre();
    const int panels = std::max(1, static_cast<int>(std::ceil(span / kPanelWidth)));
    const double half = 0.5 * span / panels;
    for (int p = 0; p < panels; ++p) {
      const double center = vLow + (2 * p + 1) * half;
      double zetaSum = 0, jSum = 0, kSum = 0;
      for (int i = 0; i < kGaussOrder; ++i) {
        const double v = center + half * rule.node[i];
        const double sh = std::sinh(v);
        const double b = phiM * sh * sh;
        const double a = phiM + b;
        const Hyperbolic ha = hyperbolic<kWithDerivatives>(a);
        const Hyperbolic hb = hyperbolic<kWithDerivatives>(b);
        const double g = 2.0 / std::sqrt(ha.s * hb.s);
        zetaSum += rule.weight[i] * g;
        if constexpr (kWithDerivatives) {
          const double l = ha.l + hb.l;
          jSum += rule.weight[i] * g * l;
          kSum += rule.weight[i] * g * (ha.m + hb.m - 0.5 * l * l);
        }
      }
      zeta += half * zetaSum;
      jIntegral += half * jSum;
      kIntegral += half * kSum;
    }
  }
  ZetaDerivatives result{zeta, 0.0, 0.0};
  if constexpr (kWithDerivatives) {
    const double aV = 0.5 * (phi0 + phiM), bV = 0.5 * (phi0 - phiM);
    const double delta = 4.0 * std::sinh(aV) * std::sinh(bV);  // 2 (cosh phi0 - cosh phi_m)
    const double q = phi0 / std::sqrt(delta);
    const Hyperbolic ha = hyperbolic<true>(aV);
    const Hyperbolic hb = hyperbolic<true>(bV);
    result.dZeta = -(q + 0.5 * jIntegral);
    result.d2Zeta = -q * phiM * std::sinh(phiM) / delta + 0.5 * q * (ha.l + hb.l) - 0.5 * kIntegral;
  }
  return result;
}

void requirePhi0(double phi0, const char* where) {
  if (!(phi0 > 0) || !std::isfinite(phi0)) {
    std::ostringstream message;
    message << where << ": phi0 must be finite and > 0, got " << phi0;
    throw std::invalid_argument(message.str());
  }
}

struct LogPotential {
  double s;       // ln phi_m
  double dZeta;   // d zeta / ds at s
  double d2Zeta;  // d2 zeta / ds2 at s (to O(last step))
};

// Solves zeta(e^s) = zeta by Newton's method in s from `guess`, safeguarded by bisection
// inside the bracket (sLo, ln phi0] that the iterates build (zeta decreases with s).
LogPotential solveLogPotential(double zeta, double phi0, double guess) {
  double sHi = std::log(phi0);
  double sLo = -std::numeric_limits<double>::infinity();
  double s = std::min(guess, std::nextafter(sHi, -1.0));
  LogPotential result{s, -1.0, 0.0};
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double phiM = std::exp(s);
    const ZetaDerivatives z =
        phiM < phi0 ? evaluateZeta<true>(phiM, phi0)
                    : ZetaDerivatives{0.0, -std::numeric_limits<double>::infinity(), 0.0};
    result = {s, z.dZeta, z.d2Zeta};
    const double f = z.zeta - zeta;
    if (f > 0) {
      sLo = s;
    } else if (f < 0) {
      sHi = s;
    } else {
      return result;
    }
    double next = s - f / z.dZeta;
    bool newton = next > sLo && next < sHi;
    if (!newton) next = std::isfinite(sLo) ? 0.5 * (sLo + sHi) : sHi - 1.0;
    const double step = std::abs(next - s);
    // The derivatives belong to the evaluated s; carry zeta' to the new s to first order
    // (a last step of up to 1e-9 would otherwise leave a 1e-9 error in the Hermite slopes).
    result = {next, z.dZeta + z.d2Zeta * (next - s), z.d2Zeta};
    s = next;
    // After a Newton step the error is ~ |zeta''/(2 zeta')| step^2; near phi_m = phi0
    // (zeta ~ sqrt(ln phi0 - s)) that factor is large, so an absolute step test would stop
    // early.
    const double curvature = std::abs(z.d2Zeta / (2.0 * z.dZeta));
    if (newton && step < 1e-9 && curvature * step * step < 1e-18) break;
    if (sHi - sLo < 1e-15 * std::max(1.0, std::abs(s))) break;
  }
  return result;
}

// Initial guess for ln phi_m(zeta): the larger of the small-zeta expansion
// phi0 - sinh(phi0) zeta^2 / 2 and the smaller of the asymptote 8 tanh(phi0/4) e^-zeta and
// the linear (Debye-Hueckel) solution phi0 / cosh(zeta).
double guessLogPotential(double zeta, double phi0) {
  // The asymptote exceeds phi0 / cosh(zeta) (the linear solution) for phi0 < 4 near zeta = 0.
  double guess = std::min(std::log(8.0 * std::tanh(0.25 * phi0)) - zeta,
                          std::log(phi0 / std::cosh(std::min(zeta, 700.0))));
  const double drop = 0.5 * std::sinh(phi0) * zeta * zeta;
  if (drop < phi0) guess = std::max(guess, std::log(phi0 - drop));
  return guess;
}

// Quintic Hermite weights on a cell of width h at t in [0, 1], for
// p = f0 + w[0] (f1 - f0) + w[1] f0' + w[2] f1' + w[3] f0'' + w[4] f1''.
std::array<double, 5> quinticWeights(double t, double h) {
  const double u = 1.0 - t;
  const double t2 = t * t, t3 = t2 * t, u2 = u * u, u3 = u2 * u;
  return {t3 * (10.0 - 15.0 * t + 6.0 * t2), h * t * u3 * (1.0 + 3.0 * t),
          -h * t3 * u * (4.0 - 3.0 * t), 0.5 * h * h * t2 * u3, 0.5 * h * h * t3 * u2};
}

// c = cosh(phi) - 1 without cancellation for small phi.
double coshMinusOne(double phi) {
  const double sh = std::sinh(0.5 * phi);
  return 2.0 * sh * sh;
}

}  // namespace

double zetaOfMidplanePotential(double phiM, double phi0) {
  requirePhi0(phi0, "zetaOfMidplanePotential");
  if (std::isnan(phiM)) return phiM;
  if (phiM >= phi0) return 0.0;
  if (phiM <= 0) return std::numeric_limits<double>::infinity();
  return evaluateZeta<false>(phiM, phi0).zeta;
}

ZetaDerivatives zetaOfMidplanePotentialWithDerivatives(double phiM, double phi0) {
  requirePhi0(phi0, "zetaOfMidplanePotentialWithDerivatives");
  if (!(phiM > 0 && phiM < phi0)) {
    std::ostringstream message;
    message << "zetaOfMidplanePotentialWithDerivatives: phiM must be in (0, phi0 = " << phi0
            << "), got " << phiM;
    throw std::invalid_argument(message.str());
  }
  return evaluateZeta<true>(phiM, phi0);
}

double solveMidplanePotential(double zeta, double phi0) {
  requirePhi0(phi0, "solveMidplanePotential");
  if (std::isnan(zeta)) return zeta;
  if (!(zeta > 0)) return phi0;
  if (std::isinf(zeta)) return 0.0;
  // Far below the scale zeta* = 2 e^(-phi0/2), phi0 - phi_m = u2 + O(u2^2 / phi0) with
  // u2 = sinh(phi0) zeta^2 / 2 (the next term is u2^2/6 for phi0 >> 1 and 5 u2^2 / (6 phi0)
  // for phi0 << 1), so for u2 < 1e-9 phi0 the quadratic term is exact to 1e-18 relative.
  const double u2 = 0.5 * std::sinh(phi0) * zeta * zeta;
  if (u2 < 1e-9 * phi0) return phi0 - u2;
  return std::exp(solveLogPotential(zeta, phi0, guessLogPotential(zeta, phi0)).s);
}

PoissonBoltzmannTable::PoissonBoltzmannTable(double phi0) : phi0_(phi0) {
  if (!(phi0 >= 0 && phi0 <= kMaxPhi0)) {
    std::ostringstream message;
    message << "PoissonBoltzmannTable: phi0 must be in [0, " << kMaxPhi0 << "], got " << phi0;
    throw std::invalid_argument(message.str());
  }
  asymptoteAmplitude_ = 8.0 * std::tanh(0.25 * phi0);
  zetaStar_ = 2.0 * std::exp(-0.5 * phi0);
  // zetaMax_ = 0: every lookup takes the closed form, zero for phi0 = 0. So does a phi0 so
  // small that cosh(phi_m) - 1 <= phi0^2 / 2 underflows (fuzz finding 5, docs/hardening.md:
  // psi0 = 7.6e-304 V made the table's nodes 0/0 and the force NaN). Below 1e-100 the
  // pressure is under 1e-200 n k T, nothing against any other force in the pair.
  if (phi0 < kNegligiblePhi0) return;

  // Segments. b = 2^-m is the largest power of two <= min(zeta*, 1).
  const int m = std::max(0, static_cast<int>(std::ceil(-std::log2(zetaStar_))));
  firstOctaveExponent_ = -m;
  geometricBegin_ = std::ldexp(1.0, -m);
  geometricEnd_ = kGeometricEnd;
  zetaMax_ = kZetaMax;
  int node = 0;
  auto addSegment = [&](double begin, double end, int cells) {
    const double step = (end - begin) / cells;
    segments_.push_back({begin, step, 1.0 / step, node, cells});
    node += cells;
  };
  addSegment(0.0, geometricBegin_, kCellsNearZero);
  for (int j = -m; j < 1; ++j)
    addSegment(std::ldexp(1.0, j), std::ldexp(1.0, j + 1), kCellsPerOctave);
  addSegment(kGeometricEnd, kZetaMax,
             static_cast<int>(std::lround((kZetaMax - kGeometricEnd) / kUniformStep)));
  const int nodeCount = node + 1;
  std::vector<double> zeta(nodeCount);
  for (const Segment& segment : segments_) {
    for (int i = 0; i <= segment.cellCount; ++i) {
      zeta[segment.firstNode + i] = segment.zetaBegin + i * segment.step;
    }
  }
  nodes_.resize(nodeCount);

  // ln phi_m at the nodes: Newton in s, continued from the previous node's Taylor
  // extrapolation (error ~h^3 s''', so 2-3 evaluations per node). At zeta = 0,
  // phi_m = phi0 - sinh(phi0) zeta^2 / 2 + O(zeta^4): s' = 0, s'' = -sinh(phi0) / phi0.
  nodes_[0].logPhi = {std::log(phi0), 0.0, -std::sinh(phi0) / phi0};
  for (int i = 1; i < nodeCount; ++i) {
    const std::array<double, 3>& previous = nodes_[i - 1].logPhi;
    const double h = zeta[i] - zeta[i - 1];
    const double guess = previous[0] + h * (previous[1] + 0.5 * h * previous[2]);
    const LogPotential solution = solveLogPotential(zeta[i], phi0, guess);
    const double slope = 1.0 / solution.dZeta;
    nodes_[i].logPhi = {solution.s, slope, -solution.d2Zeta * slope * slope * slope};
  }

  // c, c', c'' at the nodes from phi = e^s: phi' = phi s', phi'' = phi (s'' + s'^2).
  for (Node& n : nodes_) {
    const double phi = std::exp(n.logPhi[0]);
    const double d1 = phi * n.logPhi[1];
    const double d2 = phi * (n.logPhi[2] + n.logPhi[1] * n.logPhi[1]);
    n.tail[0] = std::cosh(phi) * d1 * d1 + std::sinh(phi) * d2;  // c''
    n.tail[1] = -std::sinh(phi) * d1;                            // -c'
    n.tail[2] = coshMinusOne(phi);                               // c
  }

  // Tails from the far end. Beyond zetaMax, x = phi_m^2 = A^2 e^(-2 zeta) and
  // c = x/2 + x^2/24, so T_k = x / (2 * 2^k) + x^2 / (24 * 4^k).
  {
    Node& last = nodes_.back();
    const double phi = asymptoteAmplitude_ * std::exp(-kZetaMax);
    const double x = phi * phi;
    for (int k = 1; k < kTailOrders; ++k) {
      last.tail[k + 2] = x / (2.0 * std::ldexp(1.0, k)) + x * x / (24.0 * std::ldexp(1.0, 2 * k));
    }
  }
  // Across a cell [z_i, z_i + h]: T_k(z_i) = integral_{z_i}^{z_i+h} (u - z_i)^(k-1)/(k-1)! c du
  //   + sum_{j<k} h^j / j! T_{k-j}(z_i + h), with c from the interpolated ln phi_m
  //   (16-point Gauss-Legendre; the cell is >20 times smaller than c's scale).
  const GaussLegendre& rule = gaussLegendre();
  for (int i = nodeCount - 2; i >= 0; --i) {
    const std::array<double, 3>& left = nodes_[i].logPhi;
    const std::array<double, 3>& right = nodes_[i + 1].logPhi;
    const double h = zeta[i + 1] - zeta[i];
    std::array<double, 3> moment{};  // integral of (u - z_i)^j / j! c(u) du, j = 0, 1, 2
    for (int q = 0; q < kGaussOrder; ++q) {
      const double t = 0.5 * (1.0 + rule.node[q]);
      const std::array<double, 5> w = quinticWeights(t, h);
      const double s = left[0] + w[0] * (right[0] - left[0]) + w[1] * left[1] + w[2] * right[1] +
                       w[3] * left[2] + w[4] * right[2];
      const double weighted = 0.5 * h * rule.weight[q] * coshMinusOne(std::exp(s));
      const double offset = h * t;
      moment[0] += weighted;
      moment[1] += weighted * offset;
      moment[2] += weighted * 0.5 * offset * offset;
    }
    const std::array<double, kTailOrders + 2>& far = nodes_[i + 1].tail;
    std::array<double, kTailOrders + 2>& near = nodes_[i].tail;
    near[3] = moment[0] + far[3];
    near[4] = moment[1] + far[4] + h * far[3];
    near[5] = moment[2] + far[5] + h * far[4] + 0.5 * h * h * far[3];
  }
}

PoissonBoltzmannTable::Location PoissonBoltzmannTable::locate(double zeta) const {
  const Segment* segment;
  if (zeta < geometricBegin_) {
    segment = &segments_.front();
  } else if (zeta >= geometricEnd_) {
    segment = &segments_.back();
  } else {
    // floor(log2 zeta) from the exponent bits (zeta >= b is a normal number).
    const int exponent =
        static_cast<int>((std::bit_cast<std::uint64_t>(zeta) >> 52) & 0x7ff) - 1023;
    segment = &segments_[1 + exponent - firstOctaveExponent_];
  }
  const double position = (zeta - segment->zetaBegin) * segment->inverseStep;
  const int cell = std::min(static_cast<int>(position), segment->cellCount - 1);
  return {&nodes_[segment->firstNode + cell], position - cell, segment->step};
}

double PoissonBoltzmannTable::midplanePotential(double zeta) const {
  if (zeta <= 0) return phi0_;  // exactly (exp(ln phi0) may differ by an ulp)
  if (!(zeta < zetaMax_)) return asymptoteAmplitude_ * std::exp(-zeta);
  const Location where = locate(zeta);
  const std::array<double, 3>& left = where.node[0].logPhi;
  const std::array<double, 3>& right = where.node[1].logPhi;
  const std::array<double, 5> w = quinticWeights(where.t, where.step);
  return std::exp(left[0] + w[0] * (right[0] - left[0]) + w[1] * left[1] + w[2] * right[1] +
                  w[3] * left[2] + w[4] * right[2]);
}

double PoissonBoltzmannTable::excessPressure(double zeta) const {
  if (zeta < 0) zeta = 0;
  if (!(zeta < zetaMax_)) {
    const double phi = asymptoteAmplitude_ * std::exp(-zeta);
    const double x = phi * phi;
    return x * (0.5 + x / 24.0);
  }
  const Location where = locate(zeta);
  const std::array<double, kTailOrders + 2>& left = where.node[0].tail;
  const std::array<double, kTailOrders + 2>& right = where.node[1].tail;
  const std::array<double, 5> w = quinticWeights(where.t, where.step);
  return left[2] + w[0] * (right[2] - left[2]) - w[1] * left[1] - w[2] * right[1] + w[3] * left[0] +
         w[4] * right[0];
}

std::array<double, PoissonBoltzmannTable::kTailOrders> PoissonBoltzmannTable::tails(
    double zeta) const {
  std::array<double, kTailOrders> result;
  if (zeta < 0) zeta = 0;
  if (!(zeta < zetaMax_)) {
    const double phi = asymptoteAmplitude_ * std::exp(-zeta);
    const double x = phi * phi;
    double scale = 0.5, scale2 = 1.0 / 24.0;
    for (int k = 0; k < kTailOrders; ++k) {
      result[k] = x * (scale + x * scale2);
      scale *= 0.5;
      scale2 *= 0.25;
    }
    return result;
  }
  const Location where = locate(zeta);
  const std::array<double, kTailOrders + 2>& left = where.node[0].tail;
  const std::array<double, kTailOrders + 2>& right = where.node[1].tail;
  const std::array<double, 5> w = quinticWeights(where.t, where.step);
  // T_k' = -T_{k-1}, T_k'' = T_{k-2} (index k + 2 holds T_k).
  for (int k = 0; k < kTailOrders; ++k) {
    result[k] = left[k + 2] + w[0] * (right[k + 2] - left[k + 2]) - w[1] * left[k + 1] -
                w[2] * right[k + 1] + w[3] * left[k] + w[4] * right[k];
  }
  return result;
}

double PoissonBoltzmannTable::smoothScale(double zeta) const {
  return 0.5 * std::min(1.0, std::max(zeta, 0.0) + zetaStar_);
}

}  // namespace claydem::physics
