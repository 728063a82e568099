# A small compression run for the tests: 40 platelets settle briefly and are loaded from
# 1 kPa to 1 MPa; e must fall as p rises while C_N and I_F rise, and the load must reach the
# floor. The contact is stiffer than Table 1's (K_n = 2 E R = 1.83 N/m), under which
# edge-to-face van der Waals bonds and the load push platelets through each other and the
# deep-overlap guard stops the run (docs/engine.md, "Contact stiffness"); the in-contact step cap is
# 1.0 d_m so that the load is transmitted.
scenario: {name: small-compression}
platelets: {count: 40}
box: {initial_void_ratio: 12.0, seed: 3, lateral_size: 2.5 um}
medium: {concentration: 0.16 mol/L}
interaction: {contact: {normal_stiffness: 600 N/m}}
integrator: {near_step_fraction: 1.0}
sedimentation: {max_steps: 4000, record_every: 4000}
compression:
  levels: [1 kPa, 10 kPa, 100 kPa, 1 MPa]
  max_steps_per_level: 15000
output: {paraview: false}
