// A fixed workload for instruction-count profiles of one pair evaluation (machines are shared
// and noisy; callgrind's counts are repeatable):
//   valgrind --tool=callgrind build/tools/bench/bench_pair_profile 3 20000
//   callgrind_annotate --inclusive=yes callgrind.out.*
// Arguments: theta in degrees (default 3), evaluations (default 20000), "bands" for N_x = 8
// ("exact" or anything else: exact), the gap in nm (default 2; below d_m = 0.9 nm the pair is
// in contact and the contact region is computed).
// Same pairs as bench_pair: templates 3 over 6, warm-started distance; d_n is printed (the
// pair at theta = 3 deg, gap 2 nm has d_n = 9.4 nm: its lowest vertex is beyond the rim).
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "engine/pair_sweep.hpp"
#include "geometry/bullet_hull.hpp"
#include "geometry/prism_distance.hpp"
#include "geometry/templates.hpp"
#include "physics/pair_interaction.hpp"
#include "physics/units.hpp"

int main(int argc, char** argv) {
  using namespace claydem;
  const double theta = argc > 1 ? std::atof(argv[1]) : 3.0;
  const int count = argc > 2 ? std::atoi(argv[2]) : 20000;
  physics::InteractionParams params;
  if (argc > 3 && std::strcmp(argv[3], "bands") == 0)
    params.integration = physics::Integration::Bands;
  const double gap = argc > 4 ? std::atof(argv[4]) : 2.0;
  const auto templates = geometry::paperTemplates();
  const geometry::Prism& p1 = templates[3];
  const geometry::Prism& p2 = templates[6];
  const geometry::ConvexHull h1(p1), h2(p2);
  const physics::Medium medium(physics::MediumParams::paperTable1(0.16));
  const Pose pose1 = engine::platelet1Pose(p1, theta * units::kDegree, 0.3, Vec2(60, -40), gap);
  const Pose pose2 = engine::platelet2Pose(p2);
  geometry::PrismGjkCache cache;
  double sum = 0, netDistance = 0;
  for (int i = 0; i < count; ++i) {
    const auto cp = geometry::prismClosestPoints(h1, pose1, h2, pose2, &cache);
    sum += physics::evaluatePairStatic({&p1, pose1}, {&p2, pose2}, cp, medium, params).force1.z();
    netDistance = cp.distance;
  }
  std::printf("%d evaluations, d_n %.6g nm, mean F1z %.6g pN\n", count, netDistance, sum / count);
  return 0;
}
