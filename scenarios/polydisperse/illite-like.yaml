# A polydisperse bed (issue 13): 150 platelets whose templates are drawn from a log-normal
# number distribution of the equal-area diameter (median 0.9 um, sigma_ln 0.4, truncated to
# 0.4-2 um), thicker in proportion to their diameter (40 nm at 0.9 um: d / t = 22.5 for all),
# random convex outlines of 6 to 10 vertices stretched to aspect ratios 1.0-1.4. They settle
# in sea water and are compressed to 1 MPa. Illite-like in spirit (a spread of sizes with
# the thickness growing with the diameter), not fitted to a measured illite: replace the
# population's numbers with a measured distribution (a table of diameters and number
# fractions also works, docs/input-reference.md). Every key not given takes its default. The
# budgets keep the run to a few minutes on 2 cores; levels that end at their budget say so
# (converged = 0), as in the quick scenario. With seed 1 on 2 cores the run took 2.7 min:
# e = 16.5 after sedimentation, 4.5 at 100 kPa and 4.0 at 1 MPa (C_N = 4.0, I_F = 0.47),
# and no state at rest within these budgets (numbers of states not at rest are transients).
scenario:
  name: illite-like
platelets:
  count: 150
  population:
    diameter: {distribution: lognormal, median: 0.9 um, sigma_ln: 0.4, min: 0.4 um, max: 2 um}
    aspect_ratio: [1.0, 1.4]
    thickness: {reference_thickness: 40 nm, reference_diameter: 0.9 um, exponent: 1}
    shape: random_convex
    vertices: [6, 10]
    templates: 64       # distinct shapes; each platelet draws one of them with equal weight
                        # (the seed is box.seed's)
box:
  initial_void_ratio: 21.0
  # The automatic width is 3 largest template diameters (~7 um here): a thin bed. About
  # 1.5 of the largest platelets' length keeps the column a few platelets wide and deep.
  lateral_size: 4 um
  seed: 1
medium:
  concentration: 0.16 mol/L
interaction:
  contact:
    normal_stiffness: 600 N/m   # as in scenarios/quickstart.yaml (docs/engine.md)
integrator:
  near_step_fraction: 1.0
sedimentation:
  max_steps: 40000
  record_every: 5000
compression:
  control: stress
  levels: {from: 1 kPa, to: 1 MPa, per_decade: 2}
  max_steps_per_level: 20000
