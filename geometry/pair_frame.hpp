// The local frame of a platelet pair and the overlap of its facing facets (paper 2.1,
// Figure 1; SPEC 3).
//
// Normals are oriented so that n1 . n2 >= 0 and z = (n1 + n2) / |n1 + n2| points from
// platelet 2 towards platelet 1 (z . (c1 - c2) >= 0); theta = acos(n1 . n2) in [0, 90 deg].
// The facing facets are platelet 1's facet on its -z side (plane n1 . r = d1) and platelet
// 2's facet on its +z side (plane n2 . r = d2); the mid-plane bisects them:
// (n1 + n2) . r = d1 + d2. y = n2 x n1 normalised (any unit vector normal to z when
// theta = 0) and x = y x z. The facing facets are projected orthogonally onto the
// mid-plane and intersected: the overlap I, in mid-plane coordinates (x, y) about `origin`.
// h(x) = h0 + hSlope x is the distance along z between the two facet planes at mid-plane
// point (x, y); platelet 1's facet plane lies at height +h/2 above the mid-plane and
// platelet 2's at -h/2.
#pragma once

#include "geometry/polygon_clip.hpp"
#include "geometry/prism.hpp"
#include "geometry/types.hpp"

namespace claydem::geometry {

struct PairFrame {
  Vec3 n1 = Vec3::UnitZ(), n2 = Vec3::UnitZ();                   // oriented unit normals
  Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();  // local axes, right-handed
  Vec3 origin = Vec3::Zero();                                    // a point of the mid-plane [nm]
  double theta = 0;               // acute angle between the platelets [rad]
  double cosHalf = 1;             // n1 . z = n2 . z = cos(theta / 2)
  double plane1 = 0, plane2 = 0;  // d1, d2 of the facing facet planes [nm]
  double h0 = 0, hSlope = 0;      // h(x) = h0 + hSlope x [nm]
  bool facet1IsTop = false;       // platelet 1's facing facet is its body +z facet
  bool facet2IsTop = true;        // platelet 2's facing facet is its body +z facet
  SmallPolygon facet1, facet2;    // projections onto the mid-plane, counter-clockwise [nm]
  SmallPolygon overlap;           // I = facet1 n facet2 (empty if no area)

  double gapAt(double xLocal) const { return h0 + hSlope * xLocal; }
  Vec3 toWorld(double xLocal, double yLocal, double zLocal = 0) const {
    return origin + xLocal * x + yLocal * y + zLocal * z;
  }
  // Distance of a world point from platelet 2's facing facet plane, along n2.
  double distanceFromPlane2(const Vec3& point) const { return n2.dot(point) - plane2; }
};

PairFrame computePairFrame(const Prism& prism1, const Pose& pose1, const Prism& prism2,
                           const Pose& pose2);

}  // namespace claydem::geometry
