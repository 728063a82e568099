# Paper Figure 5b: double-layer force vs net distance d_n between platelets A and B, theta = 0,
# d_n 0.5-15 nm (0.1 nm steps), N_x = 8 bands; this series: psi0 = 150 mV. Medium otherwise
# paper 2.1 defaults (293 K, 0.0015 mol/L, eps 80.1, v 1), SI Debye kappa. cutoff raised to 20
# nm so that the decay beyond the default 10 nm cut-off is visible; mechanical_gap: 0 nm, so
# that the DL and vdW laws themselves are shown, without the constant plateau below d_m (these
# figures study the laws, not the contact).
# Platelet 1 = A (4 edges, upper, tilted by theta), platelet 2 = B (7 edges, lower),
# vertex lists as in tests/support/platelets.hpp, 0.06 um thick.
# Alignment: spin_1 = 220 deg and offset [-0.06, 0] um put platelet 1's lowest vertex over
# platelet 2 at every theta in 0-90 deg (>= 20 nm inside its edge), so the sweep's gap (height
# of the lowest vertex above platelet 2's facet plane) equals the net distance d_n. With spin 0
# and no offset a corner of platelet 1 overhangs platelet 2 and d_n exceeds the gap (see
# docs/pair-figures.md).
# Run: build/tools/claydem pair THIS.yaml --out DIR   (all: scripts/make-pair-figures.sh)
pair:
  platelet_1: {polygon: [[0.00, 0.00], [0.55, 0.06], [0.50, 0.52], [0.04, 0.46]], polygon_unit: um, thickness: 0.06 um}   # A
  platelet_2: {polygon: [[0.28, 0.00], [0.17, 0.21], [-0.05, 0.29], [-0.25, 0.14], [-0.27, -0.09], [-0.10, -0.26], [0.15, -0.24]], polygon_unit: um, thickness: 0.06 um}   # B
  spin_1: 220 deg
  offset: [-0.06, 0]   # um
  theta_deg: [0]
  gap_nm: {from: 0.5, to: 15, count: 146}
medium:
  temperature: 293 K
  concentration: 0.0015 mol/L
  valence: 1
  relative_permittivity: 80.1
  surface_potential: 150 mV
  hamaker: 1e-19 J
  debye_convention: si
interaction:
  integration: bands
  bands: 8
  cutoff: 20 nm
  mechanical_gap: 0 nm
