# The quick scenario with and without the fall of clusters that nothing carries
# (integrator.cluster_fall), seeds 2 and 3 (seed 1 is the main job's, run beside them): does
# landing the floating flocs change the bed, or only which levels reach rest? Results in
# docs/engine.md, "Floating flocs".
base: ../quickstart.yaml
name: cluster-fall
grid:
  box.seed: [2, 3]
  integrator.cluster_fall: [true, false]
summary:
  stresses: [10 kPa, 100 kPa, 1 MPa]
local: {jobs: 1, threads: 1}
