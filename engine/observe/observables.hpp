// Observables of SPEC 11 (paper section 3, Eq. 17-20), computed from a configuration and the
// pair and wall interactions of one step. Pure functions: no state, no I/O.
//
// Sign convention for stresses: compression positive (soil mechanics). Pressures in MPa
// (the internal stress unit, physics/units.hpp), so 100 kPa is 0.1.
#pragma once

#include <array>
#include <vector>

#include "engine/assembly/configuration.hpp"
#include "geometry/prism.hpp"

namespace claydem::engine {

// One platelet-platelet pair as the observables need it.
struct PairSample {
  int body1 = 0, body2 = 0;
  double theta = 0;            // acute angle between the normals [rad]
  bool interacting = false;    // non-zero DL, vdW or contact force (SPEC 11, Eq. 19)
  bool contact = false;        // mechanical contact (u_n > 0)
  Vec3 force1 = Vec3::Zero();  // total force on body 1 [pN]
  Vec3 branch = Vec3::Zero();  // c1 - c2 [nm]
};

// One platelet-wall contact.
struct WallSample {
  int body = 0;
  int wall = 0;                  // 0..5: xmin, xmax, ymin, ymax, zmin (floor), zmax (top)
  Vec3 force = Vec3::Zero();     // force of the wall on the body [pN]
  Vec3 point = Vec3::Zero();     // point of application [nm]
  Vec3 centroid = Vec3::Zero();  // the body's centroid [nm]
};

// Sum of the platelets' volumes [nm^3]. Throws std::out_of_range for a template id that is
// not in `templates`.
double solidVolume(const std::vector<geometry::Prism>& templates, const Configuration& config);
// e = (V_box - V_solid) / V_solid.
double voidRatio(double boxVolume, double solidVolume);
double voidRatio(const std::vector<geometry::Prism>& templates, const Configuration& config);

// F_ij = (1/N_p) sum_k n_k,i n_k,j (Eq. 20); trace 1, independent of the sign of each n.
// Zero for an empty configuration.
Mat3 fabricTensor(const Configuration& config);
// I_F = sqrt(3 J2), J2 = tr(s^2) / 2 with s = F - tr(F)/3 I the deviator: 0 isotropic, 1 when
// every platelet is parallel (F = n n^T, whatever n).
double fabricIndex(const Mat3& fabric);

// Inclination of a normal to the vertical, acos(|n_z| / |n|) in [0, 90] deg; n and -n give
// the same value.
double inclinationDegrees(const Vec3& normal);
// Inclination of each platelet's normal, counted in 9 bins of 10 deg ([0,10), [10,20), ...,
// [80,90]; exactly 90 deg falls in the last bin).
std::array<int, 9> inclinationHistogram(const Configuration& config);

// Pair counts of SPEC 11. A pair in mechanical contact is interacting by definition (its
// contact force is non-zero), so N_c counts pairs with `interacting || contact`; the type
// counts split N_c by theta (exactly 10 deg and exactly 70 deg count as "other"). With no
// platelets cn and cnContact are 0.
struct CoordinationCounts {
  int interacting = 0;   // N_c: platelet pairs with a non-zero force
  int contacts = 0;      // pairs in mechanical contact
  int faceToFace = 0;    // interacting pairs with theta < 10 deg
  int edgeToFace = 0;    // interacting pairs with theta > 70 deg
  int other = 0;         // the remaining interacting pairs
  double cn = 0;         // C_N = 2 N_c / N_p (Eq. 19)
  double cnContact = 0;  // 2 contacts / N_p
};
CoordinationCounts coordination(const std::vector<PairSample>& pairs, int plateletCount);

// Love-Weber contact stress sigma_ij = (1/V) [sum_pairs F1_i (c1 - c2)_j
//                                             + sum_walls F_i (c - x_contact)_j] [MPa].
// Compression positive: a repulsive pair (F1 along c1 - c2) and a wall pushing a body away
// from itself add to the diagonal. pN / nm^2 is exactly MPa. Not symmetrised (it is
// symmetric when every body is in moment equilibrium). V is the box volume [nm^3].
Mat3 contactStress(const std::vector<PairSample>& pairs, const std::vector<WallSample>& walls,
                   double volume);

// A point of the compression curve.
struct CurvePoint {
  double pressure = 0;  // p [MPa]
  double voidRatio = 0;
};

// e at pressure p on the curve, interpolated linearly in log10 p between the two
// neighbouring points (the curve sorted by p); NaN outside the curve's range. Points with a
// non-positive or non-finite pressure or a non-finite e are ignored (the state after
// sedimentation may carry p = 0). A p beyond an end of the range by no more than a relative
// 1e-9 (round-off in the stress levels) takes that end's e. Where several points share the
// requested pressure, the first in pressure order (a stable sort) is returned.
double interpolateVoidRatio(const std::vector<CurvePoint>& curve, double pressure);
// Iv = (e - e100) / (e100 - e1000) (Eq. 17) for every point, in the curve's order; e100 and
// e1000 are interpolateVoidRatio at 0.1 and 1 MPa. All NaN if the curve does not reach
// 100 kPa and 1000 kPa, or if e100 == e1000.
std::vector<double> voidIndex(const std::vector<CurvePoint>& curve);
// Burland's intrinsic compression line (Eq. 18): Iv = 2.45 - 1.285 x + 0.015 x^3,
// x = log10(p / kPa); p in MPa.
double burlandIcl(double pressure);
// C_c: least-squares slope -de/dlog10(p) of the points with p >= 100 kPa (to a relative
// 1e-9, for round-off in the stress levels), positive for a curve falling with p. NaN if
// fewer than two such points or if they all share one pressure; non-finite points ignored.
double compressionIndex(const std::vector<CurvePoint>& curve);

}  // namespace claydem::engine
