# guard.yaml with the guards off: what a run stopped by guard.yaml resumes to.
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
guards: {enabled: false}
