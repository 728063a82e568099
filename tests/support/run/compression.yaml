# A small compression run for the tests: 40 platelets settle briefly and are loaded from
# 1 kPa to 1 MPa; e must fall as p rises while C_N and I_F rise.
scenario: {name: small-compression}
platelets: {count: 40}
box: {initial_void_ratio: 12.0, seed: 3, lateral_size: 2.5 um}
medium: {concentration: 0.16 mol/L}
sedimentation: {max_steps: 4000, record_every: 4000}
compression:
  levels: [1 kPa, 10 kPa, 100 kPa, 1 MPa]
  max_steps_per_level: 5000
output: {paraview: false}
