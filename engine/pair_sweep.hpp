// `claydem pair`: a sweep of static two-platelet snapshots over (theta, gap) (SPEC 12).
//
// Platelet 2 has its centroid at (0, 0, -t2/2) and normal +z, so its upper facet lies in
// z = 0. Platelet 1 is rotated by R1 = Ry(theta) Rz(spin_1) (active, right-handed), so
// n1 = (sin theta, 0, cos theta) and its lowest vertex is on the +x side; its centroid is at
// (offset_x, offset_y, z) with z such that the lowest vertex is `gap` above z = 0.
#pragma once

#include <string>
#include <vector>

#include "engine/config/pair_config.hpp"
#include "physics/pair_interaction.hpp"

namespace claydem::engine {

struct PairSweepRow {
  double theta = 0;  // [rad]
  double gap = 0;    // [nm]
  physics::PairForces forces;
};

// Pose of platelet 1 for one snapshot.
Pose platelet1Pose(const geometry::Prism& prism1, double theta, double spin, const Vec2& offset,
                   double gap);
// Pose of platelet 2: centroid (0, 0, -t2/2), identity orientation.
Pose platelet2Pose(const geometry::Prism& prism2);

// Rows in the order theta-major, gap-minor (for each theta, every gap). Rows are
// independent; they are computed in parallel with OpenMP and stored by index, so the result
// does not depend on the thread count.
std::vector<PairSweepRow> runPairSweep(const PairSweepConfig& config);

// The CSV of SPEC 12: theta_deg, gap_nm, F_dl_N, F_vdw_N, F_mech_N, F_net_N, then the total
// force and torque (about its own centroid) on each platelet, SI units.
std::string pairSweepCsv(const std::vector<PairSweepRow>& rows);

// Per-row details that pair.csv (fixed by SPEC 12) does not carry: the net distance d_n
// (equal to the gap only when platelet 1's lowest vertex lies over platelet 2), the pair
// angle theta and which van der Waals scheme applied (midplane or cuboid).
std::string pairSweepDetailsCsv(const std::vector<PairSweepRow>& rows);

}  // namespace claydem::engine
