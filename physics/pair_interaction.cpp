#include "physics/pair_interaction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/bands.hpp"
#include "geometry/pair_frame.hpp"
#include "physics/laws/double_layer.hpp"
#include "physics/laws/van_der_waals_cuboid.hpp"
#include "physics/laws/van_der_waals_midplane.hpp"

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

PairForces evaluatePairStatic(const PlacedPrism& platelet1, const PlacedPrism& platelet2,
                              const geometry::ClosestPoints& closest, const Medium& medium,
                              const InteractionParams& params) {
  const geometry::Prism& prism1 = *platelet1.prism;
  const geometry::Prism& prism2 = *platelet2.prism;
  const Vec3& c1 = platelet1.pose.position;
  const Vec3& c2 = platelet2.pose.position;

  PairForces out;
  const geometry::PairFrame frame =
      geometry::computePairFrame(prism1, platelet1.pose, prism2, platelet2.pose);
  out.theta = frame.theta;
  out.netDistance = closest.distance;
  out.doubleLayer = zeroWrench(frame.origin);
  out.vanDerWaals = zeroWrench(frame.origin);
  out.mechanical = zeroWrench(frame.origin);

  // SPEC 7: below d_m the colloidal forces keep their values at d_n = d_m.
  const double shift = std::max(0.0, params.mechanicalGap - closest.distance);

  if (closest.distance <= params.cutoff) {
    const geometry::ChordPieces pieces = geometry::chordPieces(frame.overlap);
    const bool exact = params.integration == Integration::Exact;
    if (!skipDoubleLayer(params, frame.theta) && pieces.size > 0) {
      const DoubleLayerLadder ladder(medium);
      out.doubleLayer = exact ? doubleLayerExact(frame, pieces, ladder, shift)
                              : doubleLayerBands(frame, pieces, params.bands, ladder, shift);
    }
    if (!skipVanDerWaals(params, frame.theta)) {
      const VanDerWaalsSlabLadder ladder(medium.params().hamaker, prism2.thickness());
      if (above(frame.theta, params.vdwSwitchAngle)) {
        // SPEC 6: z = n2 pointing from platelet 2 to platelet 1; slab 2' under the facet of
        // platelet 2 that faces platelet 1.
        SlabPlane plane;
        plane.normal = frame.n2.dot(c1 - c2) >= 0 ? frame.n2 : Vec3(-frame.n2);
        plane.offset = plane.normal.dot(c2) + 0.5 * prism2.thickness();
        plane.thickness = prism2.thickness();
        out.vanDerWaals = vanDerWaalsCuboid(prism1, platelet1.pose, plane, ladder, shift);
        out.vdwCuboid = true;
      } else if (pieces.size > 0) {
        out.vanDerWaals = exact ? vanDerWaalsExact(frame, pieces, ladder, prism1.thickness(), shift)
                                : vanDerWaalsBands(frame, pieces, params.bands, ladder,
                                                   prism1.thickness(), shift);
      }
    }
  }

  // Normal contact from the cut-off gap: u_n = d_m - d_n (SPEC 8), a static snapshot.
  const double overlap = params.mechanicalGap - closest.distance;
  if (overlap > 0) {
    Vec3 normal = closest.normal;
    Vec3 point = 0.5 * (closest.pointOn1 + closest.pointOn2);
    if (below(frame.theta, params.parallelTolerance) && !frame.overlap.empty()) {
      // Near-parallel facets: GJK's closest points are arbitrary on parallel faces; use the
      // mid-plane normal and the centroid of I (SPEC 8).
      normal = frame.z;
      const Vec2 centre = geometry::centroid(frame.overlap);
      point = frame.toWorld(centre.x(), centre.y());
    }
    const ContactParams contact = pairContactParams(params, prism1, prism2);
    out.mechanical.reference = point;
    out.mechanical.force = normalContactForce(contact, overlap, normal);
    out.mechanical.moment = Vec3::Zero();
  }

  for (const Wrench* part : {&out.doubleLayer, &out.vanDerWaals, &out.mechanical}) {
    out.force1 += part->force;
    out.torque1 += part->momentAbout(c1);
    out.torque2 -= part->momentAbout(c2);
  }
  out.force2 = -out.force1;
  return out;
}

}  // namespace claydem::physics
