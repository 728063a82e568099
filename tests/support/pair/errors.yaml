# Many mistakes at once; pair_config_test checks that every one is reported.
pair:
  platelet_1:
    polygon: [[0, 0], [1, 0], [0.2, 0.2], [0, 1]]
    polygon_unit: um
    thikness: 40 nm
  platelet_2:
    polygon: [[0, 0], [1, 0], [0, 1]]
    polygon_unit: mj
    thickness: -40 nm
  spin_1: 17
  theta_deg: [0, 95]
  gap_nm: {from: 1, to: 10, count: 0}
  extra: 1
medium:
  temperature: -3 K
  concentration: 3 K
interaction:
  bands: 0
  skip_vdw_between: [60 deg, 20 deg]
  contact:
    modulus: "-3 MPa"
outputs: here
