# A small sweep for the command-line tests: platelet B over platelet C (tests/support/platelets.hpp).
pair:
  platelet_1:
    polygon: [[0.28, 0.00], [0.17, 0.21], [-0.05, 0.29], [-0.25, 0.14], [-0.27, -0.09], [-0.10, -0.26], [0.15, -0.24]]
    polygon_unit: um
    thickness: 0.06 um
  platelet_2:
    polygon: [[0.27, 0.05], [0.03, 0.30], [-0.24, 0.09], [-0.17, -0.23], [0.14, -0.25]]
    polygon_unit: um
    thickness: 60 nm
  spin_1: 17 deg
  offset: [0.04, -0.025]
  theta_deg: [0, 3, 80]
  gap_nm: {from: 0.5, to: 2.0, count: 4}
medium:
  concentration: 0.16 mol/L
interaction:
  integration: exact
