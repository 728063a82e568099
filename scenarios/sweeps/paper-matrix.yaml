# The paper's matrix (issue 11, runs 1): the three salinities of Table 1, three seeds each,
# 500 platelets through the full protocol of scenarios/paper/n0.16.yaml (sedimentation, then
# stress levels from 1 kPa to 10 MPa). docs/sweeps.md.
#   build/tools/claydem sweep scenarios/sweeps/paper-matrix.yaml --out out/paper-matrix
#   build/tools/claydem sweep scenarios/sweeps/paper-matrix.yaml --out out/paper-matrix --slurm
#   build/tools/claydem sweep --status out/paper-matrix
# Each run takes tens of minutes on 2 cores (docs/paper-runs.md); a level that ends at its
# budget is marked not at rest in summary.csv and is not a result.
base: ../paper/n0.16.yaml
name: paper-matrix
grid:
  medium.concentration: [0.02 mol/L, 0.16 mol/L, 0.64 mol/L]
  box.seed: [1, 2, 3]
summary:
  stresses: [100 kPa, 1 MPa, 10 MPa]
local: {jobs: 1, threads: 2}
slurm: {time: "24:00:00", cpus_per_task: 2, memory: 2G}
