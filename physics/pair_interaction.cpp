#include "physics/pair_interaction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "geometry/bands.hpp"
#include "geometry/contact_region.hpp"
#include "geometry/pair_frame.hpp"
#include "physics/laws/double_layer.hpp"
#include "physics/laws/separation_floor.hpp"
#include "physics/laws/van_der_waals_cuboid.hpp"
#include "physics/laws/van_der_waals_midplane.hpp"
#include "physics/rigid_increment.hpp"

namespace claydem::physics {

const char* toString(Integration integration) {
  switch (integration) {
    case Integration::Exact:
      return "exact";
    case Integration::Bands:
      return "bands";
  }
  return "?";
}

const char* toString(ColloidForces forces) {
  switch (forces) {
    case ColloidForces::Printed:
      return "printed";
    case ColloidForces::EnergyGradient:
      return "energy_gradient";
  }
  return "?";
}

const char* toString(ContactPoint point) {
  switch (point) {
    case ContactPoint::Region:
      return "region";
    case ContactPoint::ClosestPoints:
      return "closest_points";
  }
  return "?";
}

namespace {

double contactRadiusOf(const geometry::Prism& prism, ContactRadius choice) {
  switch (choice) {
    case ContactRadius::EqualVolumeSphere:
      return prism.equalVolumeSphereRadius();
    case ContactRadius::HalfThickness:
      return prism.halfThickness();
    case ContactRadius::EqualAreaDisc:
      return prism.equalAreaDiscRadius();
  }
  return prism.equalVolumeSphereRadius();
}

// theta comes from rotated normals and carries round-off of order 1e-16 rad: an angle within
// kAngleTolerance of a threshold counts as equal to it, so that an input of exactly 73 deg
// is "not above" a 73 deg switch whatever the rounding.
constexpr double kAngleTolerance = 1e-12;  // [rad]

bool above(double theta, double threshold) { return theta > threshold + kAngleTolerance; }
bool below(double theta, double threshold) { return theta < threshold - kAngleTolerance; }

bool skipDoubleLayer(const InteractionParams& p, double theta) {
  return p.skipDoubleLayerAbove >= 0 && above(theta, p.skipDoubleLayerAbove);
}

bool skipVanDerWaals(const InteractionParams& p, double theta) {
  return p.skipVdwFrom >= 0 && !below(theta, p.skipVdwFrom) && !above(theta, p.skipVdwTo);
}

Wrench zeroWrench(const Vec3& reference) {
  Wrench w;
  w.reference = reference;
  return w;
}

}  // namespace

ContactParams pairContactParams(const InteractionParams& params, const geometry::Prism& prism1,
                                const geometry::Prism& prism2) {
  const double radius = effectiveRadius(contactRadiusOf(prism1, params.contactRadius),
                                        contactRadiusOf(prism2, params.contactRadius));
  if (params.normalStiffness > 0) {
    return contactParamsFromNormalStiffness(params.normalStiffness, params.stiffnessRatio, radius,
                                            params.friction, params.rollingFriction);
  }
  return contactParamsFromModulus(params.contactModulus, params.stiffnessRatio, radius,
                                  params.friction, params.rollingFriction);
}

namespace {

// The colloidal parts and the contact geometry, shared by the static and the step
// evaluations.
struct PairCore {
  PairForces forces;
  double overlap = 0;  // u_n = d_m - d_n [nm]
  Vec3 contactNormal = Vec3::UnitZ();
  Vec3 contactPoint = Vec3::Zero();
  Mat3 contactSpread = Mat3::Zero();  // covariance of the contact region [nm^2]
  // Where the colloidal forces act: the centroid of I on the mid-plane and I's covariance
  // (world), or the closest points' midpoint when I is empty.
  Vec3 colloidPoint = Vec3::Zero();
  Vec3 colloidNormal = Vec3::UnitZ();
  Mat3 colloidSpread = Mat3::Zero();
};

enum class VdwScheme { None, MidPlane, Cuboid };

// Which colloidal parts act on a pair and the SPEC 7 shifts, decided at the pair's pose. The
// energy gradient differentiates the energy of exactly these parts with these shifts, so a
// perturbation never switches a scheme (the 2-3x jump at the switch angle, SPEC 6) or a shift.
struct ColloidScheme {
  bool doubleLayer = false;
  VdwScheme vanDerWaals = VdwScheme::None;
  SlabPlane slab;                          // the cuboid's slab 2' (SPEC 6)
  Parallelepiped cuboid;                   // at the pair's pose
  double facetShift = 0, cuboidShift = 0;  // [nm]
};

// `shift` = max(0, d_m - d_n); `smallAngleMin` the smallest facet-plane separation over I.
ColloidScheme colloidScheme(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                            const geometry::Prism& prism1, const Pose& pose1,
                            const geometry::Prism& prism2, const Vec3& c2,
                            const InteractionParams& params, double shift, double smallAngleMin) {
  ColloidScheme scheme;
  // For separated solids every facet-plane separation over I (along z) and every distance of
  // platelet 1's vertices from platelet 2's plane is at least d_n, so the SPEC 7 shift keeps
  // them >= d_m. When the solids overlap, or platelet 1 dips below platelet 2's (infinite)
  // plane beside its edge, some separations are smaller than d_n; the shift is then raised so
  // that the smallest separation used is d_m, which keeps the colloidal forces at their
  // contact values instead of diverging like h^-3 (docs/physics.md, "Overlap").
  scheme.facetShift = !frame.overlap.empty() && std::isfinite(smallAngleMin)
                          ? std::max(shift, params.mechanicalGap - smallAngleMin)
                          : shift;
  scheme.doubleLayer = !skipDoubleLayer(params, frame.theta) && pieces.size > 0;
  if (skipVanDerWaals(params, frame.theta)) return scheme;
  if (above(frame.theta, params.vdwSwitchAngle)) {
    // SPEC 6: z = n2 pointing from platelet 2 to platelet 1; slab 2' under the facet of
    // platelet 2 that faces platelet 1.
    scheme.vanDerWaals = VdwScheme::Cuboid;
    scheme.slab.normal = frame.n2.dot(pose1.position - c2) >= 0 ? frame.n2 : Vec3(-frame.n2);
    scheme.slab.offset = scheme.slab.normal.dot(c2) + 0.5 * prism2.thickness();
    scheme.slab.thickness = prism2.thickness();
    // The cuboid's corner E is platelet 1's vertex nearest to the plane (SPEC 6).
    scheme.cuboid = edgeToFaceCuboid(prism1, pose1, scheme.slab);
    scheme.cuboidShift =
        std::max(shift, params.mechanicalGap - scheme.slab.distance(scheme.cuboid.corner));
  } else if (pieces.size > 0) {
    scheme.vanDerWaals = VdwScheme::MidPlane;
  }
  return scheme;
}

struct ColloidEnergy {
  double doubleLayer = 0, vanDerWaals = 0;  // [pN nm = zJ]
};

// The energies of the scheme's parts with platelet 1 at `pose1` (docs/physics.md, "Forces
// from the energy"). The cuboid's slab moves with platelet 2, which does not move here.
ColloidEnergy colloidEnergy(const geometry::Prism& prism1, const Pose& pose1,
                            const PlacedPrism& platelet2, const Medium& medium,
                            const ColloidScheme& scheme) {
  const geometry::Prism& prism2 = *platelet2.prism;
  ColloidEnergy e;
  const geometry::PairFrame frame =
      geometry::computePairFrame(prism1, pose1, prism2, platelet2.pose);
  const geometry::ChordPieces pieces = geometry::chordPieces(frame.overlap);
  if (scheme.doubleLayer)
    e.doubleLayer = doubleLayerEnergy(frame, pieces, DoubleLayerLadder(medium), scheme.facetShift);
  const VanDerWaalsSlabLadder ladder(medium.params().hamaker, prism2.thickness());
  if (scheme.vanDerWaals == VdwScheme::Cuboid) {
    const Parallelepiped cuboid = edgeToFaceCuboid(prism1, pose1, scheme.slab);
    const double fraction = cuboidFootprintFraction(cuboid, prism2, platelet2.pose);
    if (fraction > 0)
      e.vanDerWaals =
          fraction * parallelepipedEnergy(cuboid, scheme.slab, ladder, scheme.cuboidShift);
  } else if (scheme.vanDerWaals == VdwScheme::MidPlane) {
    e.vanDerWaals =
        vanDerWaalsMidPlaneEnergy(frame, pieces, ladder, prism1.thickness(), scheme.facetShift);
  }
  return e;
}

struct ColloidWrenches {
  Wrench doubleLayer, vanDerWaals;  // on platelet 1, moments about its centroid
};

// The derivative of E along one rigid motion from its energies at -2 step .. +2 step, the
// five-point central difference (truncation ~(kappa step)^4 / 30 of the force). The energy of a
// fixed scheme is continuous (I, the cuboid and its footprint change continuously with the
// pose), with kinks where I gains or loses a vertex or two edges run parallel: there the force
// of the Derjaguin energy jumps by W(h) times an edge's length (two platelets in register sit
// in such a cusp: PairEnergyGradient.SquaresInRegisterSitInACusp), and the stencil spreads the
// jump over +-2 step, a stiffness of ~jump / (4 step). Should the stencil straddle a jump of the
// energy itself (the facing facets chosen afresh, a separation floored), a second difference,
// ~(2 kappa step)^2 E ~ 2e-4 E where E is smooth (van der Waals at 1 nm: ~6e-4 E), exceeds
// 1e-3 E, and the smaller one-sided slope over one step is kept instead of a spike of jump /
// step.
double slopeAlong(const std::array<double, 5>& e, double step) {
  // e: the energies at -2, -1, 0, +1, +2 steps.
  const double scale =
      std::max({std::abs(e[0]), std::abs(e[1]), std::abs(e[2]), std::abs(e[3]), std::abs(e[4])});
  const bool smooth = std::abs(e[3] - 2.0 * e[2] + e[1]) <= 1e-3 * scale &&
                      std::abs(e[4] - 2.0 * e[2] + e[0]) <= 1e-3 * scale;
  if (smooth) return (e[0] - 8.0 * e[1] + 8.0 * e[3] - e[4]) / (12.0 * step);
  const double forward = (e[3] - e[2]) / step, backward = (e[2] - e[1]) / step;
  return std::abs(forward) < std::abs(backward) ? forward : backward;
}

// Translation step [nm]. It sets how far a kink of the energy is spread (above): at 1e-4 nm,
// the first version, an edge-aligned face-to-face bond of the quick scenario's sediment (a jump
// of ~150 pN) was 10x stiffer over its +-1e-4 nm than the relaxation's mass allows, and the
// pair chattered across its cusp by 4e-4 nm every step with ~70 pN unbalanced (docs/engine.md,
// "What the sediment's residual is made of"); at 5e-3 nm, 150 times below the Debye length of
// sea water (0.76 nm) and far below the Derjaguin approximation's resolution of an edge, the
// cusp is resolved. Errors: the truncation ~(kappa step)^4 / 30 ~ 1e-11 for the double layer,
// ~(5 step / h)^4 / 30 ~ 1e-8 for van der Waals at h = 1 nm; the double layer's tabulated tails
// carry ~1e-11 relative errors, ~2e-9 of the force after dividing by the step (E ~ F / kappa).
// Turns move no point by more than this step.
constexpr double kEnergyStep = 5e-3;

// Minus the gradient of the scheme's energies over platelet 1's translations and its turns
// about its centroid, by five-point central differences: 25 energy evaluations per pair.
ColloidWrenches energyGradient(const PlacedPrism& platelet1, const PlacedPrism& platelet2,
                               const Medium& medium, const ColloidScheme& scheme) {
  const geometry::Prism& prism1 = *platelet1.prism;
  const Pose& pose = platelet1.pose;
  const double turn = kEnergyStep / prism1.boundingRadius();  // [rad]
  const ColloidEnergy e0 = colloidEnergy(prism1, pose, platelet2, medium, scheme);
  ColloidWrenches out;
  out.doubleLayer = zeroWrench(pose.position);
  out.vanDerWaals = zeroWrench(pose.position);
  for (int k = 0; k < 6; ++k) {
    const Vec3 axis = Vec3::Unit(k % 3);
    const double step = k < 3 ? kEnergyStep : turn;
    std::array<double, 5> dl{}, vdw{};
    dl[2] = e0.doubleLayer;
    vdw[2] = e0.vanDerWaals;
    for (const int m : {-2, -1, 1, 2}) {
      Pose moved = pose;
      if (k < 3) {
        moved.position += (m * step) * axis;
      } else {
        moved.orientation =
            (Quat(Eigen::AngleAxisd(m * step, axis)) * pose.orientation).normalized();
      }
      const ColloidEnergy e = colloidEnergy(prism1, moved, platelet2, medium, scheme);
      dl[static_cast<std::size_t>(m + 2)] = e.doubleLayer;
      vdw[static_cast<std::size_t>(m + 2)] = e.vanDerWaals;
    }
    const double fdl = -slopeAlong(dl, step);
    const double fvdw = -slopeAlong(vdw, step);
    if (k < 3) {
      out.doubleLayer.force[k] = fdl;
      out.vanDerWaals.force[k] = fvdw;
    } else {
      out.doubleLayer.moment[k - 3] = fdl;
      out.vanDerWaals.moment[k - 3] = fvdw;
    }
  }
  return out;
}

PairCore evaluateCore(const PlacedPrism& platelet1, const PlacedPrism& platelet2,
                      const geometry::ClosestPoints& closest, const Medium& medium,
                      const InteractionParams& params, bool withPatch) {
  const geometry::Prism& prism1 = *platelet1.prism;
  const geometry::Prism& prism2 = *platelet2.prism;
  const Vec3& c2 = platelet2.pose.position;

  PairCore core;
  PairForces& out = core.forces;
  const geometry::PairFrame frame =
      geometry::computePairFrame(prism1, platelet1.pose, prism2, platelet2.pose);
  out.theta = frame.theta;
  out.netDistance = closest.distance;
  out.doubleLayer = zeroWrench(frame.origin);
  out.vanDerWaals = zeroWrench(frame.origin);
  out.mechanical = zeroWrench(frame.origin);
  core.colloidNormal = closest.normal;
  core.colloidPoint = 0.5 * (closest.pointOn1 + closest.pointOn2);
  if (withPatch && !frame.overlap.empty()) {
    const geometry::PolygonSpread m = geometry::polygonSpread(frame.overlap);
    core.colloidPoint = frame.toWorld(m.centroid.x(), m.centroid.y());
    core.colloidNormal = frame.z;
    Eigen::Matrix<double, 3, 2> axes;
    axes.col(0) = frame.x;
    axes.col(1) = frame.y;
    core.colloidSpread = axes * m.covariance * axes.transpose();
  }

  // SPEC 7: below d_m the colloidal forces keep their values at d_n = d_m (colloidScheme).
  const double shift = std::max(0.0, params.mechanicalGap - closest.distance);
  const double smallAngleMin = [&] {
    double m = std::numeric_limits<double>::infinity();
    for (int k = 0; k < frame.overlap.size; ++k) m = std::min(m, frame.gapAt(frame.overlap[k].x()));
    return m;
  }();

  // The van der Waals scheme that applies at this angle (SPEC 6: the cuboid when theta
  // exceeds the switch angle), whether or not the pair is within range.
  out.vdwCuboid = above(frame.theta, params.vdwSwitchAngle);
  if (params.dlvoScale > 0 && closest.distance <= params.cutoff) {
    const geometry::ChordPieces pieces = geometry::chordPieces(frame.overlap);
    const ColloidScheme scheme = colloidScheme(frame, pieces, prism1, platelet1.pose, prism2, c2,
                                               params, shift, smallAngleMin);
    if (params.colloidForces == ColloidForces::EnergyGradient) {
      const ColloidWrenches w = energyGradient(platelet1, platelet2, medium, scheme);
      out.doubleLayer = w.doubleLayer;
      out.vanDerWaals = w.vanDerWaals;
    } else {
      const bool exact = params.integration == Integration::Exact;
      if (scheme.doubleLayer) {
        const DoubleLayerLadder ladder(medium);
        out.doubleLayer =
            exact ? doubleLayerExact(frame, pieces, ladder, scheme.facetShift)
                  : doubleLayerBands(frame, pieces, params.bands, ladder, scheme.facetShift);
      }
      const VanDerWaalsSlabLadder ladder(medium.params().hamaker, prism2.thickness());
      if (scheme.vanDerWaals == VdwScheme::Cuboid) {
        // Only the part of the cuboid over platelet 2's facet is attracted by it
        // (docs/physics.md, "Cuboid footprint"); SPEC 6's slab is infinite.
        const double fraction = cuboidFootprintFraction(scheme.cuboid, prism2, platelet2.pose);
        if (fraction > 0) {
          out.vanDerWaals =
              parallelepipedAttraction(scheme.cuboid, scheme.slab, ladder, scheme.cuboidShift);
          out.vanDerWaals.force *= fraction;
          out.vanDerWaals.moment *= fraction;
        }
      } else if (scheme.vanDerWaals == VdwScheme::MidPlane) {
        out.vanDerWaals =
            exact ? vanDerWaalsExact(frame, pieces, ladder, prism1.thickness(), scheme.facetShift)
                  : vanDerWaalsBands(frame, pieces, params.bands, ladder, prism1.thickness(),
                                     scheme.facetShift);
      }
    }
    if (params.dlvoScale != 1.0) {
      for (Wrench* part : {&out.doubleLayer, &out.vanDerWaals}) {
        part->force *= params.dlvoScale;
        part->moment *= params.dlvoScale;
      }
    }
  }

  // Contact geometry from the cut-off gap: u_n = d_m - d_n (SPEC 8).
  core.overlap = params.mechanicalGap - closest.distance;
  if (core.overlap > 0) {
    core.contactNormal = closest.normal;
    core.contactPoint = 0.5 * (closest.pointOn1 + closest.pointOn2);
    const bool nearParallel =
        below(frame.theta, params.parallelTolerance) && !frame.overlap.empty();
    if (params.contactPoint == ContactPoint::Region) {
      // The centroid of the overlap of the two prisms inflated by d_m / 2
      // (geometry/contact_region.hpp): GJK's closest points are arbitrary along an edge lying
      // on a face and over nearly parallel facets, and jump between the ends of that edge
      // from step to step (docs/physics.md, "Contact point"). For parallel facets it is the
      // centroid of I on the mid-plane (SPEC 8).
      const geometry::ContactRegion region = geometry::contactRegion(
          prism1, platelet1.pose, prism2, platelet2.pose, 0.5 * params.mechanicalGap, withPatch);
      if (region.valid) {
        core.contactPoint = region.centroid;
        core.contactSpread = region.spread;
      }
    } else if (nearParallel) {
      const Vec2 centre = geometry::centroid(frame.overlap);
      core.contactPoint = frame.toWorld(centre.x(), centre.y());
    }
    // Near-parallel facets: GJK's normal is one facet's or the other's; use the mid-plane
    // normal (SPEC 8).
    if (nearParallel) core.contactNormal = frame.z;
  }
  return core;
}

void sumTotals(PairForces& out, const Vec3& c1, const Vec3& c2) {
  for (const Wrench* part : {&out.doubleLayer, &out.vanDerWaals, &out.mechanical}) {
    out.force1 += part->force;
    out.torque1 += part->momentAbout(c1);
    out.torque2 -= part->momentAbout(c2);
  }
  out.force2 = -out.force1;
}

}  // namespace

PairForces evaluatePairStatic(const PlacedPrism& platelet1, const PlacedPrism& platelet2,
                              const geometry::ClosestPoints& closest, const Medium& medium,
                              const InteractionParams& params) {
  PairCore core = evaluateCore(platelet1, platelet2, closest, medium, params, false);
  PairForces& out = core.forces;
  if (core.overlap > 0) {
    const ContactParams contact = pairContactParams(params, *platelet1.prism, *platelet2.prism);
    out.mechanical.reference = core.contactPoint;
    out.mechanical.force = normalContactForce(contact, core.overlap, core.contactNormal);
    out.mechanical.moment = Vec3::Zero();
  }
  sumTotals(out, platelet1.pose.position, platelet2.pose.position);
  return out;
}

PairStepForces evaluatePairStep(const PlacedPrism& platelet1, const PlacedPrism& platelet2,
                                const geometry::ClosestPoints& closest, const Medium& medium,
                                const InteractionParams& params, const ContactParams& contact,
                                const PairMotion& motion, ContactHistory& history, bool withPatch) {
  const Vec3& c1 = platelet1.pose.position;
  const Vec3& c2 = platelet2.pose.position;
  PairCore core = evaluateCore(platelet1, platelet2, closest, medium, params, withPatch);
  PairStepForces out;
  static_cast<PairForces&>(out) = core.forces;

  ContactKinematics kinematics;
  kinematics.overlap = core.overlap;
  kinematics.normal = core.contactNormal;
  if (core.overlap > 0) {
    // Relative displacement of the contact point this step (body 1 relative to body 2).
    const Vec3& p = core.contactPoint;
    kinematics.shearIncrement = pointIncrement(motion.displacement1, motion.rotation1, c1, p) -
                                pointIncrement(motion.displacement2, motion.rotation2, c2, p);
    kinematics.rotationIncrement = relativeRotation(motion.rotation1, motion.rotation2);
  }
  const ContactForce mechanical = evaluateContact(contact, kinematics, history);
  if (core.overlap > 0) {
    out.mechanical.reference = core.contactPoint;
    out.mechanical.force = mechanical.force;
    out.mechanical.moment = mechanical.couple;
    out.contact = true;
  }
  sumTotals(out, c1, c2);

  // kMinSeparation keeps 2 / h finite when d_m = 0 and the solids touch or overlap.
  const double h = std::max({closest.distance, params.mechanicalGap, kMinSeparation});
  const double fDl = out.doubleLayer.force.norm();
  const double fVdw = out.vanDerWaals.force.norm();
  out.stiffness = fDl * std::max(medium.debyeKappa(), 2.0 / h) + 3.0 * fVdw / h +
                  (out.contact ? contact.normalStiffness : 0.0);
  out.interacting = out.contact || fDl > 0 || fVdw > 0;

  if (!withPatch) return out;
  StiffnessPatch& patch = out.patch;
  patch.normal = out.stiffness;
  if (out.contact) {
    // The stiffness acts where d_n is measured, the closest points, not where the force is
    // applied (the region's centroid, up to ~25 nm away along an edge nearly parallel to the
    // face): turning about the centroid moves the touching corner and changes u_n, turning
    // about the corner does not. The region's spread covers the rest of the contact.
    patch.point = 0.5 * (closest.pointOn1 + closest.pointOn2);
    patch.direction = core.contactNormal;
    patch.spread = core.contactSpread;
    // A slipping shear spring unloads with its full stiffness the moment the slip reverses:
    // counted as free while it slipped, the mode stepped across the whole Coulomb range and
    // back every step (a platelet lying on a floor with friction: x +-0.09 nm, the friction
    // +-mu N, for ever). So the spring is always here, with the slip direction that lets the
    // block mass drop it while the load keeps the slip going.
    patch.shearPoint = core.contactPoint;  // where the shear increment is measured
    patch.shear = contact.shearStiffness;
    if (mechanical.sliding && history.shearForce.squaredNorm() > 0)
      patch.slip = -history.shearForce.normalized();
    patch.rolling = mechanical.rolling ? 0.0 : contact.rollingStiffness;
  } else {
    patch.point = core.colloidPoint;
    patch.direction = core.colloidNormal;
    patch.spread = core.colloidSpread;
    patch.shearPoint = patch.point;
  }
  // Geometric stiffness: a force F pulled round a corner or an edge turns as the bodies
  // slide past each other, by about the slide over the separation, so the tangential
  // stiffness is at least F / d (measured: a platelet sliding across the edge of a 0.16 nm
  // contact carrying 1e5 pN flipped its normal by 40 deg per step, an instability the
  // shear spring alone, absent once friction slips, did not cover).
  patch.geometric = out.force1.norm() / std::max(closest.distance, 0.5 * params.mechanicalGap);
  return out;
}

}  // namespace claydem::physics
