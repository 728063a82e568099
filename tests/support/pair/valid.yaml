# A complete `claydem pair` input (SPEC 12) with every key set; read by pair_config_test.
pair:
  platelet_1:
    polygon: [[0, 0], [0.9, 0], [0.9, 0.6], [0, 0.6]]
    polygon_unit: um
    thickness: 40 nm
  platelet_2:
    # no polygon_unit: bare numbers are metres; clockwise order is accepted
    polygon: [[0, 0], [4.5e-7, 8e-7], [9e-7, 0]]
    thickness: 0.06 um
  spin_1: 17 deg
  offset: [0.1, -0.05]
  theta_deg: {from: 0, to: 90, count: 4}
  gap_nm: [0.5, 1, 2.5]
medium:
  temperature: 300 K
  concentration: 10 mM
  valence: 2
  relative_permittivity: 78.5
  surface_potential: 150 mV
  hamaker: 2.2e-20 J
  debye_convention: paper_eq3
interaction:
  integration: bands
  bands: 16
  cutoff: 12 nm
  mechanical_gap: 1.0 nm
  vdw_switch_angle: 70 deg
  skip_dl_above: 80 deg
  skip_vdw_between: [20 deg, 60 deg]
  parallel_tolerance: 0.25 deg
  contact:
    modulus: 20 MPa
    normal_stiffness: 60 N/m
    stiffness_ratio: 2.5
    friction: 0.4
    rolling_friction: 0.1
    radius: half_thickness
