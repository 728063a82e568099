# The paper's run at n = 0.16 mol/L (paper 2.5, Table 1): 500 platelets from the nine
# templates, sedimentation from e = 21 in a slender box, then stress-controlled 1-D
# compression from 1 kPa to 10 MPa (4 levels per decade). Table 1: A = 1e-19 J,
# psi0 = 200 mV, d_m = 0.9 nm, E = 10 MPa, xi_k = 2, mu = 0.5, mu_r = 0.15, 1650 kg/m^3.
# Step budgets bound the wall time (docs/engine.md); a stage that hits its budget is
# flagged (converged = 0, summary.json).
scenario:
  name: paper-n0.16
platelets:
  count: 500
  area_um2: 0.64
  thickness: 40 nm
  buoyant_density: 1650 kg/m^3
  inertial_density: 1650 kg/m^3
box:
  initial_void_ratio: 21.0
  seed: 1
medium:
  temperature: 293 K
  concentration: 0.16 mol/L
  valence: 1
  relative_permittivity: 80.1
  surface_potential: 200 mV
  hamaker: 1e-19 J
  debye_convention: si
interaction:
  mechanical_gap: 0.9 nm
  contact:
    modulus: 10 MPa
    # Table 1's E gives K_n = 2 E R = 1.83 N/m (R = 91.5 nm, SPEC 8). An edge-to-face bond
    # at d_m pulls with ~60 nN of van der Waals attraction, so that contact lets the edge
    # sink ~30 nm into the face (the platelets are 40 nm thick), and the deep-overlap guard
    # stops the run during sedimentation (docs/engine.md, "Contact stiffness"). This run
    # keeps the platelets nearly rigid, as PFC's blocks are meant to be: 600 N/m holds such
    # a bond at 0.1 nm. Delete this line for Table 1 literally.
    normal_stiffness: 600 N/m
    stiffness_ratio: 2
    friction: 0.5
    rolling_friction: 0.15
integrator:
  near_step_fraction: 1.0   # the in-contact step cap, 1.0 d_m: transmits the load (docs/engine.md)
sedimentation:
  max_steps: 60000
  record_every: 10000
compression:
  control: stress
  levels: {from: 1 kPa, to: 10 MPa, per_decade: 4}
  max_steps_per_level: 20000
