pair:
  platelet_1: {polygon: [[0,0],[1,0],[1,1],[0,1],[0.5,0.5]], polygon_unit: um, thickness: -0 nm}
  platelet_2: {polygon: [[0,0],[1e-320,0],[0,1e-320]], thickness: .nan}
  theta_deg: [.inf, -.inf, .nan]
  gap_nm: [0x10, 0o7, 1_000]
  offset: [[1], {a: 2}]
