# The checkpoint tests' run (run.yaml) in a periodic box (box.lateral: periodic): 24 platelets
# in a 2.5 um cell without side walls, a checkpoint every 40 steps, ParaView files with the
# images of the platelets that cross the cell's sides.
scenario: {name: checkpointed-periodic}
platelets: {count: 24}
box: {initial_void_ratio: 12.0, seed: 7, lateral_size: 2.5 um, lateral: periodic}
medium: {concentration: 0.16 mol/L}
sedimentation: {max_steps: 1500, record_every: 500}
rest: {check_every: 50}
compression:
  levels: [1 kPa, 10 kPa, 100 kPa]
  max_steps_per_level: 300
output: {paraview: true}
checkpoint: {every_steps: 40}
