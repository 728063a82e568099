# The checkpoint tests' run (issue 4): tests/support/run/small.yaml with a checkpoint every
# 40 steps, so that a run killed at any moment loses at most 40 steps. 24 platelets, a
# short sedimentation and three load steps with ParaView files: every output file kind.
scenario: {name: checkpointed}
platelets: {count: 24}
box: {initial_void_ratio: 12.0, seed: 7, lateral_size: 2.5 um}
medium: {concentration: 0.16 mol/L}
sedimentation: {max_steps: 1500, record_every: 500}
rest: {check_every: 50}
compression:
  levels: [1 kPa, 10 kPa, 100 kPa]
  max_steps_per_level: 300
output: {paraview: true}
checkpoint: {every_steps: 40}
