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
// continuous for every p, exactly 0 included (fewer nodes where the separation barely
// changes, as between parallel facets).
//
// A Ladder type provides
//   static constexpr int kMaxLevel;              highest k for which T_k exists
//   double value(int level, double h) const;     T_level(h), h > 0
//   Levels levels(double h) const;               {T_0, ..., T_kMaxLevel}(h) in one evaluation
//   double smoothLength(double h) const;         a separation increment, starting at h, over
//                                                which GL8 integrates T_k times a cubic to 1e-12
//   static constexpr double kClosedFormAbove;    closed form for |p a| above this fraction of
//                                                the smooth length (<= 1), quadrature below
#pragma once

#include <array>
#include <cmath>

namespace claydem::physics {

// 8-point Gauss-Legendre rule on [0, 1].
struct GaussLegendre8 {
  static constexpr int kSize = 8;
  static constexpr std::array<double, 8> kNodes = {
      0.019855071751231856, 0.10166676129318664, 0.2372337950418355,  0.40828267875217511,
      0.59171732124782489,  0.7627662049581645,  0.89833323870681336, 0.98014492824876814};
  static constexpr std::array<double, 8> kWeights = {
      0.050614268145188130, 0.11119051722668724, 0.15685332293894364, 0.18134189168918099,
      0.18134189168918099,  0.15685332293894364, 0.11119051722668724, 0.050614268145188130};
};

// 2- and 4-point rules on [0, 1], for segments on which the kernel barely changes.
struct GaussLegendre2 {
  static constexpr int kSize = 2;
  static constexpr std::array<double, 2> kNodes = {0.21132486540518713, 0.78867513459481287};
  static constexpr std::array<double, 2> kWeights = {0.5, 0.5};
};
struct GaussLegendre4 {
  static constexpr int kSize = 4;
  static constexpr std::array<double, 4> kNodes = {0.069431844202973712, 0.33000947820757187,
                                                   0.66999052179242813, 0.93056815579702629};
  static constexpr std::array<double, 4> kWeights = {0.17392742256872693, 0.32607257743127307,
                                                     0.32607257743127307, 0.17392742256872693};
};

// Quadrature for a segment on which the separation changes by the fraction r <= 1 of the
// kernel's smooth length. For T ~ h^-m the nearest singularity lies 2/r beyond the
// segment's end in units of its half length (Bernstein ellipse rho = 1 + 2/r + ...), so an
// n-point rule errs by ~rho^(-2n): 2 points suffice for r <= 2e-3, 4 for r <= 0.1 and 8 up
// to r = 1 (errors below 1e-12). A kernel like exp(-2 zeta) over its smooth length obeys
// the same bounds. Calls visit(u, weight) for each node of the chosen rule on [0, a].
template <class Ladder, class Visit>
void visitQuadratureNodes(const Ladder& ladder, double h0, double p, double a, Visit&& visit) {
  const double h1 = h0 + p * a;
  const double r = std::abs(p * a) / ladder.smoothLength(std::min(h0, h1));
  auto run = [&](auto rule) {
    using Rule = decltype(rule);
    for (int i = 0; i < Rule::kSize; ++i) visit(a * Rule::kNodes[i], a * Rule::kWeights[i]);
  };
  if (r <= 2e-3) {
    run(GaussLegendre2{});
  } else if (r <= 0.1) {
    run(GaussLegendre4{});
  } else {
    run(GaussLegendre8{});
  }
}

// int_0^a u^j T_level(h0 + p u) du for j = 0..J by quadrature (visitQuadratureNodes).
template <int J, class Ladder>
std::array<double, J + 1> quadratureMoments(const Ladder& ladder, int level, double h0, double p,
                                            double a) {
  std::array<double, J + 1> out{};
  visitQuadratureNodes(ladder, h0, p, a, [&](double u, double weight) {
    double term = weight * ladder.value(level, h0 + p * u);
    for (int j = 0; j <= J; ++j) {
      out[j] += term;
      term *= u;
    }
  });
  return out;
}

// True when the segment is short enough (in separation) for quadrature rather than the
// closed form: the change of separation |p a| is below the kernel's smooth length at the
// nearer end.
// The closed form divides by p^(J+1): its terms exceed the result by about r^-(J+1),
// r = |p a| / smoothLength, so it is used only above the ladder's kClosedFormAbove (1 for a
// tabulated ladder, whose values carry interpolation errors near 1e-11; smaller for a ladder
// in exact closed form).
template <class Ladder>
bool useQuadrature(const Ladder& ladder, double h0, double p, double a) {
  const double h1 = h0 + p * a;
  return std::abs(p * a) <= Ladder::kClosedFormAbove * ladder.smoothLength(std::min(h0, h1));
}

template <class Ladder>
using LadderLevels = std::array<double, Ladder::kMaxLevel + 1>;

// moments[j] = int_0^a u^j T_level(h0 + p u) du for j = 0..J, with a >= 0 and
// level + J + 1 <= Ladder::kMaxLevel on the closed-form branch. atStart and atEnd are the
// ladder's levels at h0 and h0 + p a (callers integrating adjacent segments share them).
template <int J, class Ladder>
std::array<double, J + 1> segmentMoments(const Ladder& ladder, int level, double h0, double p,
                                         double a, const LadderLevels<Ladder>& atStart,
                                         const LadderLevels<Ladder>& atEnd) {
  static_assert(J >= 0 && J <= 3, "weights up to cubic");
  std::array<double, J + 1> out{};
  if (a <= 0) return out;
  if (useQuadrature(ladder, h0, p, a)) return quadratureMoments<J>(ladder, level, h0, p, a);
  const double invP = 1.0 / p;
  for (int j = 0; j <= J; ++j) {
    // j! / (j - k)! a^(j - k) / p^(k + 1), built up from k = j downwards.
    double factorial = 1;
    for (int i = 2; i <= j; ++i) factorial *= i;
    double invPower = invP;
    for (int i = 0; i < j; ++i) invPower *= invP;
    double sum = 0;
    double coefficient = factorial * invPower;  // k = j term: j! / p^(j+1)
    for (int k = j; k >= 0; --k) {
      sum += coefficient * atEnd[level + k + 1];
      // next k - 1: multiply by a (one more power) and p, divide by (j - k + 1)
      coefficient *= a * p / (j - k + 1);
    }
    out[j] = factorial * invPower * atStart[level + j + 1] - sum;
  }
  return out;
}

// The same, evaluating the ladder's levels at both ends itself.
template <int J, class Ladder>
std::array<double, J + 1> segmentMoments(const Ladder& ladder, int level, double h0, double p,
                                         double a) {
  if (a <= 0) return {};
  if (useQuadrature(ladder, h0, p, a)) return quadratureMoments<J>(ladder, level, h0, p, a);
  return segmentMoments<J>(ladder, level, h0, p, a, ladder.levels(h0), ladder.levels(h0 + p * a));
}

}  // namespace claydem::physics
