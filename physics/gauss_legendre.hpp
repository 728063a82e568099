// n-point Gauss-Legendre rules on [-1, 1], for quadratures whose order is chosen at run time
// (the Poisson-Boltzmann table, and the tests' reference quadratures). Nodes are the roots
// of P_n, found by Newton's method from the asymptotic guesses cos(pi (i + 3/4) / (n + 1/2));
// weights 2 / ((1 - x^2) P_n'(x)^2). Exact for polynomials of degree 2n - 1.
// (The fixed 2-, 4- and 8-point rules of the hot path are tables in physics/ladder_integral.hpp.)
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

namespace claydem::physics {

struct GaussLegendreRule {
  std::vector<double> nodes;    // ascending, on [-1, 1]
  std::vector<double> weights;  // sum to 2
};

inline GaussLegendreRule gaussLegendreRule(int n) {
  GaussLegendreRule rule{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / derivative;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    // The guesses run from +1 down; store ascending.
    rule.nodes[n - 1 - i] = x;
    rule.weights[n - 1 - i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}

}  // namespace claydem::physics
