# Paper Figure 9: normal response (DL, vdW, mechanical and net force) between platelets A and C,
# theta = 0, d_n 0.5-5 nm in 0.025 nm steps, mechanical cut-off gap d_m = 1.0 nm, K_n = 60 N/m,
# N_x = 8 bands. This series: variant: psi0 = 200 mV and the printed Eq. 3 Debye parameter.
# Platelet 1 = A (4 edges, upper, tilted by theta), platelet 2 = C (5 edges, lower),
# vertex lists as in tests/support/platelets.hpp, 0.06 um thick.
# Run: build/tools/claydem pair THIS.yaml --out DIR   (all: scripts/make-pair-figures.sh)
pair:
  platelet_1: {polygon: [[0.00, 0.00], [0.55, 0.06], [0.50, 0.52], [0.04, 0.46]], polygon_unit: um, thickness: 0.06 um}   # A
  platelet_2: {polygon: [[0.27, 0.05], [0.03, 0.30], [-0.24, 0.09], [-0.17, -0.23], [0.14, -0.25]], polygon_unit: um, thickness: 0.06 um}   # C
  theta_deg: [0]
  gap_nm: {from: 0.5, to: 5, count: 181}
medium:
  temperature: 293 K
  concentration: 0.0015 mol/L
  valence: 1
  relative_permittivity: 80.1
  surface_potential: 200 mV
  hamaker: 1e-19 J
  debye_convention: paper_eq3
interaction:
  integration: bands
  bands: 8
  cutoff: 10 nm
  mechanical_gap: 1.0 nm
  contact:
    normal_stiffness: 60 N/m
