// physics/poisson_boltzmann: the mid-plane potential phi_m(zeta; phi0) of two plates at
// constant surface potential (paper Eq. 1-3, Fig. 2; SPEC 4) and the tails T_k of
// c = cosh phi_m - 1, each against a reference that does not share the code's method:
//   - the defining integral by tanh-sinh quadrature directly in phi (endpoint singularity
//     handled by the double-exponential clustering, not by the code's v substitution);
//   - shooting the ODE phi'' = sinh(phi) from the mid-plane (RK4 + Richardson);
//   - the Debye-Hueckel solution phi0 / cosh(zeta), the small-zeta expansion and the
//     large-zeta asymptote 8 tanh(phi0/4) e^-zeta;
//   - T_k by brute-force quadrature of the definition with c from the direct solve.
#include "physics/poisson_boltzmann.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics/gauss_legendre.hpp"

namespace claydem::physics {
namespace {

constexpr double kPaperPhi0 = 7.92;  // 200 mV at 293 K

double zetaStar(double phi0) { return 2.0 * std::exp(-0.5 * phi0); }
double asymptote(double zeta, double phi0) {
  return 8.0 * std::tanh(0.25 * phi0) * std::exp(-zeta);
}
double coshMinusOne(double phi) { return 2.0 * std::sinh(0.5 * phi) * std::sinh(0.5 * phi); }
double relativeError(double value, double reference) { return std::abs(value / reference - 1.0); }

// Gauss-Legendre rule on [-1, 1], for the reference quadratures.
struct Rule {
  std::vector<double> x, w;
};
Rule gaussLegendre(int n) {
  GaussLegendreRule general = gaussLegendreRule(n);
  return {std::move(general.nodes), std::move(general.weights)};
}

// Integral of f over [a, b] with an n-point rule on `panels` equal panels.
template <class F>
double composite(const F& f, double a, double b, const Rule& rule, int panels) {
  double sum = 0;
  const double half = 0.5 * (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double center = a + (2 * p + 1) * half;
    for (size_t i = 0; i < rule.x.size(); ++i)
      sum += half * rule.w[i] * f(center + half * rule.x[i]);
  }
  return sum;
}

// zeta(phi_m) = integral_{phi_m}^{phi0} dphi / sqrt(2 (cosh phi - cosh phi_m)) by the
// tanh-sinh rule with step h: phi = phi_m + delta, delta = (phi0 - phi_m) / (1 + e^(-2y)),
// y = (pi/2) sinh t. delta is formed from e^(2y) directly, so the points that crowd into
// the singular end keep their full relative precision; 2 (cosh phi - cosh phi_m) =
// 4 sinh(phi_m + delta/2) sinh(delta/2).
double tanhSinhZeta(double phiM, double phi0, double h) {
  const double length = phi0 - phiM;
  double sum = 0;
  const int n = static_cast<int>(std::ceil(4.5 / h));
  for (int k = -n; k <= n; ++k) {
    const double t = k * h;
    const double y = 0.5 * std::numbers::pi * std::sinh(t);
    // e = e^(-2|y|); delta and the weight written without overflow on either side.
    const double e = std::exp(-2.0 * std::abs(y));
    if (e < 1e-300) continue;
    const double fraction = y < 0 ? e / (1.0 + e) : 1.0 / (1.0 + e);  // (1 + tanh y) / 2
    const double delta = length * fraction;
    // dx/dt = (pi/2) cosh t / cosh^2 y, with 1/cosh^2 y = 4 e / (1 + e)^2; dphi = length/2 dx.
    const double weight =
        0.5 * length * 0.5 * std::numbers::pi * std::cosh(t) * 4.0 * e / ((1.0 + e) * (1.0 + e));
    const double f = 1.0 / std::sqrt(4.0 * std::sinh(phiM + 0.5 * delta) * std::sinh(0.5 * delta));
    sum += weight * f;
  }
  return h * sum;
}

// Shooting from the mid-plane: phi'' = sinh(phi), phi(0) = phi_m, phi'(0) = 0, by RK4 to
// x = zeta with n steps and 2n steps, combined by Richardson extrapolation (O(h^5)).
double shootRk4(double phiM, double zeta, int steps) {
  auto run = [&](int n) {
    double phi = phiM, p = 0;
    const double h = zeta / n;
    for (int i = 0; i < n; ++i) {
      const double k1p = p, k1q = std::sinh(phi);
      const double k2p = p + 0.5 * h * k1q, k2q = std::sinh(phi + 0.5 * h * k1p);
      const double k3p = p + 0.5 * h * k2q, k3q = std::sinh(phi + 0.5 * h * k2p);
      const double k4p = p + h * k3q, k4q = std::sinh(phi + h * k3p);
      phi += h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
      p += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    }
    return phi;
  };
  return (16.0 * run(2 * steps) - run(steps)) / 15.0;
}

// The relative change of phi_m that makes the shot land on phi0 at x = zeta: the error of
// phi_m against this direct solve of the ODE.
double shootingError(double phiM, double zeta, double phi0) {
  constexpr int kSteps = 6000;
  constexpr double kProbe = 1e-6;
  const double landed = shootRk4(phiM, zeta, kSteps);
  const double probed = shootRk4(phiM * (1 + kProbe), zeta, kSteps);
  return (phi0 - landed) / ((probed - landed) / kProbe);
}

std::vector<double> randomZetas(unsigned seed, int count, double lo, double hi) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> zetas;
  for (int i = 0; i < count; ++i) {
    const double r = uniform(rng);
    // Half log-uniform (resolving zeta*), half uniform.
    zetas.push_back(i % 2 ? lo + (hi - lo) * r
                          : std::exp(std::log(1e-6) + std::log(hi / 1e-6) * r));
  }
  return zetas;
}

// ---------------------------------------------------------------------------------------
// The reference integral and its derivatives.

TEST(PoissonBoltzmannReference, ZetaIntegralMatchesTanhSinhQuadratureInPhi) {
  double worst = 0;
  for (double phi0 : {0.5, 2.0, kPaperPhi0, 12.0, 40.0}) {
    std::vector<double> potentials = {0.3, 1e-2, 2e-3, 5e-4, 1e-6, 1e-10, 1e-15};
    for (double fraction : {1 - 1e-6, 0.999, 0.9, 0.5, 0.1}) potentials.push_back(fraction * phi0);
    {
      for (double phiM : potentials) {
        if (phiM >= phi0) continue;
        const double coarse = tanhSinhZeta(phiM, phi0, 1.0 / 256);
        const double fine = tanhSinhZeta(phiM, phi0, 1.0 / 512);
        ASSERT_LT(relativeError(coarse, fine), 1e-14) << "reference not converged";
        const double zeta = zetaOfMidplanePotential(phiM, phi0);
        EXPECT_LT(relativeError(zeta, fine), 2e-14) << "phi0 " << phi0 << " phi_m " << phiM;
        worst = std::max(worst, relativeError(zeta, fine));
      }
    }
  }
  std::printf("zeta(phi_m) vs tanh-sinh: max relative difference %.2e\n", worst);
}

TEST(PoissonBoltzmannReference, ZetaEdgeValues) {
  EXPECT_EQ(zetaOfMidplanePotential(kPaperPhi0, kPaperPhi0), 0.0);
  EXPECT_EQ(zetaOfMidplanePotential(9.0, kPaperPhi0), 0.0);
  EXPECT_EQ(zetaOfMidplanePotential(0.0, kPaperPhi0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(solveMidplanePotential(0.0, kPaperPhi0), kPaperPhi0);
  EXPECT_EQ(solveMidplanePotential(-1.0, kPaperPhi0), kPaperPhi0);
  EXPECT_THROW(zetaOfMidplanePotential(0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(solveMidplanePotential(1.0, -2.0), std::invalid_argument);
  EXPECT_THROW(zetaOfMidplanePotentialWithDerivatives(3.0, 2.0), std::invalid_argument);
}

TEST(PoissonBoltzmannReference, DerivativesMatchDebyeHueckelClosedForm) {
  // phi0 -> 0: zeta = acosh(phi0 / phi_m), so with s = ln phi_m,
  // dzeta/ds = -coth zeta and d2zeta/ds2 = -1 / (cosh^2 zeta tanh^3 zeta).
  const double phi0 = 1e-6;
  for (double zeta : {0.01, 0.05, 0.3, 1.0, 3.0, 10.0}) {
    const ZetaDerivatives d = zetaOfMidplanePotentialWithDerivatives(phi0 / std::cosh(zeta), phi0);
    const double t = std::tanh(zeta), c = std::cosh(zeta);
    EXPECT_LT(relativeError(d.zeta, zeta), 1e-12) << zeta;
    EXPECT_LT(relativeError(d.dZeta, -1.0 / t), 1e-12) << zeta;
    EXPECT_LT(relativeError(d.d2Zeta, -1.0 / (c * c * t * t * t)), 1e-11) << zeta;
  }
}

TEST(PoissonBoltzmannReference, DerivativesMatchFiniteDifferences) {
  // Richardson-extrapolated central differences of zetaOfMidplanePotential in s = ln phi_m.
  for (double phi0 : {2.0, kPaperPhi0, 12.0}) {
    for (double zeta : {0.02, 0.2, 1.0, 3.0}) {
      const double s = std::log(solveMidplanePotential(zeta, phi0));
      const ZetaDerivatives d = zetaOfMidplanePotentialWithDerivatives(std::exp(s), phi0);
      auto z = [&](double ds) { return zetaOfMidplanePotential(std::exp(s + ds), phi0); };
      const double h = 1e-3 * std::min(1.0, std::log(phi0) - s);
      auto first = [&](double e) { return (z(e) - z(-e)) / (2 * e); };
      auto second = [&](double e) { return (z(e) - 2 * z(0) + z(-e)) / (e * e); };
      const double d1 = (4 * first(0.5 * h) - first(h)) / 3;
      const double d2 = (4 * second(0.5 * h) - second(h)) / 3;
      EXPECT_LT(relativeError(d.dZeta, d1), 1e-9) << phi0 << " " << zeta;
      // Finite-difference noise ~1e-16 zeta / h^2 bounds this check.
      EXPECT_LT(std::abs(d.d2Zeta - d2), 1e-6 * std::max(1.0, std::abs(d2))) << phi0 << " " << zeta;
    }
  }
}

// ---------------------------------------------------------------------------------------
// phi_m from the table.

TEST(PoissonBoltzmannTable, MatchesDirectSolveAtRandomZeta) {
  for (double phi0 : {0.5, 2.0, kPaperPhi0, 12.0, 40.0}) {
    const auto start = std::chrono::steady_clock::now();
    const PoissonBoltzmannTable table(phi0);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    double worstPhi = 0, worstC = 0;
    for (double zeta : randomZetas(17, 400, 0.0, 30.0)) {
      const double reference = solveMidplanePotential(zeta, phi0);
      worstPhi = std::max(worstPhi, relativeError(table.midplanePotential(zeta), reference));
      worstC = std::max(worstC, relativeError(table.excessPressure(zeta), coshMinusOne(reference)));
    }
    // Target: 1e-9 in phi_m for phi0 <= 12 (SPEC 4 requires 1e-6); measured ~1e-12.
    EXPECT_LT(worstPhi, 1e-10) << "phi0 " << phi0;
    EXPECT_LT(worstC, 1e-10) << "phi0 " << phi0;
    std::printf("phi0 %5.2f: built in %.1f ms; max relative error phi_m %.2e, c %.2e\n", phi0, ms,
                worstPhi, worstC);
  }
}

TEST(PoissonBoltzmannTable, ExactAtContactAndQuadraticBelowZetaStar) {
  // phi_m(0) = phi0; for zeta << zeta*, phi0 - phi_m = sinh(phi0) zeta^2 / 2 (1 +
  // O(zeta^2/zeta*^2)).
  for (double phi0 : {0.5, 2.0, kPaperPhi0, 12.0}) {
    const PoissonBoltzmannTable table(phi0);
    EXPECT_EQ(table.midplanePotential(0.0), phi0);
    EXPECT_EQ(table.midplanePotential(-3.0), phi0);
    EXPECT_EQ(table.tails(-3.0), table.tails(0.0));
    EXPECT_LT(relativeError(table.excessPressure(0.0), std::cosh(phi0) - 1), 1e-15);
    const double zeta = 1e-3 * std::min(1.0, zetaStar(phi0));
    const double drop = 0.5 * std::sinh(phi0) * zeta * zeta;
    EXPECT_LT(relativeError(phi0 - table.midplanePotential(zeta), drop), 1e-5) << phi0;
    EXPECT_LT(relativeError(phi0 - solveMidplanePotential(zeta, phi0), drop), 1e-5) << phi0;
  }
}

TEST(PoissonBoltzmannTable, ApproachesAsymptoteAtLargeZeta) {
  // Beyond the superposition asymptote A e^-zeta, A = 8 gamma, gamma = tanh(phi0/4):
  //   phi_m = A e^-zeta [1 + (alpha - 4 gamma^2 zeta) e^(-2 zeta) + ...].
  // The secular term: in the far field phi'' = phi + phi^3/6, and the cross term of
  // (phi_1 + phi_2)^3 / 6 for the two single-plate tails 4 gamma e^-(zeta -+ x) is the
  // resonant forcing 64 gamma^3 e^(-3 zeta) cosh x, whose response x sinh x, made to vanish
  // at the walls, leaves -32 gamma^3 zeta e^(-3 zeta) at the mid-plane (alpha comes from the
  // wall regions). The slope of the scaled deviation in zeta must be -4 gamma^2.
  for (double phi0 : {0.5, 2.0, kPaperPhi0, 12.0, 40.0}) {
    const PoissonBoltzmannTable table(phi0);
    const double gamma = std::tanh(0.25 * phi0);
    auto scaled = [&](double zeta) {
      return (solveMidplanePotential(zeta, phi0) / asymptote(zeta, phi0) - 1) * std::exp(2 * zeta);
    };
    const double slope = scaled(8.5) - scaled(7.5);
    const double beta = -4 * gamma * gamma;
    EXPECT_NEAR(slope, beta, 1e-3 * std::max(std::abs(beta), 0.1)) << phi0;
    // The lead's check, and the bound |alpha + beta zeta| e^(-2 zeta) with |alpha| <= 1.5.
    const double at15 = relativeError(table.midplanePotential(15.0), asymptote(15.0, phi0));
    EXPECT_LT(at15, 1e-6);
    EXPECT_LT(at15, (1.5 + 15 * std::abs(beta)) * std::exp(-30.0) + 1e-13) << phi0;
    for (double zeta : {19.0, 25.0, 30.0, 45.0}) {
      EXPECT_LT(relativeError(table.midplanePotential(zeta), asymptote(zeta, phi0)), 1e-13) << zeta;
    }
  }
}

TEST(PoissonBoltzmannTable, DebyeHueckelLimitForSmallPhi0) {
  // Linearised PB: phi_m = phi0 / cosh(zeta), with a relative correction O(phi0^2).
  double deviation[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const double phi0 = i == 0 ? 1e-3 : 2e-3;
    const PoissonBoltzmannTable table(phi0);
    for (double zeta = 0.0; zeta <= 25.0; zeta += 0.01) {
      const double linear = phi0 / std::cosh(zeta);
      deviation[i] = std::max(deviation[i], relativeError(table.midplanePotential(zeta), linear));
      ASSERT_LT(relativeError(table.excessPressure(zeta), coshMinusOne(linear)), 2 * phi0 * phi0);
    }
    EXPECT_LT(deviation[i], phi0 * phi0) << phi0;
  }
  EXPECT_NEAR(deviation[1] / deviation[0], 4.0, 0.05);  // it is the O(phi0^2) term
}

// Fuzz finding 5 (docs/hardening.md): psi0 = 7.6e-304 V, phi0 ~ 3.5e-302, made the table's
// nodes 0/0 and the double-layer force NaN. Below 1e-100 the table is the phi0 = 0 one:
// finite everywhere, with c and its tails under phi0^2 (here exactly 0 or subnormal).
TEST(PoissonBoltzmannTable, NegligiblePotentialGivesAFiniteZeroTable) {
  for (const double phi0 : {0.0, 3.5e-302, 1e-200, 1e-101}) {
    const PoissonBoltzmannTable table(phi0);
    for (double zeta = 0.0; zeta <= 30.0; zeta += 0.37) {
      const double phi = table.midplanePotential(zeta);
      ASSERT_TRUE(std::isfinite(phi)) << phi0 << " " << zeta;
      ASSERT_LE(phi, phi0 == 0 ? 0.0 : 8.0 * phi0) << phi0 << " " << zeta;
      for (const double t : table.tails(zeta)) {
        ASSERT_TRUE(std::isfinite(t) && t >= 0 && t <= 1e-199) << phi0 << " " << zeta;
      }
    }
  }
  // Just above the threshold the table is a real one and still tracks Debye-Hueckel.
  const PoissonBoltzmannTable small(1e-99);
  EXPECT_NEAR(small.midplanePotential(2.0) / (1e-99 / std::cosh(2.0)), 1.0, 1e-9);
}

TEST(PoissonBoltzmannTable, AgreesWithShootingTheOdeFromTheMidPlane) {
  // The "direct solve at phi0 = 2 and 7.92": integrate phi'' = sinh(phi) from
  // phi(0) = phi_m, phi'(0) = 0 and require phi(zeta) = phi0.
  for (double phi0 : {2.0, kPaperPhi0}) {
    const PoissonBoltzmannTable table(phi0);
    double worst = 0;
    for (double zeta : {0.005, 0.05, 0.3, 1.0, 2.5, 5.0}) {
      const double fromTable = shootingError(table.midplanePotential(zeta), zeta, phi0);
      const double fromSolve = shootingError(solveMidplanePotential(zeta, phi0), zeta, phi0);
      EXPECT_LT(std::abs(fromTable), 1e-10) << "phi0 " << phi0 << " zeta " << zeta;
      EXPECT_LT(std::abs(fromSolve), 1e-10) << "phi0 " << phi0 << " zeta " << zeta;
      worst = std::max({worst, std::abs(fromTable), std::abs(fromSolve)});
    }
    std::printf("phi0 %.2f: phi_m vs ODE shooting, max relative error %.2e\n", phi0, worst);
  }
}

TEST(PoissonBoltzmannTable, ContinuousAcrossSegmentsAndTableEnd) {
  for (double phi0 : {0.5, kPaperPhi0, 12.0, 40.0}) {
    const PoissonBoltzmannTable table(phi0);
    std::vector<double> joints = {table.zetaMax()};
    for (int j = -30; j <= 1; ++j) joints.push_back(std::ldexp(1.0, j));
    for (double joint : joints) {
      // Adjacent doubles on either side: the curves move by ~1e-15 relative between them.
      const double below = std::nextafter(joint, 0.0), above = std::nextafter(joint, 100.0);
      EXPECT_LT(relativeError(table.midplanePotential(below), table.midplanePotential(above)),
                1e-13)
          << phi0 << " " << joint;
      const auto tb = table.tails(below), ta = table.tails(above);
      for (int k = 0; k < PoissonBoltzmannTable::kTailOrders; ++k) {
        EXPECT_LT(relativeError(tb[k], ta[k]), 1e-13) << phi0 << " " << joint << " T" << k;
      }
    }
  }
}

TEST(PoissonBoltzmannTable, MonotoneOnADenseGrid) {
  // phi_m, c and every T_k decrease (SPEC 4: "interpolate monotonically"); rounding may
  // repeat a value where the curve is flat near zeta = 0.
  for (double phi0 : {0.5, kPaperPhi0, 12.0, 40.0}) {
    const PoissonBoltzmannTable table(phi0);
    std::vector<double> zetas;
    for (int i = 0; i <= 20000; ++i) zetas.push_back(1e-12 * std::pow(1e13, i / 20000.0));
    for (int i = 1; i <= 20000; ++i) zetas.push_back(10.0 + 20.0 * i / 20000.0);
    double previousPhi = table.midplanePotential(0.0);
    auto previousTails = table.tails(0.0);
    for (double zeta : zetas) {
      const auto tails = table.tails(zeta);
      const double phi = table.midplanePotential(zeta);
      ASSERT_LE(phi, previousPhi * (1 + 4e-16)) << zeta;
      for (int k = 0; k < PoissonBoltzmannTable::kTailOrders; ++k) {
        ASSERT_LE(tails[k], previousTails[k] * (1 + 4e-16)) << zeta << " T" << k;
        ASSERT_GT(tails[k], 0.0) << zeta << " T" << k;
      }
      previousPhi = phi;
      previousTails = tails;
    }
    // Lookup cost (printed, not asserted), in a shuffled order as a pair loop would see.
    std::shuffle(zetas.begin(), zetas.end(), std::mt19937_64(3));
    double checksum = 0;
    const auto start = std::chrono::steady_clock::now();
    for (double zeta : zetas) checksum += table.tails(zeta)[1];
    const double ns =
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() /
        static_cast<double>(zetas.size());
    std::printf("phi0 %5.2f: tails() %.1f ns per call (checksum %.3g)\n", phi0, ns, checksum);
  }
}

// ---------------------------------------------------------------------------------------
// The tails T_k.

TEST(PoissonBoltzmannTable, TailsMatchBruteForceQuadratureOfTheDefinition) {
  // T_k(z) = integral_z^inf (u - z)^(k-1) / (k-1)! c(u) du with c from the direct solve,
  // on panels a quarter of c's local scale, 12-point Gauss-Legendre, up to u = 40
  // (c(40) ~ e^-80 is negligible for z <= 24).
  const Rule rule = gaussLegendre(12);
  for (double phi0 : {0.5, 2.0, kPaperPhi0, 12.0}) {
    const PoissonBoltzmannTable table(phi0);
    const double star = zetaStar(phi0);
    std::vector<double> tests = {0.0, 0.5 * star, star, 3 * star, 0.01, 0.1,  0.5, 1.0,
                                 2.0, 3.3,        7.0,  12.0,     19.9, 20.0, 24.0};
    std::vector<double> edges = tests;
    for (double z = 0; z < 40;) edges.push_back(z += 0.25 * std::min(1.0, z + star));
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<double> nodes, weights, values;
    for (size_t p = 0; p + 1 < edges.size(); ++p) {
      const double center = 0.5 * (edges[p] + edges[p + 1]), half = 0.5 * (edges[p + 1] - edges[p]);
      for (size_t i = 0; i < rule.x.size(); ++i) {
        nodes.push_back(center + half * rule.x[i]);
        weights.push_back(half * rule.w[i]);
        values.push_back(coshMinusOne(solveMidplanePotential(nodes.back(), phi0)));
      }
    }
    double worst = 0;
    for (double z : tests) {
      std::array<double, 4> reference{coshMinusOne(solveMidplanePotential(z, phi0)), 0, 0, 0};
      for (size_t i = 0; i < nodes.size(); ++i) {
        if (nodes[i] < z) continue;
        const double d = nodes[i] - z;
        reference[1] += weights[i] * values[i];
        reference[2] += weights[i] * values[i] * d;
        reference[3] += weights[i] * values[i] * d * d / 2;
      }
      const auto tails = table.tails(z);
      for (int k = 0; k < 4; ++k) {
        EXPECT_LT(relativeError(tails[k], reference[k]), 1e-8)
            << "phi0 " << phi0 << " z " << z << " T" << k;
        worst = std::max(worst, relativeError(tails[k], reference[k]));
      }
    }
    std::printf("phi0 %5.2f: T_k vs brute-force quadrature, max relative error %.2e\n", phi0,
                worst);
  }
}

TEST(PoissonBoltzmannTable, TailsGiveTheWeightedIntegralOfAQuadratic) {
  // integral_a^b w c du = sum_k [w^(k)(a) T_{k+1}(a) - w^(k)(b) T_{k+1}(b)], exact for a
  // quadratic w with T_1..T_3 (a cubic would need T_4), against composite Gauss-Legendre
  // of the table's own c: the tails and c are consistent.
  const Rule rule = gaussLegendre(20);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (double phi0 : {2.0, kPaperPhi0, 12.0}) {
    const PoissonBoltzmannTable table(phi0);
    double worst = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const double a = std::exp(std::log(1e-4) + std::log(25.0 / 1e-4) * uniform(rng));
      const double b = a + std::exp(std::log(0.05) + std::log(60.0) * uniform(rng));
      // w(u) = q0 + q1 (u - a) + q2 (u - a)^2 with q_j in [-1, 1].
      const std::array<double, 3> q = {2 * uniform(rng) - 1, 2 * uniform(rng) - 1,
                                       2 * uniform(rng) - 1};
      auto w = [&](double u) { return q[0] + (u - a) * (q[1] + (u - a) * q[2]); };
      const double x = b - a;
      const std::array<double, 3> wa = {q[0], q[1], 2 * q[2]};
      const std::array<double, 3> wb = {w(b), q[1] + 2 * x * q[2], 2 * q[2]};
      const auto ta = table.tails(a), tb = table.tails(b);
      double closed = 0;
      for (int k = 0; k < 3; ++k) closed += wa[k] * ta[k + 1] - wb[k] * tb[k + 1];
      // Panels no wider than a quarter of c's local scale at a.
      const int panels =
          static_cast<int>(std::ceil(x / (0.25 * std::min(1.0, a + zetaStar(phi0)))));
      const double direct =
          composite([&](double u) { return w(u) * table.excessPressure(u); }, a, b, rule, panels);
      const double scale = composite(
          [&](double u) { return std::abs(w(u)) * table.excessPressure(u); }, a, b, rule, panels);
      EXPECT_LT(std::abs(closed - direct), 1e-9 * scale)
          << "phi0 " << phi0 << " [" << a << ", " << b << "]";
      worst = std::max(worst, std::abs(closed - direct) / scale);
    }
    std::printf("phi0 %5.2f: weighted-integral identity, max error / integral of |w| c: %.2e\n",
                phi0, worst);
  }
}

TEST(PoissonBoltzmannTable, SmoothScaleKeepsEightPointGaussLegendreAccurate) {
  // The documented claim: on [zeta, zeta + smoothScale(zeta)], 8-point Gauss-Legendre of
  // w c for a cubic w is accurate to 1e-10 relative to the integral of |w| c. Checked with
  // the exact c (direct solve), against 20-point Gauss-Legendre on 4 sub-panels.
  const Rule rule8 = gaussLegendre(8), rule20 = gaussLegendre(20);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (double phi0 : {0.5, 2.0, kPaperPhi0, 12.0, 40.0}) {
    const PoissonBoltzmannTable table(phi0);
    const double star = zetaStar(phi0);
    double worst = 0, worstTable = 0;
    std::vector<double> starts = {0.0};
    for (double r = 1e-3; r < 3e4; r *= 3) starts.push_back(r * star);
    for (double z : {0.3, 1.0, 2.0, 4.0, 9.0, 19.8, 25.0}) starts.push_back(z);
    for (double zeta : starts) {
      if (zeta > 30) continue;
      const double length = table.smoothScale(zeta);
      const std::array<double, 4> q = {uniform(rng), uniform(rng), uniform(rng), uniform(rng)};
      auto w = [&](double u) {
        const double x = (u - zeta) / length;
        return q[0] + x * (q[1] + x * (q[2] + x * q[3]));
      };
      auto exact = [&](double u) { return coshMinusOne(solveMidplanePotential(u, phi0)); };
      const double gauss8 =
          composite([&](double u) { return w(u) * exact(u); }, zeta, zeta + length, rule8, 1);
      const double reference =
          composite([&](double u) { return w(u) * exact(u); }, zeta, zeta + length, rule20, 4);
      const double scale = composite([&](double u) { return std::abs(w(u)) * exact(u); }, zeta,
                                     zeta + length, rule20, 4);
      const double tableGauss8 = composite([&](double u) { return w(u) * table.excessPressure(u); },
                                           zeta, zeta + length, rule8, 1);
      EXPECT_LT(std::abs(gauss8 - reference), 1e-10 * scale) << "phi0 " << phi0 << " zeta " << zeta;
      worst = std::max(worst, std::abs(gauss8 - reference) / scale);
      worstTable = std::max(worstTable, std::abs(tableGauss8 - reference) / scale);
    }
    std::printf(
        "phi0 %5.2f: GL8 over smoothScale, max relative error %.2e (with the table's c %.2e)\n",
        phi0, worst, worstTable);
  }
}

TEST(PoissonBoltzmannTable, RejectsPhi0OutsideItsRangeAndZeroIsTrivial) {
  for (double phi0 : {-1.0, 40.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      const PoissonBoltzmannTable table(phi0);
      ADD_FAILURE() << "accepted phi0 = " << phi0;
    } catch (const std::invalid_argument& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("phi0"), std::string::npos) << message;
      std::ostringstream value;
      value << phi0;
      EXPECT_NE(message.find(value.str()), std::string::npos) << message;
    }
  }
  const PoissonBoltzmannTable none(0.0);
  for (double zeta : {0.0, 0.3, 5.0, 50.0}) {
    EXPECT_EQ(none.midplanePotential(zeta), 0.0);
    EXPECT_EQ(none.excessPressure(zeta), 0.0);
    for (double t : none.tails(zeta)) EXPECT_EQ(t, 0.0);
  }
  const PoissonBoltzmannTable top(40.0);
  EXPECT_EQ(top.midplanePotential(0.0), 40.0);
}

}  // namespace
}  // namespace claydem::physics
