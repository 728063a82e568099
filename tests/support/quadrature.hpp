// Brute-force reference quadrature for the tests: adaptive Gauss-Kronrod (7-15) on an
// interval, independent of the kernels' closed forms and Gauss-Legendre fallbacks.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace claydem::testing {

namespace detail {
inline constexpr std::array<double, 8> kKronrodNodes = {
    0.991455371120812639, 0.949107912342758525, 0.864864423359769073, 0.741531185599394440,
    0.586087235467691130, 0.405845151377397167, 0.207784955007898468, 0.000000000000000000};
inline constexpr std::array<double, 8> kKronrodWeights = {
    0.022935322010529225, 0.063092092629978553, 0.104790010322250184, 0.140653259715525919,
    0.169004726639267903, 0.190350578064785410, 0.204432940075298892, 0.209482141084727828};
inline constexpr std::array<double, 4> kGaussWeights = {  // at Kronrod nodes 1, 3, 5, 7
    0.129484966168869693, 0.279705391489276668, 0.381830050505118945, 0.417959183673469388};

template <class F>
double kronrod(const F& f, double a, double b, double& error) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  double k = fc * kKronrodWeights[7];
  double g = fc * kGaussWeights[3];
  for (int i = 0; i < 7; ++i) {
    const double fl = f(c - h * kKronrodNodes[i]);
    const double fr = f(c + h * kKronrodNodes[i]);
    k += kKronrodWeights[i] * (fl + fr);
    if (i % 2 == 1) g += kGaussWeights[i / 2] * (fl + fr);
  }
  error = std::abs((k - g) * h);
  return k * h;
}

template <class F>
double adaptive(const F& f, double a, double b, double tolerance, int depth) {
  double error = 0;
  const double whole = kronrod(f, a, b, error);
  if (error <= tolerance || depth <= 0) return whole;
  const double m = 0.5 * (a + b);
  return adaptive(f, a, m, 0.5 * tolerance, depth - 1) +
         adaptive(f, m, b, 0.5 * tolerance, depth - 1);
}
}  // namespace detail

// Integral of f over [a, b] to an absolute tolerance (split adaptively, depth <= 40).
template <class F>
double integrate(const F& f, double a, double b, double absoluteTolerance) {
  if (b <= a) return 0.0;
  return detail::adaptive(f, a, b, absoluteTolerance, 40);
}

// Integral of f over [a, b] to a relative tolerance of the integral's magnitude, estimated
// first on `panels` equal panels (give enough panels to resolve the integrand's peaks).
template <class F>
double integrateRelative(const F& f, double a, double b, double relativeTolerance,
                         int panels = 64) {
  if (b <= a) return 0.0;
  double estimate = 0, error = 0;
  const double w = (b - a) / panels;
  for (int i = 0; i < panels; ++i)
    estimate += std::abs(detail::kronrod(f, a + i * w, a + (i + 1) * w, error));
  const double tolerance = std::max(relativeTolerance * estimate, 1e-300);
  double sum = 0;
  for (int i = 0; i < panels; ++i) {
    sum += detail::adaptive(f, a + i * w, a + (i + 1) * w, tolerance / panels, 40);
  }
  return sum;
}

}  // namespace claydem::testing
