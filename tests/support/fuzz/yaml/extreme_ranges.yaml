compression:
  levels: {from: 1e-300, to: 1e300, per_decade: 1000}
pair:
  theta_deg: {from: 0, to: 90, count: 1000000}
  gap_nm: {from: 1e-320, to: 1e308, count: 3}
