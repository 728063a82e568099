#include "engine/pair_sweep.hpp"

#include <cstdio>
#include <stdexcept>

#include "geometry/bullet_hull.hpp"
#include "geometry/prism_distance.hpp"
#include "physics/units.hpp"

namespace claydem::engine {

Pose platelet1Pose(const geometry::Prism& prism1, double theta, double spin, const Vec2& offset,
                   double gap) {
  Pose pose;
  pose.orientation =
      Quat(Eigen::AngleAxisd(theta, Vec3::UnitY())) * Quat(Eigen::AngleAxisd(spin, Vec3::UnitZ()));
  pose.orientation.normalize();
  double lowest = 0;
  bool first = true;
  for (const Vec3& v : prism1.vertices()) {
    const double z = (pose.orientation * v).z();
    if (first || z < lowest) lowest = z;
    first = false;
  }
  pose.position = Vec3(offset.x(), offset.y(), gap - lowest);
  return pose;
}

Pose platelet2Pose(const geometry::Prism& prism2) {
  Pose pose;
  pose.position = Vec3(0, 0, -0.5 * prism2.thickness());
  return pose;
}

std::vector<PairSweepRow> runPairSweep(const PairSweepConfig& config) {
  const geometry::Prism& prism1 = *config.platelet1;
  const geometry::Prism& prism2 = *config.platelet2;
  const physics::Medium medium(config.medium);
  const geometry::ConvexHull hull1(prism1);
  const geometry::ConvexHull hull2(prism2);
  const Pose pose2 = platelet2Pose(prism2);

  const long long nTheta = static_cast<long long>(config.thetas.size());
  const long long nGap = static_cast<long long>(config.gaps.size());
  std::vector<PairSweepRow> rows(static_cast<size_t>(nTheta * nGap));
  bool failed = false;
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < nTheta * nGap; ++k) {
    PairSweepRow& row = rows[static_cast<size_t>(k)];
    row.theta = config.thetas[static_cast<size_t>(k / nGap)];
    row.gap = config.gaps[static_cast<size_t>(k % nGap)];
    const Pose pose1 = platelet1Pose(prism1, row.theta, config.spin1, config.offset, row.gap);
    const geometry::ClosestPoints closest =
        geometry::prismClosestPoints(hull1, pose1, hull2, pose2);
    if (!closest.valid) {
#pragma omp atomic write
      failed = true;
      continue;
    }
    row.forces = physics::evaluatePairStatic({&prism1, pose1}, {&prism2, pose2}, closest, medium,
                                             config.interaction);
  }
  if (failed) throw std::runtime_error("the distance between the platelets could not be computed");
  return rows;
}

std::string pairSweepCsv(const std::vector<PairSweepRow>& rows) {
  std::string out =
      "theta_deg,gap_nm,F_dl_N,F_vdw_N,F_mech_N,F_net_N,"
      "F1x_N,F1y_N,F1z_N,M1x_Nm,M1y_Nm,M1z_Nm,F2x_N,F2y_N,F2z_N,M2x_Nm,M2y_Nm,M2z_Nm\n";
  char buffer[64];
  auto put = [&](double value, bool last = false) {
    std::snprintf(buffer, sizeof buffer, "%.12g", value);
    out += buffer;
    out += last ? '\n' : ',';
  };
  const double toNewton = 1.0 / units::kNewton;
  const double toNewtonMetre = 1.0 / units::kNewtonMetre;
  for (const PairSweepRow& row : rows) {
    const physics::PairForces& f = row.forces;
    put(row.theta / units::kDegree);
    put(row.gap / units::kNanometre);
    const double dl = f.doubleLayer.force.z() * toNewton;
    const double vdw = f.vanDerWaals.force.z() * toNewton;
    const double mech = f.mechanical.force.z() * toNewton;
    put(dl);
    put(vdw);
    put(mech);
    put(f.force1.z() * toNewton);
    for (int i = 0; i < 3; ++i) put(f.force1[i] * toNewton);
    for (int i = 0; i < 3; ++i) put(f.torque1[i] * toNewtonMetre);
    for (int i = 0; i < 3; ++i) put(f.force2[i] * toNewton);
    for (int i = 0; i < 3; ++i) put(f.torque2[i] * toNewtonMetre, i == 2);
  }
  return out;
}

std::string pairSweepDetailsCsv(const std::vector<PairSweepRow>& rows) {
  std::string out = "theta_deg,gap_nm,net_distance_nm,pair_theta_deg,vdw_scheme\n";
  char buffer[160];
  for (const PairSweepRow& row : rows) {
    std::snprintf(buffer, sizeof buffer, "%.12g,%.12g,%.12g,%.12g,%s\n", row.theta / units::kDegree,
                  row.gap / units::kNanometre, row.forces.netDistance / units::kNanometre,
                  row.forces.theta / units::kDegree, row.forces.vdwCuboid ? "cuboid" : "midplane");
    out += buffer;
  }
  return out;
}

}  // namespace claydem::engine
