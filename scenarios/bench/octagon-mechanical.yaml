# A mechanical-only bed for benchmarks and comparisons with other DEM codes (issue 12): 500
# regular octagons 0.879 um across flats and 40 nm thick, no double layer and no van der
# Waals (dlvo_scale 0), a linear contact (K_n = 600 N/m, K_s = K_n / 2, Coulomb friction 0.5,
# no rolling resistance), settled under 1e8 g as the mechanical floor of
# scenarios/controls/no-attraction.yaml is. Its state after sedimentation,
# octagon-mechanical-500.csv, is the bench bed (tools/bench/run-benchmarks.sh):
#   build/tools/claydem run scenarios/bench/octagon-mechanical.yaml --out out/octagon-bed
#   cp out/octagon-bed/states/sedimentation.csv scenarios/bench/octagon-mechanical-500.csv
# The regular octagon's vertices are at 22.5 + 45 k degrees, circumradius 439.5 / cos(22.5 deg)
# nm: (439.5, 439.5 tan 22.5 deg = 182.0469) and its images.
scenario:
  name: octagon-mechanical
platelets:
  count: 500
  templates:
    - polygon: [[439.5, 182.0469], [182.0469, 439.5], [-182.0469, 439.5], [-439.5, 182.0469],
                [-439.5, -182.0469], [-182.0469, -439.5], [182.0469, -439.5], [439.5, -182.0469]]
      polygon_unit: nm
      thickness: 40 nm
box:
  initial_void_ratio: 21.0
  seed: 1
interaction:
  dlvo_scale: 0
  contact:
    normal_stiffness: 600 N/m
    rolling_friction: 0
integrator:
  near_step_fraction: 1.0
  gravity: 9.81e8 m/s^2   # 1e8 g: the weight settles the pile in a bounded number of steps
sedimentation:
  max_steps: 200000
  record_every: 10000
compression: none
output: {paraview: false}
