// Integrals of a decaying kernel along a segment on which the separation is linear, with
// polynomial weights, accurate for every slope including zero.
//
// A "ladder" is a kernel g(h) together with its repeated tail integrals
//   T_0 = g,   T_k(h) = integral from h to infinity of T_{k-1}(s) ds,
// so that for h(u) = h0 + p u on u in [0, a] and w(u) = u^j, repeated integration by parts
// gives the exact result (the closed forms of SPEC 3-6)
//   int_0^a u^j T_m(h0 + p u) du
//     = j! T_{m+j+1}(h0) / p^(j+1) - sum_{k=0..j} j!/(j-k)! a^(j-k) T_{m+k+1}(h0 + p a) / p^(k+1).
// It is 0/0 as p -> 0 (parallel surfaces): when the separation changes by less than the
// kernel's smooth length over the segment, 8-point Gauss-Legendre quadrature of the
// integrand is used instead (relative error < 1e-12 there), so the result is accurate and
// continuous for every p, exactly 0 included.
//
// A Ladder type provides
//   static constexpr int kMaxLevel;              highest k for which T_k exists
//   double value(int level, double h) const;     T_level(h), h > 0
//   double smoothLength(double h) const;         a separation increment, starting at h, over
//                                                which GL8 integrates T_k times a cubic to 1e-12
#pragma once

#include <array>
#include <cmath>

namespace claydem::physics {

// 8-point Gauss-Legendre rule on [0, 1].
struct GaussLegendre8 {
  static constexpr int kSize = 8;
  static constexpr std::array<double, 8> kNodes = {
      0.019855071751231856, 0.10166676129318664, 0.2372337950418355, 0.40828267875217511,
      0.59171732124782489,  0.7627662049581645,  0.89833323870681336, 0.98014492824876814};
  static constexpr std::array<double, 8> kWeights = {
      0.050614268145188130, 0.11119051722668724, 0.15685332293894364, 0.18134189168918099,
      0.18134189168918099,  0.15685332293894364, 0.11119051722668724, 0.050614268145188130};
};

// True when the segment is short enough (in separation) for quadrature rather than the
// closed form: the change of separation |p a| is below the kernel's smooth length at the
// nearer end.
template <class Ladder>
bool useQuadrature(const Ladder& ladder, double h0, double p, double a) {
  const double h1 = h0 + p * a;
  return std::abs(p * a) <= ladder.smoothLength(std::min(h0, h1));
}

// moments[j] = int_0^a u^j T_level(h0 + p u) du for j = 0..J, with a >= 0 and
// level + J + 1 <= Ladder::kMaxLevel on the closed-form branch.
template <int J, class Ladder>
std::array<double, J + 1> segmentMoments(const Ladder& ladder, int level, double h0, double p,
                                         double a) {
  static_assert(J >= 0 && J <= 3, "weights up to cubic");
  std::array<double, J + 1> out{};
  if (a <= 0) return out;
  if (useQuadrature(ladder, h0, p, a)) {
    for (int i = 0; i < GaussLegendre8::kSize; ++i) {
      const double u = a * GaussLegendre8::kNodes[i];
      double term = a * GaussLegendre8::kWeights[i] * ladder.value(level, h0 + p * u);
      for (int j = 0; j <= J; ++j) {
        out[j] += term;
        term *= u;
      }
    }
    return out;
  }
  const double h1 = h0 + p * a;
  std::array<double, J + 2> start{}, end{};  // T_{level+k}(h0), T_{level+k}(h1), k = 1..J+1
  for (int k = 1; k <= J + 1; ++k) {
    start[k] = ladder.value(level + k, h0);
    end[k] = ladder.value(level + k, h1);
  }
  const double invP = 1.0 / p;
  for (int j = 0; j <= J; ++j) {
    // j! / (j - k)! a^(j - k) / p^(k + 1), built up from k = j downwards.
    double factorial = 1;
    for (int i = 2; i <= j; ++i) factorial *= i;
    double sum = 0;
    double coefficient = factorial * std::pow(invP, j + 1);  // k = j term: j! / p^(j+1)
    for (int k = j; k >= 0; --k) {
      sum += coefficient * end[k + 1];
      // next k - 1: multiply by a (one more power) and p, divide by (j - k + 1)
      coefficient *= a * p / (j - k + 1);
    }
    out[j] = factorial * std::pow(invP, j + 1) * start[j + 1] - sum;
  }
  return out;
}

}  // namespace claydem::physics
