// Van der Waals attraction of a volume element by an infinite slab (paper Eq. 6-8; SPEC 5).
//
// A molecule pair attracts with energy -B / r^6 and A = pi^2 B rho1 rho2 (Hamaker). A point
// at distance h above an infinite slab of thickness t2 feels, per unit volume of its own
// body, a force toward the slab of magnitude
//   f(h) = (A / 2 pi) [h^-4 - (h + t2)^-4]                         (Eq. 8 times rho1)
// This is the ladder (physics/ladder_integral.hpp) of f with its repeated tail integrals
//   T_1 = (A/2pi) [h^-3 - (h+t2)^-3] / 3,   T_2 = (A/2pi) [h^-2 - (h+t2)^-2] / 6,
//   T_3 = (A/2pi) [h^-1 - (h+t2)^-1] / 6,   T_4 = (A/2pi) ln(1 + t2/h) / 6,
// each written so that no difference of nearly equal terms is formed.
// Units: A [zJ], h and t2 [nm], f [pN/nm^3].
#pragma once

#include <array>
#include <cmath>
#include <numbers>

namespace claydem::physics {

class VanDerWaalsSlabLadder {
 public:
  static constexpr int kMaxLevel = 4;
  // The levels are exact rational expressions (a few ulps), so the closed form stays
  // accurate (~1e-16 r^-3 < 1e-12) down to r = |p a| / h = 0.05.
  static constexpr double kClosedFormAbove = 0.05;

  VanDerWaalsSlabLadder(double hamaker, double slabThickness)
      : scale_(hamaker / (2.0 * std::numbers::pi)), t_(slabThickness) {}

  double slabThickness() const { return t_; }

  double value(int level, double h) const {
    const double t = t_;
    const double g = h + t;
    switch (level) {
      case 0: {  // h^-4 - g^-4 = t (h + g)(h^2 + g^2) / (h g)^4
        const double hg = h * g;
        return scale_ * t * (h + g) * (h * h + g * g) / (hg * hg * hg * hg);
      }
      case 1: {  // (h^-3 - g^-3) / 3 = t (h^2 + h g + g^2) / (3 (h g)^3)
        const double hg = h * g;
        return scale_ * t * (h * h + h * g + g * g) / (3.0 * hg * hg * hg);
      }
      case 2: {  // (h^-2 - g^-2) / 6 = t (h + g) / (6 (h g)^2)
        const double hg = h * g;
        return scale_ * t * (h + g) / (6.0 * hg * hg);
      }
      case 3:  // (h^-1 - g^-1) / 6 = t / (6 h g)
        return scale_ * t / (6.0 * h * g);
      case 4:
        return scale_ * std::log1p(t / h) / 6.0;
      default:
        return 0.0;
    }
  }

  // {T_1, T_2}(h), sharing the products (the mid-plane kernel needs both at every node).
  std::array<double, 2> levels12(double h) const {
    const double g = h + t_;
    const double inv = 1.0 / (h * g);
    const double st = scale_ * t_;
    return {st * (h * h + h * g + g * g) * inv * inv * inv / 3.0, st * (h + g) * inv * inv / 6.0};
  }

  // All levels at once, sharing the products.
  std::array<double, kMaxLevel + 1> levels(double h) const {
    const double t = t_;
    const double g = h + t;
    const double hg = h * g;
    const double inv = 1.0 / hg;
    const double st = scale_ * t;
    const double l3 = st * inv / 6.0;
    const double l2 = st * (h + g) * inv * inv / 6.0;
    const double l1 = st * (h * h + h * g + g * g) * inv * inv * inv / 3.0;
    const double l0 = st * (h + g) * (h * h + g * g) * inv * inv * inv * inv;
    return {l0, l1, l2, l3, scale_ * std::log1p(t / h) / 6.0};
  }

  // f ~ h^-4 near the slab: over an increment equal to h itself, the integrand's nearest
  // singularity (h = 0) is a full interval length away and GL8 is accurate to ~1e-12.
  double smoothLength(double h) const { return h; }

 private:
  double scale_;  // A / (2 pi) [zJ]
  double t_;      // t2 [nm]
};

}  // namespace claydem::physics
