# The fewest keys a pair sweep needs; everything else takes its default.
pair:
  platelet_1: {polygon: [[0, 0], [1, 0], [0, 1]], polygon_unit: um, thickness: 40 nm}
  platelet_2: {polygon: [[0, 0], [1, 0], [0, 1]], polygon_unit: um, thickness: 40 nm}
  theta_deg: [0]
  gap_nm: {from: 2, to: 2, count: 1}
