// The property that fuzz_pair_kernels checks for one input, shared with the regression test
// (tests/unit/physics/fuzz_regression_kernels_test.cpp).
//
// The bytes are decoded (docs/hardening.md gives the layout) into two platelets (a convex
// polygon from an ellipse with jittered vertex angles, or raw vertex coordinates that the
// geometry layer must validate), their thicknesses, poses (a random pair, exactly parallel,
// exactly perpendicular, a chosen angle, placed at a chosen net distance from deep overlap to
// beyond the cut-off, or at the same centroid), a medium and the interaction options the
// loader would accept. Every read past the end gives zero bytes, so every input decodes.
//
// Checked, for each input:
//  - construction refuses bad polygons, thicknesses and media cleanly (Result failure or
//    std::invalid_argument), and what it accepts has finite, positive mass properties;
//  - a valid distance is finite, its normal is unit, pointOn1 - pointOn2 = d n, and the
//    separating-axis test (an independent exact lower bound, the exact depth when
//    overlapping) does not exceed it;
//  - evaluatePairStatic and two evaluatePairStep calls (touch, then a small relative motion
//    with the history) give finite outputs, F1 + F2 = 0, and the moment balance
//    T1 + T2 + x1 x F1 + x2 x F2 = 0 to round-off relative to the force scale and lever arms.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/bullet_hull.hpp"
#include "geometry/prism_distance.hpp"
#include "physics/medium.hpp"
#include "physics/pair_interaction.hpp"
#include "physics/units.hpp"

namespace claydem::fuzz {

// Reads little-endian fields from the front of the input; past the end every byte is zero.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}

  std::uint8_t u8() { return pos_ < bytes_.size() ? static_cast<std::uint8_t>(bytes_[pos_++]) : 0; }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | (u8() << 8));
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  // Any double, NaN and infinities included (raw bit pattern).
  double raw() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(u8()) << (8 * i);
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  // Uniform in [lo, hi], both ends reachable exactly.
  double range(double lo, double hi) { return lo + (hi - lo) * (u16() / 65535.0); }
  // Log-uniform in [lo, hi] (lo > 0).
  double logRange(double lo, double hi) { return std::exp(range(std::log(lo), std::log(hi))); }
  // A positive value as the loader accepts it: mostly in [lo, hi], one time in eight anywhere
  // between 1e-12 and 1e12 times the typical value.
  double positive(double lo, double hi) {
    if (u8() % 8 == 0) return std::sqrt(lo * hi) * logRange(1e-12, 1e12);
    return logRange(lo, hi);
  }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

// Decodes a polygon [nm]: a jittered ellipse (modes 1-3: strictly convex unless round-off
// says otherwise), integer grid points (mode 4: often not convex, must be validated) or raw
// doubles (mode 0, mostly rejected).
inline std::vector<Vec2> decodePolygon(ByteReader& in) {
  const int mode = in.u8() % 5;
  const int n = 3 + in.u8() % 14;
  std::vector<Vec2> vertices;
  if (mode == 0) {
    for (int i = 0; i < n; ++i) {
      const double x = in.raw();
      vertices.emplace_back(x, in.raw());
    }
  } else if (mode == 4) {
    const double grid = in.logRange(1e-3, 100.0);  // [nm per step]
    for (int i = 0; i < n; ++i) {
      const double x = grid * in.i16();
      vertices.emplace_back(x, grid * in.i16());
    }
  } else {
    const double radius = in.logRange(1.0, 3000.0);  // [nm]
    const double stretch = in.logRange(0.01, 100.0);
    const double start = in.range(0, 2 * std::numbers::pi);
    for (int i = 0; i < n; ++i) {
      const double a = start + 2 * std::numbers::pi * (i + 0.9 * in.u8() / 255.0) / n;
      vertices.emplace_back(radius * stretch * std::cos(a), radius * std::sin(a));
    }
  }
  return vertices;
}

inline double decodeThickness(ByteReader& in) {
  return in.u8() % 8 == 0 ? in.raw() : in.logRange(0.1, 500.0);  // [nm]
}

inline Quat decodeQuat(ByteReader& in) {
  const double w = in.i16(), x = in.i16(), y = in.i16(), z = in.i16();
  const Quat q(w, x, y, z);
  return q.norm() > 0 ? q.normalized() : Quat::Identity();
}

// Rotation by `angle` about a unit axis in the body x-y plane at azimuth `azimuth`.
inline Quat inPlaneTilt(double angle, double azimuth) {
  return Quat(Eigen::AngleAxisd(angle, Vec3(std::cos(azimuth), std::sin(azimuth), 0.0)));
}

inline physics::MediumParams decodeMedium(ByteReader& in) {
  physics::MediumParams m;
  m.temperature = in.range(250.0, 400.0);  // [K]
  m.ionDensity = units::ionDensityFromMolPerLitre(in.logRange(1e-5, 3.0));
  m.valence = 1 + in.u8() % 3;
  m.relativePermittivity = in.range(2.0, 100.0);
  m.surfacePotential = in.range(0.0, 0.45);  // [V]; phi0 > 40 must be refused by Medium
  m.hamaker = in.logRange(0.1, 1000.0);      // [zJ]
  m.debyeConvention =
      in.u8() % 2 ? physics::DebyeConvention::PaperEq3 : physics::DebyeConvention::Si;
  // One time in sixteen a raw value in one field: Medium must refuse or stay finite.
  const int corrupt = in.u8();
  if (corrupt % 16 == 0) {
    double* fields[] = {&m.temperature,          &m.ionDensity,       &m.valence,
                        &m.relativePermittivity, &m.surfacePotential, &m.hamaker};
    *fields[(corrupt / 16) % 6] = in.raw();
  }
  return m;
}

// The options as readInteraction accepts them (positive, angles in [0, 90 deg]).
inline physics::InteractionParams decodeInteraction(ByteReader& in) {
  constexpr double kDeg = std::numbers::pi / 180;
  physics::InteractionParams p;
  p.integration = in.u8() % 2 ? physics::Integration::Bands : physics::Integration::Exact;
  const std::uint16_t bands = in.u16();
  p.bands = 1 + (bands % 16 == 0 ? bands % 4096 : bands % 64);
  p.cutoff = in.positive(1.0, 30.0);
  // d_m > 0: the loader still accepts mechanical_gap: 0, for which evaluatePairStep's
  // stiffness is NaN in overlap (docs/hardening.md, finding 2; the disabled regression test
  // FuzzRegressionKernels.DISABLED_ZeroMechanicalGapGivesFiniteStiffnessOrIsRefused).
  p.mechanicalGap = in.positive(0.05, 3.0);
  p.vdwSwitchAngle = in.range(0, 90) * kDeg;
  if (in.u8() % 4 == 0) p.skipDoubleLayerAbove = in.range(0, 90) * kDeg;
  if (in.u8() % 4 == 0) {
    const double a = in.range(0, 90) * kDeg, b = in.range(0, 90) * kDeg;
    p.skipVdwFrom = std::min(a, b);
    p.skipVdwTo = std::max(a, b);
  }
  p.parallelTolerance = in.range(0, 5) * kDeg;
  p.contactModulus = in.positive(0.1, 1000.0);                         // [MPa]
  p.normalStiffness = in.u8() % 4 == 0 ? in.positive(1.0, 1e6) : 0.0;  // [pN/nm]
  p.stiffnessRatio = in.positive(0.5, 5.0);
  p.friction = in.u8() % 8 == 0 ? 0.0 : in.positive(0.05, 2.0);
  p.rollingFriction = in.u8() % 8 == 0 ? 0.0 : in.positive(0.01, 1.0);
  // One byte for the contact radius and, since 2026-12-17, the contact point (so that the
  // saved inputs still decode to the same platelets and placement).
  const std::uint8_t contact = in.u8();
  p.contactRadius = static_cast<physics::ContactRadius>(contact % 3);
  p.contactPoint =
      (contact / 3) % 2 ? physics::ContactPoint::ClosestPoints : physics::ContactPoint::Region;
  return p;
}

// Collects the first violated invariant.
class Violations {
 public:
  void require(bool ok, const std::string& what) {
    if (!ok && first_.empty()) first_ = what;
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

inline bool finite(const physics::Wrench& w) {
  return w.force.allFinite() && w.moment.allFinite() && w.reference.allFinite();
}

// Finite outputs and the balance of linear and angular momentum of one evaluation.
inline void checkForces(const physics::PairForces& f, const Pose& pose1, const Pose& pose2,
                        double leverScale, const char* which, Violations& v) {
  const std::string tag = std::string(which) + ": ";
  const bool allFinite = std::isfinite(f.theta) && std::isfinite(f.netDistance) &&
                         finite(f.doubleLayer) && finite(f.vanDerWaals) && finite(f.mechanical) &&
                         f.force1.allFinite() && f.torque1.allFinite() && f.force2.allFinite() &&
                         f.torque2.allFinite();
  if (!allFinite) {
    std::ostringstream out;
    out.precision(17);
    out << tag << "non-finite output: theta " << f.theta << ", d_n " << f.netDistance << ", cuboid "
        << f.vdwCuboid << ", F_dl " << f.doubleLayer.force.transpose() << ", F_vdw "
        << f.vanDerWaals.force.transpose() << " (M " << f.vanDerWaals.moment.transpose()
        << "), F_mech " << f.mechanical.force.transpose() << ", F1 " << f.force1.transpose();
    v.require(false, out.str());
  }
  if (!allFinite) return;
  v.require(f.theta >= 0 && f.theta <= std::numbers::pi / 2 + 1e-12,
            tag + "theta outside [0, 90 deg]: " + std::to_string(f.theta));
  const double scale = f.force1.norm() + f.force2.norm();
  std::ostringstream out;
  out.precision(17);
  const double linear = (f.force1 + f.force2).norm();
  out << tag << "F1 + F2 = " << linear << " for |F1| + |F2| = " << scale;
  v.require(linear <= 1e-12 * scale, out.str());
  const Vec3 angular =
      f.torque1 + f.torque2 + pose1.position.cross(f.force1) + pose2.position.cross(f.force2);
  // The moments' round-off scales with each part's force times the distance of its point of
  // application from the origin, which a huge fuzzed d_m puts far outside the platelets (the
  // contact region of prisms inflated by d_m / 2 = 1.6e11 nm had its centroid 2e9 nm away:
  // fuzz finding 6), and with the parts, which can nearly cancel in the total.
  double lever = 1 + pose1.position.norm() + pose2.position.norm() + leverScale;
  // Each part's couple enters both bodies' torques, M + (r - c1) x F and -(M + (r - c2) x F),
  // whose sum keeps the rounding of M: a fuzzed rolling friction gave a rolling couple of
  // 1.1e12 pN nm beside a contact force of 0.95 pN, balanced to 4e-5 pN nm (fuzz finding 7).
  double parts = 0, couples = 0;
  for (const physics::Wrench* w : {&f.doubleLayer, &f.vanDerWaals, &f.mechanical}) {
    parts += 2 * w->force.norm();
    couples += w->moment.norm();
    if (w->force.norm() > 0) lever = std::max(lever, 1 + w->reference.norm() + leverScale);
  }
  const double momentScale = std::max(scale, parts);
  std::ostringstream moment;
  moment.precision(17);
  moment << tag << "moment balance off by " << angular.norm() << " for force scale " << scale
         << " (parts " << parts << ") and lever " << lever;
  v.require(angular.norm() <= 1e-9 * momentScale * lever + 1e-12 * couples, moment.str());
}

inline std::string stiffnessMessage(const char* which, double stiffness, double distance,
                                    const physics::InteractionParams& params) {
  std::ostringstream out;
  out.precision(17);
  out << "evaluatePairStep (" << which << "): stiffness " << stiffness << " not finite and >= 0"
      << " (d_n = " << distance << " nm, d_m = " << params.mechanicalGap
      << " nm, cut-off = " << params.cutoff << " nm)";
  return out.str();
}

// What one input reached, for the regression test's check that the seeds decode as intended.
struct KernelReach {
  bool evaluated = false;         // both prisms, the distance and the medium were accepted
  bool overlap = false;           // d_n < 0
  bool contact = false;           // the mechanical contact acted (first step)
  bool cuboid = false;            // the large-angle van der Waals scheme was used
  double theta = 0;               // [rad]
  double distance = 0;            // d_n [nm]
  bool separatingAxis = false;    // the distance came from the separating-axis fallback
  bool pointsConsistent = false;  // pointOn1 - pointOn2 = d n (to 1e-8 nm + round-off)
};

// Checks one input (see the file comment). Returns an empty string if every property holds
// or the input was refused cleanly, else the first violation.
inline std::string checkPairKernels(std::string_view bytes, KernelReach* reach = nullptr) {
  ByteReader in(bytes);
  Violations v;

  // Platelets: validation must refuse bad ones cleanly.
  const std::vector<Vec2> vertices1 = decodePolygon(in);
  const std::vector<Vec2> vertices2 = decodePolygon(in);
  const double thickness1 = decodeThickness(in), thickness2 = decodeThickness(in);
  const Result<geometry::ConvexPolygon> polygon1 = geometry::ConvexPolygon::create(vertices1);
  const Result<geometry::ConvexPolygon> polygon2 = geometry::ConvexPolygon::create(vertices2);
  if (!polygon1 || !polygon2) return {};
  const Result<geometry::Prism> made1 = geometry::Prism::create(polygon1.value(), thickness1);
  const Result<geometry::Prism> made2 = geometry::Prism::create(polygon2.value(), thickness2);
  if (!made1 || !made2) return {};
  const geometry::Prism& p1 = made1.value();
  const geometry::Prism& p2 = made2.value();
  // Finite but absurd sizes that construction accepts (a subnormal thickness, whose volume
  // underflows to 0; a raw thickness of 1e-294 nm that makes the double-layer force NaN) are
  // docs/hardening.md's finding 3: the rest is checked inside a generous physical envelope.
  auto within = [](double x, double lo, double hi) { return x >= lo && x <= hi; };
  for (const geometry::Prism* p : {&p1, &p2}) {
    if (!within(p->thickness(), 1e-3, 1e4) || !within(p->polygon().area(), 1e-6, 1e14) ||
        !within(p->boundingRadius(), 1e-3, 1e7)) {
      return {};
    }
  }
  for (const geometry::Prism* p : {&p1, &p2}) {
    const geometry::MassProperties& m = p->massProperties();
    v.require(std::isfinite(m.volume) && m.volume > 0 && m.inertia.allFinite() &&
                  std::isfinite(p->boundingRadius()) && std::isfinite(p->equalVolumeSphereRadius()),
              "accepted prism has non-finite or non-positive mass properties");
  }
  if (!v.first().empty()) return v.first();

  // Poses. Platelet 2 anywhere; platelet 1's orientation relative to it, then its position.
  constexpr double kDeg = std::numbers::pi / 180;
  Pose pose1, pose2;
  pose2.orientation = decodeQuat(in);
  pose2.position = Vec3(in.i16(), in.i16(), in.i16()) * in.logRange(1e-3, 10.0);
  const double spin = in.range(0, 2 * std::numbers::pi),
               azimuth = in.range(0, 2 * std::numbers::pi);
  const Quat spun = pose2.orientation * Quat(Eigen::AngleAxisd(spin, Vec3::UnitZ()));
  switch (in.u8() % 6) {
    case 0:
      pose1.orientation = decodeQuat(in);
      break;
    case 1:
      pose1.orientation = pose2.orientation;
      break;  // theta = 0 exactly
    case 2:
      pose1.orientation = spun;
      break;  // theta = 0, spun
    case 3:
      pose1.orientation = spun * inPlaneTilt(90 * kDeg, azimuth);
      break;  // 90 deg
    case 4:
      pose1.orientation = spun * inPlaneTilt(180 * kDeg, azimuth);
      break;  // flipped
    default:
      pose1.orientation = spun * inPlaneTilt(in.range(0, 90) * kDeg, azimuth);
      break;
  }
  pose1.orientation.normalize();

  physics::MediumParams mp = decodeMedium(in);
  const physics::InteractionParams params = decodeInteraction(in);

  const geometry::ConvexHull h1(p1), h2(p2);
  const int placement = in.u8() % 4;
  const Vec3 direction = Vec3(in.i16(), in.i16(), in.i16());
  const Vec3 unit = direction.norm() > 0 ? direction.normalized() : Vec3::UnitX();
  if (placement == 0) {
    pose1.position = pose2.position;  // same centroid: the deepest overlap
  } else if (placement == 1) {
    pose1.position = pose2.position + Vec3(in.i16(), in.i16(), in.i16()) * in.logRange(1e-3, 1.0);
  } else {
    // Bisection along `unit` for a target net distance: a chosen value or one of the
    // thresholds of the laws (contact at d_m, the cut-off, touching).
    double target = 0;
    switch (in.u8() % 5) {
      case 0:
        target = 0;
        break;
      case 1:
        target = params.mechanicalGap;
        break;
      case 2:
        target = params.cutoff;
        break;
      case 3:
        target = in.range(-40.0, 0.0);
        break;
      default:
        target = in.range(0.0, std::min(params.cutoff, 1e3) + 5);
        break;
    }
    double lo = 0, hi = p1.boundingRadius() + p2.boundingRadius() + std::abs(target) + 1;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      pose1.position = pose2.position + mid * unit;
      const geometry::ClosestPoints cp = geometry::prismClosestPoints(h1, pose1, h2, pose2);
      (cp.valid && cp.distance > target ? hi : lo) = mid;
    }
    pose1.position = pose2.position + hi * unit;
  }

  const geometry::ClosestPoints cp = geometry::prismClosestPoints(h1, pose1, h2, pose2);
  if (std::getenv("CLAYDEM_FUZZ_VERBOSE")) {  // the decoded case, for a bug report
    std::fprintf(
        stderr,
        "polygon 1: %d vertices, area %.17g nm^2, t %.17g nm; polygon 2: %d vertices, "
        "area %.17g nm^2, t %.17g nm\n"
        "pose 1: x (%.17g %.17g %.17g) q (%.17g %.17g %.17g %.17g)\n"
        "pose 2: x (%.17g %.17g %.17g) q (%.17g %.17g %.17g %.17g)\n"
        "medium: T %.17g K, n %.17g /nm^3, v %.17g, eps %.17g, psi0 %.17g V, A %.17g zJ, "
        "convention %d\n"
        "interaction: %s, bands %d, cutoff %.17g, d_m %.17g, switch %.17g, skip_dl %.17g, "
        "skip_vdw [%.17g %.17g], parallel %.17g, E %.17g, K_n %.17g, xi %.17g, mu %.17g, "
        "mu_r %.17g, radius %d, point %s\n"
        "distance %.17g, valid %d, normal (%.17g %.17g %.17g)\n",
        p1.edgeCount(), p1.polygon().area(), p1.thickness(), p2.edgeCount(), p2.polygon().area(),
        p2.thickness(), pose1.position.x(), pose1.position.y(), pose1.position.z(),
        pose1.orientation.w(), pose1.orientation.x(), pose1.orientation.y(), pose1.orientation.z(),
        pose2.position.x(), pose2.position.y(), pose2.position.z(), pose2.orientation.w(),
        pose2.orientation.x(), pose2.orientation.y(), pose2.orientation.z(), mp.temperature,
        mp.ionDensity, mp.valence, mp.relativePermittivity, mp.surfacePotential, mp.hamaker,
        static_cast<int>(mp.debyeConvention), physics::toString(params.integration), params.bands,
        params.cutoff, params.mechanicalGap, params.vdwSwitchAngle, params.skipDoubleLayerAbove,
        params.skipVdwFrom, params.skipVdwTo, params.parallelTolerance, params.contactModulus,
        params.normalStiffness, params.stiffnessRatio, params.friction, params.rollingFriction,
        static_cast<int>(params.contactRadius), physics::toString(params.contactPoint), cp.distance,
        cp.valid, cp.normal.x(), cp.normal.y(), cp.normal.z());
  }
  if (!cp.valid) return {};  // reported as a failure, never silently wrong (bullet_hull.hpp)
  const double extent =
      pose1.position.norm() + pose2.position.norm() + p1.boundingRadius() + p2.boundingRadius();
  {
    std::ostringstream out;
    out.precision(17);
    out << "closest points: d = " << cp.distance << ", |n| = " << cp.normal.norm()
        << ", |p1 - p2 - d n| = " << (cp.pointOn1 - cp.pointOn2 - cp.distance * cp.normal).norm();
    const bool finitePoints = std::isfinite(cp.distance) && cp.pointOn1.allFinite() &&
                              cp.pointOn2.allFinite() && cp.normal.allFinite();
    v.require(finitePoints, out.str());
    if (finitePoints) {
      v.require(std::abs(cp.normal.norm() - 1) <= 1e-9, out.str());
      const geometry::ClosestPoints sat = geometry::prismSeparatingAxis(p1, pose1, p2, pose2);
      // prismClosestPoints falls back to the separating-axis test when Bullet's EPA fails;
      // its points are support vertices along the axis, not closest points (see
      // docs/hardening.md, findings), so p1 - p2 = d n is checked for the other paths only.
      const bool fallback = sat.valid && sat.distance == cp.distance &&
                            sat.pointOn1 == cp.pointOn1 && sat.pointOn2 == cp.pointOn2;
      const bool consistent =
          (cp.pointOn1 - cp.pointOn2 - cp.distance * cp.normal).norm() <= 1e-8 + 1e-13 * extent;
      if (reach) {
        reach->separatingAxis = fallback;
        reach->pointsConsistent = consistent;
      }
      v.require(fallback || consistent, out.str());
      std::ostringstream cross;
      cross.precision(17);
      cross << "separating-axis bound " << sat.distance << " exceeds the distance " << cp.distance;
      v.require(!std::isfinite(sat.distance) || sat.distance <= cp.distance + 1e-6 + 1e-12 * extent,
                cross.str());
    }
  }
  if (!v.first().empty()) return v.first();

  // The medium: refused cleanly, or finite.
  std::optional<physics::Medium> medium;
  try {
    medium.emplace(mp);
  } catch (const std::invalid_argument&) {
    return {};
  }
  if (!v.first().empty()) return v.first();

  // The medium's envelope (finding 3: T = 1e174 K is accepted by Medium and the loader).
  if (!within(mp.temperature, 1, 1e4) || !within(mp.ionDensity, 1e-12, 1e3) ||
      !within(mp.valence, 1e-3, 10) || !within(mp.relativePermittivity, 1, 1e3) ||
      !within(mp.hamaker, 1e-6, 1e6)) {
    return {};
  }
  v.require(std::isfinite(medium->debyeKappa()) && medium->debyeKappa() > 0 &&
                std::isfinite(medium->pressureScale()),
            "accepted medium has a non-finite Debye parameter or pressure scale");
  if (!v.first().empty()) return v.first();

  const double lever = p1.boundingRadius() + p2.boundingRadius();
  const physics::PairForces f =
      physics::evaluatePairStatic({&p1, pose1}, {&p2, pose2}, cp, *medium, params);
  checkForces(f, pose1, pose2, lever, "evaluatePairStatic", v);
  if (reach) {
    reach->evaluated = true;
    reach->overlap = cp.distance < 0;
    reach->cuboid = f.vdwCuboid;
    reach->theta = f.theta;
    reach->distance = cp.distance;
  }

  // Two steps with history: the first touch, then a small relative motion.
  const physics::ContactParams contact = physics::pairContactParams(params, p1, p2);
  physics::ContactHistory history;
  physics::PairMotion motion;
  const physics::PairStepForces s1 = physics::evaluatePairStep(
      {&p1, pose1}, {&p2, pose2}, cp, *medium, params, contact, motion, history);
  checkForces(s1, pose1, pose2, lever, "evaluatePairStep (first)", v);
  v.require(std::isfinite(s1.stiffness) && s1.stiffness >= 0,
            stiffnessMessage("first", s1.stiffness, cp.distance, params));
  if (reach) reach->contact = s1.contact;
  motion.displacement1 = Vec3(in.i16(), in.i16(), in.i16()) * 1e-5;  // up to 0.33 nm
  motion.rotation1 = Vec3(in.i16(), in.i16(), in.i16()) * 1e-8;      // up to 3e-4 rad
  motion.displacement2 = Vec3(in.i16(), in.i16(), in.i16()) * 1e-5;
  motion.rotation2 = Vec3(in.i16(), in.i16(), in.i16()) * 1e-8;
  Pose moved1 = pose1, moved2 = pose2;
  moved1.position += motion.displacement1;
  moved2.position += motion.displacement2;
  const geometry::ClosestPoints cp2 = geometry::prismClosestPoints(h1, moved1, h2, moved2);
  if (cp2.valid) {
    const physics::PairStepForces s2 = physics::evaluatePairStep(
        {&p1, moved1}, {&p2, moved2}, cp2, *medium, params, contact, motion, history);
    checkForces(s2, moved1, moved2, lever, "evaluatePairStep (second)", v);
    v.require(std::isfinite(s2.stiffness) && s2.stiffness >= 0,
              stiffnessMessage("second", s2.stiffness, cp2.distance, params));
    v.require(history.shearForce.allFinite() && history.rollingMoment.allFinite() &&
                  history.normal.allFinite(),
              "contact history not finite");
  }
  return v.first();
}

}  // namespace claydem::fuzz
