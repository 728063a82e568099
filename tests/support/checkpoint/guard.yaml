# run.yaml with a deep-overlap guard so strict (1e-9 of the thickness) that the first
# mechanical contact trips it, guard snapshots every 10 steps (check_every) and periodic
# checkpoints only every 1000 steps: the checkpoint written on the violation is then the
# in-memory snapshot, not a periodic checkpoint.
scenario: {name: checkpointed}
platelets: {count: 24}
box: {initial_void_ratio: 12.0, seed: 7, lateral_size: 2.5 um}
medium: {concentration: 0.16 mol/L}
sedimentation: {max_steps: 1500, record_every: 500}
rest: {check_every: 10}
compression:
  levels: [1 kPa, 10 kPa, 100 kPa]
  max_steps_per_level: 300
output: {paraview: true}
checkpoint: {every_steps: 1000}
guards: {max_overlap_fraction: 1e-9}
