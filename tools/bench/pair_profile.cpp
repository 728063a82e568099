// A fixed workload for instruction-count profiles of one pair evaluation (machines are shared
// and noisy; callgrind's counts are repeatable):
//   valgrind --tool=callgrind build/tools/bench/bench_pair_profile 3 20000
//   callgrind_annotate --inclusive=yes callgrind.out.*
// Arguments: theta in degrees (default 3), evaluations (default 20000), "bands" for N_x = 8.
// Same pair as bench_pair's near pair: templates 3 over 6 at d_n = 2 nm, warm-started distance.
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
  if (argc > 3 && std::strcmp(argv[3], "bands") == 0) params.integration = physics::Integration::Bands;
  const auto templates = geometry::paperTemplates();
  const geometry::Prism& p1 = templates[3];
  const geometry::Prism& p2 = templates[6];
  const geometry::ConvexHull h1(p1), h2(p2);
  const physics::Medium medium(physics::MediumParams::paperTable1(0.16));
  const Pose pose1 = engine::platelet1Pose(p1, theta * units::kDegree, 0.3, Vec2(60, -40), 2.0);
  const Pose pose2 = engine::platelet2Pose(p2);
  geometry::PrismGjkCache cache;
  double sum = 0;
  for (int i = 0; i < count; ++i) {
    const auto cp = geometry::prismClosestPoints(h1, pose1, h2, pose2, &cache);
    sum += physics::evaluatePairStatic({&p1, pose1}, {&p2, pose2}, cp, medium, params).force1.z();
  }
  std::printf("%d evaluations, mean F1z %.6g pN\n", count, sum / count);
  return 0;
}
