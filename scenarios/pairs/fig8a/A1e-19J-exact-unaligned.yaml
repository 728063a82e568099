# Paper Figure 8a, diagnostic variant: as fig8a/A1e-19J-exact.yaml but with spin_1 = 0 and no
# offset. Then a corner of A overhangs B, and for theta between 0 and ~43 deg the sweep's gap (1
# nm) is not the net distance d_n (up to ~4.8 nm): shows why the other series are aligned.
# mechanical_gap: 0 nm, so that the DL and vdW laws themselves are shown, without the constant
# plateau below d_m (these figures study the laws, not the contact).
# Platelet 1 = A (4 edges, upper, tilted by theta), platelet 2 = B (7 edges, lower),
# vertex lists as in tests/support/platelets.hpp, 0.06 um thick.
# Run: build/tools/claydem pair THIS.yaml --out DIR   (all: scripts/make-pair-figures.sh)
pair:
  platelet_1: {polygon: [[0.00, 0.00], [0.55, 0.06], [0.50, 0.52], [0.04, 0.46]], polygon_unit: um, thickness: 0.06 um}   # A
  platelet_2: {polygon: [[0.28, 0.00], [0.17, 0.21], [-0.05, 0.29], [-0.25, 0.14], [-0.27, -0.09], [-0.10, -0.26], [0.15, -0.24]], polygon_unit: um, thickness: 0.06 um}   # B
  theta_deg: {from: 0, to: 90, count: 1801}
  gap_nm: [1.0]
medium:
  temperature: 293 K
  concentration: 0.0015 mol/L
  valence: 1
  relative_permittivity: 80.1
  surface_potential: 50 mV
  hamaker: 1e-19 J
  debye_convention: si
interaction:
  integration: exact
  cutoff: 10 nm
  mechanical_gap: 0 nm
  vdw_switch_angle: 73 deg
