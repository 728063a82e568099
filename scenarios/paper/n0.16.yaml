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
    stiffness_ratio: 2
    friction: 0.5
    rolling_friction: 0.15
sedimentation:
  max_steps: 60000
  record_every: 10000
compression:
  control: stress
  levels: {from: 1 kPa, to: 10 MPa, per_decade: 4}
  max_steps_per_level: 20000
