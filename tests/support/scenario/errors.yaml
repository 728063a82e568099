scenario:
  nam: typo
platelets:
  count: 0
  templates: papr
  area_um2: 0.64 um^2
  thicknes: 40 nm
  buoyant_density: -1650 kg/m^3
box:
  initial_void_ratio: 0
  lateral_size: automatic
  seed: -1
integrator:
  mode: quasistatic
  local_damping: 1
  time_step: 0 s
  skin: 0 nm
  free_step: -5 nm
  near_step_fraction: 1.5
rest:
  mean_force_ratio: 0
  check_every: 2.5
compression:
  control: stres
  levels: [1 MPa, 100 kPa, 0 kPa]
output:
  states: yes
  log_interval: 10
  paraviw: true
sedimentaton: {}
