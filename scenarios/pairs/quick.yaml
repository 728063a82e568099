# Quick pair sweep (the README's main job; runs in well under a second): platelet B over C,
# theta 0-20 deg in 2 deg steps x gaps 0.5, 1, 2, 5 nm, paper Table 1 medium at n = 0.16 mol/L
# (293 K, 200 mV, eps 80.1, v 1, A = 1e-19 J), default interaction (exact, d_m = 0.9 nm, cutoff
# 10 nm, Table 1 contact: E = 10 MPa). The 0.5 nm gap is inside d_m, so F_mech_N is non-zero
# there.
# Platelet 1 = B (7 edges, upper, tilted by theta), platelet 2 = C (5 edges, lower),
# vertex lists as in tests/support/platelets.hpp, 0.06 um thick.
# Alignment: spin_1 = 320 deg and offset [-0.03, 0] um put platelet 1's lowest vertex over
# platelet 2 at every theta in 0-90 deg (>= 20 nm inside its edge), so the sweep's gap (height
# of the lowest vertex above platelet 2's facet plane) equals the net distance d_n. With spin 0
# and no offset a corner of platelet 1 overhangs platelet 2 and d_n exceeds the gap (see
# docs/pair-figures.md).
# Run: build/tools/claydem pair THIS.yaml --out DIR   (all: scripts/make-pair-figures.sh)
pair:
  platelet_1: {polygon: [[0.28, 0.00], [0.17, 0.21], [-0.05, 0.29], [-0.25, 0.14], [-0.27, -0.09], [-0.10, -0.26], [0.15, -0.24]], polygon_unit: um, thickness: 0.06 um}   # B
  platelet_2: {polygon: [[0.27, 0.05], [0.03, 0.30], [-0.24, 0.09], [-0.17, -0.23], [0.14, -0.25]], polygon_unit: um, thickness: 0.06 um}   # C
  spin_1: 320 deg
  offset: [-0.03, 0]   # um
  theta_deg: {from: 0, to: 20, count: 11}
  gap_nm: [0.5, 1, 2, 5]
medium:
  temperature: 293 K
  concentration: 0.16 mol/L
  valence: 1
  relative_permittivity: 80.1
  surface_potential: 200 mV
  hamaker: 1e-19 J
  debye_convention: si
interaction:
  integration: exact
  cutoff: 10 nm
  mechanical_gap: 0.9 nm
