# Paper Figure 9, extension: as fig9/psi200mV.yaml (A over C, theta = 0, psi0 = 200 mV, 0.0015
# mol/L, d_m = 1.0 nm, K_n = 60 N/m) but d_n from -20 nm (solids overlapping by 20 nm, distance
# from EPA) to 5 nm in 0.1 nm steps: shows where the mechanical force K_n (d_m - d_n) finally
# outweighs the DLVO plateau below d_m.
# Platelet 1 = A (4 edges, upper, tilted by theta), platelet 2 = C (5 edges, lower),
# vertex lists as in tests/support/platelets.hpp, 0.06 um thick.
# Run: build/tools/claydem pair THIS.yaml --out DIR   (all: scripts/make-pair-figures.sh)
pair:
  platelet_1: {polygon: [[0.00, 0.00], [0.55, 0.06], [0.50, 0.52], [0.04, 0.46]], polygon_unit: um, thickness: 0.06 um}   # A
  platelet_2: {polygon: [[0.27, 0.05], [0.03, 0.30], [-0.24, 0.09], [-0.17, -0.23], [0.14, -0.25]], polygon_unit: um, thickness: 0.06 um}   # C
  theta_deg: [0]
  gap_nm: {from: -20, to: 5, count: 251}
medium:
  temperature: 293 K
  concentration: 0.0015 mol/L
  valence: 1
  relative_permittivity: 80.1
  surface_potential: 200 mV
  hamaker: 1e-19 J
  debye_convention: si
interaction:
  integration: bands
  bands: 8
  cutoff: 10 nm
  mechanical_gap: 1.0 nm
  contact:
    normal_stiffness: 60 N/m
