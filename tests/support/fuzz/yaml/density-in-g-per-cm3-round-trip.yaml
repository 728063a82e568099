# Every key of a `claydem run` scenario, most with a non-default value and a unit.
scenario:
  name: full_test
platelets:
  count: 120
  templates: paper
  area_um2: 0.5
  thickness: 0.05 um
  buoyant_density: 1.75 g/cm^3
  inertial_density: 2650 kg/m^3
box:
  initial_void_ratio: 15.5
  lateral_size: 2.4 um
  seed: 42
  min_initial_gap: 10 nm
  wall_friction: 0.1
medium:
  concentration: 10 mM
  surface_potential: 50 mV
interaction:
  integration: bands
  dlvo_scale: 0.5
  contact:
    normal_stiffness: 60 N/m
integrator:
  mode: dynamic
  local_damping: 0
  time_step: 5 us
  skin: 15 nm
  free_step: 2e-9           # bare: metres
  near_step_fraction: 0.25
  gravity: 0 m/s^2
  stiffness_safety: 2
  relaxation: fire
rest:
  mean_force_ratio: 1e-5
  max_force_ratio: 0.001
  max_step: 1 pm
  check_every: 10
sedimentation:
  max_steps: 1000000
  record_every: 500
compression:
  control: strain
  levels: [10 kPa, 100 kPa, 1 MPa]
  stress_tolerance: 0.01
  servo_gain: 0.25
  servo_integral_gain: 0.05
  max_steps_per_level: 5000
  strain_per_step: 1e-5
  final_strain: 0.3
  record_strain: 0.02
  final_stress: 5 MPa
output:
  states: false
  paraview: false
  log_interval: 2 min
